"""The study's PNG figures (matplotlib, Agg). Each function writes one file and returns its name."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pandas as pd

from . import calibration, design
from .analysis import FitKey
from .regression import Fit

ROAD_COLOURS = {"AB": "tab:green", "BC": "tab:blue", "CD": "tab:orange", "DE": "tab:red",
                "EF": "tab:purple"}


def _plt() -> Any:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def fig5(fits: dict[FitKey, Fit], study: str, out: Path) -> str | None:
    """Observed vs predicted ln(index), as the paper's Fig. 5, for comfort and health,
    flexible (left) and rigid (right) tyres."""
    keys = [(i, g) for i in ("comfort.index", "health.index") for g in ("flexible", "rigid")]
    if not any((study, i, g) in fits for i, g in keys):
        return None
    plt = _plt()
    fig, axes = plt.subplots(2, 2, figsize=(9, 8), constrained_layout=True)
    for ax, (index, group) in zip(axes.flat, keys):
        f = fits.get((study, index, group))
        if f is None:
            ax.set_visible(False)
            continue
        ax.plot(f.predicted, f.observed, ".", ms=4, alpha=0.7)
        lo, hi = min(f.predicted.min(), f.observed.min()), max(f.predicted.max(), f.observed.max())
        ax.plot([lo, hi], [lo, hi], "k-", lw=0.8)
        ax.set_title(f"ln({index}), {group} tyres: adj. R² = {f.adj_r2:.3f}", fontsize=10)
        ax.set_xlabel("predicted")
        ax.set_ylabel("observed")
        ax.grid(True, alpha=0.3)
    fig.suptitle(f"Observed vs predicted (paper Fig. 5): {study}")
    name = f"fig5-{study}.png"
    fig.savefig(out / name, dpi=110)
    plt.close(fig)
    return name


def speed_curves(df: pd.DataFrame, out: Path, defaults: design.Defaults,
                 liftoff: str = "off") -> str | None:
    """Comfort index vs speed per road at the reference tyre/suspension, both conventions,
    with the 1.5 m/s2 level and the paper's Table 12 speeds."""
    d = df[df["liftoff"] == liftoff]
    if d.empty:
        return None
    plt = _plt()
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.8), sharey=True, constrained_layout=True)
    for ax, group in zip(axes, ("flexible", "rigid")):
        kw, kfs = defaults.reference(group)
        ref = d[(d["tire.k"] == kw) & (d["suspension.k"] == kfs)]
        for (amp, road), g in ref.groupby(["amplitude", "road"]):
            g = g.sort_values("speed_kmh")
            ax.plot(g["speed_kmh"], g["comfort.index"], "-o" if amp == "paper" else "--s",
                    color=ROAD_COLOURS[str(road)], ms=4, lw=1.2 if amp == "paper" else 0.8,
                    label=f"{road} {amp}")
        for road, v in calibration.PAPER_TABLE12[group].items():
            if v is not None:
                ax.plot([v], [calibration.LEVEL], "*", color=ROAD_COLOURS[str(road)], ms=13,
                        mec="k", mew=0.6)
        ax.axhline(calibration.LEVEL, color="k", lw=0.8)
        ax.set_yscale("log")
        ax.set_xlabel("speed [km/h]")
        ax.set_title(f"{group} tyre (tire.k {kw:.3g}, suspension.k {kfs:.3g} N/m)", fontsize=10)
        ax.grid(True, which="both", alpha=0.3)
    axes[0].set_ylabel("comfort index [m/s²]")
    if axes[1].get_legend_handles_labels()[0]:
        axes[1].legend(fontsize=7, ncol=2, loc="lower right")
    fig.suptitle(f"Comfort index vs speed (lift-off {liftoff}; solid: paper amplitudes, dashed: "
                 "iso; stars: paper Table 12 at 1.5 m/s²)", fontsize=10)
    name = f"speed-curves-liftoff-{liftoff}.png"
    fig.savefig(out / name, dpi=110)
    plt.close(fig)
    return name


def stiffness(df: pd.DataFrame, out: Path, defaults: design.Defaults,
              study: str = "paper-liftoff-off", road: str = "AB") -> str | None:
    """Comfort index vs tyre stiffness (at the default suspension.k) and vs suspension
    stiffness (at the default tire.k), one line per speed."""
    d = df[(df["study"] == study) & (df["road"] == road)]
    if d.empty:
        return None
    plt = _plt()
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.4), sharey=True, constrained_layout=True)
    for ax, (x, fixed, value) in zip(axes, (("tire.k", "suspension.k", defaults.suspension_k),
                                            ("suspension.k", "tire.k", defaults.tire_k))):
        sel = d[d[fixed] == value]
        for v, g in sel.groupby("speed_kmh"):
            g = g.sort_values(x)
            ax.plot(g[x], g["comfort.index"], "-o", ms=4, label=f"{v:g} km/h")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel(f"{x} [N/m]  ({fixed} = {value:.3g} N/m)")
        ax.grid(True, which="both", alpha=0.3)
    axes[0].set_ylabel("comfort index [m/s²]")
    if axes[1].get_legend_handles_labels()[0]:
        axes[1].legend(fontsize=8)
    fig.suptitle(f"Stiffness trends, road {road}, {study}", fontsize=10)
    name = f"stiffness-{study}.png"
    fig.savefig(out / name, dpi=110)
    plt.close(fig)
    return name


