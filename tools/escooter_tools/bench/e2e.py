"""End-to-end benchmarks of the escooter FMU, measured side by side in one
run and written as a Markdown table to out/bench-e2e.md (and printed).

  a. the full model with the ISO 2631-1 evaluation, simulated seconds per wall second on one
     core: a 1 km ride at 20 km/h (180 s) through fmpy's FMU2Slave with ONE doStep (the
     throughput, judged against the target), the same timed from instantiate to freeInstance
     (a short ride's fixed costs, reported apart); and the Rust simulator alone
     (target/release/examples/profile_ride 1000). Target >= 20,000x real time.
  b. the same ride with 1 ms communication steps (180,000 x doStep + getReal of 3 outputs)
     against the same loop on a trivial FMU that does nothing (bench/null-fmu, packed here
     into target/fmu/null.fmu). Added cost (t_ours - t_null)/t_null, target <= 20 %.
  c. the same ride the way a Python user would write it (escooter_tools.bench.python_ride:
     solve_ivp RK45 rtol 1e-6, bilinear Wk/Wd + lfilter at 1 kHz) on the FMU's own road,
     against the FMU (one doStep, linear tyres: the same equations). Target >= 100x faster.
  d. the 500-ride study end to end, if tools/study exists ("pending" otherwise).

Every measurement is repeated (--repeat) with the contenders interleaved, and the best (minimum)
wall time of each is reported: the minimum is the least disturbed by other jobs on the machine,
and the ratios between contenders measured in the same rounds are robust to load.
"""

from __future__ import annotations

import argparse
import os
import platform
import re
import shlex
import statistics
import subprocess
import sys
import tempfile
import time
import zipfile
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from ..fmu import Model
from ..paths import FMU, OUT, ROOT
from . import python_ride, rides
from .python_ride import Harmonics
from .rides import READ, SPEED, comm_loop_ride, one_step_ride

Row = tuple[str, str, str, str, str]  # part, benchmark, result, target, met

TARGET_RT = 20_000        # a: simulated seconds per wall second
TARGET_ADDED = 0.20       # b: added cost over the null FMU
TARGET_PYTHON = 100       # c: speed-up over the Python reference
STUDY_ARGS = ["--amplitude", "iso", "--liftoff", "on", "--calibrate", "no", "--no-docs",
              "--no-progress", "--out", "out/bench-e2e-study"]


def parse_args(argv: Sequence[str]) -> argparse.Namespace:
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--repeat", type=int, default=3,
                   help="rounds of each measurement, best reported (3; a and b: max(5, N))")
    p.add_argument("--distance", type=float, default=1000.0,
                   help="ride length [m] (1000; less only for a quick try)")
    p.add_argument("--no-build", action="store_true",
                   help="do not run cargo (null FMU, profile_ride): use what is built")
    p.add_argument("--skip", default="", help="comma-separated parts to skip, e.g. c,d")
    p.add_argument("--study-args", default=shlex.join(STUDY_ARGS),
                   help="arguments of tools/study for d (default: the 500 rides of one study, "
                        "no calibration, no docs/ copy: %(default)s)")
    p.add_argument("--fmu", type=Path, default=FMU)
    p.add_argument("--out", type=Path, default=OUT / "bench-e2e.md")
    args = p.parse_args(argv)
    if args.repeat < 1 or args.distance <= 0:
        p.error("--repeat must be >= 1 and --distance > 0")
    args.skip = {s.strip() for s in args.skip.split(",") if s.strip()}
    return args


# --------------------------------------------------------------------------- machine

THREAD_VARS = ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS")


def plain_env() -> dict[str, str]:
    """The environment without tools/bench-e2e's one-thread settings."""
    return {k: v for k, v in os.environ.items() if k not in THREAD_VARS}


def machine() -> dict[str, Any]:
    load = os.getloadavg()  # first: the load before this script adds its own
    model = "unknown"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    # GNU nproc honours OMP_NUM_THREADS, which tools/bench-e2e sets to 1 for the contenders.
    nproc = subprocess.run(["nproc"], capture_output=True, text=True,
                           env=plain_env()).stdout.strip()
    return {"load": load, "cpu": model, "nproc": nproc or str(os.cpu_count()),
            "python": platform.python_version()}


# --------------------------------------------------------------------------- builds

def cargo_target() -> Path:
    return Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))


