"""The masters of the table, one ride each: in-process Python masters (fmpy, libcosim, Ecos) and
programs (the Rust `fmi` crate master, the CVODE master of tests/python, fmusim). Every runner
takes a `Scenario` and returns an `Outcome` with the ISO results at the end of the ride; a
master that fails says why instead of raising."""

from __future__ import annotations

import contextlib
import csv
import io
import json
import math
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from functools import cache
from importlib import metadata
from pathlib import Path

import numpy as np

from ..paths import ROOT
from .outcome import Outcome, failed, short
from .scenarios import ISO_RESULTS, Scenario

STEP = 1e-3
"""Communication step of the CS masters and output interval of the ME masters [s]."""

TIMEOUT = 1800.0
"""Seconds a program may take for one ride."""

CVODE_MASTER = ROOT / "tests" / "python" / "cvode_master.py"

Runner = Callable[[Scenario], Outcome]


@dataclass(frozen=True)
class RowSpec:
    """One master with one setting: how it is named in the table and how it rides."""

    master: str
    interface: str
    settings: str
    tolerance: float
    run: Runner
    applies: Callable[[Scenario], bool] = lambda s: True


def package_version(name: str) -> str:
    try:
        return metadata.version(name)
    except metadata.PackageNotFoundError:
        return "?"


def timed(run: Callable[[], Outcome]) -> Outcome:
    """`run` with its wall time; an exception becomes a failed outcome."""
    start = time.perf_counter()
    try:
        out = run()
    except Exception as exc:  # a master's failure is a row of the table, not a crash
        out = failed(f"{type(exc).__name__}: {exc}")
    out.wall = time.perf_counter() - start
    return out


def speed_signals(scenario: Scenario, step: float = STEP) -> np.ndarray | None:
    """The speed sampled at every communication point (fmpy's input format)."""
    points = scenario.speed_points()
    if not points:
        return None
    times = [t for t, _ in points]
    n = int(round(scenario.stop_time / step))
    grid = np.array([k * step for k in range(n + 1)])
    speeds = np.interp(grid, times, [v for _, v in points])
    return np.array(list(zip(grid, speeds)), dtype=[("time", np.float64), ("speed", np.float64)])


def speed_csv(scenario: Scenario, path: Path) -> Path:
    """The speed table's knots as a CSV (time,speed), for programs that interpolate."""
    with open(path, "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["time", "speed"])
        writer.writerows([[repr(t), repr(v)] for t, v in scenario.speed_points()])
    return path


def last_row(path: Path) -> tuple[float, dict[str, float]]:
    """Time and values of a CSV's last row (header: time first, then names)."""
    with open(path, newline="") as f:
        rows = [r for r in csv.reader(f) if r]
    header, last = rows[0], rows[-1]
    values = {name.strip().strip('"'): float(x) for name, x in zip(header[1:], last[1:])}
    return float(last[0]), values


# --------------------------------------------------------------------------- fmpy

def run_fmpy(scenario: Scenario, interface: str, rtol: float | None = None) -> Outcome:
    from fmpy import simulate_fmu

    kwargs: dict[str, object] = {}
    if interface == "ModelExchange":
        kwargs = dict(solver="CVode", relative_tolerance=rtol, record_events=False)
    printed = io.StringIO()
    with contextlib.redirect_stdout(printed):
        res = simulate_fmu(scenario.fmu, fmi_type=interface, stop_time=scenario.stop_time,
                           output_interval=STEP, start_values=scenario.start_values,
                           input=speed_signals(scenario), output=list(ISO_RESULTS), **kwargs)
    reached = float(res["time"][-1])
    values = {n: float(res[n][-1]) for n in ISO_RESULTS}
    if not math.isclose(reached, scenario.stop_time, abs_tol=1e-9):
        return Outcome(False, values, "stopped early", reached)
    return Outcome(True, values)


# --------------------------------------------------------------------------- libcosim, Ecos

NS = 1_000_000_000


def run_libcosim(scenario: Scenario) -> Outcome:
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimManipulator import CosimManipulator
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    log_output_level(CosimLogLevel.ERROR)
    step_ns = int(round(STEP * NS))
    execution = CosimExecution.from_step_size(step_size=step_ns)
    index = execution.add_local_slave(
        local_slave=CosimLocalSlave(fmu_path=scenario.fmu, instance_name="escooter"))
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer=observer)
    manipulator = CosimManipulator.create_override()
    execution.add_manipulator(manipulator=manipulator)
    refs = {v.name.decode(): v.reference for v in execution.slave_variables(index)}
    for name, value in scenario.start_values.items():
        execution.real_initial_value(index, refs[name], value)
    signals = speed_signals(scenario)
    if signals is not None:
        execution.real_initial_value(index, refs["speed"], float(signals["speed"][0]))
    n = int(round(scenario.stop_time / STEP))
    for k in range(n):
        if signals is not None and k > 0:
            manipulator.slave_real_values(index, [refs["speed"]], [float(signals["speed"][k])])
        if not execution.step():
            return failed("libcosim: step failed", k * STEP)
    values = {name: float(observer.last_real_values(index, [refs[name]])[0])
              for name in ISO_RESULTS}
    return Outcome(True, values)


