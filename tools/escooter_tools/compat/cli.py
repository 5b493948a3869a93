"""tools/compat: run the matrix and write docs/compatibility.md.

  tools/compat                 the quick matrix (AB and CD; 3 s at constant speed, 10 s
                               varying; rtol 1e-6 and 1e-10), table into docs/compatibility.md
  tools/compat --full          4 roads x 4 rtol x constant and varying speed, 30 s rides
  tools/compat --out FILE      write the table elsewhere (--out - prints it)

Outside programs ride too when given: FMUSIM (fmusim), FMUCHECK (fmuCheck), OMSIMULATOR
(OMSimulator). Exit status 0 when every row passes, 1 otherwise.
"""

from __future__ import annotations

import argparse
import importlib
import os
import subprocess
import sys
from collections.abc import Callable, Mapping, Sequence
from functools import partial
from pathlib import Path

from ..paths import ROOT
from . import masters as m
from .checkers import (
    fmucheck_version,
    omsimulator_version,
    run_fmucheck,
    run_omsimulator,
)
from .masters import RowSpec
from .outcome import Outcome
from .reference import deviation
from .rows import CS_TOLERANCE, Row, describe, me_tolerance, ride_rows, ride_specs
from .scenarios import ARCHIVES, RTOLS, SSP, Scenario, matrix
from .system import ecos_ssp, fmpy_ssp, libcosim_ssp, omsimulator_ssp
from .table import render

DOC = ROOT / "docs" / "compatibility.md"
QUICK_RTOLS = (1e-6, 1e-10)
SSP_SECONDS = {"tiny": 2.0, "quick": 10.0, "full": 60.0}
SSP_TOLERANCE = 5e-3
"""libcosim and Ecos pass the road unit's feedthrough output a step apart: 1.7e-3 at 10 s."""


def commit() -> str:
    def git(*args: str) -> str:
        return subprocess.run(["git", *args], cwd=ROOT, capture_output=True, text=True,
                              check=False).stdout.strip()

    head = git("rev-parse", "--short=12", "HEAD") or "unknown"
    dirty = git("status", "--porcelain", "--untracked-files=no")
    return head + (" with local changes" if dirty else "")


def oms_specs(binary: str, rtols: Sequence[float]) -> list[RowSpec]:
    """OMSimulator on the FMU file: its command line sets no start values, so only rides at
    the FMU's defaults (AB, 20 km/h)."""
    version = omsimulator_version(binary)

    def defaults(s: Scenario) -> bool:
        return s.road == "AB" and not s.varying

    def ride(mode: str, rtol: float | None, s: Scenario) -> Outcome:
        return run_omsimulator(binary, Path(s.fmu), s, mode, rtol)

    specs = [RowSpec(version, "CS", f"step {m.STEP * 1e3:g} ms", CS_TOLERANCE,
                     partial(ride, "cs", None), defaults)]
    specs += [RowSpec(version, "ME", f"CVODE rtol {r:.0e}, max step 1 ms", me_tolerance(r),
                      partial(ride, "me", r), defaults) for r in rtols]
    return specs


def check_rows(env: Mapping[str, str]) -> tuple[list[Row], list[str]]:
    """fmuCheck on the FMI 2.0 archive (FMI Library 2 reads no FMI 3.0)."""
    binary = env.get("FMUCHECK")
    if not binary:
        return [], []
    version = fmucheck_version(binary, env.get("FMUCHECK_VERSION"))
    rows = []
    for path in [ARCHIVES["fmi2"]]:
        for kind in ("cs", "me"):
            out = run_fmucheck(binary, path, kind)
            rows.append(Row(path.name, kind.upper(), version, f"-k {kind}, defaults", out,
                            None, "no checker error", out.finished))
    return rows, [version]