def build_null_fmu(build: bool) -> Path:
    """cargo-builds bench/null-fmu and zips target/fmu/null.fmu."""
    target_dir = ROOT / "target" / "null-fmu"
    if build:
        subprocess.run(["cargo", "build", "--release", "--quiet", "--manifest-path",
                        str(ROOT / "bench" / "null-fmu" / "Cargo.toml"),
                        "--target-dir", str(target_dir)], check=True)
    lib = target_dir / "release" / "libnull.so"
    fmu = ROOT / "target" / "fmu" / "null.fmu"
    fmu.parent.mkdir(parents=True, exist_ok=True)
    with zipfile.ZipFile(fmu, "w", zipfile.ZIP_DEFLATED) as z:
        z.write(ROOT / "bench" / "null-fmu" / "modelDescription.xml", "modelDescription.xml")
        z.write(lib, "binaries/linux64/null.so")
    from fmpy.validation import validate_fmu
    problems = validate_fmu(str(fmu))
    if problems:
        raise SystemExit("bench-e2e: null.fmu is invalid:\n  " + "\n  ".join(problems))
    return fmu


def build_profile_ride(build: bool) -> Path | None:
    exe = cargo_target() / "release" / "examples" / "profile_ride"
    if build:
        r = subprocess.run(["cargo", "build", "--release", "--quiet", "--example",
                            "profile_ride"], cwd=ROOT)
        if r.returncode != 0:
            print("bench-e2e: profile_ride did not build; skipping it", file=sys.stderr)
    return exe if exe.is_file() else None


# --------------------------------------------------------------------------- FMU rides

def fmu_road_harmonics(fmu: Model, nodes: int = 16000) -> Harmonics:
    """(omega, amplitude, phase) of the FMU's built-in road, recovered exactly from `nodes`
    samples of road.front over one road period (FFT; the harmonics are i*2*pi/length with
    i <= omega_max/dOmega < nodes/2, so nothing aliases)."""
    import numpy as np
    length = fmu.real_start("road.length")
    h = 0.01
    speed = length / nodes / h  # one node per 10 ms (internal grid aligned)
    s = rides.start(fmu, nodes * h, {"speed": speed}).slave
    vr = fmu.vrs(["road.front", "distance"])
    z = np.empty(nodes)
    for k in range(nodes):
        z[k], dist = s.getReal(vr)
        if abs(dist - k * length / nodes) > 1e-9 * length:
            raise RuntimeError(f"road sampling: distance {dist} at node {k}")
        s.doStep(k * h, h)
    s.terminate()
    s.freeInstance()
    coef = 2j * np.fft.fft(z) / nodes  # A_i exp(j phi_i) at bin i
    d_omega = 2 * np.pi / length
    omin, omax = fmu.real_start("road.omega_min"), fmu.real_start("road.omega_max")
    i = np.arange(int(np.ceil(omin / d_omega - 1e-6)), int(np.floor(omax / d_omega + 1e-6)) + 1)
    return (np.asarray(i * d_omega, dtype=float), np.asarray(np.abs(coef[i]), dtype=float),
            np.asarray(np.mod(np.angle(coef[i]), 2 * np.pi), dtype=float))


# --------------------------------------------------------------------------- helpers

def profile_ride(exe: Path, seconds: float = 1000.0) -> tuple[float, float]:
    """(wall s, real-time factor) printed by profile_ride: 'N s simulated in T s: Rx real time'."""
    out = subprocess.run([str(exe), f"{seconds:g}"], capture_output=True, text=True,
                         check=True).stdout
    m = re.search(r"simulated in ([0-9.eE+-]+) s", out)
    if not m:
        raise RuntimeError(f"profile_ride printed {out!r}")
    wall = float(m.group(1))
    return wall, seconds / wall


def fmt_x(x: float) -> str:
    return f"{x:,.0f}x"


def fmt_s(t: float) -> str:
    return f"{t * 1e3:.1f} ms" if t < 1 else f"{t:.2f} s"


def yes(ok: bool) -> str:
    return "**yes**" if ok else "**no**"


def summary(name: str, times: Sequence[float]) -> str:
    return (f"  {name}: best {fmt_s(min(times))}, median {fmt_s(statistics.median(times))} "
            f"({len(times)} runs)")


# --------------------------------------------------------------------------- parts

