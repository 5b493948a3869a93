"""The commute system (drive cycle -> scooter <-> road unit) as SSP and OSP, under libcosim,
Ecos and fmpy's SSP runner.

The archives are built from the FMUs in target/fmu/ (or $ESCOOTER_FMU_DIR) into a temporary
folder by escooter_tools.system.build. Each run covers the first 20 s: the start from
standstill, the acceleration and cruise, so every connection carries a value that changes.
"""

import os
import zipfile
from pathlib import Path

import fmpy
import numpy as np
import pytest
from lxml import etree

from escooter_tools.system import build
from escooter_tools.system import ssd as ssd_module
from escooter_tools.system.build import STOP_TIME
from escooter_tools.system.engines import (
    RUNNERS,
    bound_set,
    connector_types,
    run_libcosim,
)
from escooter_tools.system.structure import (
    COMPONENTS,
    CONNECTIONS,
    FMU_DIR,
    STEP,
    TRIP,
    Connection,
    check_no_algebraic_loop,
    feedthrough,
    find_loop,
    fmu_paths,
    missing_fmus,
    parameter_sets,
    ssp_path,
)

SCHEMAS = Path(fmpy.__file__).parent / "ssp" / "schema"
T_END = 20.0
STEP_NS = int(round(STEP * 1e9))
N = int(round(T_END / STEP))


@pytest.fixture(scope="module")
def fmus() -> dict[str, Path]:
    folder = Path(os.environ.get("ESCOOTER_FMU_DIR", FMU_DIR))
    missing = missing_fmus(folder)
    if missing:
        pytest.fail(f"{missing} missing: build them with tools/build-fmu", pytrace=False)
    return fmu_paths(folder)


@pytest.fixture(scope="module")
def ssps(fmus, tmp_path_factory) -> dict[str, Path]:
    """parameter set -> its archive, written by escooter_tools.system.build."""
    out = tmp_path_factory.mktemp("ssp")
    fmu_dir = {p.parent for p in fmus.values()}.pop()
    assert build.main(["--fmu-dir", str(fmu_dir), "--out", str(out)]) == 0
    return {name: ssp_path(name, out) for name in parameter_sets()}


@pytest.fixture(scope="module")
def ssp(ssps) -> Path:
    return ssps["commute"]


@pytest.fixture(scope="module")
def ports(ssp) -> list[tuple[str, str]]:
    """Every output of every component, and every connected input."""
    root = ssd_of(ssp)
    outs = [(c.get("name"), k.get("name")) for c in root.iter(f"{{{ssd_module.SSD}}}Component")
            for k in c.iter(f"{{{ssd_module.SSD}}}Connector") if k.get("kind") == "output"]
    return outs + [c.end for c in CONNECTIONS]


@pytest.fixture(scope="module")
def runs(ssps, ports):
    """runs(engine, set) -> Run of the set's archive, each run once."""
    cache: dict = {}

    def get(engine: str, set_name: str = "commute"):
        key = (engine, set_name)
        if key not in cache:
            cache[key] = RUNNERS[engine](ssps[set_name], ports, T_END, STEP)
        return cache[key]

    return get


def ssd_of(ssp: Path):
    with zipfile.ZipFile(ssp) as z:
        return etree.fromstring(z.read("SystemStructure.ssd"))


def schema(name: str) -> etree.XMLSchema:
    return etree.XMLSchema(etree.parse(str(SCHEMAS / name)))


# ------------------------------------------------------------------------------ the documents

def test_an_archive_per_parameter_set_binding_it(ssps):
    assert sorted(ssps) == ["AB", "BC", "CD", "DE", "EF", "commute"]
    assert ssps["commute"].name == "commute.ssp" and ssps["CD"].name == "commute-CD.ssp"
    for name, path in ssps.items():
        assert bound_set(path) == name
        bindings = list(ssd_of(path).iter(f"{{{ssd_module.SSD}}}ParameterBindings"))
        assert len(bindings) == len(COMPONENTS)
        assert all(len(b) == 1 for b in bindings), "one binding per component"


