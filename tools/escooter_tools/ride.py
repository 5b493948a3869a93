"""A default e-scooter ride through fmpy: 1 km at 20 km/h on the FMU's built-in road.

Prints a short verdict (ISO 2631-1 comfort and health at the feet), the daily exposure
verdicts (Directive 2002/44/EC: whole body at the feet, hand-arm at the handlebar) and writes
out/ride.csv (every output at every communication point) and out/ride.png.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Mapping, Sequence
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from .fmu import Model
from .iso2631 import COMFORT, HEALTH
from .paths import FMU, OUT

Result = dict[str, NDArray[np.float64]]


def parse_args(argv: Sequence[str]) -> argparse.Namespace:
    p = argparse.ArgumentParser(prog="tools/ride", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--speed-kmh", type=float, default=20.0, help="riding speed [km/h] (20)")
    p.add_argument("--distance", type=float, default=1000.0, help="ride length [m] (1000)")
    p.add_argument("--step", type=float, default=0.01,
                   help="communication step and output interval [s] (0.01)")
    p.add_argument("--phi0", type=float, default=None,
                   help="road.phi0, ISO 8608 PSD at 1 rad/m [m3] (FMU default: 2e-6, AB road)")
    p.add_argument("--daily-hours", type=float, default=2.0,
                   help="riding time per day for the daily exposure [h] (2)")
    p.add_argument("--ensemble", type=int, default=0, metavar="N",
                   help="ride N road seeds (1..N) and print each number as mean ± 95 %% "
                        "confidence interval (docs/chaos.md: one rough lift-off ride is a sample)")
    p.add_argument("--out", type=Path, default=OUT, help="output folder (out/)")
    p.add_argument("--fmu", type=Path, default=FMU)
    args = p.parse_args(argv)
    if args.speed_kmh <= 0 or args.distance <= 0 or args.step <= 0:
        p.error("--speed-kmh, --distance and --step must be > 0")
    if args.daily_hours < 0:
        p.error("--daily-hours must be >= 0")
    if args.ensemble < 0 or args.ensemble == 1:
        p.error("--ensemble needs at least 2 rides (0: one ride with its plot)")
    return args


def simulate(model: Model, stop_time: float, step: float, start_values: Mapping[str, object],
             names: Sequence[str]) -> Result:
    """Every output in `names` at the communication points t_n = n * step (the last one on
    stop_time), the start values set before initialization."""
    n = int(np.ceil(stop_time / step - 1e-9))
    times = [min(k * step, stop_time) for k in range(n + 1)]
    rows = []
    with model.instantiate() as inst:
        inst.initialize(stop_time=stop_time, start_values=start_values)
        rows.append(inst.get(names))
        for t0, t1 in zip(times[:-1], times[1:]):
            inst.do_step(t0, t1 - t0)
            rows.append(inst.get(names))
        inst.terminate()
    table = np.asarray(rows, dtype=float)
    out: Result = {"time": np.asarray(times, dtype=float)}
    out.update({name: table[:, j] for j, name in enumerate(names)})
    return out


def ride(args: argparse.Namespace) -> Result:
    with Model(args.fmu) as model:
        speed = args.speed_kmh / 3.6
        start_values: dict[str, object] = {"speed": speed,
                                           "exposure.daily": args.daily_hours * 3600.0}
        if args.phi0 is not None:
            start_values["road.phi0"] = args.phi0
        return simulate(model, args.distance / speed, args.step, start_values,
                        model.names("output"))


def label(labels: list[str], value: float) -> str:
    i = int(value)
    return labels[i] if 0 <= i < len(labels) else f"unknown ({i})"


def comfort_basis() -> str:
    """What the comfort verdict rests on: the ride's own r.m.s., no duration."""
    return "    ISO 2631-1 Annex C: the ride's own r.m.s., whatever its length"


def health_basis(exposure_s: float, own: bool) -> str:
    """What the health verdict rests on: the Annex B caution zone for an exposure."""
    which = "the ride's own length" if own else "health.exposure"
    return (f"    ISO 2631-1 Annex B caution zone for {exposure_s:.1f} s of exposure ({which}; "
            "the zone is guidance for 4-8 h)")


