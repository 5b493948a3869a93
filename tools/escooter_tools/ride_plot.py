"""out/ride.png: what a ride means for the rider, in three panels.

1. the ISO 2631-1 weighted accelerations at the feet (feet.awz with Wk, feet.awx with Wd) with
   their r.m.s. since the start of the ride;
2. those r.m.s. values and the total value feet.a_v (the comfort index) on the ISO 2631-1
   Annex C comfort bands (docs/model.md#comfort);
3. the Welch PSD of the unweighted vertical feet acceleration feet.a_z, weighted by Wk too, with
   |Wk| on a second axis: which frequencies the rider feels (docs/model.md#iso-weighting).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
from matplotlib.axes import Axes
from matplotlib.ticker import FuncFormatter
from numpy.typing import NDArray
from scipy.signal import welch

from .iso2631 import COMFORT_BANDS, magnitude

# light to dark: one colour per Annex C category
BAND_COLOURS = ["#d9f0d3", "#f1f7c4", "#fee8a8", "#fdc98a", "#fb9a72", "#e7625f"]


def band_range(lo: float, hi: float) -> str:
    if lo == 0:
        return f"< {hi:g} m/s²"
    return f"> {lo:g} m/s²" if math.isinf(hi) else f"{lo:g}–{hi:g} m/s²"


def comfort_bands(ax: Axes, top: float) -> None:
    """Shade the Annex C categories from the bottom of `ax` to `top`. The bands overlap: each
    is drawn from its lower bound to the next band's lower bound, with the overlap hatched."""
    lows = [lo for _, lo, _ in COMFORT_BANDS] + [top]
    for i, (name, lo, _) in enumerate(COMFORT_BANDS):
        start = max(lo, 1e-3)
        end = min(lows[i + 1], top)
        ax.axhspan(start, end, color=BAND_COLOURS[i], zorder=0, lw=0)
        label_at = np.sqrt(start * end) if i else end / 1.6
        ax.text(1.005, label_at, f"{name}\n{band_range(lo, COMFORT_BANDS[i][2])}",
                transform=ax.get_yaxis_transform(), va="center", ha="left", fontsize=7.5,
                color="0.2", linespacing=1.1)
    for i, (_, _, hi) in enumerate(COMFORT_BANDS[:-1]):
        ax.axhspan(lows[i + 1], min(hi, top), facecolor="none", edgecolor="0.45", hatch="///",
                   lw=0, zorder=0.5)


