"""The CVODE master (cvode_master.py, set up as fmusim's --solver cvode) on both archives: rough
roads with tyre lift-off at rtol 1e-4 ... 1e-10. Every ride must finish; at rtol <= 1e-8 the ISO
results must agree with Co-Simulation (fmpy) within 1e-4 inside the chaos horizon, and beyond
it the mean over road seeds must agree within its confidence interval. fmpy's own CVode rides
too. A model written here checks time events, re-initialisation and input events against
results known in closed form."""

from __future__ import annotations

from functools import cache
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from fmpy import simulate_fmu

from cvode_master import CvodeMaster, InputTable, Ride, simulate, speed_table
from escooter_tools.ensemble import estimate

ROADS = {"AB": 2e-6, "BC": 8e-6, "CD": 3.2e-5, "DE": 1.28e-4}
# Inside the chaos horizon: at most half the 1 % horizon of docs/chaos.md (20 km/h, tire.k
# 1.3e5: AB none, BC 28.8 s, CD 7.4 s, DE 4.4 s).
RIDE_S = {"AB": 3.0, "BC": 3.0, "CD": 3.0, "DE": 1.0}
RTOLS = [1e-4, 1e-6, 1e-8, 1e-10]
ISO = ["feet.awz_rms", "feet.awx_rms", "feet.vdv_z", "comfort.index", "health.index",
       "seat.awz_rms"]
TIGHT = 1e-8
AGREE = 1e-4

# What CI rides: every road and tolerance on the FMI 2.0 archive, a cross-section on FMI 3.0.
CASES = [("fmi2", road, rtol) for road in ROADS for rtol in RTOLS] + [
    ("fmi3", "AB", 1e-8), ("fmi3", "CD", 1e-8), ("fmi3", "CD", 1e-10), ("fmi3", "DE", 1e-8)]


@pytest.fixture(scope="module")
def archives(fmu: Path, fmu3: Path) -> dict[str, Path]:
    return {"fmi2": fmu, "fmi3": fmu3}


@cache
def cs_ride(fmu: Path, phi0: float, stop: float, step: float = 1e-3) -> dict[str, float]:
    res = simulate_fmu(str(fmu), fmi_type="CoSimulation", stop_time=stop, output_interval=step,
                       start_values={"road.phi0": phi0}, output=ISO)
    return {n: float(res[n][-1]) for n in ISO}


@cache
def me_ride(fmu: Path, phi0: float, stop: float, rtol: float) -> Ride:
    return simulate(fmu, stop, rtol, start_values={"road.phi0": phi0}, outputs=ISO)


def worst(values: dict[str, float], ref: dict[str, float]) -> tuple[float, str]:
    devs = {n: abs(values[n] - ref[n]) / abs(ref[n]) for n in ISO}
    name = max(devs, key=lambda n: devs[n])
    return devs[name], name


def assert_finished(ride: Ride, stop: float) -> None:
    assert ride.finished, f"stopped at t = {ride.time}: {ride.message}"
    assert ride.time == pytest.approx(stop, abs=1e-9)


@pytest.mark.parametrize("archive,road,rtol", CASES,
                         ids=[f"{a}-{r}-{t:.0e}" for a, r, t in CASES])
def test_ride_finishes(archives, archive, road, rtol):
    stop = RIDE_S[road]
    ride = me_ride(archives[archive], ROADS[road], stop, rtol)
    assert_finished(ride, stop)
    assert ride.stats["state_events"] > 0, "lift-off on a rough road: contact changes expected"


TIGHT_CASES = [c for c in CASES if c[2] <= TIGHT]


@pytest.mark.parametrize("archive,road,rtol", TIGHT_CASES,
                         ids=[f"{a}-{r}-{t:.0e}" for a, r, t in TIGHT_CASES])
def test_iso_results_agree_with_co_simulation_inside_the_horizon(archives, archive, road, rtol):
    stop = RIDE_S[road]
    ride = me_ride(archives[archive], ROADS[road], stop, rtol)
    assert_finished(ride, stop)
    dev, name = worst(ride.values, cs_ride(archives[archive], ROADS[road], stop))
    assert dev <= AGREE, f"{name}: ME {ride.values[name]} vs CS, {dev:.2e} relative"


def test_beyond_the_horizon_the_ensemble_means_agree(fmu):
    """DE for 6 s (past its 4.4 s horizon) on eight road seeds: single rides part, but the
    mean over seeds of ME minus CS is zero within its 99 % confidence interval."""
    stop, seeds = 6.0, range(1, 9)
    pairs = []
    for seed in seeds:
        start = {"road.phi0": ROADS["DE"], "road.seed": seed}
        ride = simulate(fmu, stop, TIGHT, start_values=start, outputs=ISO)
        assert_finished(ride, stop)
        res = simulate_fmu(str(fmu), fmi_type="CoSimulation", stop_time=stop,
                           output_interval=1e-3, start_values=start, output=ISO)
        pairs.append((ride.values, {n: float(res[n][-1]) for n in ISO}))
    parted = np.median([worst(me, cs)[0] for me, cs in pairs])
    assert parted > 1e-3, f"the rides should part beyond the horizon (median {parted:.1e})"
    for name in ["comfort.index", "feet.awz_rms", "feet.vdv_z"]:
        diff = estimate([(me[name] - cs[name]) / cs[name] for me, cs in pairs], 0.99)
        assert diff.low <= 0.0 <= diff.high, f"{name}: ME - CS = {diff}"