def part_a(fmu: Model, exe: Path | None, duration: float, repeat: int) -> list[Row]:
    print("a. full model + ISO 2631-1, one doStep (and Rust profile_ride 1000)", flush=True)
    walls, steps, rust = [], [], []
    for _ in range(max(5, repeat)):
        wall, step, _ = one_step_ride(fmu, duration)
        walls.append(wall)
        steps.append(step)
        if exe is not None:
            rust.append(profile_ride(exe)[0])
    print(summary("FMU instantiate..free", walls))
    print(summary("FMU doStep alone", steps))
    rows = []
    rt_step = duration / min(steps)
    rows.append(("a", f"full model + ISO 2631-1 through fmpy `FMU2Slave`, **one `doStep`** for "
                      f"the ride: {fmt_s(min(steps))}",
                 f"{fmt_x(rt_step)} real time", f"≥ {fmt_x(TARGET_RT)}",
                 yes(rt_step >= TARGET_RT)))
    rows.append(("a", f"the same, instantiate → free, fixed costs included (fmpy loading the "
                      f"library, instance set-up with the road synthesis, free): "
                      f"{fmt_s(min(walls))}, of which "
                      f"{fmt_s(min(w - t for w, t in zip(walls, steps)))} outside `doStep`",
                 f"{fmt_x(duration / min(walls))} real time", "(per-ride latency)", ""))
    if rust:
        print(summary("profile_ride 1000", rust))
        rt_rust = 1000.0 / min(rust)
        rows.append(("a", "the same model in Rust, no FMI: `profile_ride 1000` "
                          f"(`Simulator::advance`, 1000 s): {fmt_s(min(rust))}",
                     f"{fmt_x(rt_rust)} real time", f"≥ {fmt_x(TARGET_RT)}",
                     yes(rt_rust >= TARGET_RT)))
    else:
        rows.append(("a", "the same model in Rust: `profile_ride`", "not built", "", ""))
    return rows


def part_b(fmu: Model, null: Model, duration: float, repeat: int) -> list[Row]:
    h = 1e-3
    steps = int(round(duration / h))
    print(f"b. {steps} x (doStep {h:g} s + getReal of {len(READ)} outputs): ours vs null FMU",
          flush=True)
    ours_vr = fmu.vrs(READ)
    null_vr = null.vrs(["y"]) * len(READ)  # same number of values read per step
    ours, base = [], []
    for _ in range(max(5, repeat)):
        ours.append(comm_loop_ride(fmu, ours_vr, steps, h, {"speed": SPEED}))
        base.append(comm_loop_ride(null, null_vr, steps, h))
    print(summary("escooter", ours))
    print(summary("null", base))
    added = (min(ours) - min(base)) / min(base)

    def per(t: float) -> str:
        return f"{t / steps * 1e6:.1f} µs"

    return [("b", f"**1 ms communication steps** under fmpy `FMU2Slave`: {steps:,} × (`doStep` "
                  f"+ `getReal` of {len(READ)} outputs), instantiate → free: ours "
                  f"{fmt_s(min(ours))} ({per(min(ours))}/step), same loop on a null FMU "
                  f"(`bench/null-fmu`) {fmt_s(min(base))} ({per(min(base))}/step)",
             f"{added * 100:+.1f} % added cost", f"≤ {TARGET_ADDED * 100:.0f} %",
             yes(added <= TARGET_ADDED))]


def part_c(fmu: Model, duration: float, repeat: int) -> list[Row]:
    print("c. Python/scipy reference ride vs the FMU (one doStep, linear tyres)", flush=True)
    harmonics = fmu_road_harmonics(fmu)
    params = python_ride.Params.from_model(fmu)
    py: list[float] = []
    fm: list[float] = []
    py_res: dict[str, Any] = {}
    fm_res: dict[str, float] = {}
    for _ in range(repeat):
        t0 = time.perf_counter()
        py_res = python_ride.ride(params, speed=SPEED, duration=duration, harmonics=harmonics)
        py.append(time.perf_counter() - t0)
        wall, _, fm_res = one_step_ride(fmu, duration, liftoff=False)
        fm.append(wall)
    print(summary("python", py))
    print(summary("FMU", fm))
    speedup = min(py) / min(fm)
    diff = py_res["comfort.index"] / fm_res["comfort.index"] - 1
    print(f"  comfort.index python {py_res['comfort.index']:.4f}, FMU "
          f"{fm_res['comfort.index']:.4f} ({diff * 100:+.2f} %); "
          f"{py_res['rhs_evaluations']:,} right-hand-side evaluations")
    return [("c", "the ride the way a Python user writes it (`escooter_tools.bench.python_ride`: "
                  "numpy road table, `solve_ivp` RK45 rtol 1e-6, bilinear Wk/Wd + `lfilter` at "
                  f"1 kHz, r.m.s.): {fmt_s(min(py))}, "
                  f"{py_res['rhs_evaluations']:,} RHS calls; the FMU, one `doStep`, "
                  f"`tire.liftoff = false` (the same equations), instantiate → free: "
                  f"{fmt_s(min(fm))}; comfort.index {py_res['comfort.index']:.3f} vs "
                  f"{fm_res['comfort.index']:.3f} m/s² ({diff * 100:+.2f} %)",
             f"FMU {fmt_x(speedup)} faster", f"≥ {fmt_x(TARGET_PYTHON)}",
             yes(speedup >= TARGET_PYTHON))]