def liftoff(effect: pd.DataFrame | None, out: Path) -> str | None:
    """Comfort index with lift-off vs the linear tyre, per ride."""
    if effect is None or effect.empty:
        return None
    plt = _plt()
    amps = sorted(effect["amplitude"].unique())
    fig, axes = plt.subplots(1, len(amps), figsize=(5.5 * len(amps), 5), constrained_layout=True,
                             squeeze=False)
    for ax, amp in zip(axes[0], amps):
        e = effect[effect["amplitude"] == amp]
        for road, g in e.groupby("road"):
            ax.loglog(g["comfort.index:off"], g["comfort.index:on"], ".", ms=5,
                      color=ROAD_COLOURS[str(road)], label=road)
        lo = min(e["comfort.index:off"].min(), e["comfort.index:on"].min())
        hi = max(e["comfort.index:off"].max(), e["comfort.index:on"].max())
        ax.plot([lo, hi], [lo, hi], "k-", lw=0.8)
        ax.set_xlabel("comfort index, linear tyre (lift-off off) [m/s²]")
        ax.set_ylabel("comfort index, tyres may leave the road (on) [m/s²]")
        ax.set_title(f"{amp} amplitudes", fontsize=10)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    name = "liftoff.png"
    fig.savefig(out / name, dpi=110)
    plt.close(fig)
    return name


def calibration_map(cal: pd.DataFrame | None, out: Path, defaults: design.Defaults,
                    conv: str = "paper") -> str | None:
    """Squared log-error of the Table 12 speeds over the (I_pitch, alpha0) grid."""
    if cal is None or cal.empty:
        return None
    plt = _plt()
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2), constrained_layout=True)
    for ax, how in zip(axes, ("model", "raw")):
        for a, g in cal.groupby("alpha0_deg"):
            g = g.sort_values("I_pitch")
            ax.plot(g["I_pitch"], g[f"{conv}:{how}:sse"], "-o", ms=4, label=f"alpha0 {a:g} deg")
        b = calibration.best(cal, conv, how)
        ax.plot([b["I_pitch"]], [b[f"{conv}:{how}:sse"]], "k*", ms=14, label="best")
        ax.axvline(defaults.i_pitch, color="grey", lw=0.8, ls=":")
        ax.set_xlabel("body.I_pitch [kg m²]")
        ax.set_ylabel("sum of squared log errors")
        ax.set_title(f"speeds from the {'fitted model' if how == 'model' else 'raw rides'}",
                     fontsize=10)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle(f"Calibration against Table 12 (flexible), {conv} amplitudes, linear tyre",
                 fontsize=10)
    name = f"calibration-{conv}.png"
    fig.savefig(out / name, dpi=110)
    plt.close(fig)
    return name


def seeds(seed_df: pd.DataFrame | None, out: Path, defaults: design.Defaults) -> str | None:
    """Comfort index vs speed on road AB for several road realisations (road.seed), linear
    tyre and lift-off."""
    if seed_df is None or seed_df.empty:
        return None
    plt = _plt()
    los = list(dict.fromkeys(seed_df["liftoff"]))
    fig, axes = plt.subplots(1, len(los), figsize=(5.5 * len(los), 4.5), sharey=True,
                             constrained_layout=True, squeeze=False)
    for ax, lo in zip(axes[0], los):
        for s, g in seed_df[seed_df["liftoff"] == lo].groupby("seed"):
            g = g.sort_values("speed_kmh")
            ax.plot(g["speed_kmh"], g["feet.mtvv_z"], ":", lw=0.8, color=f"C{s % 10}")
            ax.plot(g["speed_kmh"], g["comfort.index"], "-o", ms=3, lw=1, color=f"C{s % 10}",
                    label=f"seed {s}")
        ax.axhline(calibration.LEVEL, color="k", lw=0.8)
        ax.set_yscale("log")
        ax.set_xlabel("speed [km/h]")
        ax.set_title(f"lift-off {lo}", fontsize=10)
        ax.grid(True, which="both", alpha=0.3)
    axes[0][0].set_ylabel("comfort index (solid), feet.mtvv_z (dotted) [m/s²]")
    axes[0][-1].legend(fontsize=7, ncol=2)
    fig.suptitle(f"Road AB, paper amplitudes, tire.k {defaults.tire_k:.3g}, suspension.k "
                 f"{defaults.suspension_k:.3g}: road.seed 1..8", fontsize=10)
    name = "road-seeds.png"
    fig.savefig(out / name, dpi=110)
    plt.close(fig)
    return name
