"""A Model Exchange master of our own: SUNDIALS CVODE (scikit-sundae) driving fmpy's FMU2Model
or FMU3Model, set up as fmusim's `--solver cvode` is (Reference-FMUs fmusim/FMICVode.c,
FMI2MESimulation.c, FMI3MESimulation.c):

- BDF, dense linear solver with CVODE's own difference-quotient Jacobian, no maximum step, CVODE's
  other defaults (500 steps per call, 3 Newton iterations);
- rtol = the tolerance (1e-4 if none), abstol = nominal x rtol per state;
- root finding on every event indicator, in both directions;
- the next communication point is the next output point, input event or time event
  (nextEventTime), whichever comes first; completedIntegratorStep after each;
- the event iteration of the FMI 2 / FMI 3 ME state machine after a state, time, input or step
  event, and CVODE re-initialised (CVodeReInit) only when the FMU reports changed values or
  nominals of its continuous states.

Two differences from fmusim, both so that discontinuities are handled as the standard asks:
CVODE gets the time and input events as its stop time (fmusim lets it step past them and
interpolates back, integrating on the pre-event equations), and the inputs are set before every
right-hand side evaluation too (fmusim sets them only in the root function).

Inputs are constant start values or an `InputTable` (time, value columns) interpolated linearly
as fmusim does; a repeated time is a jump, an input event. The result names whether the ride
finished, the solver's message if not, the final values of the requested variables and, on
request, their time series at the output points. `reset_every_event` re-initialises CVODE
after every event, as fmpy's CVode does (a diagnosis: not what fmusim does).

Command line: `cvode_master.py FMU --stop-time 3 --rtol 1e-8 --start road.phi0=2e-6 --json`.
"""

from __future__ import annotations

import argparse
import contextlib
import ctypes
import io
import json
import math
import shutil
import sys
import tempfile
import time as clock
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Protocol

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from sksundae.cvode import CVODE  # type: ignore[import-untyped]

EPSILON = 1e-5
"""fmusim's FMIIsClose: absolute, then relative."""

DEFAULT_RTOL = 1e-4
"""fmusim's tolerance when none is given."""

DOUBLE_P = ctypes.POINTER(ctypes.c_double)


def is_close(a: float, b: float) -> bool:
    if not (math.isfinite(a) and math.isfinite(b)):
        return False
    return abs(a - b) <= EPSILON or abs(a - b) <= EPSILON * max(abs(a), abs(b))


def pointer(array: np.ndarray) -> Any:
    return array.ctypes.data_as(DOUBLE_P)


# --------------------------------------------------------------------------- inputs

@dataclass(frozen=True)
class InputTable:
    """Continuous inputs as a table: `times` increasing (a repeated time is a jump), one row of
    `values` per time, one column per name. Read as fmusim's FMIApplyInput reads a CSV."""

    names: tuple[str, ...]
    times: tuple[float, ...]
    values: tuple[tuple[float, ...], ...]

    def __post_init__(self) -> None:
        if len(self.times) < 2 or len(self.times) != len(self.values):
            raise ValueError("an input table needs two rows or more, one per time")
        if any(b < a for a, b in zip(self.times, self.times[1:])):
            raise ValueError("input times must not decrease")
        if any(len(row) != len(self.names) for row in self.values):
            raise ValueError("one value per name in every row")

    def at(self, t: float, after_event: bool = False) -> list[float]:
        """Linear interpolation in the row whose interval holds t; at a jump the row before it,
        or after it once the event is handled (`after_event`)."""
        n = len(self.times)
        row = 0
        while row < n - 1:
            nxt = self.times[row + 1]
            if (nxt > t) if after_event else (nxt >= t):
                break
            row += 1
        if row >= n - 1:
            return list(self.values[-1])
        t0, t1 = self.times[row], self.times[row + 1]
        v0, v1 = self.values[row], self.values[row + 1]
        if t1 == t0:
            return list(v1 if after_event else v0)
        w = (t - t0) / (t1 - t0)
        return [a + w * (b - a) for a, b in zip(v0, v1)]

    def next_event(self, t: float) -> float:
        """The first jump not before t (FMINextInputEvent for continuous inputs)."""
        for t0, t1 in zip(self.times, self.times[1:]):
            if t > t1 or is_close(t, t1):
                continue
            if t0 == t1:
                return t0
        return math.inf

    def csv(self) -> str:
        """The table as fmusim's --input-file reads it."""
        lines = [",".join(("time", *self.names))]
        lines += [",".join(repr(float(x)) for x in (t, *row))
                  for t, row in zip(self.times, self.values)]
        return "\n".join(lines) + "\n"

    def signals(self) -> np.ndarray:
        """The table as fmpy's simulate_fmu(input=...) takes it."""
        dtype = [("time", np.float64)] + [(n, np.float64) for n in self.names]
        return np.array([(t, *row) for t, row in zip(self.times, self.values)], dtype=dtype)