def run_ecos(scenario: Scenario) -> Outcome:
    from ecospy import EcosLib, EcosSimulation, EcosSimulationStructure

    EcosLib.set_log_level("err")
    with EcosSimulationStructure() as structure:
        structure.add_model("escooter", scenario.fmu)
        sim = EcosSimulation(structure=structure, step_size=STEP)
    try:
        for name, value in scenario.start_values.items():
            sim.set_real(f"escooter::{name}", float(value))
        signals = speed_signals(scenario)
        if signals is not None:
            sim.set_real("escooter::speed", float(signals["speed"][0]))
        if not sim.init():
            return failed("ecos: init failed")
        n = int(round(scenario.stop_time / STEP))
        for k in range(n):
            if signals is not None and k > 0:
                sim.set_real("escooter::speed", float(signals["speed"][k]))
            sim.step()
        values = {name: float(sim.get_real(f"escooter::{name}")) for name in ISO_RESULTS}
        sim.terminate()
    finally:
        sim.free()
    return Outcome(True, values)


# --------------------------------------------------------------------------- programs

def run_program(cmd: Sequence[str], timeout: float = TIMEOUT,
                cwd: Path = ROOT) -> subprocess.CompletedProcess[str]:
    return subprocess.run(list(cmd), capture_output=True, text=True, timeout=timeout, cwd=cwd)


def error_line(text: str) -> str:
    """The last line that reads like an error, else the last line."""
    lines = [ln for ln in text.splitlines() if ln.strip()]
    for line in reversed(lines):
        if "error" in line.lower() or "fail" in line.lower():
            return short(line)
    return short(lines[-1]) if lines else ""


@cache
def rust_master() -> Path:
    """examples/fmi_master.rs built (dev profile) and its path."""
    proc = subprocess.run(["cargo", "build", "--quiet", "--example", "fmi_master",
                           "--message-format=json"], cwd=ROOT, check=True,
                          capture_output=True, text=True)
    for line in proc.stdout.splitlines():
        msg = json.loads(line)
        if msg.get("reason") == "compiler-artifact" and msg.get("executable") \
                and msg["target"]["name"] == "fmi_master":
            return Path(msg["executable"])
    raise RuntimeError("cargo did not report the fmi_master executable")


def run_rust(scenario: Scenario) -> Outcome:
    with tempfile.TemporaryDirectory(prefix="compat-rust-") as tmp:
        out = Path(tmp) / "out.csv"
        cmd = [str(rust_master()), scenario.fmu, repr(scenario.stop_time), repr(STEP),
               str(out), "--outputs", ",".join(ISO_RESULTS)]
        if scenario.varying:
            cmd += ["--input", str(speed_csv(scenario, Path(tmp) / "speed.csv"))]
        cmd += [f"{k}={v!r}" for k, v in scenario.start_values.items()]
        proc = run_program(cmd)
        if proc.returncode != 0:
            return failed(error_line(proc.stderr + proc.stdout))
        reached, values = last_row(out)
    return Outcome(True, values)


def run_cvode_master(scenario: Scenario, rtol: float) -> Outcome:
    with tempfile.TemporaryDirectory(prefix="compat-cvode-") as tmp:
        cmd = [sys.executable, str(CVODE_MASTER), scenario.fmu,
               "--stop-time", repr(scenario.stop_time), "--rtol", repr(rtol),
               "--output-interval", repr(STEP), "--outputs", ",".join(ISO_RESULTS), "--json"]
        cmd += [f"--start={k}={v!r}" for k, v in scenario.start_values.items()]
        if scenario.varying:
            cmd += ["--input-file", str(speed_csv(scenario, Path(tmp) / "speed.csv"))]
        proc = run_program(cmd)
    lines = proc.stdout.strip().splitlines()
    if not lines:
        return failed(error_line(proc.stderr))
    data = json.loads(lines[-1])
    if not data["finished"]:
        return Outcome(False, data["values"], short(data["message"]), data["time"])
    return Outcome(True, data["values"])


def run_fmusim(binary: str, scenario: Scenario, interface: str, solver: str = "euler",
               rtol: float | None = None) -> Outcome:
    with tempfile.TemporaryDirectory(prefix="compat-fmusim-") as tmp:
        out = Path(tmp) / "out.csv"
        cmd = [binary, "--interface-type", interface, "--stop-time", repr(scenario.stop_time),
               "--output-interval", repr(STEP), "--output-file", str(out)]
        if interface == "me":
            cmd += ["--solver", solver]
        if rtol is not None:
            cmd += ["--tolerance", repr(rtol)]
        for name, value in scenario.start_values.items():
            cmd += ["--start-value", name, repr(value)]
        for name in ISO_RESULTS:
            cmd += ["--output-variable", name]
        if scenario.varying:
            cmd += ["--input-file", str(speed_csv(scenario, Path(tmp) / "speed.csv"))]
        proc = run_program(cmd + [scenario.fmu])
        reached, values = last_row(out) if out.is_file() else (0.0, {})
    if proc.returncode != 0:
        return Outcome(False, values, error_line(proc.stderr + proc.stdout), reached)
    return Outcome(True, values)


def fmusim_version(binary: str) -> str:
    text = run_program([binary, "--version"], timeout=60).stdout.strip()
    cvode = ""
    with contextlib.suppress(OSError):
        import re

        found = re.search(rb"cvode-(\d+\.\d+\.\d+)", Path(binary).read_bytes())
        cvode = f", CVODE {found.group(1).decode()}" if found else ""
    return (text.split(" (")[0] if text else "fmusim") + cvode
