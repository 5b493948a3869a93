"""Ride runners: the same FMU ride through several FMI 2.0 co-simulation masters.

Every runner takes a `Scenario` and a list of variable names and returns a `Result`: a dict
name -> numpy array, with "time" holding the communication points. Communication points are
t_n = n * step (as fmpy's simulate_fmu computes them); libcosim works in integer nanoseconds.
"""

from __future__ import annotations

import csv
import json
import math
import subprocess
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from fmpy import simulate_fmu

from escooter_tools.fmu import Model
from escooter_tools.paths import FMU, ROOT

FMU_PATH = FMU

Result = dict[str, np.ndarray]
InputFn = Callable[[float], dict[str, float]]


@dataclass(frozen=True)
class Scenario:
    """A ride: duration, communication step, start values and optional input signals."""

    name: str
    stop_time: float
    step: float
    start_values: dict[str, object] = field(default_factory=dict)
    inputs: InputFn | None = None

    @property
    def n_steps(self) -> int:
        return int(round(self.stop_time / self.step))

    def times(self) -> np.ndarray:
        """Communication points t_n = n * step, n = 0..n_steps."""
        return np.array([n * self.step for n in range(self.n_steps + 1)])

    def input_values(self, t: float) -> dict[str, float]:
        return self.inputs(t) if self.inputs else {}


def sine_road_varying_speed(t: float) -> dict[str, float]:
    """External road 0.01*sin(2*pi*t) m and a speed swinging 15..25 km/h."""
    return {
        "road_height": 0.01 * math.sin(2 * math.pi * t),
        "speed": (20.0 + 5.0 * math.sin(2 * math.pi * t / 7.0)) / 3.6,
    }


BUILTIN_ROAD = Scenario("builtin-road", stop_time=30.0, step=0.01)
EXTERNAL_INPUTS = Scenario("external-inputs", stop_time=30.0, step=0.01,
                           inputs=sine_road_varying_speed)
SCENARIOS = [BUILTIN_ROAD, EXTERNAL_INPUTS]


# --------------------------------------------------------------------------- model description

def variable_types(fmu: Path) -> dict[str, str]:
    """name -> FMI type ('Real', 'Integer', 'Boolean', 'Enumeration', 'String')."""
    with Model(fmu) as model:
        return {name: str(v.type) for name, v in model.variables.items()}


def output_names(fmu: Path) -> list[str]:
    with Model(fmu) as model:
        return model.names("output")


# --------------------------------------------------------------------------- (a) simulate_fmu

def input_signals(scenario: Scenario) -> np.ndarray | None:
    """The scenario's inputs sampled at every communication point, as fmpy wants them."""
    if scenario.inputs is None:
        return None
    times = scenario.times()
    names = list(scenario.input_values(0.0))
    rows = [(t, *scenario.input_values(t).values()) for t in times]
    return np.array(rows, dtype=[("time", np.float64)] + [(n, np.float64) for n in names])


def run_simulate_fmu(fmu: Path, scenario: Scenario, names: Sequence[str]) -> Result:
    res = simulate_fmu(str(fmu), stop_time=scenario.stop_time, output_interval=scenario.step,
                       start_values=dict(scenario.start_values), input=input_signals(scenario),
                       output=list(names))
    return {n: np.asarray(res[n], dtype=float) for n in ["time", *names]}


# --------------------------------------------------------------------------- (b) FMU2Slave loop

class LowLevelMaster:
    """fmpy's FMU2Slave driven by hand (through escooter_tools.fmu), with switches for
    awkward-but-legal master habits."""

    def __init__(self, fmu: Path):
        self.model = Model(fmu)
        self.md = self.model.md
        self.vars = self.model.variables
        self.instance = self.model.instantiate()
        self.slave = self.instance.slave

    def close(self) -> None:
        self.instance.free()
        self.model.close()

    def __enter__(self) -> LowLevelMaster:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def set(self, values: Mapping[str, Any]) -> None:
        self.instance.set(values)

    def get(self, names: Sequence[str]) -> list[float]:
        return self.instance.get(names)

    def initialize(self, scenario: Scenario, set_stop_time: bool = True,
                   read_in_init: Sequence[str] = ()) -> list[float]:
        """setupExperiment / start values / init mode with inputs; returns the `read_in_init`
        values read inside initialization mode."""
        self.slave.setupExperiment(startTime=0.0,
                                   stopTime=scenario.stop_time if set_stop_time else None)
        self.set(scenario.start_values)
        self.slave.enterInitializationMode()
        self.set(scenario.input_values(0.0))
        in_init = self.get(read_in_init)
        self.slave.exitInitializationMode()
        return in_init

    def run(self, scenario: Scenario, names: Sequence[str], set_stop_time: bool = True,
            extra_step: float = 0.0) -> Result:
        """One ride; with `extra_step` > 0 a last tiny step past stop_time is appended."""
        self.initialize(scenario, set_stop_time=set_stop_time)
        times = list(scenario.times())
        rows = [self.get(names)]
        for t0, t1 in zip(times[:-1], times[1:]):
            self.set(scenario.input_values(t0))
            self.slave.doStep(currentCommunicationPoint=t0, communicationStepSize=t1 - t0)
            rows.append(self.get(names))
        if extra_step > 0.0:
            self.slave.doStep(currentCommunicationPoint=times[-1], communicationStepSize=extra_step)
            times.append(times[-1] + extra_step)
            rows.append(self.get(names))
        self.slave.terminate()
        return to_result(times, names, rows)

    def reset(self) -> None:
        self.slave.reset()