@pytest.mark.parametrize("set_name", ["commute", "CD"])
def test_ssd_validates_against_the_ssp_1_0_schema(ssps, set_name):
    doc = ssd_of(ssps[set_name])
    xsd = schema("SystemStructureDescription.xsd")
    assert xsd.validate(doc), str(xsd.error_log)
    assert doc.get("version") == "1.0"


def test_every_ssv_validates_against_the_ssp_1_0_schema(ssps):
    xsd = schema("SystemStructureParameterValues.xsd")
    for path in ssps.values():
        with zipfile.ZipFile(path) as z:
            names = [n for n in z.namelist() if n.endswith(".ssv")]
            assert len(names) == len(COMPONENTS) + 1  # and resources/system.ssv
            for name in names:
                assert xsd.validate(etree.fromstring(z.read(name))), f"{name}: {xsd.error_log}"


def test_schema_check_rejects_a_broken_ssd(ssp):
    """The validation can fail: a connector of a kind SSP 1.0 does not know is refused."""
    doc = ssd_of(ssp)
    next(doc.iter(f"{{{ssd_module.SSD}}}Connector")).set("kind", "sideways")
    assert not schema("SystemStructureDescription.xsd").validate(doc)


@pytest.mark.parametrize("set_name", ["commute", "EF"])
def test_archive_holds_the_fmus_and_every_referenced_file(ssps, fmus, set_name):
    with zipfile.ZipFile(ssps[set_name]) as z:
        names = set(z.namelist())
        root = etree.fromstring(z.read("SystemStructure.ssd"))
        for path in fmus.values():
            assert z.read(f"resources/{path.name}") == path.read_bytes()
    sources = [e.get("source") for e in root.iter() if e.get("source")]
    assert len(sources) == 6  # three FMUs, three SSV bindings
    assert all(s in names for s in sources), sorted(set(sources) - names)
    assert names == {*sources, "SystemStructure.ssd", ssd_module.SYSTEM_SSV}


def test_scooter_component_and_connections(ssp):
    root = ssd_of(ssp)
    comps = {c.get("name"): c.get("source") for c in root.iter(f"{{{ssd_module.SSD}}}Component")}
    assert comps == {"drive": "resources/drive_cycle.fmu", "scooter": "resources/escooter.fmu",
                     "road": "resources/road_profile.fmu"}
    conns = {((c.get("startElement"), c.get("startConnector")),
              (c.get("endElement"), c.get("endConnector")))
             for c in root.iter(f"{{{ssd_module.SSD}}}Connection")}
    assert conns == {(("drive", "speed"), ("scooter", "speed")),
                     (("scooter", "distance"), ("road", "distance")),
                     (("road", "road_height"), ("scooter", "road_height"))}


def test_no_component_is_named_like_the_head_of_its_variables(fmus):
    """OMSimulator strips a component's own name from the head of a bound parameter's name
    (`cycle.repeat` of component `cycle` becomes `repeat`, unknown)."""
    for comp in COMPONENTS:
        names = [v.name for v in fmpy.read_model_description(str(fmus[comp.name])).modelVariables]
        assert not [n for n in names if n.split(".")[0] == comp.name], comp.name
    # the check can fail: the drive cycle's own name for it would clash
    names = [v.name for v in fmpy.read_model_description(str(fmus["drive"])).modelVariables]
    assert "cycle.repeat" in names


def test_string_parameters_are_not_connectors_and_keep_their_defaults(ssps, fmus):
    """OMSimulator refuses a String connector: the units' file parameters are left out of the
    SSD and of every set (the FMUs keep their defaults, the built-in cycle and commute.csv)."""
    strings = {(name, v.name) for name, path in fmus.items()
               for v in fmpy.read_model_description(str(path)).modelVariables
               if v.type == "String"}
    assert strings == {("drive", "cycle.file"), ("road", "profile.file")}
    for path in ssps.values():
        assert not strings & set(connector_types(path))
        with zipfile.ZipFile(path) as z:
            for name in z.namelist():
                if name.endswith(".ssv"):
                    assert b"ssv:String" not in z.read(name), name
    assert not any((c, v) in strings for pset in parameter_sets().values()
                   for c, vals in pset.values.items() for v in vals)