def plot(res: dict[str, NDArray[np.float64]], path: Path, speed_kmh: float) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = res["time"]
    fig, (ax1, ax2, ax3) = plt.subplots(3, 1, figsize=(10, 11.5), constrained_layout=True,
                                        gridspec_kw={"height_ratios": [1.0, 1.1, 1.1]})
    fig.suptitle(f"Ride at {speed_kmh:g} km/h over {res['distance'][-1]:.0f} m: vibration at "
                 "the rider's feet (ISO 2631-1)", fontsize=12)

    # 1. weighted accelerations and their running r.m.s.
    for name, colour, label in (("feet.awz", "C0", "vertical, Wk"),
                                ("feet.awx", "C1", "fore-aft, Wd")):
        ax1.plot(t, res[name], lw=0.4, color=colour, alpha=0.55, label=f"{name} ({label})")
        ax1.plot(t, res[f"{name}_rms"], lw=1.8, color=colour, label=f"{name}_rms")
        ax1.plot(t, -res[f"{name}_rms"], lw=1.8, color=colour, ls="--")
    ax1.set_xlim(t[0], t[-1])
    peak = max(float(np.abs(res[n]).max()) for n in ("feet.awz", "feet.awx"))
    ax1.set_ylim(-1.05 * peak, 1.45 * peak)  # headroom for the legend
    ax1.set_ylabel("weighted acceleration [m/s²]")
    ax1.set_title("Weighted accelerations; bold: r.m.s. since the start (±)", fontsize=10)
    ax1.grid(True, alpha=0.3)
    ax1.legend(loc="upper center", fontsize=8, ncol=4, framealpha=0.9)
    top = ax1.secondary_xaxis("top", functions=(lambda x: x * speed_kmh / 3.6,
                                                lambda s: s / (speed_kmh / 3.6)))
    top.set_xlabel("distance [m]", fontsize=9)

    # 2. r.m.s. values on the comfort bands
    later = t >= min(1.0, t[-1] / 2)  # the first second's r.m.s. is a start transient
    values = [res[n][later] for n in ("feet.awz_rms", "feet.awx_rms", "comfort.index")]
    hi = max(4.0, 1.5 * max(float(v.max()) for v in values))
    lo = min(0.1, 0.7 * min(float(v[v > 0].min()) for v in values if np.any(v > 0)))
    comfort_bands(ax2, hi)
    ax2.plot(t[later], values[0], color="C0", lw=1.5, label="feet.awz_rms")
    ax2.plot(t[later], values[1], color="C1", lw=1.5, label="feet.awx_rms")
    ax2.plot(t[later], values[2], color="k", lw=2.2, label="comfort.index = feet.a_v")
    end = float(res["comfort.index"][-1])
    ax2.annotate(f"{end:.2f} m/s²", (t[-1], end), xytext=(-6, 8), textcoords="offset points",
                 ha="right", fontsize=9, fontweight="bold")
    ax2.set_yscale("log")
    ax2.set_ylim(lo, hi)
    edges = sorted({x for _, a, b in COMFORT_BANDS for x in (a, b) if lo <= x <= hi})
    ax2.set_yticks(edges)
    ax2.yaxis.set_major_formatter(FuncFormatter(lambda y, _: f"{y:g}"))
    ax2.yaxis.set_minor_formatter(FuncFormatter(lambda y, _: ""))
    ax2.set_xlim(t[0], t[-1])
    ax2.set_xlabel("time [s]")
    ax2.set_ylabel("r.m.s. since the start [m/s²]")
    ax2.set_title("Comfort: ISO 2631-1 Annex C categories (hatched: where two overlap)",
                  fontsize=10)
    ax2.grid(True, which="both", alpha=0.25)
    ax2.legend(loc="lower right", fontsize=8)

    # 3. spectrum of the vertical feet acceleration, with Wk over it
    fs = 1.0 / float(np.median(np.diff(t)))
    a_z = res["feet.a_z"][later]
    f, psd = welch(a_z - a_z.mean(), fs=fs, nperseg=min(len(a_z), int(round(16 * fs))))
    keep = f > 0
    f, psd = f[keep], psd[keep]
    wk = magnitude(f, "Wk")
    ax3.loglog(f, psd, color="0.35", lw=1.0, label="feet.a_z (unweighted)")
    ax3.loglog(f, psd * wk**2, color="C0", lw=1.4, label="feet.a_z weighted by Wk")
    ax3.set_xlim(f[0], f[-1])
    ax3.set_ylim(max(psd.max(), 1e-12) * 1e-6, psd.max() * 3)
    ax3.set_xlabel("frequency [Hz]")
    ax3.set_ylabel("PSD [(m/s²)²/Hz]")
    seg = min(len(a_z), int(round(16 * fs))) / fs
    ax3.set_title(f"Spectrum of the vertical feet acceleration (Welch, Hann, {seg:g} s "
                  f"segments, sampled at the {1e3 / fs:g} ms communication step)", fontsize=10)
    ax3.grid(True, which="both", alpha=0.25)
    right = ax3.twinx()
    right.semilogx(f, wk, color="C3", lw=1.6, ls="--", label="|Wk|")
    right.set_ylabel("|Wk|", color="C3")
    right.set_ylim(0, 1.25)
    right.tick_params(axis="y", colors="C3")
    lines = ax3.get_legend_handles_labels()
    extra = right.get_legend_handles_labels()
    ax3.legend(lines[0] + extra[0], lines[1] + extra[1], loc="lower left", fontsize=8)
    fig.savefig(path, dpi=120)
    plt.close(fig)