def to_result(times: Sequence[float], names: Sequence[str],
              rows: Sequence[Sequence[float]]) -> Result:
    table = np.asarray(rows, dtype=float).reshape(len(rows), len(names))
    out = {"time": np.asarray(times, dtype=float)}
    out.update({n: table[:, j] for j, n in enumerate(names)})
    return out


def run_fmu2slave(fmu: Path, scenario: Scenario, names: Sequence[str]) -> Result:
    with LowLevelMaster(fmu) as master:
        return master.run(scenario, names)


# --------------------------------------------------------------------------- (c) libcosim

NS = 1_000_000_000


def run_libcosim(fmu: Path, scenario: Scenario, names: Sequence[str]) -> Result:
    """libcosim's fixed-step master. Its last-value observer only sees values after a step,
    so the result starts at the first communication point after the start time."""
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimManipulator import CosimManipulator
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    log_output_level(CosimLogLevel.WARNING)
    step_ns = int(round(scenario.step * NS))
    execution = CosimExecution.from_step_size(step_size=step_ns)
    slave = CosimLocalSlave(fmu_path=str(fmu), instance_name="escooter")
    index = execution.add_local_slave(local_slave=slave)
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer=observer)
    manipulator = CosimManipulator.create_override()
    execution.add_manipulator(manipulator=manipulator)

    variables = {v.name.decode(): (v.reference, CosimVariableType(v.type))
                 for v in execution.slave_variables(index)}
    initial = {CosimVariableType.REAL: execution.real_initial_value,
               CosimVariableType.INTEGER: execution.integer_initial_value,
               CosimVariableType.BOOLEAN: execution.boolean_initial_value}
    for name, value in {**scenario.start_values, **scenario.input_values(0.0)}.items():
        ref, kind = variables[name]
        assert initial[kind](index, ref, value), f"libcosim: cannot set initial {name}"

    getters = {CosimVariableType.REAL: observer.last_real_values,
               CosimVariableType.INTEGER: observer.last_integer_values,
               CosimVariableType.BOOLEAN: observer.last_boolean_values}

    def read() -> list[float]:
        return [float(getters[variables[n][1]](index, [variables[n][0]])[0]) for n in names]

    def override_inputs(t: float) -> None:
        for name, value in scenario.input_values(t).items():
            assert manipulator.slave_real_values(index, [variables[name][0]], [value])

    times, rows = [], []
    for n in range(scenario.n_steps):
        if n > 0:  # the start-time inputs went in as initial values
            override_inputs(n * scenario.step)
        assert execution.step(), "libcosim: step failed"
        times.append((n + 1) * step_ns / NS)
        rows.append(read())
    return to_result(times, names, rows)


# --------------------------------------------------------------------------- (e) ecospy

class EcosMaster:
    """ecospy (Python binding of the Ecos co-simulation engine, libecosc) with our FMU as its
    only model. Ecos is a fixed-step master: the step size is fixed when the simulation is
    created, it never gives the FMU a stop time (fmi2SetupExperiment with stopTimeDefined =
    false), and its clock is the running sum t += step. Values set with `set_real` & co. are
    cached and written to the FMU right before its next fmi2DoStep (or, before `init()`,
    inside initialization mode); values read come from a cache refreshed after every step."""

    def __init__(self, fmu: Path, step: float, instance: str = "escooter"):
        from ecospy import EcosLib, EcosSimulation, EcosSimulationStructure

        EcosLib.set_log_level("warn")
        self.instance = instance
        self.types = variable_types(fmu)
        with EcosSimulationStructure() as structure:
            structure.add_model(instance, str(fmu))
            self.sim = EcosSimulation(structure=structure, step_size=step)
        self._set = {"Real": self.sim.set_real, "Integer": self.sim.set_integer,
                     "Enumeration": self.sim.set_integer, "Boolean": self.sim.set_bool}
        self._get = {"Real": self.sim.get_real, "Integer": self.sim.get_integer,
                     "Enumeration": self.sim.get_integer, "Boolean": self.sim.get_bool}

    def close(self) -> None:
        self.sim.free()

    def __enter__(self) -> EcosMaster:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def ident(self, name: str) -> str:
        return f"{self.instance}::{name}"

    def set(self, values: Mapping[str, Any]) -> None:
        for name, value in values.items():
            kind = self.types[name]
            cast = float if kind == "Real" else bool if kind == "Boolean" else int
            self._set[kind](self.ident(name), cast(value))

    def get(self, names: Sequence[str]) -> list[float]:
        return [float(self._get[self.types[n]](self.ident(n))) for n in names]

    def run(self, scenario: Scenario, names: Sequence[str]) -> Result:
        """One ride: start values and the start-time inputs go in before `init()` (so in
        initialization mode), then the inputs at t_n before each step from t_n."""
        self.set({**scenario.start_values, **scenario.input_values(0.0)})
        assert self.sim.init(), "ecospy: init failed"
        times, rows = [self.sim.get_time()], [self.get(names)]
        for n in range(scenario.n_steps):
            if n > 0:
                self.set(scenario.input_values(n * scenario.step))
            times.append(self.sim.step())
            rows.append(self.get(names))
        self.sim.terminate()
        return to_result(times, names, rows)

    def reset(self) -> None:
        self.sim.reset()


