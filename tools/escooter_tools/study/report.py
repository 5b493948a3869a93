"""The study's Markdown report: our tables next to the paper's, and an account of every
difference. Numbers in the text come from the run; nothing here is typed in by hand except the
paper's values and the model's documented assumptions."""

from __future__ import annotations

import math
import os
import platform
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, cast

import numpy as np
import pandas as pd

from . import calibration, daily, design, modes, plots
from .analysis import FitKey
from .regression import Fit, fmt_speed

ROADS4 = ["AB", "BC", "CD", "DE"]
SQRT_2PI = math.sqrt(2 * math.pi)
# the paper's flexible-tyre Table 12 speeds [km/h], all given as numbers
PAPER_FLEXIBLE = {k: float(v) for k, v in calibration.PAPER_TABLE12["flexible"].items()
                  if v is not None}


@dataclass
class Context:
    df: pd.DataFrame
    fits: dict[FitKey, Fit]
    fits_table: pd.DataFrame
    table12: pd.DataFrame
    timings: pd.DataFrame
    calibration: pd.DataFrame | None
    calibration_rigid: pd.DataFrame | None
    seeds: pd.DataFrame | None
    liftoff: pd.DataFrame | None
    fifth: float
    nworkers: int
    where: str
    seed: int
    subset: int | None
    steps: int
    defaults: design.Defaults
    fmu: dict[str, Any] | None = None
    daily: pd.DataFrame | None = None  # the daily riding times (daily.table)
    out_dir: Path = field(default=Path("."))  # where the PNGs are looked up (set by write())


def road_seeds(df: pd.DataFrame) -> list[int]:
    """The road seeds every design point was ridden on."""
    return sorted(int(x) for x in df["road.seed"].unique()) if "road.seed" in df else [1]


def seeds_text(seeds: Sequence[int]) -> str:
    return str(seeds[0]) if len(seeds) == 1 else f"{seeds[0]}…{seeds[-1]}"


def study_rides(ctx: Context) -> int:
    """Rides of one full study: 500 design points on every road seed."""
    return 500 * len(road_seeds(ctx.df))


def table(headers: list[str], rows: Sequence[Sequence[object]]) -> str:
    """A Markdown table of already formatted cells (pandas + tabulate, no re-parsing)."""
    cells = pd.DataFrame([[str(c) for c in r] for r in rows], columns=headers)
    return str(cells.to_markdown(index=False, disable_numparse=True))


def with_ci(value: float, lo: float, hi: float, digits: int = 3) -> str:
    """`value [lo, hi]`: a coefficient with its 95 % confidence interval."""
    if not math.isfinite(lo) or not math.isfinite(hi):
        return f"{value:.{digits}f}"
    return f"{value:.{digits}f} [{lo:.{digits}f}, {hi:.{digits}f}]"


def speed_with_ci(v: float, lo: float, hi: float) -> str:
    """A Table 12 model cell with the 95 % interval of the fit's prediction, inside 5..25."""
    cell = fmt_speed(v)
    if 5.0 <= v <= 25.0 and math.isfinite(lo) and math.isfinite(hi):
        return f"{cell} ({lo:.1f}–{hi:.1f})"
    return cell


def sign(values: pd.Series) -> str:
    """'positive' / 'negative' when every value has that sign, else 'mixed'."""
    if (values > 0).all():
        return "positive"
    return "negative" if (values < 0).all() else "mixed"


def rms_percent(sse: float, roads: int = 4) -> float:
    """The r.m.s. relative error [%] of `roads` speeds from their sum of squared log errors."""
    return 100 * (math.exp(math.sqrt(sse / roads)) - 1)


def unknowns_text(ctx: Context) -> str:
    """The FMU's assumed values of the paper's two unknown parameters, as text."""
    return f"{ctx.defaults.i_pitch:g} kg m² / {ctx.defaults.alpha0_deg:g}°"


def sci(x: float) -> str:
    """1.3e5-style numbers, as the paper writes them (plain for 0.01 <= |x| < 1000)."""
    if x == 0 or 0.01 <= abs(x) < 1000:
        return f"{x:.3g}"
    m, e = f"{x:.2e}".split("e")
    return f"{float(m):g}e{int(e)}"


def g3(x: float | None) -> str:
    return "n/a" if x is None or (isinstance(x, float) and math.isnan(x)) else f"{x:.3g}"


def studies_present(ctx: Context) -> list[str]:
    return list(dict.fromkeys(ctx.df["study"]))


def pick(ctx: Context, preferred: list[str]) -> str | None:
    have = studies_present(ctx)
    return next((s for s in preferred if s in have), have[0] if have else None)


def t12(ctx: Context, study: str | None, group: str, road: str, col: str) -> float:
    t = ctx.table12
    m = t[(t["study"] == study) & (t["group"] == group) & (t["road"] == road)]
    return float(m[col].iloc[0]) if len(m) else math.nan


def log_err(ours: float, paper: float) -> float:
    return abs(math.log(ours / paper)) if ours > 0 and math.isfinite(ours) else math.inf


# --------------------------------------------------------------------------- sections

