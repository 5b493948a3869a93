"""The commute system under three co-simulation engines, read at every communication point.

`run_libcosim` loads an .ssp with libcosim (libcosimpy), `run_ecos` with Ecos (ecospy),
`run_fmpy` with fmpy's SSP runner. Each applies the parameter set that the archive binds
(commute.ssp: `commute`; commute-CD.ssp: `CD`, ...), then `extra` values on top as start
values, steps the system at a fixed communication step and records the named variables after
every step (t_1 = step ... t_N = N step). All three are fixed-step masters that pass every
connection's value at the start of a step (Jacobi), so their results can be compared value
for value.
"""

from __future__ import annotations

import zipfile
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from lxml import etree
from numpy.typing import NDArray

from .ssd import SSC, SSD, SSV, SYSTEM_SSV
from .structure import STEP, parameter_sets

NS = 1_000_000_000
Port = tuple[str, str]
"""(component, variable)."""
Value = float | int | bool


@dataclass
class Run:
    time: NDArray[np.float64]
    values: dict[Port, NDArray[np.float64]]

    def __getitem__(self, port: str) -> NDArray[np.float64]:
        """run["scooter.comfort.index"]: the first dot separates the component."""
        comp, var = port.split(".", 1)
        return self.values[(comp, var)]


def read_ssd(ssp: Path) -> etree._Element:
    with zipfile.ZipFile(ssp) as z:
        return etree.fromstring(z.read("SystemStructure.ssd"))


def connector_types(ssp: Path) -> dict[Port, str]:
    """(component, connector) -> SSP type name (Real, Integer, Boolean) from the SSD."""
    out: dict[Port, str] = {}
    for comp in read_ssd(ssp).iter(f"{{{SSD}}}Component"):
        for conn in comp.iter(f"{{{SSD}}}Connector"):
            kind = next(iter(conn)).tag.replace(f"{{{SSC}}}", "")
            out[(comp.get("name"), conn.get("name"))] = kind
    return out


def bound_set(ssp: Path) -> str:
    """The name of the parameter set the archive's SSD binds (the same for every component)."""
    names = set()
    with zipfile.ZipFile(ssp) as z:
        root = etree.fromstring(z.read("SystemStructure.ssd"))
        for binding in root.iter(f"{{{SSD}}}ParameterBinding"):
            doc = etree.fromstring(z.read(binding.get("source")))
            names.add(doc.get("name"))
    if len(names) != 1:
        raise ValueError(f"{ssp}: expected one bound parameter set, found {sorted(names)}")
    return names.pop()


def bound_values(ssp: Path) -> dict[Port, Value]:
    """The values the archive's SSD binds, read from its SSV files: (component, variable) ->
    value."""
    cast: dict[str, Callable[[str], Value]] = {"Real": float, "Integer": int,
                                               "Boolean": lambda text: text == "true"}
    out: dict[Port, Value] = {}
    with zipfile.ZipFile(ssp) as z:
        root = etree.fromstring(z.read("SystemStructure.ssd"))
        for comp in root.iter(f"{{{SSD}}}Component"):
            for binding in comp.iter(f"{{{SSD}}}ParameterBinding"):
                doc = etree.fromstring(z.read(binding.get("source")))
                for p in doc.iter(f"{{{SSV}}}Parameter"):
                    typed = next(iter(p))
                    kind = typed.tag.replace(f"{{{SSV}}}", "")
                    out[(comp.get("name"), p.get("name"))] = cast[kind](typed.get("value"))
    return out


def overrides(set_name: str) -> dict[Port, Value]:
    """The values of a parameter set as (component, variable) -> value."""
    pset = parameter_sets()[set_name]
    return {(c, v): x for c, vals in pset.values.items() for v, x in vals.items()}


def n_steps(stop_time: float, step: float) -> int:
    return int(round(stop_time / step))