def part_d(study_args: str) -> list[Row]:
    tool = ROOT / "tools" / "study"
    if not tool.is_file():
        print("d. tools/study does not exist yet: pending", flush=True)
        return [("d", "the 500-ride study end to end (`tools/study`)", "pending", "", "")]
    cmd = [str(tool), *shlex.split(study_args)]
    print(f"d. {shlex.join(cmd)}", flush=True)
    t0 = time.perf_counter()
    r = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, env=plain_env())
    wall = time.perf_counter() - t0
    if r.returncode != 0:
        sys.stderr.write(r.stdout[-3000:] + r.stderr[-3000:])
        return [("d", f"the 500-ride study end to end (`tools/study {study_args}`)",
                 f"failed (exit {r.returncode})", "", "")]
    m = re.findall(r"total wall time ([0-9.]+) s", r.stdout)
    own = f"; it reports {float(m[-1]):.1f} s" if m else ""
    rides = re.findall(r"study \S+: (\d+) rides", r.stdout)
    n = sum(int(x) for x in rides) if rides else None
    workers = re.findall(r"dask: (\d+) workers", r.stdout)
    print(f"  {wall:.1f} s wall{own}")
    detail = ", ".join(x for x in [f"{n} rides" if n else "",
                                    f"{workers[-1]} Dask workers" if workers else ""] if x)
    rate = f" ({n / wall:.1f} rides/s)" if n else ""
    return [("d", f"the 500-ride study end to end: `tools/study {study_args}`"
                  + (f" ({detail})" if detail else "")
                  + f", wall time including its start-up{own}",
             f"{wall:.1f} s{rate}", "", "")]


# --------------------------------------------------------------------------- table

def table(m: dict[str, Any], rows: Sequence[Row], repeat: int, duration: float,
          step_ms: str) -> str:
    load = " / ".join(f"{x:.2f}" for x in m["load"])
    lines = [
        f"Machine: `nproc` {m['nproc']}, {m['cpu']}; load average at the start "
        f"{load} (1 / 5 / 15 min); Python {m['python']}. A {duration:g} m ride at 20 km/h "
        f"({duration / SPEED:g} s) on the built-in AB road, `solver.step` {step_ms}; each "
        f"contender measured side by side in the same run (interleaved), best of "
        f"{max(5, repeat)} (c: best of {repeat}); `tools/bench-e2e`.",
        "",
        "| | benchmark | result | target | met |",
        "|---|---|---|---|---|",
    ]
    lines += [f"| {' | '.join(r)} |" for r in rows]
    return "\n".join(lines) + "\n"


def main(argv: Sequence[str] | None = None) -> int:
    m = machine()
    args = parse_args(sys.argv[1:] if argv is None else argv)
    if not args.fmu.is_file():
        print(f"bench-e2e: {args.fmu} is missing: run tools/build-fmu", file=sys.stderr)
        return 1
    duration = args.distance / SPEED
    null_path = build_null_fmu(not args.no_build)
    exe = build_profile_ride(not args.no_build)
    rows = []
    with tempfile.TemporaryDirectory(prefix="bench-e2e-") as tmp:
        fmu = Model(args.fmu, Path(tmp) / "escooter")
        null = Model(null_path, Path(tmp) / "null")
        step_ms = f"{fmu.real_start('solver.step') * 1e3:g} ms"
        if "a" not in args.skip:
            rows += part_a(fmu, exe, duration, args.repeat)
        if "b" not in args.skip:
            rows += part_b(fmu, null, duration, args.repeat)
        if "c" not in args.skip:
            rows += part_c(fmu, duration, args.repeat)
    if "d" not in args.skip:
        rows += part_d(args.study_args)
    md = table(m, rows, args.repeat, args.distance, step_ms)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(md)
    print()
    print(md)
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
