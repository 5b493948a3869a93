"""Undamped natural frequencies of the linear 3-DOF model of SPEC §1 (body heave, body pitch,
front wheel), to explain trends of the study: which modes sit in the ISO 2631-1 Wk band."""

from __future__ import annotations

import math
from typing import List

import numpy as np

DEFAULTS = {"frame.mass": 10.741, "rider.mass": 71.0, "tire.mass": 1.0,
            "geometry.wheelbase": 1.083, "body.x_cg": 0.0198, "body.I_pitch": 17.2,
            "fork.alpha0": math.radians(15.0), "tire.k": 1.3e5, "suspension.k": 2.4e5}


def frequencies(**over) -> List[float]:
    """Natural frequencies [Hz], ascending, for the SPEC §1 equations with `over` replacing
    the default parameters (FMI names with '.' written as '_': tire_k=1e6)."""
    p = dict(DEFAULTS)
    p.update({k.replace("_", ".", 1): v for k, v in over.items()})
    M = p["frame.mass"] + p["rider.mass"]
    m = p["tire.mass"]
    Lb = p["geometry.wheelbase"] / 2 + p["body.x_cg"]
    Lf = p["geometry.wheelbase"] / 2 - p["body.x_cg"]
    kw = p["tire.k"]
    ks = math.cos(p["fork.alpha0"]) * p["suspension.k"]
    I = p["body.I_pitch"]
    mass = np.array([[M + m, -m * Lb, 0.0], [-m * Lb, I + m * Lb ** 2, 0.0], [0.0, 0.0, m]])
    stiff = np.array([[ks + kw, ks * Lf - kw * Lb, -ks],
                      [ks * Lf - kw * Lb, ks * Lf ** 2 + kw * Lb ** 2, -ks * Lf],
                      [-ks, -ks * Lf, ks + kw]])
    w2 = np.linalg.eigvals(np.linalg.solve(mass, stiff)).real
    return sorted(float(math.sqrt(max(x, 0.0)) / (2 * math.pi)) for x in w2)


def wheelbase_nulls(speed_kmh: float, wheelbase: float = 1.083, f_max: float = 20.0) -> List[float]:
    """Frequencies [Hz] at which the rear wheel's road is in antiphase with the front's (heave
    input cancels): f = (2n+1) v / (2 * wheelbase)."""
    v = speed_kmh / 3.6
    out, n = [], 0
    while (f := (2 * n + 1) * v / (2 * wheelbase)) <= f_max:
        out.append(f)
        n += 1
    return out