def test_omsimulator_annotation_carries_a_fixed_step_master(ssp):
    root = ssd_of(ssp)
    system = root.find(f"{{{ssd_module.SSD}}}System")
    annotation = system.find(f"{{{ssd_module.SSD}}}Annotations/{{{ssd_module.SSC}}}Annotation")
    assert annotation.get("type") == "org.openmodelica"
    oms = ssd_module.OMS
    master = annotation.find(f"{{{oms}}}Annotations/{{{oms}}}SimulationInformation/"
                             f"{{{oms}}}FixedStepMaster")
    assert master is not None
    assert float(master.get("stepSize")) == STEP


def test_default_experiment_covers_the_trip_with_omsimulators_annotation(ssp):
    """OMSimulator reports deprecated content for a DefaultExperiment without its vendor
    annotation."""
    experiment = ssd_of(ssp).find(f"{{{ssd_module.SSD}}}DefaultExperiment")
    assert float(experiment.get("startTime")) == 0.0
    assert float(experiment.get("stopTime")) == STOP_TIME == 380.0
    oms = ssd_module.OMS
    info = experiment.find(f"{{{ssd_module.SSD}}}Annotations/{{{ssd_module.SSC}}}Annotation"
                           f"[@type='org.openmodelica']/{{{oms}}}Annotations/"
                           f"{{{oms}}}SimulationInformation")
    assert info is not None and info.get("resultFile") == ""


def test_no_algebraic_loop_and_the_check_can_fail(fmus):
    check_no_algebraic_loop(fmus)
    # the scooter's road_height feeds tire.front_force directly; fed back to the road's input,
    # the loop road.distance -> road.road_height -> scooter.road_height -> ... closes
    loop = (*CONNECTIONS, Connection(("scooter", "tire.front_force"), ("road", "distance")))
    with pytest.raises(ValueError, match=r"algebraic loop \(step\)"):
        check_no_algebraic_loop(fmus, loop)


def test_scooter_distance_depends_on_no_input_in_a_step_or_at_the_start(fmus):
    """OMSimulator looks for loops at initialization too: an initial unknown without a
    dependencies list depends on every input. The distance starts at 0 and lists none, and in
    Model Exchange it depends on its own state only (not on the mechanics)."""
    md = fmpy.read_model_description(str(fmus["scooter"]))
    distance = next(u for u in md.outputs if u.variable.name == "distance")
    assert [v.name for v in distance.dependencies] == ["distance"]
    initial = next(u for u in md.initialUnknowns if u.variable.name == "distance")
    assert initial.dependencies == []
    force = next(u for u in md.initialUnknowns if u.variable.name == "tire.front_force")
    assert force.dependencies is None  # every known: the start is on the road
    # with the distance depending on every input at the start, the road unit closes a loop
    through = {name: feedthrough(path, initial=True) for name, path in fmus.items()}
    assert through["scooter"]["distance"] == set()
    through["scooter"]["distance"] = {"road_height", "speed"}
    with pytest.raises(ValueError, match=r"algebraic loop \(initialization\)"):
        find_loop(through, CONNECTIONS, "initialization")


# ------------------------------------------------------------------------------ the engines

@pytest.mark.parametrize("engine", sorted(RUNNERS))
def test_default_parameter_set_is_applied(runs, engine):
    run = runs(engine)
    speed = run["drive.speed"]
    assert speed.max() == pytest.approx(TRIP["cycle.v_cruise"], rel=1e-12)
    assert np.all(speed[run.time <= TRIP["cycle.t_start"] - STEP] == 0.0)
    assert np.all(speed[run.time >= TRIP["cycle.t_start"] + STEP] > 0.0)
    assert np.ptp(run["road.road_height"]) > 1e-4  # the road unit's profile is on
    # and the scooter's built-in road is off: the road under its front wheel is the unit's
    # (as the engine records it, up to a step apart)
    front, unit = run["scooter.road.front"], run["scooter.road_height"]
    assert any(np.max(np.abs(front[lag:] - unit[:N - lag])) < 1e-15 for lag in (0, 1, 2))