def speed_table(points: Sequence[tuple[float, float]]) -> InputTable:
    """(time, speed) pairs as an input table of `speed`."""
    return InputTable(("speed",), tuple(float(t) for t, _ in points),
                      tuple((float(v),) for _, v in points))


# --------------------------------------------------------------------------- FMI adapters

class ModelExchange(Protocol):
    """What the master calls: an FMU's Model Exchange interface, FMI 2 or FMI 3 alike."""

    nx: int
    nz: int
    needs_completed_step: bool
    log: list[str]

    def set(self, values: Mapping[str, Any]) -> None: ...
    def get(self, names: Sequence[str]) -> dict[str, float]: ...
    def initialize(self, start_time: float, stop_time: float,
                   tolerance: float | None) -> None: ...
    def exit_initialization(self) -> None: ...
    def update_discrete_states(self) -> tuple[bool, bool, bool, bool, bool, float]: ...
    def enter_continuous_time_mode(self) -> None: ...
    def enter_event_mode(self) -> None: ...
    def completed_integrator_step(self) -> tuple[bool, bool]: ...
    def set_time(self, t: float) -> None: ...
    def set_states(self, x: np.ndarray) -> None: ...
    def get_states(self, x: np.ndarray) -> None: ...
    def get_nominals(self, x: np.ndarray) -> None: ...
    def get_derivatives(self, dx: np.ndarray) -> None: ...
    def get_event_indicators(self, z: np.ndarray) -> None: ...
    def terminate(self) -> None: ...
    def free(self) -> None: ...


