"""docs/compatibility.md from the rows: what was run, with which tools, and the table."""

from __future__ import annotations

import math
from collections.abc import Sequence

from .outcome import short
from .rows import Row

INTRO = """\
# Compatibility

Written by `tools/compat` ({matrix} matrix); do not edit by hand. Each row is one ride (or one
check) of an archive under one master or engine: whether it finished, the largest relative
deviation of its ISO results (`feet.awz_rms`, `feet.awx_rms`, `feet.vdv_z`, `comfort.index`,
`health.index`, `seat.awz_rms` at the end) from the Co-Simulation reference, the criterion it
was judged by, and the wall time of the row (loading the FMU included; programs as processes).

- **Reference**: the FMI 2.0 archive in Co-Simulation through fmpy's `FMU2Slave`, 1 ms
  steps, a varying speed given with its derivative (`fmi2SetRealInputDerivatives`). Both
  archives are judged against it.
- **Inside the chaos horizon** (constant speed, at most half the 1 % horizon of
  [docs/chaos.md](chaos.md)): a Co-Simulation master must agree within 1e-4, a Model Exchange
  ride at `rtol` within `max(1e-4, sqrt(rtol))`. fmusim's default forward Euler only has to
  finish (its deviation is shown).
- **Beyond it** (longer rides, and every ride with a varying speed: accelerating and braking
  lift the tyres on any road): every ISO result must lie in the 99 % prediction interval of
  eight reference rides at communication steps 0.25, 0.37, 0.5, 0.73, 1, 3, 5 and 7.3 ms. A
  ride with a varying speed also passes within 1e-3 (or its own tolerance if looser): masters
  without input derivatives hold the speed over their 1 ms step and ride the road up to 3 mm
  late (6.5e-4 on AB).
- **Speeds**: constant 20 km/h (the default), or a table that accelerates to 25 km/h over the
  first 30 % of the ride, brakes to a stop by 80 % and stands, linear between its knots
  (masters without input derivatives hold or sample it at their steps).
- Model Exchange masters use a 1 ms output interval; `cvode_master` is the project's own
  CVODE master (tests/python/cvode_master.py), set up as fmusim's `--solver cvode`.
- **The commute system** (`commute.ssp`, default parameter set, 10 ms steps) is judged
  against libcosim on the same archive within 5e-3 (engines pass the road unit's feedthrough
  output a step apart: libcosim and Ecos differ by 1.7e-3 after 10 s).
- fmuCheck runs with its defaults (`-k cs`, `-k me`: the default experiment, 500 output points,
  forward Euler for ME); its row passes when the checker reports no error.
"""


def fmt_dev(row: Row) -> str:
    if row.deviation is None:
        return "—"
    if not math.isfinite(row.deviation):
        return "∞"
    return f"{row.deviation:.1e}"


def fmt_finished(row: Row) -> str:
    out = row.outcome
    message = short(out.message)
    if out.finished:
        return "yes" + (f" ({message})" if message else "")
    at = f" at t = {out.reached:.4g} s" if out.reached is not None else ""
    return f"**no**{at}: {message}" if message else f"**no**{at}"


def render(rows: Sequence[Row], matrix: str, commit: str, tools: Sequence[str],
           notes: Sequence[str] = ()) -> str:
    failing = [r for r in rows if not r.passed]
    lines = [INTRO.format(matrix=matrix), f"Commit `{commit}`. Tools: " + "; ".join(tools) + ".",
             ""]
    lines += [f"- {n}" for n in notes]
    if notes:
        lines.append("")
    lines += [f"**{len(rows) - len(failing)} of {len(rows)} rows pass.**", "",
              "| archive | interface | master | settings | finished | deviation | criterion "
              "| time s | result |",
              "|---|---|---|---|---|---:|---|---:|---|"]
    for r in rows:
        lines.append(f"| {r.target} | {r.interface} | {r.master} | {r.settings} | "
                     f"{fmt_finished(r)} | {fmt_dev(r)} | {r.criterion} | "
                     f"{r.outcome.wall:.1f} | {'pass' if r.passed else '**FAIL**'} |")
    return "\n".join(lines) + "\n"
