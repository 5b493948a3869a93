"""The FMI 3.0 archive through fmpy: it validates; its Co-Simulation gives the FMI 2.0
archive's bits for the same ride (simulate_fmu, and FMU3Slave step by step against FMU2Slave),
with every doStep output argument set, enumerations through Int64 and FMU states that
resume; its Model Exchange gives FMI 2.0 Model Exchange's outputs under the same fmpy solver
(CVode, Euler) and, call by call, FMU3Model's states, derivatives, event indicators and
partial derivatives are FMU2Model's."""

from __future__ import annotations

import ctypes
import shutil
import zipfile
from pathlib import Path
from xml.etree import ElementTree

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Model, FMU2Slave
from fmpy.fmi3 import FMU3Model, FMU3Slave
from fmpy.validation import validate_fmu

import masters

RIDE = masters.Scenario("fmi3-ride", stop_time=10.0, step=0.01,
                        start_values={"road.phi0": 32e-6, "road.seed": 3},
                        inputs=masters.sine_road_varying_speed)
NX, NZ = 43, 2


def ptr(a: np.ndarray) -> ctypes._Pointer:
    """A float64 array as the C array an FMI function takes."""
    return a.ctypes.data_as(ctypes.POINTER(ctypes.c_double))


def test_fmpy_validate_finds_no_problem(fmu3):
    assert validate_fmu(str(fmu3)) == []
    md = read_model_description(str(fmu3))
    assert md.fmiVersion == "3.0"
    assert md.coSimulation is not None and md.modelExchange is not None
    assert md.modelExchange.modelIdentifier == md.coSimulation.modelIdentifier == "escooter"
    assert md.modelExchange.needsCompletedIntegratorStep
    # fmpy 0.3.32 reads FMI 2.0's spellings (providesDirectionalDerivative, ...FMUstate), so
    # the FMI 3.0 flags are read from the XML itself.
    with zipfile.ZipFile(fmu3) as z:
        me = ElementTree.fromstring(z.read("modelDescription.xml")).find("ModelExchange")
    assert me is not None
    assert me.get("providesDirectionalDerivatives") == me.get("providesAdjointDerivatives") \
        == "true"
    assert me.get("canGetAndSetFMUState") == me.get("canSerializeFMUState") == "false"
    assert (md.numberOfContinuousStates, md.numberOfEventIndicators) == (NX, NZ)
    assert [z.variable.name for z in md.eventIndicators] == ["tire.front_indicator",
                                                            "tire.rear_indicator"]
    assert md.coSimulation.canHandleVariableCommunicationStepSize
    # fmpy keeps FMI 2.0's attribute spelling for the FMI 3.0 flags.
    assert md.coSimulation.canGetAndSetFMUstate and md.coSimulation.canSerializeFMUstate
    assert not md.coSimulation.hasEventMode
    types = {v.name: v.type for v in md.modelVariables}
    assert types["road.amplitude"] == types["health.equation"] == "Enumeration"
    assert types["road.seed"] == "Int32" and types["feet.a_z"] == "Float64"


def test_same_names_defaults_and_units_as_fmi2(fmu, fmu3):
    v2 = {v.name: v for v in read_model_description(str(fmu)).modelVariables}
    v3 = {v.name: v for v in read_model_description(str(fmu3)).modelVariables}
    assert set(v3) == set(v2) | {"time"}
    for name, a in v2.items():
        b = v3[name]
        assert (a.valueReference, a.causality, a.variability, a.start) == \
            (b.valueReference, b.causality, b.variability, b.start), name
        assert units(a) == units(b), name


def units(v) -> tuple:
    """A variable's unit and display unit, its own or its declared type's."""
    t = v.declaredType
    return (v.unit or (t.unit if t else None), v.displayUnit or (t.displayUnit if t else None))


def test_simulate_fmu_is_bit_identical_to_fmi2(fmu, fmu3, outputs):
    a = masters.run_simulate_fmu(fmu, RIDE, outputs)
    b = masters.run_simulate_fmu(fmu3, RIDE, outputs)
    assert len(b["time"]) == RIDE.n_steps + 1
    for name in ["time", *outputs]:
        assert np.array_equal(a[name], b[name]), name
    assert np.any(a["feet.a_z"] != 0.0)


