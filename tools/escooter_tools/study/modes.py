"""Undamped natural frequencies of the linear 3-DOF model of docs/model.md#mechanics (body
heave, body pitch, front wheel), to explain trends of the study: which modes sit in the
ISO 2631-1 Wk band."""

from __future__ import annotations

import math
from collections.abc import Mapping

import numpy as np

from ..fmu import Value


def frequencies(defaults: Mapping[str, Value], **over: float) -> list[float]:
    """Natural frequencies [Hz], ascending, for the docs/model.md#mechanics equations at the
    FMU's default parameters `defaults` (FMI name -> value), with `over` replacing some of
    them (FMI names with '.' written as '_': tire_k=1e6)."""
    p = {k: float(v) for k, v in defaults.items()}
    p.update({k.replace("_", ".", 1): v for k, v in over.items()})
    M = p["frame.mass"] + p["rider.mass"]
    m = p["tire.mass"]
    Lb = p["geometry.wheelbase"] / 2 + p["body.x_cg"]
    Lf = p["geometry.wheelbase"] / 2 - p["body.x_cg"]
    kw = p["tire.k"]
    ks = math.cos(p["fork.alpha0"]) * p["suspension.k"]
    i_pitch = p["body.I_pitch"]
    mass = np.array([[M + m, -m * Lb, 0.0], [-m * Lb, i_pitch + m * Lb ** 2, 0.0], [0.0, 0.0, m]])
    stiff = np.array([[ks + kw, ks * Lf - kw * Lb, -ks],
                      [ks * Lf - kw * Lb, ks * Lf ** 2 + kw * Lb ** 2, -ks * Lf],
                      [-ks, -ks * Lf, ks + kw]])
    w2 = np.linalg.eigvals(np.linalg.solve(mass, stiff)).real
    return sorted(float(math.sqrt(max(x, 0.0)) / (2 * math.pi)) for x in w2)


def wheelbase_nulls(speed_kmh: float, wheelbase: float,
                    f_max: float = 20.0) -> list[float]:
    """Frequencies [Hz] at which the rear wheel's road is in antiphase with the front's (heave
    input cancels): f = (2n+1) v / (2 * wheelbase)."""
    v = speed_kmh / 3.6
    out, n = [], 0
    while (f := (2 * n + 1) * v / (2 * wheelbase)) <= f_max:
        out.append(f)
        n += 1
    return out