def run_ecospy(fmu: Path, scenario: Scenario, names: Sequence[str]) -> Result:
    with EcosMaster(fmu, scenario.step) as master:
        return master.run(scenario, names)


# --------------------------------------------------------------------------- (d) Rust fmi crate

def fmi_master_binary() -> Path:
    """Build `examples/fmi_master.rs` (dev profile: the master is tiny, the FMU is release)
    and return its path; honours CARGO_TARGET_DIR."""
    proc = subprocess.run(
        ["cargo", "build", "--quiet", "--example", "fmi_master", "--message-format=json"],
        cwd=ROOT, check=True, capture_output=True, text=True)
    for line in proc.stdout.splitlines():
        msg = json.loads(line)
        if msg.get("reason") == "compiler-artifact" and msg.get("executable") \
                and msg["target"]["name"] == "fmi_master":
            return Path(msg["executable"])
    raise RuntimeError("cargo did not report the fmi_master executable")


def write_inputs_csv(path: Path, scenario: Scenario) -> None:
    signals = input_signals(scenario)
    assert signals is not None, f"{scenario.name} has no inputs"
    with open(path, "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(signals.dtype.names or ())
        writer.writerows([[repr(float(x)) for x in row] for row in signals])


def read_csv(path: Path) -> Result:
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], np.array(rows[1:], dtype=float)
    return {name: body[:, j] for j, name in enumerate(header)}


def run_rust_fmi(fmu: Path, scenario: Scenario, names: Sequence[str], workdir: Path,
                 binary: Path | None = None) -> Result:
    binary = binary or fmi_master_binary()
    out = workdir / f"rust-{scenario.name}.csv"
    cmd = [str(binary), str(fmu), repr(scenario.stop_time), repr(scenario.step), str(out),
           "--outputs", ",".join(names)]
    if scenario.inputs is not None:
        inputs_csv = workdir / f"inputs-{scenario.name}.csv"
        write_inputs_csv(inputs_csv, scenario)
        cmd += ["--input", str(inputs_csv)]
    cmd += [f"{k}={v}" for k, v in scenario.start_values.items()]
    subprocess.run(cmd, check=True)
    return read_csv(out)


# --------------------------------------------------------------------------- comparison

RTOL = 1e-9
ATOL = 1e-12


def on_common_times(a: Result, b: Result) -> tuple:
    """Index arrays selecting the communication points present in both results (matched to
    the nanosecond: libcosim's integer-nanosecond clock vs n * step)."""
    keys_b = {int(round(t * NS)): j for j, t in enumerate(b["time"])}
    pairs = [(i, keys_b[k]) for i, t in enumerate(a["time"])
             if (k := int(round(t * NS))) in keys_b]
    ia, ib = zip(*pairs) if pairs else ((), ())
    return np.array(ia, dtype=int), np.array(ib, dtype=int)


def relative_differences(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """|x - y| / max(|x|, |y|), 0 where x == y (equal infinities too) or |x - y| <= ATOL;
    NaN anywhere counts as an infinite difference."""
    with np.errstate(invalid="ignore"):
        diff = np.where(x == y, 0.0, np.abs(x - y))
        scale = np.maximum(np.abs(x), np.abs(y))
        rel = np.where(diff <= ATOL, 0.0, diff / np.where(scale > 0, scale, 1.0))
    return np.where(np.isnan(x) | np.isnan(y) | np.isnan(rel), np.inf, rel)


def max_rel_disagreement(a: Result, b: Result, names: Sequence[str]) -> tuple:
    """(worst relative difference, variable, time) over the common communication points."""
    ia, ib = on_common_times(a, b)
    worst: tuple[float, str | None, float | None] = (0.0, None, None)
    for name in names:
        rel = relative_differences(a[name][ia], b[name][ib])
        k = int(np.argmax(rel)) if rel.size else 0
        if rel.size and rel[k] > worst[0]:
            worst = (float(rel[k]), name, float(a["time"][ia][k]))
    return worst


def mismatches(a: Result, b: Result, names: Sequence[str]) -> list[str]:
    """Human-readable list of the variables where the results disagree beyond RTOL / ATOL."""
    ia, ib = on_common_times(a, b)
    problems = []
    for name in names:
        x, y = a[name][ia], b[name][ib]
        bad = relative_differences(x, y) > RTOL
        if bad.any():
            k = int(np.flatnonzero(bad)[0])
            problems.append(f"{name}: {int(bad.sum())} points differ, first at "
                            f"t={a['time'][ia][k]!r}: {x[k]!r} vs {y[k]!r}")
    return problems
