"""out/commute.png: the commute against distance, in three panels sharing the distance axis.

1. speed from the drive-cycle unit (and the road profile under the front wheel);
2. the unweighted feet accelerations feet.a_z and feet.a_x;
3. the running comfort index comfort.index (read every step) on the ISO 2631-1 Annex C bands.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .ride_plot import comfort_bands
from .system.engines import Run
from .system.structure import TRIP_LENGTH


def plot(run: Run, path: Path, set_name: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    d = run["scooter.distance"]
    fig, (ax1, ax2, ax3) = plt.subplots(3, 1, figsize=(10, 10), sharex=True,
                                        constrained_layout=True,
                                        gridspec_kw={"height_ratios": [0.8, 1.0, 1.1]})
    road = "1 km AB then 1 km CD (road unit)" if set_name == "commute" else \
        f"built-in ISO 8608 class {set_name}"
    fig.suptitle(f"Commute of {d[-1]:.0f} m, {road}: speed, feet accelerations and comfort",
                 fontsize=12)

    ax1.plot(d, run["drive.speed"] * 3.6, color="C0", lw=1.6, label="drive.speed")
    ax1.set_ylabel("speed [km/h]")
    ax1.set_ylim(0, float(run["drive.speed"].max()) * 3.6 * 1.25)
    ax1r = ax1.twinx()
    ax1r.plot(d, run["road.road_height"] * 1e3, color="0.5", lw=0.3, alpha=0.5,
              label="road.road_height")
    ax1r.set_ylabel("road height [mm]", color="0.4")
    lines = ax1.get_legend_handles_labels()[0] + ax1r.get_legend_handles_labels()[0]
    ax1.legend(lines, [str(h.get_label()) for h in lines], loc="lower center", fontsize=8)

    # fore-aft under vertical: the vertical acceleration is the larger one on a rough road
    ax2.plot(d, run["scooter.feet.a_x"], lw=0.3, color="C1", alpha=0.8, label="feet.a_x (fore-aft)")
    ax2.plot(d, run["scooter.feet.a_z"], lw=0.3, color="C0", alpha=0.6, label="feet.a_z (vertical)")
    ax2.set_ylabel("feet acceleration [m/s²]")
    both = np.concatenate([run["scooter.feet.a_z"], run["scooter.feet.a_x"]])
    lim = float(np.percentile(np.abs(both), 99.9)) * 1.2
    ax2.set_ylim(-lim, lim)
    for line in ax2.legend(loc="upper left", fontsize=8).get_lines():
        line.set_linewidth(2.0)

    index = run["scooter.comfort.index"]
    top = max(3.0, float(index.max()) * 1.2)
    comfort_bands(ax3, top)
    ax3.plot(d, index, color="k", lw=1.8, label="comfort.index (running feet.a_v)")
    ax3.set_yscale("log")
    ax3.set_ylim(0.05, top)
    ax3.set_ylabel("comfort index [m/s²]")
    ax3.set_xlabel("distance [m]")
    ax3.legend(loc="upper left", fontsize=8)
    for ax in (ax1, ax2, ax3):
        ax.axvline(TRIP_LENGTH / 2, color="0.3", ls=":", lw=1)
        ax.grid(alpha=0.3)
    ax1.text(TRIP_LENGTH / 4, ax1.get_ylim()[1] * 0.92, "AB", ha="center", fontsize=9)
    ax1.text(3 * TRIP_LENGTH / 4, ax1.get_ylim()[1] * 0.92, "CD", ha="center", fontsize=9)
    ax3.set_xlim(0, max(float(d[-1]), TRIP_LENGTH) * 1.01)
    fig.savefig(path, dpi=130)
    plt.close(fig)
