"""The Python examples a user copies (examples/python/), each run and its numbers checked:
the FMU2Slave and FMU3Slave loops against simulate_fmu on the same ride, a road input sampled
as docs/inputs.md#road-sampling recommends against the same road built in, and a ride whose
speed changes against the profile and the hand-computed load transfer."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path
from types import ModuleType

import numpy as np
import pytest
from fmpy import simulate_fmu

EXAMPLES = Path(__file__).resolve().parents[2] / "examples" / "python"


def example(name: str) -> ModuleType:
    spec = importlib.util.spec_from_file_location(name, EXAMPLES / f"{name}.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    spec.loader.exec_module(module)
    return module


def simulate_fmu_end(fmu: Path, loop: ModuleType) -> dict[str, float]:
    """The loop's ride through simulate_fmu: its speed as a start value, its step."""
    res = simulate_fmu(str(fmu), stop_time=loop.STOP, output_interval=loop.STEP,
                       start_values={"speed": loop.SPEED, **loop.START}, output=loop.RESULTS)
    return {name: float(res[name][-1]) for name in loop.RESULTS}


@pytest.mark.parametrize("name", ["fmu2slave_loop", "fmu3slave_loop"])
def test_a_slave_loop_gives_the_iso_results_of_simulate_fmu(name, fmu, fmu3):
    loop = example(name)
    archive = fmu if name == "fmu2slave_loop" else fmu3
    got = loop.ride(archive)
    want = simulate_fmu_end(archive, loop)
    for key in loop.RESULTS:
        assert got[key] == pytest.approx(want[key], rel=1e-12, abs=1e-12), key
    # The speed set at the top of the first step is where the ride starts: no pulse.
    assert got["vehicle.a_x"] == 0.0
    assert got["distance"] == pytest.approx(loop.SPEED * loop.STOP, rel=1e-12)
    # The README's loop as it was measured with the speed set before initialisation (with the
    # old pulse: feet.awz_rms 8.41, comfort.index 10.13).
    assert got["feet.awz_rms"] == pytest.approx(1.46, abs=0.005)
    assert got["comfort.index"] == pytest.approx(1.56, abs=0.005)


def test_a_road_input_sampled_as_recommended_rides_the_built_in_road(fmu):
    road_input = example("road_input")
    road_input.STOP = 20.0  # type: ignore[attr-defined]
    road = road_input.road_table()
    assert road["time"][-1] > road_input.STOP
    built_in = road_input.comfort(fmu, 0.001)
    held = road_input.comfort(fmu, 0.001, road)
    ramped = road_input.comfort_with_rates(fmu, 0.001, road)
    coarse = road_input.comfort(fmu, 0.01, road)
    print(f"built in {built_in:.5f}, held {held:.5f}, ramped {ramped:.5f}, 10 ms {coarse:.5f}")
    # docs/inputs.md#road-sampling: with its rate at 1 ms within 0.3 %; held, within 1.5 %.
    assert ramped == pytest.approx(built_in, rel=3e-3)
    assert held == pytest.approx(built_in, rel=1.5e-2)
    assert abs(ramped / built_in - 1) < abs(held / built_in - 1)
    assert coarse != pytest.approx(built_in, rel=3e-3)


def test_a_varying_speed_ride_feels_the_profile_and_the_load_transfer(fmu):
    vs = example("varying_speed")
    res = vs.ride(fmu)
    t = res["time"]
    a = res["vehicle.a_x"]
    # Each step's change of speed is felt over the next: the profile's slope, one step late.
    up = (t > 1.0 + 2 * vs.STEP) & (t < vs.T_CRUISE - vs.STEP)
    down = (t > vs.T_BRAKE + 2 * vs.STEP) & (t < vs.T_STOP - vs.STEP)
    assert np.allclose(a[up], vs.ACCEL, atol=1e-9)
    assert np.allclose(a[down], vs.BRAKE, atol=1e-9)
    assert np.max(np.abs(a)) <= 3.0 + 1e-9, "never clipped at vehicle.a_max"
    # The distance is the sum of the speeds held over each step (fmpy interpolates the table
    # at the communication points).
    v = np.interp(t[:-1], vs.profile()["time"], vs.profile()["speed"])
    assert res["distance"][-1] == pytest.approx(float(np.sum(v) * vs.STEP), rel=1e-9)
    # Late in the brake the transient has settled: the rear tyre carries the static load less
    # the transfer computed by hand, the front tyre gains it.
    cruise = (t > vs.T_CRUISE + 1.0) & (t < vs.T_BRAKE)
    late = (t > vs.T_STOP - 0.5) & (t < vs.T_STOP - vs.STEP)
    rear_drop = res["tire.rear_force"][cruise].mean() - res["tire.rear_force"][late].mean()
    front_gain = res["tire.front_force"][late].mean() - res["tire.front_force"][cruise].mean()
    want = vs.load_transfer(vs.BRAKE)
    assert rear_drop == pytest.approx(want, rel=0.01)
    assert front_gain == pytest.approx(want, rel=0.01)
    assert res["feet.awx_rms"][-1] > 0.1
