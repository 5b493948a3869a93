"""fmpy's SSP runner (fmpy.ssp.simulation.simulate_ssp) on the commute archives.

It applies no ParameterBinding and starts every connection at 0. Given the archive's
system-level parameter set (resources/system.ssv) it rides exactly like ecos, whose clock it
shares (t += step); without it the FMUs ride on their defaults from a false start.
"""

import zipfile

import fmpy
import numpy as np
import pytest
from lxml import etree

from escooter_tools.system import ssd as ssd_module
from escooter_tools.system.engines import bound_values, run_ecos, run_fmpy, system_parameters
from escooter_tools.system.structure import AT_REST, CONNECTIONS, STEP, TRIP, feedthrough
from test_system import fmus, ssps  # noqa: F401  (module fixtures)

T_END = 20.0
PORTS = [("drive", "speed"), ("scooter", "speed"), ("scooter", "distance"),
         ("road", "distance"), ("road", "road_height"), ("scooter", "road_height"),
         ("scooter", "body.z"), ("scooter", "feet.a_z"), ("scooter", "feet.awz_rms"),
         ("scooter", "comfort.index"), ("scooter", "tire.rear_force")]


def test_system_ssv_is_the_bound_set_with_the_inputs_at_rest(ssps, fmus):  # noqa: F811
    for path in ssps.values():
        system = system_parameters(path)
        bound = bound_values(path)
        booleans = {p for p, v in bound.items() if isinstance(v, bool)}
        assert booleans == {("drive", "cycle.repeat")}
        # every bound value but the Booleans (which keep their FMU's start value) ...
        assert {p: float(v) for p, v in system.items() if p in bound} == \
            {p: float(v) for p, v in bound.items() if p not in booleans}
        # ... and every connected input at the value its output has at t = 0
        assert {p: float(v) for p, v in system.items() if p not in bound} == \
            {c.end: AT_REST[c.start] for c in CONNECTIONS}
    md = fmpy.read_model_description(str(fmus["drive"]))
    repeat = next(v for v in md.modelVariables if v.name == "cycle.repeat")
    assert repeat.start == "false" and TRIP["cycle.repeat"] is False


def test_system_ssv_names_resolve_to_parameters_and_inputs(ssps, fmus):  # noqa: F811
    causality = {(c, v.name): v.causality for c, path in fmus.items()
                 for v in fmpy.read_model_description(str(path)).modelVariables}
    with zipfile.ZipFile(ssps["CD"]) as z:
        root = etree.fromstring(z.read(ssd_module.SYSTEM_SSV))
    names = [p.get("name") for p in root.iter(f"{{{ssd_module.SSV}}}Parameter")]
    assert len(names) == len(system_parameters(ssps["CD"])) == 11
    for name in names:
        comp, var = name.split(".", 1)
        assert causality[(comp, var)] in ("parameter", "input"), name


@pytest.mark.parametrize("set_name", ["commute", "CD"])
def test_with_the_system_ssv_fmpy_rides_exactly_like_ecos(ssps, fmus, set_name):  # noqa: F811
    """Every input and every output without direct feedthrough is the same bit for bit. ecos
    reads an output after passing the next inputs, fmpy (like libcosim) before: the road
    unit's road_height, a function of its input, is a step ahead under ecos, and the scooter's
    feedthrough outputs (feet.a_z, the tyre forces) are left out."""
    a = run_fmpy(ssps[set_name], PORTS, T_END, STEP)
    b = run_ecos(ssps[set_name], PORTS, T_END, STEP)
    np.testing.assert_array_equal(a.time, b.time)
    through = {name: feedthrough(path) for name, path in fmus.items()}
    compared = [p for p in PORTS if not through[p[0]].get(p[1])]
    assert len(compared) == 8
    for port in compared:
        np.testing.assert_array_equal(a.values[port], b.values[port], err_msg=".".join(port))
    road = ("road", "road_height")
    np.testing.assert_array_equal(a.values[road][1:], b.values[road][:-1])
    if set_name == "commute":
        assert np.ptp(a.values[road]) > 1e-3
        assert np.max(np.abs(a.values[road] - b.values[road])) > 1e-6
    assert np.ptp(a["scooter.body.z"]) > 1e-3


def test_without_a_parameter_set_fmpy_rides_the_fmus_defaults_from_a_false_start(ssps):  # noqa: F811
    """What the docs say fmpy does without resources/system.ssv: the drive cycle starts at
    once (cycle.t_start's default 0), the scooter was initialised at its default speed and gets
    0 in the first step, and the built-in AB road adds to the road unit's."""
    wrong = run_fmpy(ssps["commute"], PORTS, T_END, STEP, with_system_ssv=False)
    right = run_fmpy(ssps["commute"], PORTS, T_END, STEP)
    assert wrong["drive.speed"][0] == pytest.approx(0.01)  # 1 m/s2 from t = 0
    assert right["drive.speed"][0] == 0.0
    assert wrong["scooter.comfort.index"][0] > 50.0  # the 20 km/h -> 0 jump
    assert right["scooter.comfort.index"][0] < 0.1
    assert wrong["scooter.comfort.index"][-1] > 5 * right["scooter.comfort.index"][-1]