def run_libcosim(ssp: Path, ports: Sequence[Port], stop_time: float, step: float = STEP,
                 extra: Mapping[Port, Value] | None = None) -> Run:
    """libcosim applies the archive's binding itself (its default parameter set)."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.WARNING)
    types = connector_types(ssp)
    step_ns = int(round(step * NS))
    execution = CosimExecution.from_ssp_file(str(ssp), step_size=step_ns)
    index = {i.name.decode(): i.index for i in execution.slave_infos()}
    refs = {(name, v.name.decode()): v.reference for name, i in index.items()
            for v in execution.slave_variables(i)}
    initial = {"Real": execution.real_initial_value, "Integer": execution.integer_initial_value,
               "Boolean": execution.boolean_initial_value}
    for port, value in (extra or {}).items():
        kind = types[port]
        cast = float if kind == "Real" else int if kind == "Integer" else bool
        if not initial[kind](index[port[0]], refs[port], cast(value)):
            raise RuntimeError(f"libcosim: cannot set {'.'.join(port)}")
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer=observer)
    getters = {"Real": observer.last_real_values, "Integer": observer.last_integer_values,
               "Boolean": observer.last_boolean_values}
    n = n_steps(stop_time, step)
    table = np.empty((n, len(ports)))
    for k in range(n):
        if not execution.step():
            raise RuntimeError(f"libcosim: step {k} failed")
        for j, port in enumerate(ports):
            table[k, j] = float(getters[types[port]](index[port[0]], [refs[port]])[0])
    times = np.arange(1, n + 1) * step_ns / NS
    return Run(times, {p: table[:, j] for j, p in enumerate(ports)})


def run_ecos(ssp: Path, ports: Sequence[Port], stop_time: float, step: float = STEP,
             extra: Mapping[Port, Value] | None = None,
             parameter_set: str | None = None) -> Run:
    """ecos applies a bound set only when it is named at init, and ignores a name the SSD does
    not bind: the name is the archive's bound set unless given, and checked here. A named set
    overrides values set through the API before init: with `extra`, the bound values and the
    extra ones all go in through the API and no set is named."""
    from ecospy import EcosLib, EcosSimulation

    name = bound_set(ssp) if parameter_set is None else parameter_set
    if name != bound_set(ssp):
        raise ValueError(f"{ssp} binds no parameter set {name!r} (it binds {bound_set(ssp)!r})")
    EcosLib.set_log_level("warn")
    types = connector_types(ssp)
    sim = EcosSimulation(step_size=step, ssp_path=str(ssp))
    try:
        setters = {"Real": (sim.set_real, float), "Integer": (sim.set_integer, int),
                   "Boolean": (sim.set_bool, bool)}
        getters = {"Real": sim.get_real, "Integer": sim.get_integer, "Boolean": sim.get_bool}
        start = {**bound_values(ssp), **extra} if extra else {}
        for port, value in start.items():
            setter, cast = setters[types[port]]
            setter(f"{port[0]}::{port[1]}", cast(value))
        if not (sim.init() if extra else sim.init(parameter_set=name)):
            raise RuntimeError("ecos: init failed")
        n = n_steps(stop_time, step)
        table = np.empty((n, len(ports)))
        times = np.empty(n)
        idents = [(f"{c}::{v}", getters[types[(c, v)]]) for c, v in ports]
        for k in range(n):
            times[k] = sim.step()
            for j, (ident, get) in enumerate(idents):
                table[k, j] = float(get(ident))
        sim.terminate()
    finally:
        sim.free()
    return Run(times, {p: table[:, j] for j, p in enumerate(ports)})


def system_parameters(ssp: Path) -> dict[Port, str]:
    """The archive's system-level SSV (resources/system.ssv): (component, variable) -> value
    text, split at the first dot."""
    with zipfile.ZipFile(ssp) as z:
        root = etree.fromstring(z.read(SYSTEM_SSV))
    out: dict[Port, str] = {}
    for p in root.iter(f"{{{SSV}}}Parameter"):
        comp, var = p.get("name").split(".", 1)
        out[(comp, var)] = next(iter(p)).get("value")
    return out


def run_fmpy(ssp: Path, ports: Sequence[Port], stop_time: float, step: float = STEP,
             with_system_ssv: bool = True) -> Run:
    """fmpy's simulate_ssp applies no binding of the SSD and starts every connection at 0;
    given the archive's system-level SSV as its parameter set, it starts like the others.
    Its row k holds the time of step k's start with the values at its end: shifted here."""
    from fmpy.ssp.simulation import simulate_ssp
    from fmpy.ssp.ssd import read_ssv

    pset = read_ssv(str(ssp), SYSTEM_SSV) if with_system_ssv else None
    n = n_steps(stop_time, step)
    # its loop runs while time < stop_time with time += step: stop half a step early
    rows = simulate_ssp(str(ssp), stop_time=(n - 0.5) * step, step_size=step,
                        parameter_set=pset)
    if len(rows) != n:
        raise RuntimeError(f"fmpy: {len(rows)} steps, expected {n}")
    values = {p: np.asarray(rows[".".join(p)], dtype=np.float64) for p in ports}
    return Run(np.asarray(rows["time"]) + step, values)


RUNNERS: dict[str, Callable[..., Run]] = {"libcosim": run_libcosim, "ecos": run_ecos,
                                         "fmpy": run_fmpy}
"""engine name -> its runner (ssp, ports, stop_time, step, ...)."""