class Fmu:
    """The calls the master makes, over fmpy's FMU2Model or FMU3Model; log messages collected."""

    def __init__(self, path: Path, instance_name: str = "escooter") -> None:
        self.md = read_model_description(str(path))
        if self.md.modelExchange is None:
            raise ValueError(f"{path}: no Model Exchange interface")
        self.version = int(self.md.fmiVersion[0])
        self.unzipdir = extract(str(path), unzipdir=tempfile.mkdtemp(prefix="cvode-master-"))
        self.variables = {v.name: v for v in self.md.modelVariables}
        self.log: list[str] = []
        self.nx = int(self.md.numberOfContinuousStates)
        self.nz = int(self.md.numberOfEventIndicators)
        self.needs_completed_step = self._needs_completed_step()
        kwargs = dict(guid=self.md.guid, unzipDirectory=self.unzipdir,
                      modelIdentifier=self.md.modelExchange.modelIdentifier,
                      instanceName=instance_name)
        if self.version == 2:
            from fmpy.fmi2 import FMU2Model
            self.fmu: Any = FMU2Model(**kwargs)
            self.fmu.instantiate(callbacks=self._fmi2_callbacks())
        else:
            from fmpy.fmi3 import FMU3Model
            self.fmu = FMU3Model(**kwargs)
            self.fmu.instantiate(logMessage=self._fmi3_logger)
        self._freed = False

    def _needs_completed_step(self) -> bool:
        me = self.md.modelExchange
        if self.version == 2:
            return not bool(me.completedIntegratorStepNotNeeded)
        return bool(me.needsCompletedIntegratorStep)

    def _fmi2_callbacks(self) -> Any:
        from fmpy.fmi2 import (
            calloc,
            fmi2CallbackAllocateMemoryTYPE,
            fmi2CallbackFreeMemoryTYPE,
            fmi2CallbackFunctions,
            fmi2CallbackLoggerTYPE,
            free,
        )
        from fmpy.logging import addLoggerProxy

        def logger(env: Any, name: bytes, status: int, category: bytes, message: bytes) -> None:
            self.log.append(f"[{status}] {message.decode(errors='replace')}")

        callbacks = fmi2CallbackFunctions()
        callbacks.logger = fmi2CallbackLoggerTYPE(logger)
        callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        addLoggerProxy(ctypes.byref(callbacks))
        self._keep = (logger, callbacks)  # the FMU holds pointers to both
        return callbacks

    def _fmi3_logger(self, env: Any, status: int, category: bytes, message: bytes) -> None:
        self.log.append(f"[{status}] {message.decode(errors='replace')}")

    # values by name ------------------------------------------------------------------

    def _accessor(self, kind: str, name: str) -> tuple[Callable[..., Any], int]:
        var = self.variables[name]
        vtype = str(var.type)
        if vtype == "Enumeration":
            vtype = "Integer" if self.version == 2 else "Int64"
        return getattr(self.fmu, kind + vtype), int(var.valueReference)

    def set(self, values: Mapping[str, Any]) -> None:
        for name, value in values.items():
            setter, vr = self._accessor("set", name)
            setter([vr], [value])

    def get(self, names: Sequence[str]) -> dict[str, float]:
        out = {}
        for name in names:
            getter, vr = self._accessor("get", name)
            out[name] = float(getter([vr])[0])
        return out

    # the state machine ---------------------------------------------------------------

    def initialize(self, start_time: float, stop_time: float,
                   tolerance: float | None) -> None:
        """setupExperiment and enterInitializationMode (FMI 2), or the latter (FMI 3); the
        tolerance is defined only when given (as fmusim: only when > 0)."""
        if self.version == 2:
            self.fmu.setupExperiment(tolerance=tolerance, startTime=start_time,
                                     stopTime=stop_time)
            self.fmu.enterInitializationMode()
        else:
            self.fmu.enterInitializationMode(tolerance=tolerance, startTime=start_time,
                                             stopTime=stop_time)

    def exit_initialization(self) -> None:
        self.fmu.exitInitializationMode()

    def update_discrete_states(self) -> tuple[bool, bool, bool, bool, bool, float]:
        """(again, terminate, nominals changed, values changed, next time defined, next time)
        from fmi2NewDiscreteStates or fmi3UpdateDiscreteStates."""
        if self.version == 2:
            info = self.fmu.newDiscreteStates()
        else:
            info = self.fmu.updateDiscreteStates()
        return (bool(info[0]), bool(info[1]), bool(info[2]), bool(info[3]), bool(info[4]),
                float(info[5]))

    def enter_continuous_time_mode(self) -> None:
        self.fmu.enterContinuousTimeMode()

    def enter_event_mode(self) -> None:
        self.fmu.enterEventMode()

    def completed_integrator_step(self) -> tuple[bool, bool]:
        """(enter event mode, terminate)."""
        event, terminate = self.fmu.completedIntegratorStep(True)
        return bool(event), bool(terminate)

    def set_time(self, t: float) -> None:
        self.fmu.setTime(t)

    def set_states(self, x: np.ndarray) -> None:
        self.fmu.setContinuousStates(pointer(x), self.nx)

    def get_states(self, x: np.ndarray) -> None:
        self.fmu.getContinuousStates(pointer(x), self.nx)

    def get_nominals(self, x: np.ndarray) -> None:
        self.fmu.getNominalsOfContinuousStates(pointer(x), self.nx)

    def get_derivatives(self, dx: np.ndarray) -> None:
        if self.version == 2:
            self.fmu.getDerivatives(pointer(dx), self.nx)
        else:
            self.fmu.getContinuousStateDerivatives(pointer(dx), self.nx)

    def get_event_indicators(self, z: np.ndarray) -> None:
        self.fmu.getEventIndicators(pointer(z), self.nz)

    def terminate(self) -> None:
        self.fmu.terminate()

    def free(self) -> None:
        if not self._freed:
            self._freed = True
            with contextlib.suppress(Exception):
                self.fmu.freeInstance()
            shutil.rmtree(self.unzipdir, ignore_errors=True)