# Which step's output an engine shows on the receiving input after a step: libcosim's observer
# shows the value the step just taken used (the output one step earlier); ecos shows the value
# already passed on for the next step, except behind the road unit, whose feedthrough output it
# reads before passing the new distance; fmpy records every connector after passing them on.
LAG = {("libcosim", c.end): 1 for c in CONNECTIONS}
LAG.update({("ecos", ("scooter", "speed")): 0, ("ecos", ("road", "distance")): 0,
            ("ecos", ("scooter", "road_height")): 1})
LAG.update({("fmpy", c.end): 0 for c in CONNECTIONS})


@pytest.mark.parametrize("engine", sorted(RUNNERS))
@pytest.mark.parametrize("conn", CONNECTIONS, ids=lambda c: f"{'.'.join(c.start)}->"
                         f"{'.'.join(c.end)}")
def test_connection_carries_the_value(runs, engine, conn):
    run = runs(engine)
    sent, received = run.values[conn.start], run.values[conn.end]
    assert np.ptp(sent) > 1e-4, "the connection carries a value that changes"
    lag = LAG[(engine, conn.end)]
    np.testing.assert_array_equal(received[lag:], sent[:N - lag])
    # and not with the other offset: the comparison tells the steps apart
    other = 1 - lag
    assert np.max(np.abs(received[other:] - sent[:N - other])) > 0


@pytest.mark.parametrize("set_name", ["AB", "BC"])
def test_engines_agree_on_every_state_output(runs, ports, fmus, set_name):
    """Every output that depends on no input directly (the state, the ISO 2631-1 results, the
    distance) is the same under both engines to 1e-9 of its scale: they drive the FMUs with the
    same inputs. An output with direct feedthrough (feet.a_z, the road unit's road_height) is
    read with the inputs of the step taken (libcosim) or of the next (ecos): left out."""
    a, b = runs("libcosim", set_name), runs("ecos", set_name)
    np.testing.assert_allclose(a.time, b.time, rtol=0, atol=1e-9)
    through = {name: feedthrough(path) for name, path in fmus.items()}
    compared = [p for p in ports if p[1] in through[p[0]] and not through[p[0]][p[1]]]
    assert ("scooter", "comfort.index") in compared and ("scooter", "distance") in compared
    assert len(compared) > 40
    for port in compared:
        scale = max(1.0, float(np.max(np.abs(a.values[port]))))
        meaningful = crest_is_meaningful(a, port)
        np.testing.assert_allclose(a.values[port][meaningful], b.values[port][meaningful],
                                   rtol=0, atol=1e-9 * scale, err_msg=".".join(port))


def crest_is_meaningful(run, port: tuple[str, str]) -> np.ndarray:
    """Where a crest factor (peak over r.m.s.) is more than a ratio of rounding errors: the
    r.m.s. above 1e-9 m/s2. Standing still before the drive cycle starts, both are at 1e-15, and
    ecos's clock, a rounding ahead, starts the cycle's speed (so the vehicle's acceleration)
    at 7e-16 m/s one step earlier: a crest factor of noise moves by 1e-7."""
    component, name = port
    if ".crest_" not in name:
        return np.ones(len(run.values[port]), dtype=bool)
    rms = run.values[(component, name.replace("crest_", "aw") + "_rms")]
    return np.asarray(rms) > 1e-9