class Pair:
    """The same ride through FMU2Slave and FMU3Slave, call by call."""

    def __init__(self, fmu: Path, fmu3: Path, tmp: Path):
        self.md2, self.md3 = read_model_description(str(fmu)), read_model_description(str(fmu3))
        self.dirs = [extract(str(fmu), str(tmp / "fmi2")), extract(str(fmu3), str(tmp / "fmi3"))]
        self.s2 = FMU2Slave(guid=self.md2.guid, unzipDirectory=self.dirs[0],
                            modelIdentifier=self.md2.coSimulation.modelIdentifier,
                            instanceName="a")
        self.s3 = FMU3Slave(guid=self.md3.guid, unzipDirectory=self.dirs[1],
                            modelIdentifier=self.md3.coSimulation.modelIdentifier,
                            instanceName="b")
        self.v2 = {v.name: v for v in self.md2.modelVariables}
        self.v3 = {v.name: v for v in self.md3.modelVariables}
        self.s2.instantiate()
        self.s3.instantiate()

    def set(self, values: dict) -> None:
        for name, x in values.items():
            r2, r3 = [self.v2[name].valueReference], [self.v3[name].valueReference]
            kind = self.v3[name].type
            if kind == "Float64":
                self.s2.setReal(r2, [x])
                self.s3.setFloat64(r3, [x])
            elif kind == "Int32":
                self.s2.setInteger(r2, [x])
                self.s3.setInt32(r3, [x])
            elif kind == "Enumeration":
                self.s2.setInteger(r2, [x])
                self.s3.setInt64(r3, [x])
            else:
                self.s2.setBoolean(r2, [x])
                self.s3.setBoolean(r3, [x])

    def get(self, names: list[str]) -> tuple[list, list]:
        a, b = [], []
        for name in names:
            r2, r3 = [self.v2[name].valueReference], [self.v3[name].valueReference]
            kind = self.v3[name].type
            if kind == "Float64":
                a += self.s2.getReal(r2)
                b += self.s3.getFloat64(r3)
            elif kind == "Int32":
                a += self.s2.getInteger(r2)
                b += self.s3.getInt32(r3)
            elif kind == "Enumeration":
                a += self.s2.getInteger(r2)
                b += self.s3.getInt64(r3)
            else:
                a += self.s2.getBoolean(r2)
                b += self.s3.getBoolean(r3)
        return a, b

    def close(self) -> None:
        for s, d in zip((self.s2, self.s3), self.dirs):
            s.freeInstance()
            shutil.rmtree(d, ignore_errors=True)


def test_fmu3slave_step_by_step_is_bit_identical_to_fmu2slave(fmu, fmu3, outputs, tmp_path):
    p = Pair(fmu, fmu3, tmp_path)
    try:
        p.set({"road.phi0": 32e-6, "road.amplitude": 2, "health.equation": 2, "road.seed": 5})
        p.s2.setupExperiment(startTime=0.0, stopTime=20.0)
        p.s2.enterInitializationMode()
        p.s3.enterInitializationMode(startTime=0.0, stopTime=20.0)
        p.s2.exitInitializationMode()
        p.s3.exitInitializationMode()
        assert p.get(["road.amplitude", "health.equation"]) == ([2, 2], [2, 2])
        # Varying communication steps.
        t, k, pattern = 0.0, 0, [0.01, 0.02, 0.005, 0.1, 0.013]
        while t < 8.0:
            h = pattern[k % len(pattern)]
            p.set(masters.sine_road_varying_speed(t))
            a, b = p.get(outputs)
            assert a == b, f"t = {t}"
            p.s2.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            event, terminate, early, last = p.s3.doStep(currentCommunicationPoint=t,
                                                        communicationStepSize=h)
            assert (event, terminate, early) == (False, False, False)
            t += h
            assert last == pytest.approx(t, rel=1e-12, abs=1e-12)
            assert p.s3.getFloat64([0]) == [last], "time"
            k += 1
        a, b = p.get(outputs)
        assert a == b
        p.s2.terminate()
        p.s3.terminate()
    finally:
        p.close()