# --------------------------------------------------------------------------- the ride

@dataclass
class Ride:
    """The outcome of one ride."""

    finished: bool
    time: float
    """The time reached (stop time when finished)."""
    message: str
    """Why the ride stopped early ('' when it finished)."""
    values: dict[str, float]
    """The requested variables at `time`."""
    series: dict[str, np.ndarray] | None = None
    """'time' and the requested variables at every output point reached, on request."""
    stats: dict[str, int] = field(default_factory=dict)
    """Counts: rhs evaluations, Jacobians, state/time/input/step events, solver resets."""
    wall: float = 0.0


class SolverFailure(Exception):
    def __init__(self, message: str, time: float | None = None) -> None:
        super().__init__(message)
        self.time = time


class CvodeMaster:
    """One ride of one FMU under CVODE; see the module doc for the set-up."""

    def __init__(self, fmu: Path, stop_time: float, rtol: float | None = None,
                 output_interval: float = 1e-3, start_values: Mapping[str, Any] | None = None,
                 inputs: InputTable | None = None, outputs: Sequence[str] = (),
                 record: bool = False, stop_at_events: bool = True,
                 reset_every_event: bool = False) -> None:
        self.path = Path(fmu)
        self.stop_time = stop_time
        self.tolerance = rtol
        self.rtol = rtol if rtol and rtol > 0 else DEFAULT_RTOL
        self.output_interval = output_interval
        self.start_values = dict(start_values or {})
        self.inputs = inputs
        self.outputs = list(outputs)
        self.record = record
        self.stop_at_events = stop_at_events
        self.reset_every_event = reset_every_event
        self.stats = {"rhs": 0, "jacobians": 0, "state_events": 0, "time_events": 0,
                      "input_events": 0, "step_events": 0, "resets": 0}

    # inputs ------------------------------------------------------------------------

    def _apply_inputs(self, fmu: ModelExchange, t: float, after_event: bool = False) -> None:
        if self.inputs is not None:
            fmu.set(dict(zip(self.inputs.names, self.inputs.at(t, after_event))))

    def _next_input_event(self, t: float) -> float:
        return self.inputs.next_event(t) if self.inputs is not None else math.inf

    # CVODE ------------------------------------------------------------------------

    def _solver(self, fmu: ModelExchange) -> tuple[CVODE, np.ndarray]:
        nx = max(fmu.nx, 1)  # fmusim's dummy state of a model without states
        x = np.zeros(nx)
        nominals = np.ones(nx)
        if fmu.nx > 0:
            fmu.get_states(x)
            fmu.get_nominals(nominals)
        else:
            x[0] = 1.0

        def rhs(t: float, y: np.ndarray, yp: np.ndarray) -> None:
            self.stats["rhs"] += 1
            fmu.set_time(t)
            if fmu.nx == 0:
                yp[0] = 0.0
                return
            self._apply_inputs(fmu, t)
            fmu.set_states(y)
            fmu.get_derivatives(yp)

        def roots(t: float, y: np.ndarray, z: np.ndarray) -> None:
            fmu.set_time(t)
            self._apply_inputs(fmu, t)
            if fmu.nx > 0:
                fmu.set_states(y)
            fmu.get_event_indicators(z)

        options: dict[str, Any] = dict(method="BDF", linsolver="dense", rtol=self.rtol,
                                       atol=nominals * self.rtol, max_step=0.0)
        if fmu.nz > 0:
            roots.terminal = [True] * fmu.nz  # type: ignore[attr-defined]
            roots.direction = [0] * fmu.nz  # type: ignore[attr-defined]
            options.update(eventsfn=roots, num_events=fmu.nz)
        self._roots = roots if fmu.nz > 0 else None
        solver = CVODE(rhs, **options)
        return solver, x

    def _start(self, solver: CVODE, t: float, x: np.ndarray) -> None:
        res = solver.init_step(t, x)
        if not res.success:
            raise SolverFailure(f"CVodeInit at t = {t}: {res.message}")

    def _step(self, solver: CVODE, fmu: ModelExchange, t_next: float,
              stop: bool) -> tuple[float, bool]:
        """CVode to t_next (CV_NORMAL; t_next the stop time too with `stop`): the time
        reached and whether a root was found; the states reached are set in the FMU."""
        printed = io.StringIO()
        with contextlib.redirect_stdout(printed):
            res = solver.step(t_next, tstop=t_next if stop else None)
        self.stats["jacobians"] = int(res.njev)
        if self._roots is not None:
            # scikit-sundae keeps every root it saw and copies them all at each call
            for name in ("_i", "_t", "_y"):
                getattr(self._roots, name).clear()
        if not res.success:
            detail = " ".join(printed.getvalue().split())
            raise SolverFailure(f"CVode failed at t = {res.t!r}: {res.message}"
                                + (f" ({detail})" if detail else ""), float(res.t))
        if fmu.nx > 0:
            fmu.set_states(np.ascontiguousarray(res.y))
        return float(res.t), res.status == 2

    def _reset(self, solver: CVODE, fmu: ModelExchange, t: float) -> None:
        """FMICVodeReset: the FMU's states, CVodeReInit (the nominals fmusim reads again
        never reach CVODE, which copied the tolerances at CVodeSVtolerances)."""
        x = np.zeros(max(fmu.nx, 1))
        if fmu.nx > 0:
            fmu.get_states(x)
        else:
            x[0] = 1.0
        self.stats["resets"] += 1
        self._start(solver, t, x)

    # the simulation loop -----------------------------------------------------------

    def _sample(self, fmu: ModelExchange, t: float, rows: list[list[float]]) -> None:
        if self.record:
            values = fmu.get(self.outputs)
            rows.append([t, *(values[n] for n in self.outputs)])

    def _event_iteration(self, fmu: ModelExchange) -> tuple[bool, bool, bool, float]:
        """(terminate, reset solver, next time defined, next time)."""
        reset = False
        while True:
            again, terminate, nominals, values, defined, nxt = fmu.update_discrete_states()
            reset |= nominals or values
            if terminate or not again:
                return terminate, reset, defined, nxt

    def run(self, model: ModelExchange | None = None) -> Ride:
        """The ride, on `model` if given (else the FMU file, instantiated here); the model is
        terminated and freed at the end."""
        wall = clock.perf_counter()
        fmu = model if model is not None else Fmu(self.path)
        rows: list[list[float]] = []
        t = 0.0
        message = ""
        finished = False
        try:
            fmu.set(self.start_values)
            fmu.initialize(0.0, self.stop_time,
                           self.tolerance if self.tolerance and self.tolerance > 0 else None)
            self._apply_inputs(fmu, t)
            fmu.exit_initialization()
            terminate, _, defined, next_event = self._event_iteration(fmu)
            if terminate:
                raise SolverFailure("the FMU asked to terminate in the initial event iteration")
            fmu.enter_continuous_time_mode()
            solver, x = self._solver(fmu)
            self._start(solver, t, x)
            n_steps = 0
            self._sample(fmu, t, rows)
            while not (t > self.stop_time or is_close(t, self.stop_time)):
                regular = (n_steps + 1) * self.output_interval
                t_next = regular
                input_time = self._next_input_event(t)
                if t_next > input_time and not is_close(t_next, input_time):
                    t_next = input_time
                if defined and t_next > next_event and not is_close(t_next, next_event):
                    t_next = next_event
                if t_next > self.stop_time and not is_close(t_next, self.stop_time):
                    t_next = self.stop_time
                input_event = is_close(t_next, input_time)
                time_event = defined and is_close(t_next, next_event)
                stop = self.stop_at_events and (input_event or time_event)
                t, state_event = self._step(solver, fmu, t_next, stop)
                fmu.set_time(t)
                self._apply_inputs(fmu, t)
                if is_close(t, regular):
                    n_steps += 1
                step_event = False
                if fmu.needs_completed_step:
                    step_event, terminate = fmu.completed_integrator_step()
                    if terminate:
                        raise SolverFailure(f"the FMU asked to terminate at t = {t!r}")
                if input_event or time_event or state_event or step_event:
                    for name, flag in [("input_events", input_event),
                                       ("time_events", time_event),
                                       ("state_events", state_event),
                                       ("step_events", step_event)]:
                        self.stats[name] += int(bool(flag))
                    fmu.enter_event_mode()
                    if input_event:
                        self._apply_inputs(fmu, t, after_event=True)
                    terminate, reset, defined, next_event = self._event_iteration(fmu)
                    if terminate:
                        raise SolverFailure(f"the FMU asked to terminate at t = {t!r}")
                    fmu.enter_continuous_time_mode()
                    if reset or self.reset_every_event:
                        self._reset(solver, fmu, t)
                if is_close(t, regular):
                    self._sample(fmu, t, rows)
            finished = True
        except (SolverFailure, FMICallException) as exc:
            message = str(exc)
            if isinstance(exc, SolverFailure) and exc.time is not None:
                t = exc.time
            if isinstance(exc, FMICallException) and fmu.log:
                message += ": " + fmu.log[-1]
        values: dict[str, float] = {}
        with contextlib.suppress(FMICallException):
            values = fmu.get(self.outputs)
        with contextlib.suppress(FMICallException):
            fmu.terminate()
        fmu.free()
        series = None
        if self.record:
            table = np.array(rows, dtype=float).reshape(len(rows), len(self.outputs) + 1)
            series = {name: table[:, j] for j, name in enumerate(["time", *self.outputs])}
        return Ride(finished, t, message, values, series, dict(self.stats),
                    clock.perf_counter() - wall)


