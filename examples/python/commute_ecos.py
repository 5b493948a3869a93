"""The 2 km e-scooter commute (target/ssp/commute.ssp) under Ecos, through ecospy.

    .venv/bin/python examples/python/commute_ecos.py [--set CD] [--stop-time 20]

Ecos applies a parameter set of the SSD only when it is named at init, and silently ignores a
name the SSD does not bind. Each archive binds one set, named after it: commute.ssp binds
`commute` (the road unit's 1 km AB + 1 km CD profile), commute-CD.ssp binds `CD` (the scooter's
built-in class CD road). Prints when the scooter moved, how far it went and its ISO 2631-1
results at the feet at the end.
"""

import argparse
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

from ecospy import EcosLib, EcosSimulation

SSP_DIR = Path(__file__).resolve().parents[2] / "target" / "ssp"
STEP = 0.01  # communication step [s]
SSD = "{http://ssp-standard.org/SSP1/SystemStructureDescription}"


def archive(set_name: str) -> Path:
    return SSP_DIR / ("commute.ssp" if set_name == "commute" else f"commute-{set_name}.ssp")


def ssd_stop_time(ssp: Path) -> float:
    with zipfile.ZipFile(ssp) as z:
        root = ET.fromstring(z.read("SystemStructure.ssd"))
    experiment = root.find(f"{SSD}DefaultExperiment")
    if experiment is None:
        raise SystemExit(f"{ssp}: no DefaultExperiment")
    return float(experiment.attrib["stopTime"])


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--set", default="commute", help="commute (default) or AB, BC, CD, DE, EF")
    p.add_argument("--ssp", type=Path, help="the archive, default: the set's in target/ssp/")
    p.add_argument("--stop-time", type=float, help="[s], default: the SSD's")
    args = p.parse_args()
    ssp = args.ssp or archive(args.set)
    stop_time = args.stop_time or ssd_stop_time(ssp)

    EcosLib.set_log_level("warn")
    sim = EcosSimulation(step_size=STEP, ssp_path=str(ssp))
    try:
        if not sim.init(parameter_set=args.set):
            raise SystemExit("ecos: init failed")
        moving = []
        for _ in range(round(stop_time / STEP)):
            t = sim.step()
            if sim.get_real("drive::speed") > 0:
                moving.append(t)
        print(f"ecos on {ssp.name} (parameter set {args.set}), {stop_time:g} s")
        print(f"moving {moving[0]:.2f} s to {moving[-1]:.2f} s" if moving else "standing still")
        print(f"distance {sim.get_real('scooter::distance'):.3f} m")
        for name in ("feet.awz_rms", "feet.awx_rms", "comfort.index"):
            print(f"{name} {sim.get_real(f'scooter::{name}'):.6f} m/s2")
        sim.terminate()
    finally:
        sim.free()


if __name__ == "__main__":
    main()
