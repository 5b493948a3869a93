"""The paper's regression models (eqs. 20-26) and the speeds at a given comfort index.

    ln(index) = -A + B*ln(v) + C*ln(R) + D/k_w + E/k_fs

v in km/h, R = road.phi0 / 1e-6 m3 (the paper's Table 6 values 2 ... 512), k_w and k_fs in
1e5 N/m (the paper's Table 10 units). Fitted by ordinary least squares (numpy.linalg.lstsq),
separately for the flexible tyres and the rigid tyre; for the rigid tyre k_w is constant, so
the D/k_w term drops out (D is reported as 0).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Dict, Optional, Sequence

import numpy as np

TERMS = ["A", "B", "C", "D", "E"]


@dataclass
class Fit:
    coef: Dict[str, float]
    r2: float
    adj_r2: float
    n: int
    terms: Sequence[str]
    observed: np.ndarray = field(repr=False)
    predicted: np.ndarray = field(repr=False)

    def predict_ln(self, v, R, kw, kfs):
        c = self.coef
        return (-c["A"] + c["B"] * np.log(v) + c["C"] * np.log(R) + c["D"] / np.asarray(kw)
                + c["E"] / np.asarray(kfs))

    def speed_at(self, index: float, R: float, kw: float, kfs: float) -> float:
        """Speed [km/h] at which the model reaches `index` (eq. 20 solved for v)."""
        c = self.coef
        rest = -c["A"] + c["C"] * math.log(R) + c["D"] / kw + c["E"] / kfs
        return math.exp((math.log(index) - rest) / c["B"]) if c["B"] != 0 else math.nan


def design_matrix(v, R, kw, kfs, with_kw: bool = True) -> np.ndarray:
    cols = [np.ones_like(np.asarray(v, dtype=float)), np.log(v), np.log(R)]
    if with_kw:
        cols.append(1.0 / np.asarray(kw, dtype=float))
    cols.append(1.0 / np.asarray(kfs, dtype=float))
    return np.column_stack(cols)


def fit(index, v, R, kw, kfs, with_kw: Optional[bool] = None) -> Fit:
    """Least-squares fit of ln(index); `with_kw` defaults to "k_w varies in the data"."""
    index, v, R, kw, kfs = (np.asarray(x, dtype=float) for x in (index, v, R, kw, kfs))
    if with_kw is None:
        with_kw = bool(np.ptp(kw) > 0)
    X = design_matrix(v, R, kw, kfs, with_kw)
    y = np.log(index)
    beta, *_ = np.linalg.lstsq(X, y, rcond=None)
    pred = X @ beta
    n, p = X.shape  # p includes the intercept
    ss_res = float(np.sum((y - pred) ** 2))
    ss_tot = float(np.sum((y - y.mean()) ** 2))
    r2 = 1.0 - ss_res / ss_tot if ss_tot > 0 else math.nan
    adj = 1.0 - (1.0 - r2) * (n - 1) / (n - p) if n > p else math.nan
    names = ["A", "B", "C", "D", "E"] if with_kw else ["A", "B", "C", "E"]
    coef = dict(zip(names, beta))
    coef["A"] = -coef["A"]  # the paper writes the intercept as -A
    coef.setdefault("D", 0.0)
    return Fit(coef={k: float(coef[k]) for k in TERMS}, r2=r2, adj_r2=adj, n=n,
               terms=names, observed=y, predicted=pred)


def fit_frame(df, index: str) -> Fit:
    """Fit `index` (a column name) over the rows of a pandas DataFrame of the study."""
    return fit(df[index], df["speed_kmh"], df["R"], df["kw_1e5"], df["kfs_1e5"])


def crossing_speed(speeds: Sequence[float], values: Sequence[float], level: float) -> float:
    """Lowest speed at which the simulated index reaches `level`, interpolating ln(index)
    linearly in ln(v) between neighbouring design speeds. -inf: already above at the lowest
    speed ("< 5 km/h"); +inf: never reached ("> 25 km/h")."""
    order = np.argsort(speeds)
    s = np.asarray(speeds, dtype=float)[order]
    y = np.asarray(values, dtype=float)[order]
    if y[0] >= level:
        return -math.inf
    for i in range(1, len(s)):
        if y[i] >= level:
            a, b = math.log(y[i - 1]), math.log(y[i])
            t = (math.log(level) - a) / (b - a)
            return math.exp(math.log(s[i - 1]) + t * (math.log(s[i]) - math.log(s[i - 1])))
    return math.inf


def fmt_speed(v: float, lo: float = 5.0, hi: float = 25.0) -> str:
    """A Table 12 cell: '< 5' / '> 25' outside the design's speeds (with the model's
    extrapolated value in brackets when there is one)."""
    if math.isnan(v):
        return "n/a"
    if v == -math.inf:
        return f"< {lo:g}"
    if v == math.inf:
        return f"> {hi:g}"
    if v < lo:
        return f"< {lo:g} ({v:.1f})"
    if v > hi:
        return f"> {hi:g} ({v:.0f})"
    return f"{v:.1f}"


def extrapolated_crossing(speeds: Sequence[float], values: Sequence[float], level: float) -> float:
    """crossing_speed, continued beyond the design's speeds along the ln-ln line through the
    two end points (for the calibration's objective, which needs a finite number)."""
    v = crossing_speed(speeds, values, level)
    if math.isfinite(v):
        return v
    order = np.argsort(speeds)
    s = np.log(np.asarray(speeds, dtype=float)[order])
    y = np.log(np.asarray(values, dtype=float)[order])
    (s0, s1), (y0, y1) = ((s[0], s[1]), (y[0], y[1])) if v < 0 else ((s[-2], s[-1]), (y[-2], y[-1]))
    slope = (y1 - y0) / (s1 - s0)
    if slope <= 0:  # the index does not grow there: no crossing to continue to
        return v
    return float(math.exp(s0 + (math.log(level) - y0) / slope))
