"""Plot a road profile and its one-sided PSD against the ISO 8608 class boundaries.

Reads a CSV written by the `road_profile` binary (`distance,height[,slope]`, or
`time,road_height[,...]` together with --speed) or runs that binary itself, and writes a PNG with
two panels: the profile against distance, and its one-sided PSD Phi(Omega) [m^3] against the
angular spatial frequency Omega [rad/m] on log-log axes, with the ISO 8608 class boundary lines
Phi = phi0_class * (Omega / 1 rad/m)^-2 for AB, BC, CD, DE and EF.

Examples:
    tools/plot-road road.csv -o road.png
    tools/plot-road -o bc.png --run --phi0 8e-6 --seed 3   # runs the CLI (cargo)
    tools/plot-road ride.csv --speed 5.56 --method periodogram

The PSD is normalised so that its integral over Omega is the variance of the profile: for the
built-in road with the ISO amplitude convention it lies on Phi(Omega) = phi0*Omega^-2 inside
[omega_min, omega_max]; with the paper convention it lies 2*pi lower.
"""

import argparse
import os
import subprocess
import sys
import tempfile

import numpy as np
from numpy.typing import NDArray

from .paths import ROOT

Array = NDArray[np.float64]

# ISO 8608 class boundaries, phi0 in m^3 at Omega0 = 1 rad/m (docs/model.md#road).
ISO_CLASS_BOUNDARIES = [("AB", 2e-6), ("BC", 8e-6), ("CD", 32e-6), ("DE", 128e-6), ("EF", 512e-6)]



def run_road_profile(road_args: list[str], binary: str | None) -> str:
    """Runs road_profile with road_args into a temporary CSV and returns its path."""
    fd, path = tempfile.mkstemp(suffix=".csv", prefix="road_")
    os.close(fd)
    if binary:
        cmd = [binary]
    else:
        cmd = ["cargo", "run", "--quiet", "--release", "--bin", "road_profile", "--"]
    cmd += list(road_args) + ["--out", path]
    try:
        subprocess.run(cmd, check=True, cwd=ROOT)
    except (OSError, subprocess.CalledProcessError) as e:
        os.unlink(path)
        sys.exit(f"plot_road: cannot run road_profile ({' '.join(cmd)}): {e}")
    return path


def read_profile(path: str, speed: float | None) -> tuple[Array, Array]:
    """Returns (distance [m], height [m]) from a road_profile CSV."""
    try:
        data = np.genfromtxt(path, delimiter=",", names=True)
    except (OSError, ValueError) as e:
        sys.exit(f"plot_road: cannot read {path}: {e}")
    names = data.dtype.names or ()
    if len(names) < 2 or data.size < 8:
        sys.exit(f"plot_road: {path}: need a header and at least 8 rows of two columns")
    first, height = np.asarray(data[names[0]], float), np.asarray(data[names[1]], float)
    if names[0] == "distance":
        s = first
    elif names[0] == "time":
        if speed is None:
            sys.exit("plot_road: a time,road_height CSV needs --speed <m/s> "
                     "(distance = time*speed)")
        s = first * speed
    else:
        sys.exit(f"plot_road: {path}: first column must be `distance` or `time`, not `{names[0]}`")
    ds = np.diff(s)
    if not np.all(ds > 0) or np.ptp(ds) > 1e-4 * np.mean(ds):
        sys.exit(f"plot_road: {path}: samples must be uniformly spaced in distance")
    return s, height


def psd_periodogram(z: Array, ds: float) -> tuple[Array, Array]:
    """One-sided periodogram in angular frequency: sum(P)*dOmega = mean((z - mean)^2)."""
    m = len(z)
    x = np.fft.rfft(z - z.mean())
    p = 2.0 * np.abs(x) ** 2 * ds / (2.0 * np.pi * m)
    p[0] /= 2.0
    if m % 2 == 0:
        p[-1] /= 2.0  # the Nyquist bin has no mirror image
    omega = 2.0 * np.pi * np.fft.rfftfreq(m, ds)
    return np.asarray(omega[1:], dtype=float), np.asarray(p[1:], dtype=float)


