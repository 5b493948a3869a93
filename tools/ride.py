"""A default e-scooter ride through fmpy: 1 km at 20 km/h on the FMU's built-in road.

Prints a short verdict (ISO 2631-1 comfort and health at the feet) and writes
out/ride.csv (every output at every communication point) and out/ride.png.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]

COMFORT = ["not uncomfortable", "a little uncomfortable", "fairly uncomfortable",
           "uncomfortable", "very uncomfortable", "extremely uncomfortable"]
HEALTH = ["below the caution zone", "inside the caution zone", "above the caution zone"]


def parse_args(argv: list[str]) -> argparse.Namespace:
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--speed-kmh", type=float, default=20.0, help="riding speed [km/h] (20)")
    p.add_argument("--distance", type=float, default=1000.0, help="ride length [m] (1000)")
    p.add_argument("--step", type=float, default=0.01,
                   help="communication step and output interval [s] (0.01)")
    p.add_argument("--phi0", type=float, default=None,
                   help="road.phi0, ISO 8608 PSD at 1 rad/m [m3] (FMU default: 2e-6, AB road)")
    p.add_argument("--out", type=Path, default=ROOT / "out", help="output folder (out/)")
    p.add_argument("--fmu", type=Path, default=ROOT / "target" / "fmu" / "escooter.fmu")
    args = p.parse_args(argv)
    if args.speed_kmh <= 0 or args.distance <= 0 or args.step <= 0:
        p.error("--speed-kmh, --distance and --step must be > 0")
    return args


def ride(args: argparse.Namespace):
    from fmpy import read_model_description, simulate_fmu

    md = read_model_description(str(args.fmu))
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    speed = args.speed_kmh / 3.6
    start_values = {"speed": speed}
    if args.phi0 is not None:
        start_values["road.phi0"] = args.phi0
    return simulate_fmu(str(args.fmu), stop_time=args.distance / speed,
                        output_interval=args.step, start_values=start_values, output=outputs)


def label(labels: list[str], value) -> str:
    i = int(value)
    return labels[i] if 0 <= i < len(labels) else f"unknown ({i})"


def verdict(res, speed_kmh: float) -> str:
    end = res[-1]
    return "\n".join([
        "e-scooter ride (ISO 2631-1 at the feet)",
        f"  distance           {end['distance']:10.1f} m in {end['time']:.1f} s",
        f"  speed              {speed_kmh:10.1f} km/h",
        f"  feet.awz_rms       {end['feet.awz_rms']:10.3f} m/s2",
        f"  feet.awx_rms       {end['feet.awx_rms']:10.3f} m/s2",
        f"  comfort.index      {end['comfort.index']:10.3f} m/s2  -> "
        f"{int(end['comfort.category'])}: {label(COMFORT, end['comfort.category'])}",
        f"  health.index       {end['health.index']:10.3f} m/s2  -> "
        f"{int(end['health.zone'])}: {label(HEALTH, end['health.zone'])}",
        f"  feet.vdv_z         {end['feet.vdv_z']:10.3f} m/s1.75",
        f"  feet.mtvv_z        {end['feet.mtvv_z']:10.3f} m/s2",
        f"  feet.crest_z       {end['feet.crest_z']:10.3f}",
    ])


def plot(res, path: Path) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 1, sharex=True, figsize=(10, 6), constrained_layout=True)
    for ax, name in zip(axes, ["feet.a_z", "feet.a_x"]):
        ax.plot(res["distance"], res[name], lw=0.5)
        ax.set_ylabel(f"{name} [m/s2]")
        ax.grid(True, alpha=0.3)
    axes[0].set_title("Acceleration at the rider's feet (unweighted)")
    axes[-1].set_xlabel("distance [m]")
    fig.savefig(path, dpi=120)
    plt.close(fig)


def main(argv: list[str]) -> int:
    args = parse_args(argv)
    if not args.fmu.is_file():
        print(f"ride: {args.fmu} is missing: build it with tools/build-fmu", file=sys.stderr)
        return 1
    res = ride(args)
    args.out.mkdir(parents=True, exist_ok=True)
    from fmpy.util import write_csv
    write_csv(args.out / "ride.csv", res)
    plot(res, args.out / "ride.png")
    print(verdict(res, args.speed_kmh))
    print(f"wrote {args.out / 'ride.csv'} and {args.out / 'ride.png'}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