def simulate(fmu: Path, stop_time: float, rtol: float | None = None, **kwargs: Any) -> Ride:
    """One ride; keyword arguments as `CvodeMaster`."""
    return CvodeMaster(fmu, stop_time, rtol, **kwargs).run()


# --------------------------------------------------------------------------- command line

def parse_value(text: str) -> Any:
    lowered = text.lower()
    if lowered in ("true", "false"):
        return lowered == "true"
    try:
        return int(text)
    except ValueError:
        return float(text)


def read_table(path: Path) -> InputTable:
    lines = [ln.strip() for ln in path.read_text().splitlines() if ln.strip()]
    header = lines[0].split(",")
    rows = [[float(x) for x in ln.split(",")] for ln in lines[1:]]
    return InputTable(tuple(header[1:]), tuple(r[0] for r in rows), tuple(tuple(r[1:])
                                                                          for r in rows))


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("fmu", type=Path)
    parser.add_argument("--stop-time", type=float, required=True)
    parser.add_argument("--rtol", type=float, default=None)
    parser.add_argument("--output-interval", type=float, default=1e-3)
    parser.add_argument("--start", action="append", default=[], metavar="NAME=VALUE")
    parser.add_argument("--input-file", type=Path, help="CSV: time, then one column per input")
    parser.add_argument("--outputs", default="", help="comma-separated names")
    parser.add_argument("--json", action="store_true", help="print the result as JSON")
    args = parser.parse_args(argv)
    start = {k: parse_value(v) for k, v in (s.split("=", 1) for s in args.start)}
    inputs = read_table(args.input_file) if args.input_file else None
    outputs = [n for n in args.outputs.split(",") if n]
    ride = simulate(args.fmu, args.stop_time, args.rtol, output_interval=args.output_interval,
                    start_values=start, inputs=inputs, outputs=outputs)
    if args.json:
        print(json.dumps({"finished": ride.finished, "time": ride.time,
                          "message": ride.message, "values": ride.values,
                          "stats": ride.stats, "wall": ride.wall}))
    else:
        state = "finished" if ride.finished else f"stopped at t = {ride.time}: {ride.message}"
        print(f"{args.fmu.name}: {state} ({ride.wall:.2f} s)")
        for name, value in ride.values.items():
            print(f"  {name} = {value!r}")
    return 0 if ride.finished else 1


if __name__ == "__main__":
    sys.exit(main())