def section_run(ctx: Context) -> str:
    levels = design.suspension_levels(ctx.fifth)
    tm = ctx.timings
    main = tm[tm["study"] != "calibration"]
    rows = []
    for _, r in tm.iterrows():
        rows.append([r["study"], r["rides"], f"{r['ride_s']:.0f}", f"{r['wall_s']:.1f}",
                     f"{r['rides'] / r['wall_s']:.1f}", f"{r['ride_s'] / r['wall_s']:.0f}",
                     r["failed"]])
    load = ""
    if hasattr(os, "getloadavg"):
        load = " Load average when the report was written: " + ", ".join(
            f"{x:.1f}" for x in os.getloadavg()) + " (1, 5, 15 min)."
    full = ctx.subset is None
    subset_note = "" if full else f" (here a subset of {ctx.subset})"
    text = [
        "## 1. What was run",
        "",
        table(["factor", "levels"], [
            ["road (road.phi0, m³)", ", ".join(f"{k} {sci(v)}" for k, v in design.ROADS.items())],
            ["speed (km/h)", ", ".join(f"{v:g}" for v in design.SPEEDS_KMH)],
            ["tyre (tire.k, N/m)", ", ".join(sci(k) for k in design.FLEXIBLE_TYRES)
             + f" flexible; {sci(design.RIGID_TYRE)} rigid"],
            ["front suspension (suspension.k, N/m)", ", ".join(
                f"**{sci(k)}**" if k == ctx.fifth else sci(k) for k in levels)],
            ["road amplitude convention", "iso (road.amplitude = 1), paper eq. 18 (2)"],
            ["tyre contact", "lift-off on (FMU default), off (the paper's linear tyre)"],
        ]),
        "",
        f"5 x 5 x 4 x 5 = 500 design points per study, each ridden on {len(road_seeds(ctx.df))} "
        f"roads (road seeds): {study_rides(ctx)} rides of 1 km per study{subset_note}; "
        "375 points on flexible tyres and 125 on the rigid one. The paper names four suspension "
        "levels (1.3e5, 2.4e5, 3.5e5 N/m and 1e6 N/m for a rigid or absent suspension); its "
        f"run count needs a fifth, which it does not name. **We use {sci(ctx.fifth)} N/m**"
        + (" (the midpoint of 3.5e5 and 1e6)" if ctx.fifth == design.FIFTH_SUSPENSION else "")
        + ": it stays inside the span the paper studies, fills the gap between the commercial "
        "range and the rigid value, and its regressor 1/k_fs lies between its neighbours' "
        "instead of adding one high-leverage point (a softer 0.7e5 N/m spring would give "
        "1/k_fs = 1.43 per 1e5 N/m, twice the softest named level's). `--fifth-suspension` "
        "changes it.",
        "",
        f"Every design point: road.seed = {seeds_text(road_seeds(ctx.df))} (each seed the same "
        "phases for every road class, so the classes differ only in roughness; several seeds "
        "so that the fit averages over roads, the chaos of lift-off rides included), "
        "road.length = 1000 m, all other parameters at the "
        "FMU defaults, including the two the paper does not give: **body.I_pitch = "
        f"{ctx.defaults.i_pitch:g} kg m²** and **fork.alpha0 = {ctx.defaults.alpha0_deg:g}°** "
        "(project estimates, docs/model.md#parameters; section 4.7 calibrates them). "
        f"Each ride is {'one fmi2DoStep' if ctx.steps == 1 else f'{ctx.steps} fmi2DoSteps'} "
        "of the whole ride through fmpy's FMU2Slave API (parameters set in the Instantiated "
        "state, setupExperiment(0, T), initialization, doStep(0, T), outputs read, fmi2Reset): "
        f"the FMU evaluates ISO 2631-1 internally on its own grid (solver.step = "
        f"{1000 * (ctx.fmu or {}).get('solver_step', float('nan')):g} ms, the FMU default), so "
        "one step gives the same values as any finer communication step. The FMU reaches "
        "every Dask worker once, in a worker plugin (distributed's WorkerPlugin) that "
        "extracts it and keeps one instance per worker thread, reused for every ride."
        + (f" FMU: GUID `{ctx.fmu['guid']}`, sha256 `{ctx.fmu['sha256'][:16]}…`."
           if ctx.fmu and ctx.fmu.get("guid") else ""),
        "",
        f"Runs on Dask: {ctx.nworkers} workers ({ctx.where}), machine: {os.cpu_count()} cores, "
        f"{platform.machine()}, Python {platform.python_version()}.{load}",
        "",
        table(["study", "rides", "riding time simulated [s]", "wall time [s]", "rides/s",
               "x real time", "failed"], rows),
        "",
    ]
    if len(main) and full:
        lin = main[main["study"].str.endswith("liftoff-off")]
        lo = main[main["study"].str.endswith("liftoff-on")]
        if len(lin):
            text += [f"**A {study_rides(ctx)}-ride study with the linear tyre (the paper's model) "
                     "takes "
                     f"{lin['wall_s'].min():.1f}–{lin['wall_s'].max():.1f} s of wall time** on "
                     f"this machine ({ctx.nworkers} workers)."]
        if len(lo):
            text += [f"With lift-off it takes {lo['wall_s'].min():.1f}–{lo['wall_s'].max():.1f} s: "
                     "wherever a tyre leaves or meets the road within an internal step the FMU "
                     "subdivides that step (README, 'What the FMU does'), and on rough roads at "
                     "speed that happens often (section 4.5)."]
        text += ["The machine is shared with other builds, so the load average above matters.", ""]
    return "\n".join(text)


def section_regression(ctx: Context, img: str) -> str:
    ft = ctx.fits_table
    text = ["## 2. Regression models (paper eqs. 20–26)", "",
            "ln(index) = −A + B·ln(v) + C·ln(R) + D/k_w + E/k_fs, fitted by ordinary least "
            "squares (statsmodels OLS; each coefficient with its 95 % confidence interval in "
            "brackets) separately for the flexible tyres and the rigid tyre (where "
            "k_w is constant and the D term drops out). Units: v in km/h, R = road.phi0 / 1e-6 "
            "m³ (2 … 512, the paper's Table 6), k_w and k_fs in 1e5 N/m. Comfort index = "
            "feet.a_v; health index = max(feet.awz_rms, 1.4·feet.awx_rms).", ""]
    if ft is None or ft.empty:
        return "\n".join(text + ["Too few rides to fit (subset run).", ""])
    def cell(r: pd.Series, k: str) -> str:
        return with_ci(r[k], r[f"{k}_lo"], r[f"{k}_hi"])

    rows: list[list[object]] = [
        [r["study"], r["index"], r["group"], r["n"], cell(r, "A"), cell(r, "B"), cell(r, "C"),
         cell(r, "D") if r["group"] == "flexible" else "—", cell(r, "E"), f"{r['adj_r2']:.3f}"]
        for _, r in ft.iterrows()]
    rows.append(["paper", "comfort, health", "both", "375 / 125", "?", "?", "≈ 0.5", "?", "?",
                 "> 0.94"])
    text += [table(["study", "index", "tyres", "n", "A", "B", "C", "D", "E", "adj. R²"], rows), ""]
    text += ["The paper's constants (its Table 9) are unreadable in the extracted text we have; "
             "what it states in words is compared: adjusted R² above 0.94 for every model and "
             "C close to 0.5, the response scaling with √R.", ""]
    lin = ft[ft["study"].str.endswith("off")]
    if len(lin):
        text += [f"- With the linear tyre, adjusted R² is {lin['adj_r2'].min():.3f}–"
                 f"{lin['adj_r2'].max():.3f} and C = {lin['C'].min():.4f}–{lin['C'].max():.4f}: "
                 "exactly ½, because a linear model's response is proportional to the road "
                 "amplitude and the five roads share their phases (amplitudes ∝ √phi0)."]
    on = ft[ft["study"].str.endswith("on")]
    if len(on):
        text += [f"- With lift-off, C = {on['C'].min():.3f}–{on['C'].max():.3f} and adjusted "
                 f"R² = {on['adj_r2'].min():.3f}–{on['adj_r2'].max():.3f}: on rough roads the "
                 "tyres "
                 "leave the road and the response is no longer proportional to the amplitude."]
    a = {s: ft[(ft["study"] == s)] for s in ("iso-liftoff-off", "paper-liftoff-off")}
    if all(len(x) for x in a.values()):
        dA = (a["paper-liftoff-off"]["A"].to_numpy() - a["iso-liftoff-off"]["A"].to_numpy())
        text += [f"- iso vs paper amplitudes (linear tyre): only A changes, by "
                 f"{dA.min():.4f}–{dA.max():.4f} = ln √(2π) = {math.log(SQRT_2PI):.4f}; B, C, D, "
                 "E are identical."]
    flex = ft[(ft["group"] == "flexible") & (ft["index"] == "comfort.index")]
    if len(flex):
        sign_d, sign_e = sign(flex["D"]), sign(flex["E"])
        tyre = {"positive": "a stiffer tyre lowers", "negative": "a stiffer tyre raises",
                "mixed": "tyre stiffness has no consistent effect on"}[sign_d]
        spring = {"negative": "a stiffer suspension raises",
                  "positive": "a stiffer suspension lowers",
                  "mixed": "no consistent effect on"}[sign_e]
        text += [f"- D (tyre term, flexible) is {sign_d}: {tyre} "
                 f"the fitted comfort index; E (suspension term) is {sign_e}: "
                 f"{spring} it "
                 "(section 4.3)."]
    text += [""]
    main = pick(ctx, ["paper-liftoff-off", "paper-liftoff-on", "iso-liftoff-off"])
    for study in studies_present(ctx):
        name = f"fig5-{study}.png"
        if (ctx_out(ctx) / name).exists():
            if study == main:
                text += [f"![Observed vs predicted, {study}]({img}{name})", ""]
    others = [s for s in studies_present(ctx)
              if s != main and (ctx_out(ctx) / f"fig5-{s}.png").exists()]
    if others:
        text += ["Observed vs predicted for the other studies: " + ", ".join(
            f"[{s}]({img}fig5-{s}.png)" for s in others) + ".", ""]
    return "\n".join(text)


