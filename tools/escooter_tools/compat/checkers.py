"""fmuCheck (FMU Compliance Checker) on each archive with its defaults, and OMSimulator on the
single FMU: rows judged by their own summaries and, where they ride, the reference."""

from __future__ import annotations

import csv
import re
import tempfile
import time
from pathlib import Path

from .masters import STEP, run_program
from .outcome import Outcome, failed, short
from .scenarios import ISO_RESULTS, Scenario


def fmucheck_version(binary: str, label: str | None = None) -> str:
    """`label` (FMUCHECK_VERSION) if given: builds from source may call themselves "Test"."""
    if label:
        return f"fmuCheck ({label})"
    first = run_program([binary, "-v"], timeout=60).stdout.strip().splitlines()
    return "fmuCheck" + (f" ({short(first[0].split(' build date')[0], 60)})" if first else "")


def run_fmucheck(binary: str, fmu: Path, kind: str) -> Outcome:
    """`fmuCheck -k cs|me` with its defaults (the default experiment, 500 output points; ME by
    forward Euler at that interval). Passes when the checker reports no error."""
    start = time.perf_counter()
    with tempfile.TemporaryDirectory(prefix="compat-fmucheck-") as tmp:
        log = Path(tmp) / "log.txt"
        proc = run_program([binary, "-k", kind, "-e", str(log), "-o", str(Path(tmp) / "o.csv"),
                            "-t", tmp, str(fmu)])
        text = log.read_text(errors="replace") if log.is_file() else proc.stderr
    wall = time.perf_counter() - start
    counts = {k: int(n) for n, k in re.findall(r"(\d+) (Warning|Error)\(s\)", text)}
    fatal = [ln for ln in text.splitlines() if "[FATAL]" in ln or "[FMU status:Error]" in ln]
    summary = (f"checker: {counts.get('Warning', 0)} warnings, {counts.get('Error', 0)} errors"
               if counts else "no summary")
    if fatal:
        summary += "; " + "; ".join(short(f, 110) for f in fatal[:3])
    ok = proc.returncode == 0 and counts.get("Error", 0) == 0
    return Outcome(ok, {}, summary, None, wall)


def omsimulator_version(binary: str) -> str:
    text = run_program([binary, "--version"], timeout=60).stdout.strip()
    return text.split("-g")[0] if text else "OMSimulator"


def run_omsimulator(binary: str, target: Path, scenario: Scenario, mode: str,
                    rtol: float | None = None, names: tuple[str, ...] = ISO_RESULTS) -> Outcome:
    """OMSimulator on an FMU (its default experiment and flags; `mode` cs or me, CVODE at
    `rtol` with at most STEP per step) or an SSP, in a fresh working directory."""
    with tempfile.TemporaryDirectory(prefix="compat-oms-") as tmp:
        result = Path(tmp) / "result.csv"
        n = int(round(scenario.stop_time / STEP))
        cmd = [binary, f"--tempDir={tmp}", f"--workingDir={tmp}", f"--mode={mode}",
               f"--stopTime={scenario.stop_time!r}", f"--intervals={n}",
               f"--stepSize={STEP!r}", f"--resultFile={result}"]
        if rtol is not None:
            cmd += ["--solver=cvode", f"--tolerance={rtol!r}"]
        # run in the fresh directory too: OMSimulator leaves its model's folder in the
        # current one when it crashes
        proc = run_program(cmd + [str(target)], cwd=Path(tmp))
        values, reached = read_result(result, names)
    errors = [ln for ln in (proc.stdout + proc.stderr).splitlines() if ln.startswith("error")]
    if proc.returncode != 0 or errors:
        crash = " (crashed: signal 11)" if proc.returncode == -11 or proc.returncode == 139 \
            else ""
        return Outcome(False, values, short("; ".join(errors[:3]) or "failed") + crash, reached)
    if reached is None or abs(reached - scenario.stop_time) > 1e-9:
        return failed("stopped early", reached)
    return Outcome(True, values)


def read_result(path: Path, names: tuple[str, ...]) -> tuple[dict[str, float], float | None]:
    """The last row of an OMSimulator CSV result: the named values (matched by the end of the
    column name, which carries the model's prefix) and the time."""
    if not path.is_file():
        return {}, None
    with open(path, newline="") as f:
        rows = [r for r in csv.reader(f) if r]
    if len(rows) < 2:
        return {}, None
    header = [h.strip().strip('"') for h in rows[0]]
    last = rows[-1]
    values = {}
    for name in names:
        for col, text in zip(header, last):
            if col == name or col.endswith("." + name):
                values[name] = float(text)
                break
    return values, float(last[0])