def psd_welch(z: Array, ds: float, segment: int) -> tuple[Array, Array]:
    """Welch estimate (Hann window, 50 % overlap), normalised like psd_periodogram."""
    n = min(segment, len(z))
    w = np.hanning(n)
    hop = n // 2
    starts = range(0, len(z) - n + 1, hop)
    acc = np.zeros(n // 2 + 1)
    for k in starts:
        seg = z[k : k + n]
        acc += np.abs(np.fft.rfft((seg - seg.mean()) * w)) ** 2
    p = 2.0 * acc / len(starts) * ds / (2.0 * np.pi * np.sum(w**2))
    p[0] /= 2.0
    if n % 2 == 0:
        p[-1] /= 2.0
    omega = 2.0 * np.pi * np.fft.rfftfreq(n, ds)
    return np.asarray(omega[1:], dtype=float), np.asarray(p[1:], dtype=float)


def main() -> None:
    import matplotlib

    matplotlib.use("Agg")  # headless: only files are written
    import matplotlib.pyplot as plt

    ap = argparse.ArgumentParser(
        prog="tools/plot-road",
        description=__doc__.split("\n\n")[0],
        epilog="Everything after --run is passed to road_profile (see road_profile --help); "
        "its --phi0 and --waviness also set the nominal line.",
    )
    ap.add_argument("csv", nargs="?", help="road_profile CSV (omit with --run)")
    ap.add_argument("-o", "--out", default="road.png", help="output PNG [road.png]")
    ap.add_argument("--run", nargs=argparse.REMAINDER, metavar="ROAD_PROFILE_ARGS",
                    help="run road_profile with these arguments instead of reading a CSV; "
                    "must come last")
    ap.add_argument("--binary", help="road_profile executable for --run [cargo run --release]")
    ap.add_argument("--speed", type=float, help="m/s, to turn a time CSV back into distance")
    ap.add_argument("--method", choices=["welch", "periodogram"], default="welch",
                    help="PSD estimate [welch]; a periodogram over exactly one road period is "
                    "exact per harmonic")
    ap.add_argument("--segment", type=float,
                    help="Welch segment length in m [a quarter of the record]")
    ap.add_argument("--phi0", type=float,
                    help="also draw the nominal Phi = phi0*Omega^-waviness")
    ap.add_argument("--waviness", type=float, default=2.0,
                    help="waviness of the nominal line [2]")
    args = ap.parse_args()

    if args.run is not None:
        if args.csv:
            ap.error("give either a CSV or --run, not both")
        # The nominal line follows the road that is generated.
        for flag in ("--phi0", "--waviness"):
            if flag in args.run[:-1]:
                try:
                    value = float(args.run[args.run.index(flag) + 1])
                except ValueError:
                    ap.error(f"--run {flag} needs a number")
                setattr(args, flag[2:], value)
        path, temporary = run_road_profile(args.run, args.binary), True
    elif args.csv:
        path, temporary = args.csv, False
    else:
        ap.error("give a CSV file or --run")

    try:
        s, z = read_profile(path, args.speed)
    finally:
        if temporary:
            os.unlink(path)
    ds = float(np.mean(np.diff(s)))

    if args.method == "periodogram":
        # A record that closes a period repeats its first sample: drop it so the window is periodic.
        zz = z[:-1] if len(z) > 1 and z[-1] == z[0] else z
        omega, psd = psd_periodogram(zz, ds)
        label = f"periodogram, {len(zz) * ds:g} m"
    else:
        n = int(round(args.segment / ds)) if args.segment else len(z) // 4
        n = max(8, min(n, len(z)))
        omega, psd = psd_welch(z, ds, n)
        label = f"Welch, Hann, {n * ds:g} m segments"

    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(9, 9), constrained_layout=True)
    ax1.plot(s, z * 1e3, lw=0.6)
    ax1.set_xlabel("distance s [m]")
    ax1.set_ylabel("height z [mm]")
    ax1.set_title(f"road profile, r.m.s. {np.std(z) * 1e3:.3g} mm")
    ax1.grid(True, alpha=0.3)

    # ISO 8608 classifies up to ~63 rad/m (10 cycles/m); beyond that there is only the empty
    # band above omega_max, which would squash the interesting part.
    keep = (psd > 0) & (omega <= 100.0)
    if not np.any(keep):
        sys.exit("plot_road: the profile is flat, there is no PSD to plot")
    lo, hi = omega[keep].min(), omega[keep].max()
    ax2.loglog(omega[keep], psd[keep], lw=0.6, color="C0", label=label, zorder=3)
    line = np.array([lo, hi])
    for name, phi0 in ISO_CLASS_BOUNDARIES:
        ax2.loglog(line, phi0 * line**-2.0, "--", color="0.45", lw=0.9)
        ax2.annotate(f"{name} {phi0 * 1e6:g}e-6", (hi, phi0 * hi**-2.0), xytext=(3, 0),
                     textcoords="offset points", va="center", fontsize=8, color="0.3")
    floor = 2e-6 * hi**-2.0
    if args.phi0:
        nominal = args.phi0 * line**-args.waviness
        ax2.loglog(line, nominal, color="C3", lw=2.5, alpha=0.6, zorder=2,
                   label=f"nominal phi0 = {args.phi0:g} m3, w = {args.waviness:g}")
        floor = min(floor, nominal.min())
    ax2.set_xlim(lo, hi * 3.0)  # room for the class labels
    ax2.set_ylim(floor * 1e-2, max(psd[keep].max(), 512e-6 * lo**-2.0) * 2.0)
    ax2.set_xlabel("angular spatial frequency Omega [rad/m]")
    ax2.set_ylabel("one-sided PSD Phi(Omega) [m^3]")
    ax2.set_title("PSD vs ISO 8608 class boundaries Phi = phi0 (Omega/1 rad/m)^-2")
    ax2.grid(True, which="both", alpha=0.3)
    ax2.legend(loc="lower left", fontsize=8)
    fig.savefig(args.out, dpi=120)
    print(f"plot_road: wrote {args.out}", file=sys.stderr)


if __name__ == "__main__":
    main()
