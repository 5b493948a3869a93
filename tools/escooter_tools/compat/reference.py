"""The Co-Simulation reference of a ride, and how a row is judged against it.

The reference is the FMI 2.0 archive in Co-Simulation through fmpy's FMU2Slave at 1 ms steps;
a varying speed is given with its derivative at every step (fmi2SetRealInputDerivatives), so the
FMU rides the table's speed exactly. Inside the chaos horizon a row passes when its largest
relative deviation over the ISO results is within the row's tolerance. Beyond it, rides at seven
other communication steps form an ensemble (the step only changes which sample of the ride's
distribution one gets, docs/chaos.md), and a row passes when every ISO result lies in the 99 %
prediction interval of that ensemble (mean ± t s sqrt(1 + 1/n)).
"""

from __future__ import annotations

import contextlib
import io
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from functools import cache

import numpy as np
from scipy import stats

from ..fmu import Model
from .outcome import short
from .scenarios import ARCHIVES, ISO_RESULTS, Scenario, speed_at

STEP = 1e-3
ENSEMBLE_STEPS = (0.25e-3, 0.37e-3, 0.5e-3, 0.73e-3, 3e-3, 5e-3, 7.3e-3)
"""None a multiple of the FMU's 2 ms internal step (those give the 2 ms ride again)."""


class ReferenceFailure(Exception):
    pass


def cs_ride(scenario: Scenario, step: float = STEP,
            names: Sequence[str] = ISO_RESULTS) -> dict[str, float]:
    """The named values at the end of the ride, FMI 2.0 Co-Simulation at `step`; a failure
    raises ReferenceFailure with the FMU's last error message and the time."""
    printed = io.StringIO()
    try:
        with contextlib.redirect_stdout(printed):
            return _cs_ride(scenario, step, names)
    except Exception as exc:
        errors = [ln for ln in printed.getvalue().splitlines() if ln.startswith("[ERROR]")]
        at = f" (step from t = {exc.args[1]!r} s)" if len(exc.args) > 1 else ""
        raise ReferenceFailure(short((errors[-1] if errors else str(exc.args[0])) + at)) \
            from exc


def _cs_ride(scenario: Scenario, step: float, names: Sequence[str]) -> dict[str, float]:
    points = scenario.speed_points()
    n = int(round(scenario.stop_time / step))
    with Model(ARCHIVES["fmi2"]) as model:
        inst = model.instantiate()
        try:
            speed0 = {"speed": points[0][1]} if points else {}
            inst.initialize(stop_time=scenario.stop_time,
                            start_values={**scenario.start_values, **speed0})
            vr = model.vrs(["speed"])
            for k in range(n):
                t = k * step
                h = min(step, scenario.stop_time - t)
                try:
                    if points:
                        v, slope = speed_at(points, t)
                        inst.set({"speed": v})
                        inst.slave.setRealInputDerivatives(vr, [1], [slope])
                    inst.do_step(t, h)
                except Exception as exc:
                    raise RuntimeError(str(exc), t) from exc
            values = inst.get(list(names))
            inst.terminate()
        finally:
            inst.free()
    return dict(zip(names, values))


@dataclass(frozen=True)
class Interval:
    low: float
    high: float

    def __contains__(self, x: float) -> bool:
        return self.low <= x <= self.high


def prediction_interval(sample: Sequence[float], confidence: float = 0.99) -> Interval:
    x = np.asarray(sample, dtype=float)
    t = float(stats.t.ppf(0.5 + confidence / 2, x.size - 1))
    half = t * float(x.std(ddof=1)) * math.sqrt(1 + 1 / x.size)
    return Interval(float(x.mean()) - half, float(x.mean()) + half)


@cache
def reference(scenario: Scenario) -> dict[str, float]:
    """The 1 ms reference; the archive of `scenario` is not used (one reference for both)."""
    return cs_ride(Scenario("fmi2", scenario.road, scenario.stop_time, scenario.varying))


@dataclass(frozen=True)
class Ensemble:
    intervals: dict[str, Interval] | None
    """None with fewer than three rides."""
    failures: tuple[tuple[float, str], ...]
    """(step, message) of the reference rides that failed."""


@cache
def ensemble(scenario: Scenario) -> Ensemble:
    """Prediction intervals of the ISO results over the 1 ms ride and ENSEMBLE_STEPS."""
    base = Scenario("fmi2", scenario.road, scenario.stop_time, scenario.varying)
    rides, failures = [], []
    for step in (STEP, *ENSEMBLE_STEPS):
        try:
            rides.append(reference(base) if step == STEP else cs_ride(base, step))
        except ReferenceFailure as exc:
            failures.append((step, str(exc)))
    intervals = None
    if len(rides) >= 3:
        intervals = {n: prediction_interval([r[n] for r in rides]) for n in ISO_RESULTS}
    return Ensemble(intervals, tuple(failures))


def deviation(values: Mapping[str, float], ref: Mapping[str, float]) -> float:
    """The largest relative deviation over the ISO results both have (inf when one lacks)."""
    worst = 0.0
    for name in ISO_RESULTS:
        if name not in values or not math.isfinite(values[name]):
            return math.inf
        worst = max(worst, abs(values[name] - ref[name]) / abs(ref[name]))
    return worst


@dataclass(frozen=True)
class Judgement:
    passed: bool
    deviation: float
    criterion: str


VARYING_TOLERANCE = 1e-3
"""A varying speed held over 1 ms steps (the masters without input derivatives) rides the road
up to 3 mm late: 6.5e-4 on AB."""


def judge(scenario: Scenario, values: Mapping[str, float], tolerance: float) -> Judgement:
    """Inside the horizon: within `tolerance` (inf: finishing is all that is asked). Beyond
    it: in the ensemble's intervals, or with a varying speed within VARYING_TOLERANCE."""
    try:
        dev = deviation(values, reference(scenario))
    except ReferenceFailure as exc:
        return Judgement(False, math.inf, f"no reference: {exc}")
    if math.isinf(tolerance):
        return Judgement(True, dev, "finishes (deviation shown only)")
    if scenario.inside_horizon:
        return Judgement(dev <= tolerance, dev, f"≤ {tolerance:.0e}")
    intervals = ensemble(scenario).intervals
    if intervals is None:
        return Judgement(False, dev, "no ensemble: its reference rides failed")
    inside = math.isfinite(dev) and all(values[n] in intervals[n] for n in ISO_RESULTS)
    if scenario.varying:
        limit = max(tolerance, VARYING_TOLERANCE)
        return Judgement(inside or dev <= limit, dev,
                         f"≤ {limit:.0e} or in the 99 % step ensemble")
    return Judgement(inside, dev, "in the 99 % step ensemble")