def test_fmu_state_resumes_and_serializes_like_fmi2(fmu, fmu3, outputs, tmp_path):
    p = Pair(fmu, fmu3, tmp_path)
    try:
        p.s2.setupExperiment(startTime=0.0)
        for s in (p.s2, p.s3):
            s.enterInitializationMode()
            s.exitInitializationMode()
        for n in range(200):
            p.s2.doStep(n * 0.01, 0.01)
            p.s3.doStep(n * 0.01, 0.01)
        state3 = p.s3.getFMUState()
        bytes3 = p.s3.serializeFMUState(state3)
        state2 = p.s2.getFMUState()
        assert bytes(p.s2.serializeFMUState(state2)) == bytes(bytes3)
        later = []
        for n in range(200, 300):
            p.s3.doStep(n * 0.01, 0.01)
            later.append(p.get(outputs)[1])
        # Back to t = 2 s from the serialized bytes, and the same ride again.
        p.s3.setFMUState(p.s3.deserializeFMUState(bytes3))
        again = []
        for n in range(200, 300):
            p.s3.doStep(n * 0.01, 0.01)
            again.append(p.get(outputs)[1])
        assert again == later
        p.s3.freeFMUState(state3)
        p.s2.freeFMUState(state2)
    finally:
        p.close()


def test_the_same_states_and_derivatives_as_fmi2(fmu, fmu3):
    """FMI 3.0's ContinuousStateDerivative list is FMI 2.0's Derivatives, state by state."""
    md2, md3 = read_model_description(str(fmu)), read_model_description(str(fmu3))
    pairs2 = [(d.variable.derivative.name, d.variable.name) for d in md2.derivatives]
    pairs3 = [(d.variable.derivative.name, d.variable.name) for d in md3.derivatives]
    assert len(pairs3) == NX
    assert pairs3 == pairs2
    assert pairs3[0] == ("body.z", "der(body.z)") and pairs3[36] == ("distance", "der(distance)")


ME_OUTPUTS_START = {"road.phi0": 32e-6, "tire.liftoff": True, "road.seed": 3}


def me_ride(path: Path, solver: str, outputs: list[str]) -> np.ndarray:
    """2 s of the CD road with lift-off under fmpy's solver, outputs every millisecond."""
    return simulate_fmu(str(path), fmi_type="ModelExchange", solver=solver, stop_time=2.0,
                        output_interval=1e-3, step_size=1e-3 if solver == "CVode" else 1e-4,
                        relative_tolerance=1e-8, start_values=ME_OUTPUTS_START,
                        output=outputs, record_events=False)


@pytest.mark.parametrize("solver", ["CVode", "Euler"])
def test_simulate_fmu_model_exchange_matches_fmi2(fmu, fmu3, outputs, solver):
    """Issue #17, point 5: FMI 3.0 Model Exchange matches FMI 2.0 Model Exchange under the same
    solver settings within 1e-9 (relative to max(1, |value|)), every output at every point."""
    a = me_ride(fmu, solver, outputs)
    b = me_ride(fmu3, solver, outputs)
    assert len(a) == len(b) == 2001
    worst = max(float(np.max(np.abs(a[n].astype(float) - b[n].astype(float))
                             / np.maximum(1.0, np.abs(a[n].astype(float)))))
                for n in outputs)
    print(f"{solver}: FMI 3.0 ME vs FMI 2.0 ME, {len(outputs)} outputs x {len(a)} points, "
          f"max difference {worst:.3e}")
    assert worst <= 1e-9
    contact = a["tire.front_contact"].astype(int)
    assert np.count_nonzero(np.diff(contact)) >= 2, "the ride has contact changes (events)"


