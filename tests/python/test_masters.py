"""The same rides through four FMI 2.0 masters agree, and awkward master habits are handled."""

import itertools
import math
from dataclasses import replace

import numpy as np
import pytest

import masters
from masters import BUILTIN_ROAD, SCENARIOS, LowLevelMaster

MASTERS = ["simulate_fmu", "fmu2slave", "libcosim", "rust_fmi"]
# libcosim's observer only reports values after a step: it has no row at the start time
FIRST_ROW = {"libcosim": 1}


@pytest.mark.parametrize("scenario", SCENARIOS, ids=lambda s: s.name)
@pytest.mark.parametrize("master", MASTERS)
def test_master_reports_every_communication_point(ride, master, scenario):
    times = ride(master, scenario)["time"]
    expected = scenario.times()[FIRST_ROW.get(master, 0):]
    np.testing.assert_allclose(times, expected, rtol=0, atol=1e-12)


@pytest.mark.parametrize("scenario", SCENARIOS, ids=lambda s: s.name)
@pytest.mark.parametrize("a,b", list(itertools.combinations(MASTERS, 2)))
def test_masters_agree(ride, outputs, scenario, a, b):
    ra, rb = ride(a, scenario), ride(b, scenario)
    ia, _ = masters.on_common_times(ra, rb)
    assert len(ia) >= scenario.n_steps, "too few common communication points"
    worst = masters.max_rel_disagreement(ra, rb, outputs)
    print(f"{scenario.name} {a} vs {b}: max relative disagreement {worst[0]:.3e} "
          f"({worst[1]} at t={worst[2]})")
    assert masters.mismatches(ra, rb, outputs) == []


def not_finite(res, outputs) -> list:
    """Outputs that are NaN anywhere or infinite after the start time (at T = 0 s of
    exposure the health caution-zone bounds sqrt(8 h / T) are legitimately infinite)."""
    later = res["time"] > 0
    return [n for n in outputs
            if np.isnan(res[n]).any() or not np.isfinite(res[n][later]).all()]


@pytest.mark.parametrize("scenario", SCENARIOS, ids=lambda s: s.name)
def test_outputs_are_finite(ride, outputs, scenario):
    assert not_finite(ride("simulate_fmu", scenario), outputs) == []


@pytest.mark.parametrize("master", MASTERS)
def test_external_inputs_reach_the_fmu(ride, master):
    """Each master really feeds the scenario's inputs: distance follows the varying speed."""
    builtin = ride(master, BUILTIN_ROAD)
    external = ride(master, masters.EXTERNAL_INPUTS)
    assert masters.mismatches(builtin, external, ["distance", "feet.a_z", "road.front"]) != []
    speeds = [masters.sine_road_varying_speed(t)["speed"] for t in external["time"]]
    assert np.ptp(np.diff(external["distance"]) / np.diff(external["time"])) > 0.5 * np.ptp(speeds)


def test_comparison_detects_a_tiny_difference(ride, outputs):
    """The agreement check is not vacuous: a 1e-8 relative change of one value fails it."""
    res = ride("fmu2slave", BUILTIN_ROAD)
    changed = {k: v.copy() for k, v in res.items()}
    changed["body.z"][1500] *= 1 + 1e-8
    assert masters.mismatches(res, changed, outputs) != []
    assert masters.mismatches(res, res, outputs) == []


# --------------------------------------------------------------------------- master habits

def standard_run(fmu, outputs, scenario=BUILTIN_ROAD, **kwargs):
    with LowLevelMaster(fmu) as master:
        return master.run(scenario, outputs, **kwargs)


def test_no_stop_time_gives_the_same_ride(ride, fmu, outputs):
    without = standard_run(fmu, outputs, set_stop_time=False)
    assert masters.mismatches(ride("fmu2slave", BUILTIN_ROAD), without, outputs) == []


def test_step_of_stop_time_over_500(ride, fmu, outputs):
    """A coarse step (stop_time/500 = 60 ms) runs and tracks the 10 ms ride within 0.1 %
    of each output's range (SPEC §4: outputs independent of the communication step)."""
    coarse_scenario = replace(BUILTIN_ROAD, name="coarse", step=BUILTIN_ROAD.stop_time / 500)
    coarse = standard_run(fmu, outputs, coarse_scenario)
    fine = ride("fmu2slave", BUILTIN_ROAD)
    assert len(coarse["time"]) == 501
    ic, i_f = masters.on_common_times(coarse, fine)
    assert len(ic) == 501
    off = []
    for name in outputs:
        x, y = coarse[name][ic][1:], fine[name][i_f][1:]
        assert np.all(np.isfinite(x)), name
        scale = max(np.max(np.abs(y)), 1e-12)
        if np.max(np.abs(x - y)) > 1e-3 * scale:
            off.append(f"{name}: {np.max(np.abs(x - y)) / scale:.2e} of its range")
    assert off == []


def test_outputs_read_in_initialization_mode(fmu, outputs):
    """Inputs set and outputs read while in initialization mode: finite, and the same as
    right after exitInitializationMode."""
    scenario = masters.EXTERNAL_INPUTS
    with LowLevelMaster(fmu) as master:
        in_init = np.array(master.initialize(scenario, read_in_init=outputs))
        after = np.array(master.get(outputs))
    assert not np.isnan(in_init).any()
    rel = masters.relative_differences(in_init, after)
    assert [n for n, r in zip(outputs, rel) if r > masters.RTOL] == []


def test_tiny_extra_step_at_the_end(fmu, outputs):
    res = standard_run(fmu, outputs, extra_step=1e-9)
    assert not_finite(res, outputs) == []
    speed = 20 / 3.6
    # distance ~ 167 m: its last digit is ~3e-14 m, so compare the increment to 1e-4
    assert math.isclose(res["distance"][-1] - res["distance"][-2], speed * 1e-9, rel_tol=1e-4)


def test_reset_then_run_again_is_identical(fmu, outputs):
    with LowLevelMaster(fmu) as master:
        first = master.run(masters.EXTERNAL_INPUTS, outputs)
        master.reset()
        second = master.run(masters.EXTERNAL_INPUTS, outputs)
    assert [n for n in outputs if not np.array_equal(first[n], second[n])] == []
