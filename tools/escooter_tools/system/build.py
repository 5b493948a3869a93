"""Writes target/ssp/commute.ssp (the default set), one archive per road class
(target/ssp/commute-AB.ssp ... commute-EF.ssp), target/ssp/commute-osp/ and the container FMU
target/ssp/commute-container.fmu from the FMUs in target/fmu/.

    python -m escooter_tools.system.build [--fmu-dir target/fmu] [--out target/ssp]
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from pathlib import Path

from .container import write_container
from .osp import write_osp
from .ssd import write_ssp
from .structure import (
    FMU_DIR,
    SSP_DIR,
    TRIP_LENGTH,
    V_CRUISE,
    check_no_algebraic_loop,
    fmu_paths,
    missing_fmus,
    parameter_sets,
    ssp_path,
)

# the trip's duration with margin: 1 s wait, accelerate, cruise, brake, stand still
STOP_TIME = float(round(TRIP_LENGTH / V_CRUISE + 20.0))


def main(argv: Sequence[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="escooter_tools.system.build", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--fmu-dir", type=Path, default=FMU_DIR)
    p.add_argument("--out", type=Path, default=SSP_DIR)
    args = p.parse_args(sys.argv[1:] if argv is None else argv)
    missing = missing_fmus(args.fmu_dir)
    if missing:
        names = ", ".join(str(m) for m in missing)
        print(f"system.build: {names} missing: commute.ssp not written", file=sys.stderr)
        return 1
    fmus = fmu_paths(args.fmu_dir)
    check_no_algebraic_loop(fmus)
    archives = [ssp_path(name, args.out) for name in parameter_sets()]
    for name, path in zip(parameter_sets(), archives):
        write_ssp(path, fmus, STOP_TIME, name)
    write_osp(args.out / "commute-osp", fmus)
    write_container(args.out / "commute-container.fmu", fmus)
    print(f"wrote {', '.join(p.name for p in archives)}, commute-osp/ and "
          f"commute-container.fmu in {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