def test_fmpy_cvode_agrees_with_co_simulation(archives):
    for archive in ("fmi2", "fmi3"):
        fmu = archives[archive]
        res = simulate_fmu(str(fmu), fmi_type="ModelExchange", solver="CVode",
                           relative_tolerance=TIGHT, stop_time=3.0, output_interval=1e-3,
                           start_values={"road.phi0": ROADS["CD"]}, output=ISO,
                           record_events=False)
        assert res["time"][-1] == pytest.approx(3.0)
        dev, name = worst({n: float(res[n][-1]) for n in ISO}, cs_ride(fmu, ROADS["CD"], 3.0))
        assert dev <= AGREE, f"{archive} {name}: {dev:.2e}"


# --------------------------------------------------------------------------- inputs

V0, V1 = 20 / 3.6, 25 / 3.6
PROFILE = [(0.0, V0), (1.5, V1), (4.0, 0.0), (5.0, 0.0)]


def integral(points: list[tuple[float, float]]) -> float:
    return sum((t1 - t0) * (v0 + v1) / 2 for (t0, v0), (t1, v1) in zip(points, points[1:]))


def test_speed_table_ride_goes_the_table_s_distance(fmu):
    """Accelerate, brake to a stop and stand on AB (linear tyres: the master's inputs, not the
    contact, are under test): the distance (a state) is the table's integral, and the ISO
    results agree with fmpy's CVode on the same table."""
    table = speed_table(PROFILE)
    out = ISO + ["distance"]
    start = {"road.phi0": ROADS["AB"], "tire.liftoff": False}
    ride = simulate(fmu, 5.0, 1e-10, start_values=start, inputs=table, outputs=out)
    assert_finished(ride, 5.0)
    assert ride.values["distance"] == pytest.approx(integral(PROFILE), rel=1e-9)
    res = simulate_fmu(str(fmu), fmi_type="ModelExchange", relative_tolerance=TIGHT,
                       stop_time=5.0, output_interval=1e-3, start_values=start,
                       input=table.signals(), output=out, record_events=False)
    dev, name = worst(ride.values, {n: float(res[n][-1]) for n in ISO})
    assert dev <= 1e-3, f"{name}: {dev:.2e} from fmpy's CVode"


def test_speed_jump_is_an_input_event(fmu):
    """20 km/h, then 15 km/h from t = 1 s (a repeated time in the table): one input event;
    the distance is the piecewise-constant speed's. The jump in the distance's derivative is
    not a change of the states, so CVODE keeps its history across it (as in fmusim): at
    rtol 1e-8 it copes (at 1e-10 it fails the error test at the jump, as fmusim does)."""
    table = speed_table([(0.0, V0), (1.0, V0), (1.0, 15 / 3.6), (2.0, 15 / 3.6)])
    start = {"road.phi0": ROADS["AB"], "tire.liftoff": False}
    ride = simulate(fmu, 2.0, TIGHT, start_values=start, inputs=table, outputs=["distance"])
    assert_finished(ride, 2.0)
    assert ride.stats["input_events"] == 1
    assert ride.values["distance"] == pytest.approx(V0 + 15 / 3.6, rel=1e-8)


def test_input_table_reads_as_fmusim():
    table = InputTable(("u",), (0.0, 1.0, 1.0, 3.0), ((0.0,), (2.0,), (5.0,), (9.0,)))
    assert table.at(0.5) == [1.0]
    assert table.at(1.0) == [2.0]  # before the jump
    assert table.at(1.0, after_event=True) == [5.0]
    assert table.at(2.0) == [7.0]
    assert table.at(4.0) == [9.0]  # held after the last row
    assert table.next_event(0.0) == 1.0
    assert table.next_event(1.5) == float("inf")
    with pytest.raises(ValueError):
        InputTable(("u",), (1.0, 0.0), ((0.0,), (1.0,)))


# --------------------------------------------------------------------------- error path

def test_an_fmu_error_ends_the_ride_with_its_message(fmu):
    ride = simulate(fmu, 1.0, 1e-6, start_values={"speed": -1.0}, outputs=["distance"])
    assert not ride.finished
    assert "fmi2SetReal" in ride.message, ride.message


# --------------------------------------------------------------------------- a model of our own

