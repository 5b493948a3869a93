"""The same rides through five FMI 2.0 masters agree, and awkward master habits are handled."""

import itertools
import math
from dataclasses import replace

import numpy as np
import pytest

import masters
from masters import BUILTIN_ROAD, SCENARIOS, EcosMaster, LowLevelMaster

MASTERS = ["simulate_fmu", "fmu2slave", "libcosim", "rust_fmi", "ecospy"]
# libcosim's observer only reports values after a step: it has no row at the start time
FIRST_ROW = {"libcosim": 1}


def time_tolerance(master, scenario) -> float:
    """Ecos's clock is the running sum t += step: n roundings of at most half an ulp of
    stop_time each (30 s, 3000 steps: < 1.1e-11 s; seen 1.9e-12 s). The others compute
    n * step or count integer nanoseconds."""
    if master == "ecospy":
        return scenario.n_steps * np.finfo(float).eps * scenario.stop_time / 2
    return 1e-12


@pytest.fixture(scope="session")
def ride(ride, fmu, outputs):
    """conftest's ride(master, scenario) plus the ecospy master, each ride run once."""
    cache = {}

    def get(master, scenario):
        if master != "ecospy":
            return ride(master, scenario)
        if scenario.name not in cache:
            cache[scenario.name] = masters.run_ecospy(fmu, scenario, outputs)
        return cache[scenario.name]

    return get


@pytest.mark.parametrize("scenario", SCENARIOS, ids=lambda s: s.name)
@pytest.mark.parametrize("master", MASTERS)
def test_master_reports_every_communication_point(ride, master, scenario):
    times = ride(master, scenario)["time"]
    expected = scenario.times()[FIRST_ROW.get(master, 0):]
    np.testing.assert_allclose(times, expected, rtol=0, atol=time_tolerance(master, scenario))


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
# Run through fmpy's FMU2Slave, and through ecospy where its API allows: ecospy never gives a
# stop time and always sets the start-time inputs in initialization mode (values set before
# init() are written there), so those habits are part of its every ride; it cannot read
# outputs inside initialization mode (its Python listeners see steps only) nor take a last
# step of another size (the step size is fixed when the simulation is created).

def standard_run(fmu, outputs, scenario=BUILTIN_ROAD, **kwargs):
    with LowLevelMaster(fmu) as master:
        return master.run(scenario, outputs, **kwargs)


def ecospy_run(fmu, outputs, scenario=BUILTIN_ROAD):
    return masters.run_ecospy(fmu, scenario, outputs)


@pytest.mark.parametrize("master", ["fmu2slave", "ecospy"])
def test_no_stop_time_gives_the_same_ride(ride, fmu, outputs, master):
    if master == "ecospy":
        without = ecospy_run(fmu, outputs)  # fmi2SetupExperiment(stopTimeDefined = false)
    else:
        without = standard_run(fmu, outputs, set_stop_time=False)
    assert masters.mismatches(ride("fmu2slave", BUILTIN_ROAD), without, outputs) == []


@pytest.mark.parametrize("master", ["fmu2slave", "ecospy"])
def test_step_of_stop_time_over_500(ride, fmu, outputs, master):
    """A coarse step (stop_time/500 = 60 ms) runs and tracks the 10 ms ride within 0.1 %
    of each output's range (docs/model.md#numerics: outputs independent of the communication
    step)."""
    coarse_scenario = replace(BUILTIN_ROAD, name="coarse", step=BUILTIN_ROAD.stop_time / 500)
    run = ecospy_run if master == "ecospy" else standard_run
    coarse = run(fmu, outputs, coarse_scenario)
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


@pytest.mark.parametrize("master", ["fmu2slave", "ecospy"])
def test_reset_then_run_again_is_identical(fmu, outputs, master):
    """fmi2Reset after fmi2Terminate, then the same coupled ride again: bit for bit."""
    opened: EcosMaster | LowLevelMaster
    if master == "ecospy":
        opened = EcosMaster(fmu, masters.EXTERNAL_INPUTS.step)
    else:
        opened = LowLevelMaster(fmu)
    with opened as m:
        first = m.run(masters.EXTERNAL_INPUTS, outputs)
        m.reset()
        second = m.run(masters.EXTERNAL_INPUTS, outputs)
    assert np.array_equal(first["time"], second["time"])
    assert [n for n in outputs if not np.array_equal(first[n], second[n])] == []


ISO_RESULTS = ["feet.awz_rms", "feet.awx_rms", "comfort.index", "health.index", "feet.vdv_z",
               "feet.mtvv_z", "seat.awz_rms", "seat.awx_rms"]


def non_chaotic_ride(step: float) -> masters.Scenario:
    """BC road at 20 km/h with lift-off: contact changes, but no chaos for 20 s
    (docs/chaos.md); 20.35 s is a whole number of every step below."""
    return masters.Scenario(f"bc-liftoff-{step}", stop_time=20.35, step=step,
                            start_values={"road.phi0": 8e-6, "tire.liftoff": True})


def test_iso_results_of_a_non_chaotic_ride_agree_across_masters_and_steps(ride):
    """Four masters at four communication steps (one, 5 ms, 1 ms and 0.37 ms) give the same
    ISO results within 0.01 %."""
    runs: dict[tuple[str, float], dict[str, float]] = {}
    for master, step in [("fmu2slave", 20.35), ("libcosim", 5e-3), ("simulate_fmu", 1e-3),
                         ("rust_fmi", 0.37e-3)]:
        res = ride(master, non_chaotic_ride(step))
        np.testing.assert_allclose(res["time"][-1], 20.35, rtol=0, atol=1e-9)
        runs[(master, step)] = {name: float(res[name][-1]) for name in ISO_RESULTS}
    first = next(iter(runs.values()))
    for (master, step), results in runs.items():
        for name in ISO_RESULTS:
            rel = abs(results[name] - first[name]) / abs(first[name])
            print(f"{master} at {step} s: {name} {results[name]:.9g} ({rel:.1e})")
            assert rel < 1e-4, f"{master} at {step} s: {name} differs by {rel:.1e}"
