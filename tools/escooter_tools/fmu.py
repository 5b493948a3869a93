"""Driving an FMI 2.0 co-simulation FMU through fmpy's low-level FMU2Slave API.

One wrapper for every Python tool and test of the project: `Model` reads the model description
and extracts the archive once; `Model.instantiate()` gives an `Instance` that sets and reads
variables by name (grouped by FMI type, one fmi2Set/Get call per type), initializes, steps and
frees. Start values in the model description are returned as Python numbers, so constants
such as the default parameters are read from the FMU instead of being typed in again.
"""

from __future__ import annotations

import shutil
import tempfile
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path
from types import TracebackType
from typing import Any

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

Value = float | int | bool

INTEGER_TYPES = ("Integer", "Enumeration")


def start_value(var: Any) -> Value | None:
    """A variable's start attribute as a Python number (None when it has none)."""
    if var.start is None:
        return None
    text = str(var.start)
    if var.type == "Real":
        return float(text)
    if var.type in INTEGER_TYPES:
        return int(text)
    if var.type == "Boolean":
        return text.lower() in ("true", "1")
    raise TypeError(f"{var.name}: unsupported type {var.type}")


class Model:
    """An FMU's model description and its files, extracted once (removed by close())."""

    def __init__(self, path: Path | str, unzipdir: Path | str | None = None) -> None:
        self.path = Path(path)
        self.md = read_model_description(str(self.path))
        if self.md.coSimulation is None:
            raise ValueError(f"{self.path}: not a co-simulation FMU")
        self._own_dir = unzipdir is None
        target = unzipdir if unzipdir is not None else tempfile.mkdtemp(prefix="escooter-fmu-")
        self.unzipdir: str = extract(str(self.path), unzipdir=str(target))
        self.variables: dict[str, Any] = {v.name: v for v in self.md.modelVariables}

    @property
    def guid(self) -> str:
        return str(self.md.guid)

    @property
    def identifier(self) -> str:
        return str(self.md.coSimulation.modelIdentifier)

    def names(self, *causalities: str) -> list[str]:
        """Variable names of the given causalities, in model-description order."""
        return [v.name for v in self.md.modelVariables if v.causality in causalities]

    def start(self, name: str) -> Value:
        """The start value of `name`; KeyError if it has none."""
        value = start_value(self.variables[name])
        if value is None:
            raise KeyError(f"{name} has no start value")
        return value

    def real_start(self, name: str) -> float:
        return float(self.start(name))

    def starts(self, *causalities: str) -> dict[str, Value]:
        """name -> start value of every variable of these causalities that has one."""
        out: dict[str, Value] = {}
        for name in self.names(*causalities):
            value = start_value(self.variables[name])
            if value is not None:
                out[name] = value
        return out

    def vrs(self, names: Iterable[str]) -> list[int]:
        return [int(self.variables[n].valueReference) for n in names]

    def instantiate(self, instance_name: str = "escooter", logging: bool = False) -> Instance:
        slave = FMU2Slave(guid=self.md.guid, unzipDirectory=self.unzipdir,
                          modelIdentifier=self.identifier, instanceName=instance_name)
        slave.instantiate(loggingOn=logging)
        return Instance(self, slave)

    def close(self) -> None:
        if self._own_dir:
            shutil.rmtree(self.unzipdir, ignore_errors=True)

    def __enter__(self) -> Model:
        return self

    def __exit__(self, kind: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        self.close()


class Instance:
    """One FMU2Slave instance of a `Model`; `slave` is fmpy's object for direct calls in hot
    loops (the benchmarks time doStep/getReal without a Python layer in between)."""

    def __init__(self, model: Model, slave: FMU2Slave) -> None:
        self.model = model
        self.slave = slave
        self._freed = False

    def _by_type(self, names: Iterable[str]) -> dict[str, list[tuple[int, str]]]:
        groups: dict[str, list[tuple[int, str]]] = {"Real": [], "Integer": [], "Boolean": []}
        for i, name in enumerate(names):
            var = self.model.variables[name]
            kind = "Integer" if var.type in INTEGER_TYPES else str(var.type)
            if kind not in groups:
                raise TypeError(f"{name}: unsupported type {var.type}")
            groups[kind].append((i, name))
        return groups

    def set(self, values: Mapping[str, object]) -> None:
        """Set variables by name: one fmi2SetReal/Integer/Boolean call per type present."""
        setters = {"Real": (self.slave.setReal, float), "Integer": (self.slave.setInteger, int),
                   "Boolean": (self.slave.setBoolean, bool)}
        for kind, items in self._by_type(values).items():
            if items:
                setter, cast = setters[kind]
                setter(self.model.vrs(n for _, n in items),
                       [cast(values[n]) for _, n in items])

    def get_values(self, names: Sequence[str]) -> dict[str, Value]:
        """name -> value with its FMI type (float, int or bool)."""
        getters = {"Real": (self.slave.getReal, float), "Integer": (self.slave.getInteger, int),
                   "Boolean": (self.slave.getBoolean, bool)}
        out: dict[str, Value] = {}
        for kind, items in self._by_type(names).items():
            if items:
                getter, cast = getters[kind]
                got = getter(self.model.vrs(n for _, n in items))
                out.update({n: cast(x) for (_, n), x in zip(items, got)})
        return {n: out[n] for n in names}

    def get(self, names: Sequence[str]) -> list[float]:
        """The values of `names` as floats, in their order (booleans as 0.0 / 1.0)."""
        values = self.get_values(names)
        return [float(values[n]) for n in names]

    def initialize(self, stop_time: float | None = None,
                   start_values: Mapping[str, object] | None = None,
                   start_time: float = 0.0) -> None:
        """Start values (Instantiated state), setupExperiment, enter and exit initialization."""
        if start_values:
            self.set(start_values)
        self.slave.setupExperiment(startTime=start_time, stopTime=stop_time)
        self.slave.enterInitializationMode()
        self.slave.exitInitializationMode()

    def do_step(self, t: float, h: float) -> None:
        self.slave.doStep(currentCommunicationPoint=t, communicationStepSize=h)

    def terminate(self) -> None:
        self.slave.terminate()

    def reset(self) -> None:
        self.slave.reset()

    def free(self) -> None:
        """fmi2FreeInstance, once (later calls do nothing)."""
        if not self._freed:
            self._freed = True
            self.slave.freeInstance()

    def __enter__(self) -> Instance:
        return self

    def __exit__(self, kind: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        self.free()
