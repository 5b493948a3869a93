"""Ensembles of rides over road seeds: each verdict number as mean ± 95 % confidence interval.

With tyre lift-off on rough roads the scooter is chaotic (docs/chaos.md): one ride's comfort
index is a sample, so `tools/ride --ensemble N` rides N road seeds and reports the mean with
its Student-t interval, and says when the comfort category or the health zone is not settled
at that confidence (the interval straddles a band edge).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
from scipy import stats

from .fmu import Model
from .iso2631 import COMFORT, COMFORT_BANDS, HEALTH

# Lower edges of the Annex C bands 1..5: the category is the highest band reached.
COMFORT_EDGES = [lower for _, lower, _ in COMFORT_BANDS[1:]]
NUMBERS = ["feet.awz_rms", "feet.awx_rms", "comfort.index", "health.index", "feet.vdv_z",
           "feet.mtvv_z", "feet.crest_z"]
UNITS = {"feet.vdv_z": "m/s1.75", "feet.crest_z": ""}


@dataclass(frozen=True)
class Estimate:
    """Mean of a sample with the half-width of its two-sided confidence interval."""

    mean: float
    half_width: float

    @property
    def low(self) -> float:
        return self.mean - self.half_width

    @property
    def high(self) -> float:
        return self.mean + self.half_width


def estimate(values: Sequence[float], confidence: float = 0.95) -> Estimate:
    """Mean and Student-t half-width `t(1 - a/2, n - 1) * s / sqrt(n)`; infinite for n = 1."""
    x = np.asarray(values, dtype=float)
    if x.size == 0:
        raise ValueError("an ensemble needs at least one ride")
    if x.size == 1:
        return Estimate(float(x[0]), math.inf)
    t = float(stats.t.ppf(0.5 + confidence / 2, x.size - 1))
    return Estimate(float(x.mean()), t * float(x.std(ddof=1)) / math.sqrt(x.size))


def comfort_category(a_v: float) -> int:
    """ISO 2631-1 Annex C category 0..5 of a comfort index (the highest band reached)."""
    return sum(a_v >= edge for edge in COMFORT_EDGES)


def health_zone(index: float, lower: float, upper: float) -> int:
    """Annex B zone: 0 below the caution zone, 1 inside it, 2 above."""
    return 0 if index < lower else (1 if index <= upper else 2)


def ride_seeds(model: Model, seeds: Sequence[int], stop_time: float,
               start_values: Mapping[str, object]) -> dict[str, list[float]]:
    """The end-of-ride outputs of one ride per road seed, each ride in one `doStep` (the FMU
    evaluates ISO 2631-1 on its own grid, so the result does not depend on the step)."""
    names = [*NUMBERS, "health.lower", "health.upper"]
    out: dict[str, list[float]] = {name: [] for name in names}
    for seed in seeds:
        with model.instantiate() as inst:
            inst.initialize(stop_time=stop_time, start_values={**start_values, "road.seed": seed})
            inst.do_step(0.0, stop_time)
            for name, value in zip(names, inst.get(names)):
                out[name].append(value)
            inst.terminate()
    return out


def report(results: Mapping[str, Sequence[float]], speed_kmh: float, distance: float) -> str:
    """The verdict of an ensemble, every number as mean ± half-width of its 95 % interval."""
    n = len(results["comfort.index"])
    lines = [f"e-scooter rides (ISO 2631-1 at the feet): ensemble of {n} road seeds, "
             "mean ± 95 % confidence interval",
             f"  distance           {distance:10.1f} m each",
             f"  speed              {speed_kmh:10.1f} km/h"]
    est = {name: estimate(results[name]) for name in NUMBERS}
    for name in NUMBERS:
        unit = UNITS.get(name, "m/s2")
        e = est[name]
        lines.append(f"  {name:<18} {e.mean:10.3f} ± {e.half_width:.3f} {unit}".rstrip())
    comfort = est["comfort.index"]
    low, high = comfort_category(comfort.low), comfort_category(comfort.high)
    if low == high:
        lines.append(f"  comfort category   {low}: {COMFORT[low]} (settled at 95 %)")
    else:
        lines.append(f"  comfort category   not settled at 95 %: {low} ({COMFORT[low]}) to "
                     f"{high} ({COMFORT[high]}); ride more seeds")
    lines.append("    ISO 2631-1 Annex C: each ride's own r.m.s., whatever its length")
    health = est["health.index"]
    lower, upper = results["health.lower"][0], results["health.upper"][0]
    zlow, zhigh = health_zone(health.low, lower, upper), health_zone(health.high, lower, upper)
    if zlow == zhigh:
        lines.append(f"  health zone        {zlow}: {HEALTH[zlow]} (settled at 95 %)")
    else:
        lines.append(f"  health zone        not settled at 95 %: {zlow} ({HEALTH[zlow]}) to "
                     f"{zhigh} ({HEALTH[zhigh]}); ride more seeds")
    lines.append(f"    ISO 2631-1 Annex B caution zone for {distance / (speed_kmh / 3.6):.1f} s of "
                 "exposure (each ride's own length; the zone is guidance for 4-8 h)")
    return "\n".join(lines)
