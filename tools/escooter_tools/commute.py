"""The 2 km commute through the SSP system under libcosim: start, cruise on AB then CD, brake
hard, stop.

The drive-cycle unit gives the speed, the road unit streams its profile (1 km class AB, then
1 km class CD) by the scooter's distance, and the scooter reports ISO 2631-1 at the feet every
step. Prints the verdicts and writes out/commute.csv and out/commute.png.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from .iso2631 import COMFORT, HEALTH
from .paths import OUT
from .system.build import STOP_TIME
from .system.engines import Port, Run, run_libcosim
from .system.structure import DECEL, SSP_DIR, STEP, TRIP_LENGTH, V_CRUISE, ssp_path

PORTS: list[Port] = [("drive", "speed"), ("drive", "acceleration"), ("road", "road_height")] + [
    ("scooter", n) for n in (
        "distance", "speed", "road_height", "feet.a_z", "feet.a_x", "feet.awz", "feet.awx",
        "feet.awz_rms", "feet.awx_rms", "feet.vdv_z", "feet.mtvv_z", "comfort.index",
        "comfort.category", "health.index", "health.zone", "tire.front_force",
        "tire.rear_force")]


def parse_args(argv: Sequence[str]) -> argparse.Namespace:
    p = argparse.ArgumentParser(prog="tools/commute", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--ssp", type=Path, default=None,
                   help="the system [default: target/ssp/commute.ssp, or commute-<set>.ssp]")
    p.add_argument("--set", default="commute",
                   help="parameter set: commute (default) or a road class AB..EF on the "
                        "scooter's built-in road (its archive)")
    p.add_argument("--stop-time", type=float, default=STOP_TIME, help="[s]")
    p.add_argument("--out", type=Path, default=OUT, help="output folder (out/)")
    return p.parse_args(argv)


def label(labels: list[str], value: float) -> str:
    i = int(value)
    return labels[i] if 0 <= i < len(labels) else f"unknown ({i})"


def at_distance(run: Run, port: str, d: float) -> float:
    """The value of `port` at the first communication point at or past distance d."""
    k = int(np.searchsorted(run["scooter.distance"], d))
    return float(run[port][min(k, len(run.time) - 1)])


def verdict(run: Run) -> str:
    end = {p: float(v[-1]) for p, v in run.values.items()}
    s = {p[1]: end[p] for p in end if p[0] == "scooter"}
    moving = run.time[run["drive.speed"] > 0]
    half = at_distance(run, "scooter.comfort.index", TRIP_LENGTH / 2)
    return "\n".join([
        "e-scooter commute through the SSP system (libcosim; ISO 2631-1 at the feet)",
        f"  distance           {s['distance']:10.1f} m, moving {moving[0]:.1f} s to "
        f"{moving[-1]:.1f} s",
        f"  cruise speed       {V_CRUISE * 3.6:10.1f} km/h, braking at {DECEL:g} m/s2",
        f"  comfort.index      {half:10.3f} m/s2 after the AB kilometre",
        f"  comfort.index      {s['comfort.index']:10.3f} m/s2 at the end  -> "
        f"{int(s['comfort.category'])}: {label(COMFORT, s['comfort.category'])}",
        "    ISO 2631-1 Annex C: the commute's own r.m.s., whatever its length",
        f"  health.index       {s['health.index']:10.3f} m/s2  -> "
        f"{int(s['health.zone'])}: {label(HEALTH, s['health.zone'])}",
        f"    ISO 2631-1 Annex B caution zone for {float(run.time[-1]):.1f} s of exposure (the "
        "commute's own length; the zone is guidance for 4-8 h)",
        f"  feet.awz_rms       {s['feet.awz_rms']:10.3f} m/s2",
        f"  feet.awx_rms       {s['feet.awx_rms']:10.3f} m/s2",
        f"  feet.vdv_z         {s['feet.vdv_z']:10.3f} m/s1.75",
        f"  feet.mtvv_z        {s['feet.mtvv_z']:10.3f} m/s2",
        f"  rear tyre force    {float(run['scooter.tire.rear_force'].min()):10.1f} N minimum",
    ])


def write_csv(run: Run, path: Path) -> None:
    names = ["time"] + [".".join(p) for p in run.values]
    table = np.column_stack([run.time, *run.values.values()])
    np.savetxt(path, table, delimiter=",", header=",".join(names), comments="", fmt="%.17g")


def main(argv: Sequence[str] | None = None) -> int:
    args = parse_args(sys.argv[1:] if argv is None else argv)
    ssp = args.ssp or ssp_path(args.set, SSP_DIR)
    if not ssp.is_file():
        print(f"commute: {ssp} is missing: build it with tools/build-fmu", file=sys.stderr)
        return 1
    run = run_libcosim(ssp, PORTS, args.stop_time, STEP)
    args.out.mkdir(parents=True, exist_ok=True)
    write_csv(run, args.out / "commute.csv")
    from .commute_plot import plot

    plot(run, args.out / "commute.png", args.set)
    print(verdict(run))
    print(f"wrote {args.out / 'commute.csv'} and {args.out / 'commute.png'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
