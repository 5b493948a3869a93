"""The paper's regression models (eqs. 20-26) and the speeds at a given comfort index.

    ln(index) = -A + B*ln(v) + C*ln(R) + D/k_w + E/k_fs

v in km/h, R = road.phi0 / 1e-6 m3 (the paper's Table 6 values 2 ... 512), k_w and k_fs in
1e5 N/m (the paper's Table 10 units). Fitted by ordinary least squares (statsmodels OLS, with
95 % confidence intervals of every coefficient), separately for the flexible tyres and the
rigid tyre; for the rigid tyre k_w is constant, so the D/k_w term drops out (D is reported
as 0, without an interval).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import pandas as pd
import statsmodels.api as sm
from numpy.typing import ArrayLike, NDArray

TERMS = ["A", "B", "C", "D", "E"]
ALPHA = 0.05  # 95 % confidence intervals
# speeds searched for the interval of a Table 12 speed [km/h]
SPEED_GRID = np.exp(np.linspace(math.log(0.5), math.log(500.0), 4001))

Array = NDArray[np.float64]


@dataclass
class Fit:
    coef: dict[str, float]
    r2: float
    adj_r2: float
    n: int
    terms: Sequence[str]
    observed: Array = field(repr=False)
    predicted: Array = field(repr=False)
    # 95 % interval (low, high) of each fitted coefficient, in the paper's signs
    ci: dict[str, tuple[float, float]] = field(default_factory=dict)
    result: Any = field(default=None, repr=False)  # statsmodels' RegressionResults

    def row(self, v: ArrayLike, R: float, kw: float, kfs: float) -> Array:
        """Design-matrix rows of this fit's terms at speeds v and one road/tyre/suspension."""
        v = np.atleast_1d(np.asarray(v, dtype=float))
        n = len(v)
        return design_matrix(v, np.full(n, R), np.full(n, kw), np.full(n, kfs),
                             with_kw="D" in self.terms)

    def speed_at(self, index: float, R: float, kw: float, kfs: float) -> float:
        """Speed [km/h] at which the model reaches `index` (eq. 20 solved for v)."""
        c = self.coef
        rest = -c["A"] + c["C"] * math.log(R) + c["D"] / kw + c["E"] / kfs
        return math.exp((math.log(index) - rest) / c["B"]) if c["B"] != 0 else math.nan

    def speed_interval(self, index: float, R: float, kw: float,
                       kfs: float) -> tuple[float, float]:
        """95 % interval of speed_at from the fit's prediction: the speeds at which the upper
        and the lower confidence bound of the mean ln(index) reach ln(index) (nan where the
        bound does not cross inside 0.5..500 km/h)."""
        if self.result is None:
            return (math.nan, math.nan)
        bounds = self.result.get_prediction(self.row(SPEED_GRID, R, kw, kfs)).conf_int(
            alpha=ALPHA)
        target = math.log(index)
        return (_crossing(bounds[:, 1], target), _crossing(bounds[:, 0], target))


def _crossing(y: Array, target: float) -> float:
    """The speed of SPEED_GRID where y (increasing in v) first reaches target, ln-interpolated."""
    above = np.flatnonzero(y >= target)
    if len(above) == 0 or above[0] == 0:
        return math.nan
    i = int(above[0])
    lv = np.log(SPEED_GRID)
    t = (target - y[i - 1]) / (y[i] - y[i - 1])
    return float(math.exp(lv[i - 1] + t * (lv[i] - lv[i - 1])))


def design_matrix(v: ArrayLike, R: ArrayLike, kw: ArrayLike, kfs: ArrayLike,
                  with_kw: bool = True) -> Array:
    v = np.asarray(v, dtype=float)
    cols = [np.ones_like(v), np.log(v), np.log(np.asarray(R, dtype=float))]
    if with_kw:
        cols.append(1.0 / np.asarray(kw, dtype=float))
    cols.append(1.0 / np.asarray(kfs, dtype=float))
    return np.column_stack(cols)


def fit(index: ArrayLike, v: ArrayLike, R: ArrayLike, kw: ArrayLike, kfs: ArrayLike,
        with_kw: bool | None = None) -> Fit:
    """OLS fit of ln(index); `with_kw` defaults to "k_w varies in the data"."""
    index, v, R, kw, kfs = (np.asarray(x, dtype=float) for x in (index, v, R, kw, kfs))
    if with_kw is None:
        with_kw = bool(np.ptp(kw) > 0)
    X = design_matrix(v, R, kw, kfs, with_kw)
    y = np.log(index)
    res = sm.OLS(y, X).fit()
    names = ["A", "B", "C", "D", "E"] if with_kw else ["A", "B", "C", "E"]
    beta = dict(zip(names, (float(b) for b in res.params)))
    low_high = np.asarray(res.conf_int(alpha=ALPHA), dtype=float)
    ci = {k: (float(lo), float(hi)) for k, (lo, hi) in zip(names, low_high)}
    beta["A"] = -beta["A"]  # the paper writes the intercept as -A
    ci["A"] = (-ci["A"][1], -ci["A"][0])
    beta.setdefault("D", 0.0)
    n = int(res.nobs)
    tss = float(np.sum((y - y.mean()) ** 2))
    r2 = float(res.rsquared) if tss > 0 else math.nan
    adj = float(res.rsquared_adj) if tss > 0 and n > X.shape[1] else math.nan
    return Fit(coef={k: beta[k] for k in TERMS}, r2=r2, adj_r2=adj, n=n, terms=names,
               observed=y, predicted=np.asarray(res.fittedvalues, dtype=float), ci=ci,
               result=res)


def fit_frame(df: pd.DataFrame, index: str) -> Fit:
    """Fit `index` (a column name) over the rows of a pandas DataFrame of the study."""
    return fit(df[index], df["speed_kmh"], df["R"], df["kw_1e5"], df["kfs_1e5"])


def crossing_speed(speeds: ArrayLike, values: ArrayLike, level: float) -> float:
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


def extrapolated_crossing(speeds: ArrayLike, values: ArrayLike, level: float) -> float:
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
