"""Which masters ride which scenarios with which settings, and the rows that come out."""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from functools import partial
from pathlib import Path

from . import masters as m
from .masters import RowSpec
from .outcome import Outcome
from .reference import ensemble, judge
from .scenarios import Scenario

CS_TOLERANCE = 1e-4


def me_tolerance(rtol: float) -> float:
    """What a Model Exchange ride at `rtol` must meet inside the horizon: sqrt(rtol), 1e-4
    from rtol 1e-8 down."""
    return max(1e-4, math.sqrt(rtol))


@dataclass(frozen=True)
class Row:
    target: str
    interface: str
    master: str
    settings: str
    outcome: Outcome
    deviation: float | None
    criterion: str
    passed: bool


def fmi2_only(s: Scenario) -> bool:
    return s.archive == "fmi2"


def ride_specs(rtols: Sequence[float], env: Mapping[str, str]) -> list[RowSpec]:
    """The masters that ride a scenario: Python ones always, programs when present."""
    fmpy = f"fmpy {m.package_version('fmpy')}"
    sundae = f"scikit-sundae {m.package_version('scikit-sundae')}"
    step = f"step {m.STEP * 1e3:g} ms"
    specs = [
        RowSpec(fmpy, "CS", step, CS_TOLERANCE, lambda s: m.run_fmpy(s, "CoSimulation")),
        RowSpec(f"libcosimpy {m.package_version('libcosimpy')}", "CS", step, CS_TOLERANCE,
                m.run_libcosim, fmi2_only),
        RowSpec(f"ecospy {m.package_version('ecospy')}", "CS", step, CS_TOLERANCE, m.run_ecos),
    ]
    if env.get("COMPAT_RUST", "1") != "0":
        m.rust_master()  # built here, not in a row's time
        specs.append(RowSpec(f"Rust fmi {rust_fmi_version()} (examples/fmi_master.rs)", "CS",
                             step, CS_TOLERANCE, m.run_rust, fmi2_only))
    for rtol in rtols:
        specs.append(RowSpec(fmpy, "ME", f"CVode rtol {rtol:.0e}", me_tolerance(rtol),
                             _fmpy_me(rtol)))
    for rtol in rtols:
        specs.append(RowSpec(f"cvode_master ({sundae})", "ME", f"CVODE rtol {rtol:.0e}",
                             me_tolerance(rtol), _cvode(rtol)))
    fmusim = env.get("FMUSIM")
    if fmusim:
        version = m.fmusim_version(fmusim)
        specs.append(RowSpec(version, "CS", step, CS_TOLERANCE, _fmusim(fmusim, "cs")))
        specs.append(RowSpec(version, "ME", f"Euler (default), {step}", math.inf,
                             _fmusim(fmusim, "me")))
        for rtol in rtols:
            specs.append(RowSpec(version, "ME", f"CVODE rtol {rtol:.0e}", me_tolerance(rtol),
                                 _fmusim(fmusim, "me", "cvode", rtol)))
    return specs


def _fmpy_me(rtol: float) -> m.Runner:
    return lambda s: m.run_fmpy(s, "ModelExchange", rtol)


def _cvode(rtol: float) -> m.Runner:
    return lambda s: m.run_cvode_master(s, rtol)


def _fmusim(binary: str, interface: str, solver: str = "euler",
            rtol: float | None = None) -> m.Runner:
    return lambda s: m.run_fmusim(binary, s, interface, solver, rtol)


def rust_fmi_version() -> str:
    """The `fmi` crate's version in Cargo.lock."""
    lock = (m.ROOT / "Cargo.lock").read_text().split("[[package]]")
    for block in lock:
        if '\nname = "fmi"\n' in block:
            for line in block.splitlines():
                if line.startswith("version = "):
                    return line.split('"')[1]
    return "?"


def ride_rows(scenarios: Sequence[Scenario], specs: Sequence[RowSpec],
              progress: Callable[[str], None] = lambda _: None) -> list[Row]:
    rows = []
    for scenario in scenarios:
        for spec in specs:
            if not spec.applies(scenario):
                continue
            outcome = m.timed(partial(spec.run, scenario))
            if outcome.finished:
                j = judge(scenario, outcome.values, spec.tolerance)
                dev: float | None = j.deviation
                passed, criterion = j.passed, j.criterion
            else:
                dev, passed, criterion = None, False, "finishes"
            row = Row(Path(scenario.fmu).name, spec.interface, spec.master,
                      f"{scenario.label}; {spec.settings}", outcome, dev, criterion, passed)
            progress(describe(row))
            rows.append(row)
        rows += reference_failures(scenario, progress)
    return rows


def reference_failures(scenario: Scenario,
                       progress: Callable[[str], None] = lambda _: None) -> list[Row]:
    """A row for every reference ride of the scenario's ensemble that failed (once, on the
    FMI 2.0 archive's scenario): the FMU failing under fmpy's FMU2Slave is a finding too."""
    if scenario.inside_horizon or scenario.archive != "fmi2":
        return []
    rows = []
    for step, message in ensemble(scenario).failures:
        row = Row("escooter.fmu", "CS", f"fmpy {m.package_version('fmpy')} FMU2Slave "
                  "(reference ensemble)", f"{scenario.label}; step {step * 1e3:g} ms, with "
                  "speed derivatives", Outcome(False, {}, message), None, "finishes", False)
        progress(describe(row))
        rows.append(row)
    return rows


def describe(row: Row) -> str:
    state = "ok  " if row.passed else "FAIL"
    dev = "" if row.deviation is None else f" dev {row.deviation:.1e}"
    why = "" if row.outcome.finished else f" ({row.outcome.message})"
    return (f"{state} {row.target} {row.interface} {row.master} [{row.settings}]{dev}"
            f" {row.outcome.wall:.1f} s{why}")