def test_engines_clocks_differ_by_rounding_only(runs):
    """The one master difference under the commute set: libcosim counts integer nanoseconds,
    ecos sums t += step in floating point. The drive cycle, a closed form in time, turns that
    into speeds a few 1e-14 m/s apart; the rest follows from there."""
    a, b = runs("libcosim"), runs("ecos")
    dt = np.abs(a.time - b.time)
    assert 0 < dt.max() < 1e-11
    np.testing.assert_array_equal(a.time, np.arange(1, N + 1) * STEP_NS / 1e9)
    dv = np.abs(a["drive.speed"] - b["drive.speed"])
    assert dv.max() < 1e-12
    np.testing.assert_allclose(a["scooter.distance"], b["scooter.distance"], rtol=0,
                               atol=1e-11)


def test_osp_structure_runs_like_the_ssp(ssp):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver

    path = ssp.parent / "commute-osp" / "OspSystemStructure.xml"
    execution = CosimExecution.from_osp_config_file(str(path))
    index = {i.name.decode(): i.index for i in execution.slave_infos()}
    refs = {v.name.decode(): v.reference for v in execution.slave_variables(index["scooter"])}
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer=observer)
    names = ["distance", "comfort.index", "feet.a_z", "road.phi0"]
    got = []
    for _ in range(N):
        assert execution.step()
        got.append(observer.last_real_values(index["scooter"], [refs[n] for n in names]))
    table = np.asarray(got)
    want = run_libcosim(ssp, [("scooter", n) for n in names], T_END, STEP)
    for j, name in enumerate(names):
        np.testing.assert_array_equal(table[:, j], want.values[("scooter", name)], name)


# ------------------------------------------------------------------------------ container FMU

def test_container_fmu_runs_and_resolves_the_road_units_feedthrough(ssp):
    """fmpy's container FMU of the same system: the speed chain (no direct feedthrough) is the
    same as under libcosim; the road unit's road_height is computed from the distance of the
    same communication point, one step earlier than libcosim passes it."""
    from fmpy import simulate_fmu

    from escooter_tools.system.container import OUTPUTS

    path = ssp.parent / "commute-container.fmu"
    res = simulate_fmu(str(path), stop_time=T_END, step_size=STEP, output_interval=STEP,
                       output=[f"{c}.{n}" for c, n in OUTPUTS])
    assert len(res) == N + 1  # t_0 ... t_N
    ref = run_libcosim(ssp, OUTPUTS, T_END, STEP)
    np.testing.assert_allclose(res["time"][1:], ref.time, rtol=0, atol=1e-9)
    for port in [("drive", "speed"), ("scooter", "distance")]:
        np.testing.assert_allclose(res[".".join(port)][1:], ref.values[port], rtol=0,
                                   atol=1e-9, err_msg=".".join(port))
    road, scooter = res["road.road_height"], res["scooter.road_height"]
    assert np.ptp(road) > 1e-4
    np.testing.assert_array_equal(scooter, road)
    np.testing.assert_allclose(road[:-1], ref["road.road_height"], rtol=0, atol=1e-12)
    assert np.max(np.abs(road[1:] - ref["road.road_height"])) > 1e-6
    # so the scooter's state differs from libcosim's, by a step of road delay
    assert np.max(np.abs(res["scooter.body.z"][1:] - ref["scooter.body.z"])) > 1e-9


# ------------------------------------------------------------------------------ tools/commute

def test_commute_prints_the_verdicts_and_writes_csv_and_png(ssp, tmp_path, capsys):
    from escooter_tools import commute

    assert commute.main(["--ssp", str(ssp), "--stop-time", "5", "--out", str(tmp_path)]) == 0
    text = capsys.readouterr().out
    assert text.startswith("e-scooter commute through the SSP system (libcosim")
    for key in ("comfort.index", "health.index", "feet.awz_rms", "feet.vdv_z", "rear tyre"):
        assert key in text
    table = np.genfromtxt(tmp_path / "commute.csv", delimiter=",", names=True)
    assert len(table) == 500
    assert table["time"][-1] == pytest.approx(5.0)
    # the verdict's last comfort line is the CSV's last comfort.index, as printed
    final = f"{table['scootercomfortindex'][-1]:10.3f} m/s2 at the end"
    assert final in text
    png = (tmp_path / "commute.png").read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 20_000
