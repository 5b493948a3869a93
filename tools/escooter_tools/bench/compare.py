"""The FMU of this checkout against the FMU of an earlier git revision, side by side.

Builds the FMU at REV in a temporary `git worktree` (its own CARGO_TARGET_DIR under
target/bench-compare/, kept and reused, so a second run rebuilds nothing), then times both FMUs
in the same rounds, interleaved, best of --repeat, through fmpy's FMU2Slave:

  a. a 1 km ride at 20 km/h (180 s) in ONE doStep (instantiate and free not timed);
  b. the same ride in 1 ms communication steps, 3 outputs read per step (instantiate to free).

It also checks that both FMUs give the same outputs after ride a, bit for bit, and prints a
Markdown table with the ratio this checkout / REV (written to out/bench-compare.md). Exits
with 2 when the outputs differ.
"""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
import tempfile
from collections.abc import Sequence
from pathlib import Path

from ..fmu import Model
from ..paths import FMU, OUT, ROOT
from .rides import READ, SPEED, comm_loop_ride, one_step_ride

CACHE = ROOT / "target" / "bench-compare"


def parse_args(argv: Sequence[str]) -> argparse.Namespace:
    p = argparse.ArgumentParser(prog="tools/bench-compare", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("rev", help="git revision to compare with, e.g. HEAD~1 or a commit hash")
    p.add_argument("--repeat", type=int, default=7, help="rounds, best reported (7)")
    p.add_argument("--distance", type=float, default=1000.0, help="ride length [m] (1000)")
    p.add_argument("--fmu", type=Path, default=FMU,
                   help="this checkout's FMU (target/fmu/escooter.fmu; build it first)")
    p.add_argument("--out", type=Path, default=OUT / "bench-compare.md")
    args = p.parse_args(argv)
    if args.repeat < 1 or args.distance <= 0:
        p.error("--repeat must be >= 1 and --distance > 0")
    return args


def git(*args: str) -> str:
    return subprocess.run(["git", *args], cwd=ROOT, check=True, capture_output=True,
                          text=True).stdout.strip()


def build_at(rev: str) -> tuple[str, Path]:
    """(full commit hash, FMU built at it). The FMU is kept under target/bench-compare/<hash>/
    and the build's target directory reused, so only the first call for a revision builds."""
    sha = git("rev-parse", "--verify", f"{rev}^{{commit}}")
    home = CACHE / sha
    fmu = home / "escooter.fmu"
    if fmu.is_file():
        return sha, fmu
    home.mkdir(parents=True, exist_ok=True)
    tree = Path(tempfile.mkdtemp(prefix="bench-compare-"))
    try:
        git("worktree", "add", "--detach", str(tree), sha)
        env = dict(os.environ, CARGO_TARGET_DIR=str(home / "cargo"))
        print(f"bench-compare: building {sha[:10]} in {tree}", file=sys.stderr, flush=True)
        subprocess.run([str(tree / "tools" / "build-fmu")], cwd=tree, env=env, check=True)
        shutil.copy2(tree / "target" / "fmu" / "escooter.fmu", fmu)
    finally:
        subprocess.run(["git", "worktree", "remove", "--force", str(tree)], cwd=ROOT,
                       capture_output=True)
        shutil.rmtree(tree, ignore_errors=True)
    return sha, fmu


def fmt_s(t: float) -> str:
    return f"{t * 1e3:.1f} ms" if t < 1 else f"{t:.3f} s"


def same_outputs(ours: Model, theirs: Model, duration: float) -> list[str]:
    """Outputs whose values differ (bit for bit) after ride a; both FMUs must declare them."""
    names = sorted(set(ours.names("output")) & set(theirs.names("output")))
    values = []
    for model in (ours, theirs):
        inst = model.instantiate("bench-compare")
        inst.initialize(stop_time=duration, start_values={"speed": SPEED})
        inst.do_step(0.0, duration)
        values.append(inst.get_values(names))
        inst.free()
    return [n for n in names if values[0][n] != values[1][n]]


def main(argv: Sequence[str] | None = None) -> int:
    args = parse_args(sys.argv[1:] if argv is None else argv)
    if not args.fmu.is_file():
        print(f"bench-compare: {args.fmu} is missing: run tools/build-fmu", file=sys.stderr)
        return 1
    sha, old_path = build_at(args.rev)
    head = git("rev-parse", "--short=10", "HEAD")
    dirty = " (with uncommitted changes)" if git("status", "--porcelain", "--", "src") else ""
    duration = args.distance / SPEED
    h = 1e-3
    steps = int(round(duration / h))
    with tempfile.TemporaryDirectory(prefix="bench-compare-") as tmp:
        ours = Model(args.fmu, Path(tmp) / "ours")
        theirs = Model(old_path, Path(tmp) / "theirs")
        differ = same_outputs(ours, theirs, duration)
        a: dict[str, list[float]] = {"ours": [], "theirs": []}
        b: dict[str, list[float]] = {"ours": [], "theirs": []}
        for k in range(args.repeat):
            # alternate who goes first, so a trend in the machine's load favours neither
            order = [("ours", ours), ("theirs", theirs)]
            for name, model in order if k % 2 == 0 else order[::-1]:
                a[name].append(one_step_ride(model, duration)[1])
                b[name].append(comm_loop_ride(model, model.vrs(READ), steps, h,
                                              {"speed": SPEED}))
            print(f"round {k + 1}/{args.repeat}: a {fmt_s(a['ours'][-1])} vs "
                  f"{fmt_s(a['theirs'][-1])}, b {fmt_s(b['ours'][-1])} vs "
                  f"{fmt_s(b['theirs'][-1])}", file=sys.stderr, flush=True)
    load = " / ".join(f"{x:.2f}" for x in os.getloadavg())
    shown = args.fmu.relative_to(ROOT) if args.fmu.is_relative_to(ROOT) else args.fmu
    lines = [
        f"This checkout ({head}{dirty}, `{shown}`) against {sha[:10]}: a {args.distance:g} m "
        f"ride at 20 km/h ({duration:g} s), "
        f"interleaved, best of {args.repeat}; load average at the end {load}. Outputs after "
        f"ride a: " + ("bit-identical." if not differ else f"differ in {', '.join(differ)}."),
        "",
        f"| benchmark | {sha[:10]} | this checkout | ratio |",
        "|---|---|---|---|",
    ]
    for label, times in (("a. one `doStep` of the ride", a),
                         (f"b. {steps:,} × (`doStep` 1 ms + `getReal` of {len(READ)} "
                          "outputs)", b)):
        old, new = min(times["theirs"]), min(times["ours"])
        lines.append(f"| {label} | {fmt_s(old)} | {fmt_s(new)} | {new / old:.3f} |")
    md = "\n".join(lines) + "\n"
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(md)
    print(md)
    print(f"wrote {args.out}")
    return 0 if not differ else 2


if __name__ == "__main__":
    sys.exit(main())
