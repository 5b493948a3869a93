"""Every road class selectable in every SSP engine: each class has its own archive binding its
parameter set (commute-AB.ssp ... commute-EF.ssp), and the result shows the set applied. The
runs cover the first 20 s (start, acceleration, cruise) like test_system's."""


import numpy as np
import pytest

from escooter_tools.system.engines import RUNNERS, overrides, run_ecos
from escooter_tools.system.structure import ROAD_CLASSES, STEP, TRIP
from test_system import fmus, ssps  # noqa: F401  (module fixtures)

T_END = 20.0
PORTS = [("drive", "speed"), ("road", "road_height"), ("scooter", "road_height"),
         ("scooter", "road.front"), ("scooter", "distance"), ("scooter", "comfort.index"),
         ("scooter", "feet.awz_rms")]
PHI0 = ("scooter", "road.phi0")  # a parameter: libcosim and ecos read it back, fmpy does not


@pytest.fixture(scope="module")
def runs(ssps):  # noqa: F811
    cache: dict = {}

    def get(engine: str, set_name: str):
        if (engine, set_name) not in cache:
            ports = PORTS if engine == "fmpy" else [*PORTS, PHI0]
            cache[(engine, set_name)] = RUNNERS[engine](ssps[set_name], ports, T_END, STEP)
        return cache[(engine, set_name)]

    return get


@pytest.mark.parametrize("engine", sorted(RUNNERS))
@pytest.mark.parametrize("set_name", sorted(ROAD_CLASSES))
def test_class_archive_rides_the_classes_built_in_road(runs, engine, set_name):
    run, ab = runs(engine, set_name), runs(engine, "AB")
    assert np.all(run["road.road_height"] == 0.0), "the road unit is scaled to 0"
    assert np.all(run["scooter.road_height"] == 0.0)
    # the drive cycle is the trip's, whatever the class
    speed = run["drive.speed"]
    assert speed.max() == pytest.approx(TRIP["cycle.v_cruise"], rel=1e-12)
    assert np.all(speed[run.time <= TRIP["cycle.t_start"] - STEP] == 0.0)
    # the built-in road has the same phases in every class, its heights scale with
    # sqrt(phi0): under the front wheel it is the AB road times sqrt(phi0 / 2e-6)
    front, front_ab = run["scooter.road.front"], ab["scooter.road.front"]
    assert np.ptp(front_ab) > 1e-4
    ratio = np.sqrt(ROAD_CLASSES[set_name] / ROAD_CLASSES["AB"])
    np.testing.assert_allclose(front, ratio * front_ab, rtol=1e-12, atol=1e-18)
    if engine != "fmpy":
        assert np.all(run["scooter.road.phi0"] == ROAD_CLASSES[set_name])


@pytest.mark.parametrize("engine", sorted(RUNNERS))
def test_rougher_classes_ride_rougher(runs, engine):
    """ISO 8608 classes a factor 4 apart in phi0: the vertical r.m.s. at the feet after 20 s
    rises with every class (by less than the road's factor 2 where the tyres lift off)."""
    awz = [runs(engine, c)["scooter.feet.awz_rms"][-1] for c in sorted(ROAD_CLASSES)]
    assert all(b > 1.1 * a for a, b in zip(awz, awz[1:])), awz


@pytest.mark.parametrize("set_name", ["AB", "EF"])
@pytest.mark.parametrize("engine", ["libcosim", "ecos"])
def test_bound_set_is_the_set_given_as_start_values(ssps, runs, engine, set_name):  # noqa: F811
    """The class archive under its own binding rides exactly like commute.ssp with the class's
    values set as start values through the engine's API: the engine applied the binding."""
    by_api = RUNNERS[engine](ssps["commute"], [*PORTS, PHI0], T_END, STEP,
                             extra=overrides(set_name))
    bound = runs(engine, set_name)
    for port, values in bound.values.items():
        np.testing.assert_array_equal(values, by_api.values[port], err_msg=".".join(port))
    # and the comparison can fail: the commute set rides another road
    commute = runs(engine, "commute")["scooter.road.front"]
    assert np.max(np.abs(bound["scooter.road.front"] - commute)) > 1e-4


def test_ecos_ignores_a_set_its_ssd_does_not_bind(ssps):  # noqa: F811
    """ecos applies nothing for a name no binding has (the FMUs keep their defaults: the drive
    cycle starts at once); run_ecos refuses such a name instead."""
    from ecospy import EcosLib, EcosSimulation

    EcosLib.set_log_level("warn")
    sim = EcosSimulation(step_size=STEP, ssp_path=str(ssps["commute"]))
    try:
        assert sim.init(parameter_set="CD")
        sim.step()
        assert sim.get_real("drive::speed") > 0  # cycle.t_start's default 0, not the trip's 1 s
        assert sim.get_real("scooter::road.phi0") == 2e-6  # the scooter's default, not CD's
        sim.terminate()
    finally:
        sim.free()
    with pytest.raises(ValueError, match="binds no parameter set 'CD'"):
        run_ecos(ssps["commute"], PORTS, 1.0, parameter_set="CD")