class MePair:
    """The same ride through FMU2Model and FMU3Model, call by call."""

    def __init__(self, fmu: Path, fmu3: Path, tmp: Path):
        self.md2, self.md3 = read_model_description(str(fmu)), read_model_description(str(fmu3))
        self.dirs = [extract(str(fmu), str(tmp / "me2")), extract(str(fmu3), str(tmp / "me3"))]
        self.m2 = FMU2Model(guid=self.md2.guid, unzipDirectory=self.dirs[0],
                            modelIdentifier=self.md2.modelExchange.modelIdentifier,
                            instanceName="a")
        self.m3 = FMU3Model(guid=self.md3.guid, unzipDirectory=self.dirs[1],
                            modelIdentifier=self.md3.modelExchange.modelIdentifier,
                            instanceName="b")
        self.vr = {v.name: v.valueReference for v in self.md3.modelVariables}
        self.m2.instantiate()
        self.m3.instantiate()

    def states(self) -> tuple[np.ndarray, np.ndarray]:
        x2, x3 = np.zeros(NX), np.zeros(NX)
        self.m2.getContinuousStates(ptr(x2), NX)
        self.m3.getContinuousStates(ptr(x3), NX)
        return x2, x3

    def derivatives(self) -> tuple[np.ndarray, np.ndarray]:
        d2, d3 = np.zeros(NX), np.zeros(NX)
        self.m2.getDerivatives(ptr(d2), NX)
        self.m3.getContinuousStateDerivatives(ptr(d3), NX)
        return d2, d3

    def indicators(self) -> tuple[np.ndarray, np.ndarray]:
        z2, z3 = np.zeros(NZ), np.zeros(NZ)
        self.m2.getEventIndicators(ptr(z2), NZ)
        self.m3.getEventIndicators(ptr(z3), NZ)
        return z2, z3

    def close(self) -> None:
        for m, d in zip((self.m2, self.m3), self.dirs):
            m.freeInstance()
            shutil.rmtree(d, ignore_errors=True)


def test_fmu3model_call_by_call_is_fmu2model(fmu, fmu3, outputs, tmp_path):
    """Forward Euler through fmpy's low-level classes: FMU3Model's states, derivatives, event
    indicators, outputs and partial derivatives are FMU2Model's bits at every step, every
    output argument of fmi3UpdateDiscreteStates and fmi3CompletedIntegratorStep is set, and the
    contact changes are handled as events in both."""
    p = MePair(fmu, fmu3, tmp_path)
    try:
        assert p.m3.getNumberOfContinuousStates() == NX
        assert p.m3.getNumberOfEventIndicators() == NZ
        for name, x in ME_OUTPUTS_START.items():
            r = [p.vr[name]]
            if isinstance(x, bool):
                p.m2.setBoolean(r, [x])
                p.m3.setBoolean(r, [x])
            elif isinstance(x, int):
                p.m2.setInteger(r, [x])
                p.m3.setInt32(r, [x])
            else:
                p.m2.setReal(r, [x])
                p.m3.setFloat64(r, [x])
        p.m2.setupExperiment(startTime=0.0)
        p.m2.enterInitializationMode()
        p.m3.enterInitializationMode(startTime=0.0)
        p.m2.exitInitializationMode()
        p.m3.exitInitializationMode()
        info = p.m2.newDiscreteStates()
        # No update needed, no jump, the sample clock's first tick next.
        first = p.m3.updateDiscreteStates()
        assert first[:5] == (False, False, False, False, True) and first[5] > 0.0
        assert not info[0]
        p.m2.enterContinuousTimeMode()
        p.m3.enterContinuousTimeMode()
        kinds = {v.name: v.type for v in p.md3.modelVariables}
        real = [p.vr[n] for n in outputs if kinds[n] == "Float64"]
        h, events = 1e-4, 0
        z_before = p.indicators()[1]
        for k in range(5000):
            x2, x3 = p.states()
            d2, d3 = p.derivatives()
            assert np.array_equal(x2, x3) and np.array_equal(d2, d3), f"step {k}"
            t = (k + 1) * h
            p.m2.setTime(t)
            p.m3.setTime(t)
            p.m2.setContinuousStates(ptr(x2 + h * d2), NX)
            p.m3.setContinuousStates(ptr(x3 + h * d3), NX)
            tick2, tick3 = p.m2.completedIntegratorStep(), p.m3.completedIntegratorStep()
            assert tick2 == tick3 and not tick3[1]
            z2, z3 = p.indicators()
            assert np.array_equal(z2, z3)
            contact = bool(np.any((z3 > 0) != (z_before > 0)))
            events += contact
            if contact or tick3[0]:
                # A contact change, or a tick of the sample clock.
                p.m2.enterEventMode()
                p.m3.enterEventMode()
                info2 = p.m2.newDiscreteStates()
                info3 = p.m3.updateDiscreteStates()
                assert info3[4] and info3[5] == info2[5], (info2, info3)
                p.m2.enterContinuousTimeMode()
                p.m3.enterContinuousTimeMode()
            z_before = z3
            if k % 500 == 499:
                assert p.m2.getReal(real) == p.m3.getFloat64(real), f"t = {t}"
        assert events >= 2, events
        # Partial derivatives: the Jacobian along a seed over every state and input as FMI
        # 2.0's, and the adjoint against it: v'(J u) = (v'J) u.
        states = [p.vr[d.variable.derivative.name] for d in p.md3.derivatives]
        ders = [d.variable.valueReference for d in p.md3.derivatives]
        knowns = states + [p.vr["road_height"], p.vr["speed"]]
        seed = [float((7 * k + 3) % 11 - 5) for k in range(len(knowns))]
        j2 = p.m2.getDirectionalDerivative(ders, knowns, seed)
        j3 = p.m3.getDirectionalDerivative(ders, knowns, seed)
        assert j2 == j3
        v = [float((5 * i + 1) % 13 - 6) for i in range(NX)]
        # fmpy sizes the adjoint's sensitivity by the unknowns unless told: one per known.
        vj = p.m3.getAdjointDerivative(ders, knowns, v, nSensitivity=len(knowns))
        left, right = float(np.dot(v, j3)), float(np.dot(vj, seed))
        assert left == pytest.approx(right, rel=1e-12, abs=1e-9)
        p.m2.terminate()
        p.m3.terminate()
    finally:
        p.close()


