"""Calibration of the paper's two unknown parameters (body.I_pitch, fork.alpha0) against the
paper's Table 12: a grid search on a reduced design (roads AB..DE x 5 speeds at the reference
flexible tyre and suspension, linear tyre as in the paper), minimizing the squared log-error of
the speeds at a comfort index of 1.5 m/s2, computed two ways:

- model: from ln(index) = a + B ln(v) + C ln(R) fitted to the point's 20 rides (the paper's
  eq. 20 at a fixed tyre and suspension, as the paper's Table 12 was derived from its models);
- raw: interpolated between the simulated speeds (ln-ln), continued along the end segment's
  line where the crossing lies outside 5..25 km/h.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import cast

import numpy as np
import pandas as pd

from . import design, regression

Point = tuple[float, float]

LEVEL = 1.5  # m/s2
# paper Table 12 [km/h]; rigid DE is "< 5" (None: only checked for being below 5 km/h)
PAPER_TABLE12: dict[str, dict[str, float | None]] = {
    "flexible": {"AB": 20.0, "BC": 14.0, "CD": 10.0, "DE": 7.0},
    "rigid": {"AB": 18.0, "BC": 11.0, "CD": 6.0, "DE": None},
}
I_PITCH_GRID = [6.0, 8.0, 10.0, 12.0, 14.0, 16.0, 17.2, 18.0, 20.0, 22.0, 25.0, 30.0, 35.0,
                40.0]  # kg m2
ALPHA0_GRID_DEG = [0.0, 15.0, 30.0]
SPEED_CLAMP = (1.0, 100.0)  # km/h, keeps the objective finite for a curve that never crosses
# iso amplitudes are this much larger (docs/model.md#road-amplitude)
ISO_OVER_PAPER = math.sqrt(2 * math.pi)


def grid(default: Point, i_pitch: Sequence[float] = I_PITCH_GRID,
         alpha0: Sequence[float] = ALPHA0_GRID_DEG) -> list[Point]:
    """The (I_pitch, alpha0) grid, with the FMU's defaults `default` on it."""
    pts = [(float(i), float(a)) for i in i_pitch for a in alpha0]
    return pts if default in pts else pts + [default]


def rides(defaults: design.Defaults, points: Sequence[Point], seed: int = 1,
          group: str = "flexible") -> list[design.Ride]:
    out = []
    for i_pitch, alpha0 in points:
        out += design.calibration_rides(defaults, i_pitch, alpha0, "paper", False, seed,
                                        group=group)
    return out


def speeds(df: pd.DataFrame, level: float = LEVEL) -> dict[str, float]:
    """road -> speed at `level` by interpolating the rides (extrapolated if needed), for one
    grid point's rows."""
    out = {}
    for road, g in df.groupby("road", sort=False):
        out[str(road)] = regression.extrapolated_crossing(g["speed_kmh"], g["comfort.index"], level)
    return out


def model_speeds(df: pd.DataFrame, level: float = LEVEL) -> dict[str, float]:
    """road -> speed at `level` from ln(index) = a + B ln(v) + C ln(R) fitted to one grid
    point's rows (the paper's model at a fixed tyre and suspension)."""
    X = np.column_stack([np.ones(len(df)), np.log(df["speed_kmh"]), np.log(df["R"])])
    (a, b, c), *_ = np.linalg.lstsq(X, np.log(df["comfort.index"].to_numpy()), rcond=None)
    out = {}
    for road, g in df.groupby("road", sort=False):
        R = float(g["R"].iloc[0])
        out[str(road)] = float(math.exp((math.log(level) - a - c * math.log(R)) / b))
    return out


def log_error(ours: Mapping[str, float], paper: Mapping[str, float | None]) -> float:
    total = 0.0
    for road, ref in paper.items():
        v = ours.get(road, math.nan)
        if ref is None:  # "< 5": a miss only when ours is above 5
            ref = 5.0
            if not (v > ref):
                continue
        v = min(max(v, SPEED_CLAMP[0]), SPEED_CLAMP[1]) if not math.isnan(v) else SPEED_CLAMP[1]
        total += math.log(v / ref) ** 2
    return total


def evaluate(df: pd.DataFrame, group: str = "flexible") -> pd.DataFrame:
    """Objective per grid point, for both conventions: 'paper' from the rides themselves and
    'iso' from the same rides scaled by sqrt(2*pi) (exact: the linear tyre makes every r.m.s.
    proportional to the road amplitude). Returns a pandas DataFrame, one row per grid point."""
    rows = []
    for key, g in df.groupby(["I_pitch", "alpha0_deg"], sort=True):
        i_pitch, alpha0 = cast(tuple[float, float], key)
        row: dict[str, float] = {"I_pitch": float(i_pitch), "alpha0_deg": float(alpha0)}
        for conv, level in (("paper", LEVEL), ("iso", LEVEL / ISO_OVER_PAPER)):
            for how, fn in (("raw", speeds), ("model", model_speeds)):
                v = fn(g, level)
                for road, x in v.items():
                    row[f"{conv}:{how}:{road}"] = x
                row[f"{conv}:{how}:sse"] = log_error(v, PAPER_TABLE12[group])
        rows.append(row)
    return pd.DataFrame(rows)


def best(table: pd.DataFrame, conv: str = "paper", how: str = "model") -> pd.Series:
    """The grid point with the smallest squared log-error."""
    return table.iloc[int(np.argmin(table[f"{conv}:{how}:sse"].to_numpy()))]


def at(table: pd.DataFrame, i_pitch: float, alpha0: float) -> pd.Series | None:
    m = table[(table["I_pitch"] == i_pitch) & (table["alpha0_deg"] == alpha0)]
    return m.iloc[0] if len(m) else None