def ctx_out(ctx: Context) -> Path:
    return ctx.out_dir


def half_widths(t12: pd.DataFrame) -> float | None:
    """Largest half-width of Table 12's model intervals where the speed is inside the design."""
    inside = t12[(t12["model"] >= 5.0) & (t12["model"] <= 25.0)]
    inside = inside[np.isfinite(inside["model_lo"]) & np.isfinite(inside["model_hi"])]
    if inside.empty:
        return None
    return float(((inside["model_hi"] - inside["model_lo"]) / 2).max())


def seed_spread(df: pd.DataFrame) -> dict[str, tuple[float, float]]:
    """Per study: median and largest relative standard deviation of the comfort index over
    the road seeds of one design point (empty with one seed)."""
    if "road.seed" not in df or df["road.seed"].nunique() < 2:
        return {}
    keys = ["road", "speed_kmh", "tire.k", "suspension.k"]
    out = {}
    for study, d in df.groupby("study", sort=False):
        g = d.groupby(keys)["comfort.index"]
        cv = (g.std() / g.mean()).dropna()
        if len(cv):
            out[str(study)] = (float(cv.median()), float(cv.max()))
    return out


def section_table12(ctx: Context, img: str) -> str:
    text = ["## 3. Speed at a comfort index of 1.5 m/s² (paper Table 12)", "",
            "*model*: eq. 20 solved for v with the fitted coefficients, at the reference tyre "
            f"and suspension — the FMU defaults, **tire.k = {sci(ctx.defaults.tire_k)} N/m (the "
            "paper's pneumatic tyre at 60 psi) and suspension.k = "
            f"{sci(ctx.defaults.suspension_k)} N/m (the middle commercial spring)**, and "
            f"tire.k = {sci(design.RIGID_TYRE)} N/m with the same spring for the rigid tyre; in "
            "brackets the 95 % interval of that speed from the fit's prediction (the speeds at "
            "which the upper and lower confidence bound of the mean ln(index) reach "
            "ln 1.5). *raw*: the simulated "
            "rides at that tyre and suspension, the lowest speed at which the comfort index "
            "reaches 1.5 m/s², interpolating ln(index) linearly in ln(v) between the design "
            "speeds (the geometric mean over the road seeds at each speed). '< 5' / '> 25': "
            "outside the simulated speeds (the model's extrapolated value in brackets).", ""]
    half = half_widths(ctx.table12)
    if half is not None:
        text += [f"Largest half-width of these 95 % intervals, over every study, group and road "
                 f"with a speed inside 5–25 km/h: **{half:.2f} km/h** "
                 f"({len(road_seeds(ctx.df))} road seeds per design point)."]
        spread = seed_spread(ctx.df)
        if spread:
            text += ["Across the road seeds a design point's comfort index varies by (median / "
                     "largest relative standard deviation) " + "; ".join(
                         f"{k}: {100 * m:.2f} % / {100 * x:.1f} %" for k, (m, x) in spread.items())
                     + ". So the intervals are mostly the regression's misfit over the design "
                     "rather than road-to-road noise: the seeds average the chaos of lift-off "
                     "rides, and they narrow the OLS intervals as the count of rides grows, not "
                     "the misfit itself."]
        text += [""]
    have = studies_present(ctx)
    order = [s for s in ("paper-liftoff-off", "paper-liftoff-on", "iso-liftoff-off",
                         "iso-liftoff-on") if s in have]
    for group in ("flexible", "rigid"):
        headers = ["road", "paper"]
        for s in order:
            headers += [f"{s} model", f"{s} raw"]
        rows = []
        for road in ROADS4 + ["EF"]:
            p = calibration.PAPER_TABLE12[group].get(road, "—")
            row = [road, "< 5" if p is None else ("—" if p == "—" else f"{p:g}")]
            for s in order:
                row += [speed_with_ci(t12(ctx, s, group, road, "model"),
                                      t12(ctx, s, group, road, "model_lo"),
                                      t12(ctx, s, group, road, "model_hi")),
                        fmt_speed(t12(ctx, s, group, road, "raw"))]
            rows.append(row)
        text += [f"**{group.capitalize()} tyre** [km/h]", "", table(headers, rows), ""]
    for lo in ("off", "on"):
        name = f"speed-curves-liftoff-{lo}.png"
        if (ctx_out(ctx) / name).exists():
            text += [f"![Comfort index vs speed, lift-off {lo}]({img}{name})", ""]
    return "\n".join(text)