def ssp_rows(stop_time: float, env: Mapping[str, str]) -> tuple[list[Row], list[str]]:
    engines: list[tuple[str, Callable[[], Outcome]]] = [
        (f"libcosimpy {m.package_version('libcosimpy')} (reference)",
         partial(libcosim_ssp, stop_time)),
        (f"ecospy {m.package_version('ecospy')}", partial(ecos_ssp, stop_time)),
        (f"fmpy {m.package_version('fmpy')} (fmpy.ssp)", partial(fmpy_ssp, stop_time)),
    ]
    tools = []
    binary = env.get("OMSIMULATOR")
    if binary:
        engines.append((omsimulator_version(binary), partial(omsimulator_ssp, binary, stop_time)))
        tools.append(omsimulator_version(binary))
    rows: list[Row] = []
    ref: dict[str, float] | None = None
    for name, run in engines:
        out = m.timed(run)
        if ref is None:
            ref = out.values if out.finished else None
        dev = deviation(out.values, ref) if out.finished and ref else None
        passed = out.finished and dev is not None and dev <= SSP_TOLERANCE
        rows.append(Row(SSP.name, "SSP", name, f"default set, {stop_time:g} s, step 10 ms",
                        out, dev, f"≤ {SSP_TOLERANCE:.0e} from libcosim", passed))
    return rows, tools


def tool_versions(env: Mapping[str, str]) -> list[str]:
    from .rows import rust_fmi_version

    tools = [f"fmpy {m.package_version('fmpy')}",
             f"libcosimpy {m.package_version('libcosimpy')}",
             f"ecospy {m.package_version('ecospy')}",
             f"Rust fmi crate {rust_fmi_version()}",
             f"scikit-sundae {m.package_version('scikit-sundae')} (cvode_master)"]
    try:
        sundials = importlib.import_module("sksundae").SUNDIALS_VERSION
        tools[-1] = tools[-1].replace(")", f", SUNDIALS {sundials})")
    except ImportError:
        pass
    if env.get("FMUSIM"):
        tools.append(m.fmusim_version(env["FMUSIM"]))
    return tools


def run(kind: str, env: Mapping[str, str], progress: Callable[[str], None]) -> tuple[list[Row],
                                                                                      str]:
    rtols = RTOLS if kind == "full" else QUICK_RTOLS
    specs = ride_specs(rtols, env)
    if env.get("OMSIMULATOR"):
        specs += oms_specs(env["OMSIMULATOR"], rtols)
    rows = ride_rows(matrix(kind), specs, progress)
    tools = tool_versions(env)
    checks, check_tools = check_rows(env)
    for row in checks:
        progress(describe(row))
    systems, system_tools = ssp_rows(SSP_SECONDS[kind], env)
    for row in systems:
        progress(describe(row))
    notes = []
    if env.get("OMSIMULATOR"):
        notes.append("OMSimulator's command line sets no start values: on the FMU file it "
                     "rides the FMU's defaults (AB, 20 km/h) only.")
    if env.get("FMUCHECK"):
        notes.append("fmuCheck checks escooter.fmu only: its FMI Library reads no FMI 3.0 "
                     "(\"This version of FMI standard is not supported\").")
    missing = [k for k in ("FMUSIM", "FMUCHECK", "OMSIMULATOR") if not env.get(k)]
    if missing:
        notes.append("Not run (no binary given): " + ", ".join(missing) + ".")
    all_rows = rows + checks + systems
    text = render(all_rows, kind, commit(), tools + check_tools + system_tools, notes)
    return all_rows, text


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="tools/compat", description=__doc__.split("\n")[0])
    parser.add_argument("--full", action="store_true", help="the whole matrix")
    parser.add_argument("--tiny", action="store_true", help=argparse.SUPPRESS)
    parser.add_argument("--out", default=str(DOC), help="Markdown file, or - for stdout")
    args = parser.parse_args(argv)
    kind = "full" if args.full else "tiny" if args.tiny else "quick"

    def progress(line: str) -> None:
        print(line, file=sys.stderr, flush=True)

    rows, text = run(kind, os.environ, progress)
    if args.out == "-":
        sys.stdout.write(text)
    else:
        Path(args.out).write_text(text)
        print(f"wrote {args.out}: {sum(r.passed for r in rows)} of {len(rows)} rows pass",
              file=sys.stderr)
    return 0 if all(r.passed for r in rows) else 1