def test_fmu3model_refuses_co_simulation_calls_and_fmu_states(fmu3, tmp_path):
    """A Model Exchange instance has no doStep and no FMU states (canGetAndSetFMUState =
    false), and says so through the logger."""
    md = read_model_description(str(fmu3))
    d = extract(str(fmu3), str(tmp_path / "me"))
    model = FMU3Model(guid=md.guid, unzipDirectory=d,
                      modelIdentifier=md.modelExchange.modelIdentifier, instanceName="me")
    messages = []
    model.instantiate(loggingOn=True,
                      logMessage=lambda env, status, cat, msg: messages.append(msg))
    try:
        model.enterInitializationMode()
        model.exitInitializationMode()
        with pytest.raises(FMICallException, match="fmi3GetFMUState"):
            model.getFMUState()
        assert any(b"fmi3GetFMUState" in m and b"Model Exchange" in m for m in messages), messages
    finally:
        model.freeInstance()
        shutil.rmtree(d, ignore_errors=True)


def ecospy_ride(path: Path, names: list[str], kinds: dict[str, str]) -> list[tuple]:
    from ecospy import EcosLib, EcosSimulation, EcosSimulationStructure

    EcosLib.set_log_level("warn")
    with EcosSimulationStructure() as structure:
        structure.add_model("scooter", str(path))
        sim = EcosSimulation(structure=structure, step_size=0.01)
    get = {"Real": sim.get_real, "Float64": sim.get_real, "Integer": sim.get_integer,
           "Int32": sim.get_integer, "Boolean": sim.get_bool}
    sim.set_real("scooter::speed", 4.0)
    assert sim.init()
    rows = []
    for _ in range(300):
        t = sim.step()
        rows.append((t, *(get[kinds[n]](f"scooter::{n}") for n in names)))
    sim.terminate()
    sim.free()
    return rows


def test_ecospy_rides_the_fmi3_archive_like_the_fmi2_one(fmu, fmu3, outputs):
    """ecospy loads FMI 3.0 Co-Simulation; it skips Enumeration variables (not read here)."""
    kinds3 = {v.name: v.type for v in read_model_description(str(fmu3)).modelVariables}
    kinds2 = {v.name: v.type for v in read_model_description(str(fmu)).modelVariables}
    a = ecospy_ride(fmu, outputs, kinds2)
    b = ecospy_ride(fmu3, outputs, kinds3)
    assert len(b) == 300 and b[-1][0] == pytest.approx(3.0)
    assert a == b