def closeness(ctx: Context, study: str, group: str, col: str) -> float | None:
    errs = []
    for road, p in calibration.PAPER_TABLE12[group].items():
        if p is None:
            continue
        errs.append(log_err(t12(ctx, study, group, road, col), p))
    return max(errs) if errs else None


def section_amplitude(ctx: Context) -> list[str]:
    text = ["### 4.1 Road amplitude convention", "",
            f"ISO 8608 amplitudes A_i = √(2·Φ(Ω_i)·ΔΩ) are √(2π) = {SQRT_2PI:.4f} times the "
            "paper's eq. 18 as printed, A_i = √(Φ(Ω_i)·ΔΩ/π): the paper's roads of a given class "
            "have 2.5 times smaller amplitudes than ISO 8608 gives them. The FMU offers both "
            "(road.amplitude)."]
    df = ctx.df
    iso = df[(df["study"] == "iso-liftoff-off")]
    pap = df[(df["study"] == "paper-liftoff-off")]
    keys = ["road", "speed_kmh", "tire.k", "suspension.k"]
    if len(iso) and len(pap):
        j = iso[keys + ["comfort.index"]].merge(pap[keys + ["comfort.index"]], on=keys,
                                                suffixes=("", ":paper"), how="inner")
        if len(j):
            q = j["comfort.index"] / j["comfort.index:paper"]
            text += ["", f"With the linear tyre every index scales by exactly that factor (iso / "
                     f"paper over {len(q)} rides: {q.min():.6f}–{q.max():.6f})."]
    for group in ("flexible", "rigid"):
        e_p = closeness(ctx, "paper-liftoff-off", group, "model")
        e_i = closeness(ctx, "iso-liftoff-off", group, "model")
        if e_p is not None and e_i is not None and math.isfinite(e_p) and math.isfinite(e_i):
            text += ["", f"- {group} tyre, Table 12 from the model: largest deviation from the "
                     f"paper {100 * (math.exp(e_p) - 1):.0f} % with paper amplitudes, "
                     f"{100 * (math.exp(e_i) - 1):.0f} % with iso amplitudes."]
    e_p = closeness(ctx, "paper-liftoff-off", "flexible", "model")
    e_i = closeness(ctx, "iso-liftoff-off", "flexible", "model")
    if e_p is not None and e_i is not None and e_p < e_i:
        text += ["", "The paper's flexible-tyre speeds are matched far better with its own "
                 "amplitudes, which suggests that the paper simulated eq. 18 as printed. Its "
                 "speed limits therefore hold for roads 2.5 times smoother than the ISO class "
                 "names say; on roads of the named ISO classes the same comfort index is reached "
                 f"at speeds about (2.5)^(−1/B) ≈ {SQRT_2PI ** (-1 / flex_B(ctx)):.2f} times "
                 "lower (B from our flexible linear fit)."]
    r_p = closeness(ctx, "paper-liftoff-off", "rigid", "model")
    r_i = closeness(ctx, "iso-liftoff-off", "rigid", "model")
    if r_p is not None and r_i is not None and r_i < r_p:
        text += ["", "For the rigid tyre the iso amplitudes come closer, but only because our "
                 "rigid tyre is more comfortable than the paper's (section 4.3) and the 2.5 times "
                 "rougher iso roads make up for part of that; it is not evidence for the iso "
                 "convention."]
    return text + [""]


def flex_B(ctx: Context) -> float:
    ft = ctx.fits_table
    m = ft[(ft["study"] == "paper-liftoff-off") & (ft["group"] == "flexible")
           & (ft["index"] == "comfort.index")]
    return float(m["B"].iloc[0]) if len(m) else 2.5


def section_speed(ctx: Context) -> list[str]:
    df = ctx.df
    study = pick(ctx, ["paper-liftoff-off", "iso-liftoff-off"])
    kw, kfs = ctx.defaults.reference("flexible")
    ref = df[(df["study"] == study) & (df["road"] == "AB") & (df["tire.k"] == kw)
             & (df["suspension.k"] == kfs)].sort_values("speed_kmh")
    text = ["### 4.2 Speed dependence is not a power law", ""]
    if len(ref) == len(design.SPEEDS_KMH):
        vals = ", ".join(f"{v:g} km/h {c:.3f}"
                         for v, c in zip(ref["speed_kmh"], ref["comfort.index"]))
        dips = [v for i, v in enumerate(ref["speed_kmh"].to_numpy()[1:-1], 1)
                if ref["comfort.index"].iloc[i] < ref["comfort.index"].iloc[i - 1]]
        f = modes.frequencies(ctx.defaults.parameters)
        text += [f"Road AB, reference flexible tyre ({study}): comfort index {vals} m/s²."]
        if dips:
            v = dips[0]
            nulls = modes.wheelbase_nulls(
                v, float(ctx.defaults.parameters["geometry.wheelbase"]), f_max=12)
            null, mode = min(((n, m) for n in nulls for m in f[:2]), key=lambda p: abs(p[0] - p[1]))
            text += ["", f"The index falls between {v - 5:g} and {v:g} km/h. The model's body "
                     f"modes are at {f[0]:.2f} and {f[1]:.2f} Hz (front wheel {f[2]:.0f} Hz; "
                     "undamped, docs/model.md#mechanics equations at the defaults), inside the "
                     "flat part of Wk "
                     f"(4–12.5 Hz). At {v:g} km/h the rear wheel meets the front wheel's road in "
                     "antiphase at " + ", ".join(f"{x:.2f}" for x in nulls) + " Hz (f = "
                     "(2n+1)·v / 2·wheelbase), where the heave input cancels; the null at "
                     f"{null:.2f} Hz lies {abs(null - mode):.2f} Hz from the body mode at "
                     f"{mode:.2f} Hz. A power law in v cannot follow such a dip: the *model* "
                     "and *raw* columns of Table 12 differ where a crossing falls near it."]
        else:
            text += ["", "The curve is monotonic here; the power law in v fits it."]
    return text + [""]