def verdict(res: Result, speed_kmh: float, health_exposure: float = 0.0) -> str:
    """The ISO 2631-1 verdicts at the end of the ride, each with the standard and the
    duration it rests on (health: the ride's own length unless `health_exposure` > 0)."""
    end = {name: float(values[-1]) for name, values in res.items()}
    exposure = health_exposure if health_exposure > 0 else end["time"]
    return "\n".join([
        "e-scooter ride (ISO 2631-1 at the feet)",
        f"  distance           {end['distance']:10.1f} m in {end['time']:.1f} s",
        f"  speed              {speed_kmh:10.1f} km/h",
        f"  feet.awz_rms       {end['feet.awz_rms']:10.3f} m/s2",
        f"  feet.awx_rms       {end['feet.awx_rms']:10.3f} m/s2",
        f"  comfort.index      {end['comfort.index']:10.3f} m/s2  -> "
        f"{int(end['comfort.category'])}: {label(COMFORT, end['comfort.category'])}",
        comfort_basis(),
        f"  health.index       {end['health.index']:10.3f} m/s2  -> "
        f"{int(end['health.zone'])}: {label(HEALTH, end['health.zone'])}",
        health_basis(exposure, health_exposure <= 0),
        f"  feet.vdv_z         {end['feet.vdv_z']:10.3f} m/s1.75",
        f"  feet.mtvv_z        {end['feet.mtvv_z']:10.3f} m/s2",
        f"  feet.crest_z       {end['feet.crest_z']:10.3f}",
    ])


ZONES = ["below the action value", "between the action and the limit value",
         "above the limit value"]
# The FMU reports this riding time [s] when no time reaches a value (no vibration).
NEVER = 1e9


def hours(seconds: float) -> str:
    return "never" if seconds >= NEVER else f"{seconds / 3600.0:.2f} h"


def daily_verdict(res: Result, daily_hours: float) -> str:
    """The daily exposure verdicts at the end of the ride, as if every ride of the day were
    like it (docs/model.md#daily-exposure)."""
    end = {name: float(values[-1]) for name, values in res.items()}
    return "\n".join([
        f"daily exposure (Directive 2002/44/EC), {daily_hours:.2f} h of such riding a day",
        f"    every value for exposure.daily = {daily_hours:.2f} h a day of rides like this one "
        f"({end['time']:.1f} s)",
        f"  whole body A(8)    {end['exposure.wbv_a8']:10.3f} m/s2, "
        f"VDV {end['exposure.wbv_vdv']:.3f} m/s1.75  -> "
        f"{int(end['exposure.wbv_zone'])}: {label(ZONES, end['exposure.wbv_zone'])}",
        f"    riding time a day to the action value {hours(end['exposure.wbv_time_to_action'])}"
        f", to the limit value {hours(end['exposure.wbv_time_to_limit'])}",
        f"  hand-arm A(8)      {end['exposure.hav_a8']:10.3f} m/s2  -> "
        f"{int(end['exposure.hav_zone'])}: {label(ZONES, end['exposure.hav_zone'])}",
        f"    riding time a day to the action value {hours(end['exposure.hav_time_to_action'])}"
        f", to the limit value {hours(end['exposure.hav_time_to_limit'])}",
    ])


def durations_note(res: Result, daily_hours: float) -> str:
    """Why the verdicts may seem to disagree: each answers for its own duration."""
    t = float(res["time"][-1])
    return (f"each verdict for its own duration: comfort for the ride as it is, health for "
            f"{t:.1f} s of exposure, the daily values for {daily_hours:.2f} h a day")


def write_csv(res: Result, path: Path) -> None:
    names = list(res)
    table = np.column_stack([res[n] for n in names])
    np.savetxt(path, table, delimiter=",", header=",".join(names), comments="", fmt="%.17g")


def ride_ensemble(args: argparse.Namespace) -> int:
    from .ensemble import report, ride_seeds

    speed = args.speed_kmh / 3.6
    start_values: dict[str, object] = {"speed": speed}
    if args.phi0 is not None:
        start_values["road.phi0"] = args.phi0
    seeds = list(range(1, args.ensemble + 1))
    with Model(args.fmu) as model:
        results = ride_seeds(model, seeds, args.distance / speed, start_values)
    args.out.mkdir(parents=True, exist_ok=True)
    names = list(results)
    table = np.column_stack([seeds, *[results[n] for n in names]])
    np.savetxt(args.out / "ensemble.csv", table, delimiter=",", comments="", fmt="%.17g",
               header=",".join(["road.seed", *names]))
    print(report(results, args.speed_kmh, args.distance))
    print(f"wrote {args.out / 'ensemble.csv'}")
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    args = parse_args(sys.argv[1:] if argv is None else argv)
    if not args.fmu.is_file():
        print(f"ride: {args.fmu} is missing: build it with tools/build-fmu", file=sys.stderr)
        return 1
    if args.ensemble:
        return ride_ensemble(args)
    res = ride(args)
    args.out.mkdir(parents=True, exist_ok=True)
    write_csv(res, args.out / "ride.csv")
    from .ride_plot import plot

    plot(res, args.out / "ride.png", args.speed_kmh)
    print(verdict(res, args.speed_kmh))
    print(daily_verdict(res, args.daily_hours))
    print(durations_note(res, args.daily_hours))
    print(f"wrote {args.out / 'ride.csv'} and {args.out / 'ride.png'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
