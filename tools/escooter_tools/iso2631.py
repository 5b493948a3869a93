"""ISO 2631-1 frequency weightings and comfort bands (docs/model.md#iso-weighting,
docs/model.md#comfort), for plots and the pure-Python reference ride."""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray
from scipy.signal import freqs

Stage = tuple[list[float], list[float]]

# Annex C: lower and upper bound of each category [m/s2]; the bands overlap.
COMFORT_BANDS: list[tuple[str, float, float]] = [
    ("not uncomfortable", 0.0, 0.315),
    ("a little uncomfortable", 0.315, 0.63),
    ("fairly uncomfortable", 0.5, 1.0),
    ("uncomfortable", 0.8, 1.6),
    ("very uncomfortable", 1.25, 2.5),
    ("extremely uncomfortable", 2.0, math.inf),
]
COMFORT = [name for name, _, _ in COMFORT_BANDS]
HEALTH = ["below the caution zone", "inside the caution zone", "above the caution zone"]


def weighting_stages(kind: str) -> list[Stage]:
    """Continuous-time stages (b, a) in s of Wk or Wd: H_h, H_l, H_t (and H_s for Wk)."""

    def w(f: float) -> float:
        return 2 * math.pi * f

    q1 = q2 = 1 / math.sqrt(2)
    step: tuple[float, float, float, float] | None
    if kind == "Wk":
        f3, f4, q4, step = 12.5, 12.5, 0.63, (2.37, 0.91, 3.35, 0.91)
    elif kind == "Wd":
        f3, f4, q4, step = 2.0, 2.0, 0.63, None
    else:
        raise ValueError(kind)
    w1, w2, w3, w4 = w(0.4), w(100.0), w(f3), w(f4)
    stages: list[Stage] = [
        ([1.0, 0.0, 0.0], [1.0, w1 / q1, w1**2]),  # high-pass H_h
        ([w2**2], [1.0, w2 / q2, w2**2]),  # low-pass H_l
        ([1 / w3, 1.0], [1 / w4**2, 1 / (q4 * w4), 1.0]),  # transition H_t (K = 1)
    ]
    if step is not None:  # upward step H_s
        f5, q5, f6, q6 = step
        w5, w6 = w(f5), w(f6)
        stages.append(([1.0, w5 / q5, w5**2], [1.0, w6 / q6, w6**2]))
    return stages


def magnitude(f: NDArray[np.float64], kind: str = "Wk") -> NDArray[np.float64]:
    """|W(j 2 pi f)| of the weighting `kind` at the frequencies f [Hz]."""
    out = np.ones_like(np.asarray(f, dtype=float))
    for b, a in weighting_stages(kind):
        _, h = freqs(b, a, worN=2 * np.pi * np.asarray(f, dtype=float))
        out = out * np.abs(h)
    return out