class Staircase:
    """x' = u + w, u counting the time events (every `period`), w an input; every `every`-th
    event sets x to 0 and says so (valuesOfContinuousStatesChanged)."""

    nx, nz, needs_completed_step = 1, 0, True

    def __init__(self, period: float, every: int) -> None:
        self.period, self.every = period, every
        self.log: list[str] = []
        self.t, self.x, self.u, self.w = 0.0, 0.0, 0, 0.0
        self.mode = "instantiated"

    def set(self, values: Any) -> None:
        self.w = float(values.get("w", self.w))

    def get(self, names: Any) -> dict[str, float]:
        return {n: {"x": self.x, "u": float(self.u)}[n] for n in names}

    def initialize(self, start_time: float, stop_time: float,
                   tolerance: float | None) -> None:
        self.mode = "init"

    def exit_initialization(self) -> None:
        self.mode = "event"

    def update_discrete_states(self) -> tuple[bool, bool, bool, bool, bool, float]:
        assert self.mode == "event"
        changed = False
        k = round(self.t / self.period)
        if self.t > 0 and abs(self.t - k * self.period) < 1e-12 and k > self.u:
            self.u = k
            if k % self.every == 0:
                self.x, changed = 0.0, True
        return False, False, False, changed, True, (self.u + 1) * self.period

    def enter_continuous_time_mode(self) -> None:
        self.mode = "continuous"

    def enter_event_mode(self) -> None:
        self.mode = "event"

    def completed_integrator_step(self) -> tuple[bool, bool]:
        return False, False

    def set_time(self, t: float) -> None:
        self.t = t

    def set_states(self, x: np.ndarray) -> None:
        self.x = float(x[0])

    def get_states(self, x: np.ndarray) -> None:
        x[0] = self.x

    def get_nominals(self, x: np.ndarray) -> None:
        x[0] = 1.0

    def get_derivatives(self, dx: np.ndarray) -> None:
        dx[0] = self.u + self.w

    def get_event_indicators(self, z: np.ndarray) -> None:
        raise AssertionError("no event indicators")

    def terminate(self) -> None:
        self.mode = "terminated"

    def free(self) -> None:
        pass


def staircase_x(t: float, period: float, every: int, w: float = 0.0) -> float:
    """x(t) of Staircase in closed form: since the last reset, u = k over [k, k+1) periods."""
    k = int(np.floor(t / period + 1e-9))
    last = (k // every) * every
    x = sum(j * period for j in range(last, k)) + k * (t - k * period)
    return x + w * (t - last * period)


def test_time_events_stop_the_solver_and_reset_it_when_the_states_change():
    period, every, stop = 0.5e-3, 7, 0.0123
    master = CvodeMaster(Path("staircase"), stop, 1e-10, outputs=["x", "u"], record=True)
    ride = master.run(Staircase(period, every))
    assert_finished(ride, stop)
    assert ride.stats["time_events"] == 24
    assert ride.stats["resets"] == 3
    assert ride.values["u"] == 24
    assert ride.values["x"] == pytest.approx(staircase_x(stop, period, every), rel=1e-9)
    assert ride.series is not None
    for t, x in zip(ride.series["time"], ride.series["x"]):
        assert x == pytest.approx(staircase_x(t, period, every), rel=1e-9, abs=1e-15), t


def test_without_stop_times_cvode_steps_across_the_time_events():
    """The check above can fail: letting CVODE step past the events (as fmusim does) puts
    the old staircase step into the new one."""
    period, every, stop = 0.5e-3, 1000, 0.0123
    ride = CvodeMaster(Path("staircase"), stop, 1e-10, outputs=["x"],
                       stop_at_events=False).run(Staircase(period, every))
    assert_finished(ride, stop)
    exact = staircase_x(stop, period, every)
    assert abs(ride.values["x"] - exact) > 1e-6 * exact


@pytest.mark.parametrize("rtol,reset", [(1e-6, False), (1e-10, True)])
def test_input_is_interpolated_in_every_right_hand_side(rtol, reset):
    """w from a table with a jump: x(T) is the table's integral. Kept across the jump (as
    fmusim keeps it), CVODE's history fails the error test at tight tolerances; so 1e-6, and
    1e-10 with a reset at every event (as fmpy does)."""
    period, every, stop = 1.0, 1000, 0.9
    table = InputTable(("w",), (0.0, 0.3, 0.3, 0.9), ((0.0,), (3.0,), (-1.0,), (2.0,)))
    ride = CvodeMaster(Path("staircase"), stop, rtol, inputs=table, outputs=["x"],
                       reset_every_event=reset).run(Staircase(period, every))
    assert_finished(ride, stop)
    assert ride.stats["input_events"] == 1
    assert ride.values["x"] == pytest.approx(0.3 * 3.0 / 2 + 0.6 * 1.0 / 2, rel=10 * rtol)


def test_a_jump_kept_in_cvode_s_history_fails_at_tight_tolerances():
    """The limit the test above works around, shown: why an FMU whose derivatives jump at
    an event must report changed states to a master that resets only then."""
    table = InputTable(("w",), (0.0, 0.3, 0.3, 0.9), ((0.0,), (3.0,), (-1.0,), (2.0,)))
    ride = CvodeMaster(Path("staircase"), 0.9, 1e-10, inputs=table,
                       outputs=["x"]).run(Staircase(1.0, 1000))
    assert not ride.finished
    assert ride.time == pytest.approx(0.3)
    assert "error test failed repeatedly" in ride.message
