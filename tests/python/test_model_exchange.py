"""Model Exchange under fmpy's own solvers (CVode and forward Euler), against the same rides in
Co-Simulation: the ISO verdicts, the motion, the contact changes and the external road."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu

VERDICTS = ["comfort.index", "feet.awz_rms", "health.index"]
AB, CD = 2e-6, 32e-6
SPEED = 20 / 3.6
WHEELBASE = 1.083


def cs_ride(fmu: Path, stop: float, step: float, start: dict, output: list, **kw) -> np.ndarray:
    return simulate_fmu(fmu, fmi_type="CoSimulation", stop_time=stop, output_interval=step,
                        start_values=start, output=output, **kw)


# fmpy restarts CVODE at every time event: a sample clock of the internal step (2 ms) costs
# it a quarter of the default 0.5 ms clock's restarts (docs/fmi.md).
CLOCK = {"solver.sample_period": 2e-3}


def me_ride(fmu: Path, stop: float, step: float, start: dict, output: list,
            solver: str = "CVode", **kw) -> np.ndarray:
    clock = CLOCK if solver == "CVode" else {}
    return simulate_fmu(fmu, fmi_type="ModelExchange", solver=solver, stop_time=stop,
                        output_interval=step, step_size=step, relative_tolerance=1e-8,
                        start_values={**clock, **start}, output=output, record_events=False,
                        **kw)


def test_both_interfaces_are_declared(fmu):
    md = read_model_description(fmu)
    assert md.coSimulation is not None and md.modelExchange is not None
    assert md.modelExchange.modelIdentifier == md.coSimulation.modelIdentifier == "escooter"
    assert md.modelExchange.providesDirectionalDerivative
    assert md.numberOfContinuousStates == 43
    assert md.numberOfEventIndicators == 2
    states = [d.variable.derivative.name for d in md.derivatives]
    assert states[:6] == ["body.z", "body.pitch", "wheel_front.z", "body.vz",
                          "body.pitch_rate", "wheel_front.vz"]
    assert states[36] == "distance"
    assert states[37:] == [f"filter.wd_accel[{i}]" for i in range(1, 7)]


@pytest.mark.parametrize("phi0,liftoff", [(AB, False), (CD, False), (AB, True)],
                         ids=["AB", "CD", "AB-liftoff"])
def test_cvode_agrees_with_co_simulation_over_a_minute(fmu, phi0, liftoff):
    start = {"road.phi0": phi0, "tire.liftoff": liftoff}
    cs = cs_ride(fmu, 60.0, 0.01, start, VERDICTS)
    me = me_ride(fmu, 60.0, 0.01, start, VERDICTS)
    assert me["time"][-1] == pytest.approx(60.0)
    for name in VERDICTS:
        a, b = me[name][-1], cs[name][-1]
        assert abs(a - b) <= 5e-4 * abs(b), f"{name}: ME {a} vs CS {b}"
    assert cs["comfort.index"][-1] > 0.5  # a real ride, not a flat road


def contact_changes(r: np.ndarray, name: str) -> np.ndarray:
    return r["time"][1:][np.diff(r[name].astype(int)) != 0]


def test_cd_with_liftoff_first_second(fmu):
    """Lift-off on a rough road: the same acceleration to 1e-3 relative r.m.s., and the same
    contact changes, sampled every millisecond, as Co-Simulation reports."""
    out = ["feet.a_z", "tire.front_contact", "tire.rear_contact"]
    start = {"road.phi0": CD, "tire.liftoff": True}
    cs = cs_ride(fmu, 1.0, 1e-3, start, out)
    me = me_ride(fmu, 1.0, 1e-3, start, out)
    a, b = me["feet.a_z"], cs["feet.a_z"]
    assert len(a) == len(b) == 1001
    rel = np.sqrt(np.mean((a - b) ** 2) / np.mean(b ** 2))
    assert rel < 1e-3, f"feet.a_z relative r.m.s. difference {rel:.2e}"
    for name in ["tire.front_contact", "tire.rear_contact"]:
        changes = contact_changes(cs, name)
        assert len(changes) >= 4, f"{name}: the rough road should lift the tyre"
        np.testing.assert_array_equal(contact_changes(me, name), changes, err_msg=name)


def test_euler_converges_to_co_simulation(fmu):
    """Forward Euler (one step per output interval) is first order: halving the step halves
    the error of the comfort index against Co-Simulation."""
    start = {"road.phi0": AB}
    ref = cs_ride(fmu, 2.0, 0.01, start, VERDICTS)["comfort.index"][-1]
    errors = []
    for h in [1e-4, 5e-5]:
        r = me_ride(fmu, 2.0, h, start, ["comfort.index"], solver="Euler")
        assert r["time"][-1] == pytest.approx(2.0)
        errors.append(abs(r["comfort.index"][-1] - ref) / ref)
    assert errors[1] < 0.02, errors
    assert 1.6 < errors[0] / errors[1] < 2.4, errors


def test_mtvv_sampled_at_completed_steps(fmu):
    """MTVV in Model Exchange is advanced at the master's completed steps (here every
    millisecond): close to Co-Simulation's, never above the peak 1 s window it can see."""
    out = ["feet.mtvv_z", "feet.vdv_z", "feet.crest_z"]
    start = {"road.phi0": AB}
    cs = cs_ride(fmu, 5.0, 1e-3, start, out)
    me = me_ride(fmu, 5.0, 1e-3, start, out)
    for name, tol in [("feet.mtvv_z", 1e-3), ("feet.vdv_z", 5e-4), ("feet.crest_z", 2e-2)]:
        a, b = me[name][-1], cs[name][-1]
        assert abs(a - b) <= tol * abs(b), f"{name}: ME {a} vs CS {b}"


def test_external_road_reaches_the_rear_wheel_one_wheelbase_later(fmu):
    """A 1 cm kerb in road_height at t = 0.5 s on a flat built-in road: the front meets it at
    once, the rear one wheelbase later, in Model Exchange as in Co-Simulation."""
    signal = np.array([(0.0, 0.0), (0.5, 0.0), (0.5, 0.01), (2.0, 0.01)],
                      dtype=[("time", np.float64), ("road_height", np.float64)])
    out = ["road.front", "road.rear"]
    start = {"road.phi0": 0.0}
    cs = cs_ride(fmu, 1.0, 1e-3, start, out, input=signal)
    me = me_ride(fmu, 1.0, 1e-3, start, out, input=signal)
    expected = 0.5 + WHEELBASE / SPEED
    for r, label in [(me, "ME"), (cs, "CS")]:
        front = r["time"][np.argmax(r["road.front"] > 0.005)]
        rear = r["time"][np.argmax(r["road.rear"] > 0.005)]
        assert front == pytest.approx(0.5, abs=1.5e-3), label
        assert rear == pytest.approx(expected, abs=1.5e-3), f"{label}: rear at {rear}"
        assert r["road.rear"][-1] == pytest.approx(0.01), label