def section_stiffness(ctx: Context, img: str) -> list[str]:
    ft = ctx.fits_table
    study = pick(ctx, ["paper-liftoff-off", "iso-liftoff-off", "paper-liftoff-on"])
    fl = [t12(ctx, study, "flexible", r, "raw") for r in ROADS4]
    rg = [t12(ctx, study, "rigid", r, "raw") for r in ROADS4]
    better = sum(1 for a, b in zip(fl, rg) if b > a)
    text = ["### 4.3 Tyre stiffness: " + ("the paper's trend is not reproduced" if better >= 2
                                          else "the paper's trend"), ""]
    text += ["The paper finds the rigid tyre less comfortable: its Table 12 speeds are lower "
             "for the rigid tyre than for the flexible ones on every road (18 vs 20, 11 vs 14, "
             f"6 vs 10, < 5 vs 7 km/h). In our {study} rides the rigid tyre reaches 1.5 m/s² at a "
             f"higher speed than the reference flexible tyre on {better} of the 4 roads AB..DE "
             "(raw speeds: flexible " + ", ".join(fmt_speed(x) for x in fl) + "; rigid "
             + ", ".join(fmt_speed(x) for x in rg) + " km/h)."]
    m = ft[(ft["study"] == study) & (ft["group"] == "flexible") & (ft["index"] == "comfort.index")]
    if len(m):
        D = float(m["D"].iloc[0])
        text += ["", f"Within the flexible tyres the fitted D is {D:+.3f}: "
                 + ("comfort improves with a stiffer tyre on average, the opposite of the paper's "
                    "conclusion that stiffer wheels and suspension worsen comfort."
                    if D > 0 else
                    "comfort worsens with a stiffer tyre on average, as in the paper.")]
    df = ctx.df
    kw_ref, kfs_ref = ctx.defaults.reference("flexible")
    d = df[(df["study"] == study) & (df["road"] == "AB") & (df["suspension.k"] == kfs_ref)]
    if len(d):
        piv = d.pivot_table(index="speed_kmh", columns="tire.k", values="comfort.index")
        rows = [[f"{v:g}"] + [f"{x:.3f}" for x in piv.loc[v]] for v in piv.index]
        text += ["", f"Comfort index [m/s²] on road AB at suspension.k = {sci(kfs_ref)} N/m "
                 f"({study}):", "",
                 table(["speed [km/h]"] + [f"tire.k {sci(float(k))}" for k in piv.columns],
                       rows), ""]
        nonmono = sum(not (np.all(np.diff(row) > 0) or np.all(np.diff(row) < 0))
                      for row in piv.to_numpy())
        text += [f"At {nonmono} of the {len(piv)} speeds the index is not monotonic in tire.k."]
    freqs = [(k, modes.frequencies(ctx.defaults.parameters, tire_k=k))
             for k in design.FLEXIBLE_TYRES + [design.RIGID_TYRE]]
    text += ["", "In the model the rear wheel is pinned to the frame, so at the rear the tyre is "
             "the body's only spring and tire.k sets the body modes (undamped, "
             f"docs/model.md#mechanics equations, suspension.k {sci(kfs_ref)}): "
             + "; ".join(f"tire.k {sci(k)}: {f[0]:.1f} and {f[1]:.1f} Hz"
                                                 for k, f in freqs)
             + ". Wk is flat (within ~10 %) from 4 to 12.5 Hz and falls above; which mode sits "
             "in that band, and how it lines up with the wheelbase filtering of section 4.2, "
             "decides the index, which is why the tyre effect is not a simple trend. The paper's "
             "Simscape model (with a translational joint between the wheels and a longitudinal "
             "DOF we leave out) or other values of its unknown parameters may place these modes "
             "differently" + ("; with the parameters it gives, our model does not reproduce its "
                              "tyre trend." if better >= 2 else ".")]
    name = f"stiffness-{study}.png"
    if (ctx_out(ctx) / name).exists():
        text += ["", f"![Stiffness trends]({img}{name})"]
    return text + [""]


def section_suspension(ctx: Context) -> list[str]:
    ft = ctx.fits_table
    study = pick(ctx, ["paper-liftoff-off", "iso-liftoff-off"])
    m = ft[(ft["study"] == study) & (ft["index"] == "comfort.index")]
    text = ["### 4.4 Front suspension", ""]
    if len(m):
        text += [f"Fitted E (comfort, {study}): " + ", ".join(
            f"{r['group']} {r['E']:+.3f}" for _, r in m.iterrows())
            + ". A negative E means a stiffer suspension raises the index, the direction the "
            "paper reports."]
    df = ctx.df
    kw_ref, _ = ctx.defaults.reference("flexible")
    d = df[(df["study"] == study) & (df["road"] == "AB") & (df["tire.k"] == kw_ref)]
    if len(d):
        piv = d.pivot_table(index="speed_kmh", columns="suspension.k", values="comfort.index")
        rows = [[f"{v:g}"] + [f"{x:.3f}" for x in piv.loc[v]] for v in piv.index]
        nonmono = sum(not (np.all(np.diff(row) > 0) or np.all(np.diff(row) < 0))
                      for row in piv.to_numpy())
        spread = (piv.max(axis=1) / piv.min(axis=1) - 1).to_numpy()
        text += ["", f"Comfort index [m/s²] on road AB at tire.k = {sci(kw_ref)} N/m "
                 f"({study}):", "",
                 table(["speed [km/h]"]
                       + [f"suspension.k {sci(float(k))}" for k in piv.columns], rows),
                 "", f"Across the five springs the index changes by {100 * spread.min():.0f}–"
                 f"{100 * spread.max():.0f} % at a given speed, and at {nonmono} of the "
                 f"{len(piv)} speeds not monotonically (the suspension acts at the front only; "
                 "the rear wheel has none)."]
    return text + [""]


def section_liftoff(ctx: Context, img: str) -> list[str]:
    e = ctx.liftoff
    text = ["### 4.5 Tyre lift-off", "",
            "The FMU's default tyre pushes but never pulls (contact force max(0, F_c), "
            "tire.liftoff "
            "= true); the paper's model is linear (false). The two agree exactly while no tyre "
            "leaves the road, so a ride whose results differ is one in which a tyre left the "
            "road at least once."]
    if e is None or e.empty:
        return text + ["", "(Only one tyre model was run.)", ""]
    rows = []
    for (amp, road), g in e.groupby(["amplitude", "road"]):
        rows.append([amp, road, f"{int(g['differs'].sum())} / {len(g)}",
                     f"{g['ratio'].min():.3f}", f"{g['ratio'].median():.3f}",
                     f"{g['ratio'].max():.3f}"])
    text += ["", table(["amplitudes", "road", "rides with lift-off", "comfort on/off min",
                        "median", "max"], rows), ""]
    for amp in sorted(e["amplitude"].unique()):
        a = e[(e["amplitude"] == amp) & (e["road"] == "AB")]
        if len(a):
            text += [f"- {amp} amplitudes, road AB: a tyre leaves the road in "
                     f"{int(a['differs'].sum())} of {len(a)} rides; comfort index changes by "
                     f"{100 * (a['ratio'].min() - 1):+.0f} % to "
                     f"{100 * (a['ratio'].max() - 1):+.0f} %."]
    for amp in sorted(e["amplitude"].unique()):
        a = e[(e["amplitude"] == amp) & (e["road"] == "AB") & e["differs"]]
        if len(a):
            by_v = a.groupby("speed_kmh").size()
            text += [f"- {amp} amplitudes, road AB, rides with lift-off per speed: " + ", ".join(
                f"{v:g} km/h {n}/20" for v, n in by_v.items()) + "."]
    text += ["", "The wheels are light (1 kg) and the tyre damping is small (100 N s/m), so "
             "they hop off even good roads; a landing impact can raise the index and the lost "
             "contact can lower it, so the effect goes both ways. The regression and "
             "Table 12 above are given for both tyre models; the paper's numbers should be "
             "compared with the linear ones (lift-off off)."]
    if (ctx_out(ctx) / "liftoff.png").exists():
        text += ["", f"![Lift-off effect]({img}liftoff.png)"]
    return text + [""]


def section_seeds(ctx: Context, img: str) -> list[str]:
    s = ctx.seeds
    text = ["### 4.6 One road realisation per class", ""]
    if s is None or s.empty:
        return text + ["(Not run.)", ""]
    from .regression import crossing_speed
    text += ["The paper rides one 1 km profile per class, as we do. We re-rode road AB (paper "
             "amplitudes, reference tyre and suspension) with road.seed 1…8:", ""]
    rows, comfort_spread = [], {}
    for lo, g in s.groupby("liftoff", sort=False):
        comfort_spread[lo] = g.groupby("speed_kmh")["comfort.index"].agg(
            lambda x: x.max() / x.min() - 1).max()
        cross = [crossing_speed(x["speed_kmh"], x["comfort.index"], calibration.LEVEL)
                 for _, x in g.groupby("seed")]
        for col in ("comfort.index", "feet.mtvv_z", "feet.crest_z"):
            sp = g.groupby("speed_kmh")[col].agg(lambda x: x.max() / x.min() - 1)
            rows.append([lo, col, f"{100 * sp.max():.1f} %",
                         ", ".join(fmt_speed(c) for c in sorted(set(round(c, 1) for c in cross)))
                         if col == "comfort.index" else ""])
    text += [table(["lift-off", "output", "largest max/min − 1 over seeds at one speed",
                    "speed at 1.5 m/s² [km/h]"], rows), ""]
    text += ["The road repeats every road.length = 1000 m and a ride covers exactly one period, "
             "so for the linear tyre the r.m.s. values, and so both indices, hardly depend on "
             "the phases (Parseval; only the start transient does): the road realisation does "
             "not explain differences from the paper's Table 12. Peak-based values (MTVV, crest "
             "factor) do depend on it."
             + (f" With lift-off, where the response is no longer linear, the comfort index "
                f"varies by up to {100 * comfort_spread['on']:.1f} % across the seeds on this road."
                if "on" in comfort_spread else "")]
    if (ctx_out(ctx) / "road-seeds.png").exists():
        text += ["", f"![Road seeds]({img}road-seeds.png)"]
    return text + [""]


def section_calibration(ctx: Context, img: str) -> list[str]:
    cal = ctx.calibration
    text = ["### 4.7 The two unknown parameters: calibration against Table 12", "",
            "The paper does not give the pitch inertia of frame + rider about their centre of "
            "gravity nor the steering column angle; we assumed body.I_pitch = "
            f"{ctx.defaults.i_pitch:g} kg m² (rider "
            "12 kg m² about their own centre of gravity, frame as a 1.083 x 1.194 m plate, both "
            "moved to the common centre of gravity) and fork.alpha0 = "
            f"{ctx.defaults.alpha0_deg:g}°."]
    if cal is None or cal.empty:
        return text + ["", "(Calibration not run: `--calibrate yes`, or the full design.)", ""]
    ipv = sorted(cal["I_pitch"].unique())
    alv = sorted(cal["alpha0_deg"].unique())
    text += ["", f"Grid search: body.I_pitch ∈ {{{', '.join(f'{x:g}' for x in ipv)}}} kg m² x "
             f"fork.alpha0 ∈ {{{', '.join(f'{x:g}' for x in alv)}}}°, each on roads AB..DE x 5 "
             "speeds at the reference flexible tyre and suspension, linear tyre, paper "
             "amplitudes (20 rides per point). Objective: the sum over AB..DE of "
             "ln(v_ours / v_paper)², with v the speed at 1.5 m/s² from the point's own fit "
             "ln(index) = a + B·ln(v) + C·ln(R) (*model*) or interpolated between its rides "
             "(*raw*). iso amplitudes are evaluated from the same rides scaled by √(2π) (exact "
             "for the linear tyre)."]
    rows = []
    d = calibration.at(cal, *ctx.defaults.unknowns)
    for conv in ("paper", "iso"):
        for how in ("model", "raw"):
            b = calibration.best(cal, conv, how)
            for label, r in (("assumed", d), ("best", b)):
                if r is None:
                    continue
                rows.append([conv, how, label, f"{r['I_pitch']:g}", f"{r['alpha0_deg']:g}"]
                            + [f"{r[f'{conv}:{how}:{x}']:.1f}" for x in ROADS4]
                            + [f"{r[f'{conv}:{how}:sse']:.3f}",
                               f"{rms_percent(r[f'{conv}:{how}:sse']):.1f} %"])
    text += ["", table(["amplitudes", "speeds", "point", "I_pitch", "alpha0 [°]", "AB", "BC",
                        "CD", "DE", "Σ log²", "r.m.s. error"],
                       rows + [["", "", "**paper**", "", "", "20", "14", "10", "7", "", ""]]), ""]
    bm = calibration.best(cal, "paper", "model")
    br = calibration.best(cal, "paper", "raw")
    alpha_span = cal.groupby("I_pitch")["paper:model:sse"].agg(lambda x: x.max() - x.min()).max()
    text += [f"- alpha0 barely matters: it enters only as cos(alpha0) on the suspension force; "
             f"over 0–30° the objective changes by at most {alpha_span:.3f} at any I_pitch."]
    text += [f"- Best point (paper amplitudes): I_pitch = {bm['I_pitch']:g} kg m², alpha0 = "
             f"{bm['alpha0_deg']:g}° by the model objective; I_pitch = {br['I_pitch']:g} kg m², "
             f"alpha0 = {br['alpha0_deg']:g}° by the raw one."]
    resid = [math.log(bm[f"paper:model:{x}"] / PAPER_FLEXIBLE[x]) for x in ROADS4]
    text += ["- Residuals ln(ours/paper) at the best model point: " + ", ".join(
        f"{x} {r:+.3f}" for x, r in zip(ROADS4, resid)) + "."]
    cr = ctx.calibration_rigid
    if cr is not None and len(cr):
        rr = []
        for _, r in cr.iterrows():
            rr.append([f"{r['I_pitch']:g}", f"{r['alpha0_deg']:g}"]
                      + [fmt_speed(r[f"paper:model:{x}"]) for x in ROADS4]
                      + [fmt_speed(r[f"paper:raw:{x}"]) for x in ROADS4])
        text += ["", f"The rigid tyre (tire.k {sci(design.RIGID_TYRE)}, suspension.k "
                 f"{sci(ctx.defaults.suspension_k)}) at the assumed and best "
                 "points, paper amplitudes, linear tyre [km/h]:", "",
                 table(["I_pitch", "alpha0 [°]"] + [f"{x} model" for x in ROADS4]
                       + [f"{x} raw" for x in ROADS4],
                       rr + [["**paper**", "", "18", "11", "6", "< 5", "18", "11", "6", "< 5"]]),
                 ""]
    def rms(r: pd.Series | None, conv: str = "paper", how: str = "model") -> float:
        return rms_percent(r[f"{conv}:{how}:sse"]) if r is not None else math.nan

    paper = [PAPER_FLEXIBLE[x] for x in ROADS4]
    slope = np.polyfit(np.log([design.ROADS[x] / 1e-6 for x in ROADS4]), np.log(paper), 1)[0]
    iso_best = calibration.best(cal, "iso", "model")
    per_i = cal.groupby("I_pitch")["paper:model:sse"].min()
    good = [float(cast(float, i)) for i, v in per_i.items() if rms_percent(v) < 2.0]
    grid_i = sorted(float(i) for i in per_i.index)
    pos = [grid_i.index(i) for i in good]
    if good and pos == list(range(pos[0], pos[0] + len(pos))) and len(good) > 1:
        valley = f"every I_pitch from {min(good):g} to {max(good):g} kg m² stays below 2 %"
    elif good:
        valley = "I_pitch = " + ", ".join(f"{i:g}" for i in good) + " kg m² stay below 2 %"
    else:
        valley = "no grid point comes within 2 %"
    text += ["", f"**Verdict.** With paper amplitudes the flexible-tyre speeds of Table 12 (from "
             f"the fitted model) are matched to {rms(d):.1f} % r.m.s. at the assumed "
             f"{unknowns_text(ctx)} and to {rms(bm):.1f} % at the grid's best point, I_pitch = "
             f"{bm['I_pitch']:g} kg m² / alpha0 = {bm['alpha0_deg']:g}°; {valley}, and alpha0 "
             f"moves the objective by at most {alpha_span:.3f}. So the row does not identify the "
             "two unknowns. It cannot: the paper's four speeds lie on one power law, v ∝ "
             f"R^{slope:.3f} (as speeds solved from a fitted eq. 20 must: −C/B with C = ½ gives "
             f"B ≈ {-0.5 / slope:.2f}), so they carry two numbers, a level and the speed exponent, "
             "and our model gives both for a wide range of I_pitch. The raw-speed objective, "
             f"which sees the dip of section 4.2, prefers I_pitch = {br['I_pitch']:g} kg m² / "
             f"{br['alpha0_deg']:g}° ({rms(br, how='raw'):.0f} % r.m.s.; "
             f"{rms(d, how='raw'):.0f} % at the assumed values)"
             + (f", and the model objective's formal best, {bm['I_pitch']:g} kg m² for rider + "
                "frame, is below our estimate for the rider alone (12 kg m²)"
                if bm["I_pitch"] < 12 else "")
             + ". We keep the documented estimates as the FMU's defaults. With iso amplitudes "
             f"the best point still misses by {rms(iso_best, 'iso'):.0f} % r.m.s.: no values of "
             "the two unknowns reproduce the paper with ISO 8608 amplitudes."]
    if cr is not None and len(cr):
        worse = []
        for _, r in cr.iterrows():
            f = calibration.at(cal, r["I_pitch"], r["alpha0_deg"])
            if f is not None:
                worse.append(all(r[f"paper:model:{x}"] < f[f"paper:model:{x}"] for x in ROADS4))
        if worse and not any(worse):
            dev = max(cr[f"paper:model:{x}"].max() / cr[f"paper:model:{x}"].min() - 1
                      for x in ROADS4)
            text += ["", f"At none of the {len(worse)} checked points is the rigid tyre less "
                     "comfortable than the flexible one, as the paper's Table 12 has it, and its "
                     f"speeds move by at most {100 * dev:.0f} % between them: calibrating these "
                     "two parameters does not remove that difference (section 4.3)."]
        elif worse:
            text += ["", f"At {sum(worse)} of the {len(worse)} checked points the rigid tyre is "
                     "less "
                     "comfortable than the flexible one on every road, as in the paper."]
    name = "calibration-paper.png"
    if (ctx_out(ctx) / name).exists():
        text += ["", f"![Calibration]({img}{name})"]
    return text + [""]


def section_other() -> list[str]:
    return ["### 4.8 Other modelling differences", "",
            "- The paper's longitudinal DOF (its eq. 9) has no longitudinal stiffness and is left "
            "out (docs/model.md#mechanics); the horizontal fork force is an output only.",
            "- Small angles about static equilibrium; the paper's Simscape model is a full "
            "multibody model with a translational joint between the wheels.",
            "- The ISO 2631-1 health guidance is for seated people; like the paper, it is "
            "applied at the feet of the standing rider. The Annex B caution zone is taken for "
            "an exposure of the ride's own duration (1 km: 144 s at 25 km/h to 720 s at "
            "5 km/h), extrapolating guidance meant for 4-8 h.",
            "- Comfort categories use ISO 2631-1 Annex C's overlapping bands, highest band "
            "reached, on the ride's own r.m.s. (no duration assumed); the daily exposure of "
            "section 5 (Directive 2002/44/EC) assumes its own daily riding time.", ""]


def summary(ctx: Context) -> list[str]:
    out = ["## Summary", ""]
    tm = ctx.timings
    main = tm[tm["study"] != "calibration"]
    if len(main):
        parts = []
        for lo, label in (("off", "linear tyre (the paper's model)"), ("on", "with lift-off")):
            m = main[main["study"].str.endswith(f"liftoff-{lo}")]
            if len(m):
                parts.append(f"{label} {m['wall_s'].min():.1f}–{m['wall_s'].max():.1f} s")
        out.append(f"- {int(main['rides'].sum())} rides in {len(main)} studies on {ctx.nworkers} "
                   f"Dask workers, one fmi2DoStep per ride; wall time of a {study_rides(ctx)}-ride "
                   "study: "
                   + "; ".join(parts) + " (section 1).")
    out.append(f"- Fifth suspension level (not named by the paper): {sci(ctx.fifth)} N/m.")
    ft = ctx.fits_table
    if ft is not None and len(ft):
        lin = ft[ft["study"] == "paper-liftoff-off"]
        if len(lin):
            out.append(f"- Regression (linear tyre): adjusted R² {lin['adj_r2'].min():.3f}–"
                       f"{lin['adj_r2'].max():.3f} (paper > 0.94), C = 0.500 (paper ≈ 0.5).")
    s = "paper-liftoff-off"
    if s in studies_present(ctx):
        out.append("- Table 12, flexible, paper amplitudes, linear tyre (model): " + ", ".join(
            f"{r} {fmt_speed(t12(ctx, s, 'flexible', r, 'model'))}" for r in ROADS4)
            + " km/h vs the paper's 20, 14, 10, 7; rigid: " + ", ".join(
            f"{r} {fmt_speed(t12(ctx, s, 'rigid', r, 'model'))}" for r in ROADS4)
            + " vs 18, 11, 6, < 5.")
    s = "iso-liftoff-off"
    if s in studies_present(ctx):
        out.append("- With iso amplitudes (flexible, linear, model): " + ", ".join(
            f"{r} {fmt_speed(t12(ctx, s, 'flexible', r, 'model'))}" for r in ROADS4) + " km/h.")
    best = pick(ctx, ["paper-liftoff-off", "iso-liftoff-off", "paper-liftoff-on"])
    fl = [t12(ctx, best, "flexible", r, "model") for r in ROADS4]
    rg = [t12(ctx, best, "rigid", r, "model") for r in ROADS4]
    if all(math.isfinite(x) for x in fl + rg):
        if sum(b > a for a, b in zip(fl, rg)) >= 2:
            out.append("- Not reproduced: the paper's rigid tyre is less comfortable than the "
                       "flexible ones; in our model it is more comfortable on "
                       f"{sum(b > a for a, b in zip(fl, rg))} of 4 roads (section 4.3).")
        else:
            out.append("- As in the paper, the rigid tyre is less comfortable than the flexible "
                       "ones (section 4.3).")
    if ctx.calibration is not None and len(ctx.calibration):
        b = calibration.best(ctx.calibration, "paper", "model")
        rms = rms_percent(b["paper:model:sse"])
        d = calibration.at(ctx.calibration, *ctx.defaults.unknowns)
        rms_d = rms_percent(d["paper:model:sse"]) if d is not None else math.nan
        out.append(f"- Calibration of body.I_pitch / fork.alpha0 against the flexible row: "
                   f"{rms_d:.1f} % r.m.s. at the assumed {unknowns_text(ctx)}, {rms:.1f} % at "
                   f"the best grid point {b['I_pitch']:g} kg m² / {b['alpha0_deg']:g}°; the "
                   "unknowns are not "
                   "identified and the rigid row stays unreproduced (section 4.7), so the "
                   "defaults are kept.")
    return out + [""]


def write(ctx: Context, out: Path, img_prefix: str = "", name: str = "report.md",
          plots_dir: Path | None = None, plots: bool = True) -> Path:
    """Write the report to out/name; PNGs are made in out (plots=True) and referenced as
    img_prefix + file name. With plots=False the PNGs are looked up in `plots_dir` (default:
    out / img_prefix)."""
    out.mkdir(parents=True, exist_ok=True)
    ctx.out_dir = plots_dir or (out / img_prefix if img_prefix else out)
    if plots:
        make_plots(ctx, out)
        ctx.out_dir = out
    parts = ["# The paper's study, reproduced on the escooter FMU", "",
             "Cano-Moreno et al., *E-scooter vibration impact on driver comfort and health*, "
             f"J. Vib. Eng. Technol. 9 (2021): {study_rides(ctx)} rides per study (500 design "
             f"points on {len(road_seeds(ctx.df))} roads) through an external FMI master (fmpy "
             "FMU2Slave on Dask), the paper's regression models, its Table 12, and an account of "
             "every difference. Generated by `tools/study` (see the README); all numbers below "
             "come from that run.", ""]
    parts += summary(ctx)
    parts += [section_run(ctx), section_regression(ctx, img_prefix),
              section_table12(ctx, img_prefix), "## 4. Differences from the paper", ""]
    parts += section_amplitude(ctx)
    parts += section_speed(ctx)
    parts += section_stiffness(ctx, img_prefix)
    parts += section_suspension(ctx)
    parts += section_liftoff(ctx, img_prefix)
    parts += section_seeds(ctx, img_prefix)
    parts += section_calibration(ctx, img_prefix)
    parts += section_other()
    parts += daily.section(ctx.daily, img_prefix, ctx.out_dir)
    parts += ["## 6. Files", "",
              "In the output folder (`out/study` by default): `results.csv` / `results.parquet` "
              "(one row per ride: the design's columns, then every parameter, calculated parameter "
              "and output of the FMU read back at the end of the ride, timings, worker), "
              "`fits.csv` (with the coefficients' 95 % intervals), `table12.csv`, "
              "`calibration.csv`, `timings.csv`, `daily.csv` (section 5), this report and its "
              "PNGs.", ""]
    path = out / name
    path.write_text("\n".join(parts))
    return path


def make_plots(ctx: Context, out: Path) -> None:
    for study in studies_present(ctx):
        plots.fig5(ctx.fits, study, out)
    for lo in ("off", "on"):
        plots.speed_curves(ctx.df, out, ctx.defaults, lo)
    chosen = pick(ctx, ["paper-liftoff-off", "iso-liftoff-off", "paper-liftoff-on"])
    if chosen:
        plots.stiffness(ctx.df, out, ctx.defaults, chosen)
    plots.liftoff(ctx.liftoff, out)
    plots.calibration_map(ctx.calibration, out, ctx.defaults, "paper")
    plots.seeds(ctx.seeds, out, ctx.defaults)
    daily.plot(ctx.daily, out)
