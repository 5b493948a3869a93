"""The 2 km e-scooter commute (target/ssp/commute.ssp) under libcosim, through libcosimpy.

    .venv/bin/python examples/python/commute_libcosim.py [--set CD] [--stop-time 20]

libcosim applies the parameter set the archive binds (commute.ssp: `commute`, the road unit's
1 km AB + 1 km CD profile; commute-CD.ssp: `CD`, the scooter's built-in class CD road), so a
road class is chosen by its archive. It reads the SSD's start time but not its stop time: the
stop time is read here. Prints when the scooter moved, how far it went and its ISO 2631-1
results at the feet at the end.
"""

import argparse
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimObserver import CosimObserver

SSP_DIR = Path(__file__).resolve().parents[2] / "target" / "ssp"
STEP_NS = 10_000_000  # 10 ms communication step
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

    log_output_level(CosimLogLevel.WARNING)
    execution = CosimExecution.from_ssp_file(str(ssp), step_size=STEP_NS)
    index = {s.name.decode(): s.index for s in execution.slave_infos()}
    ref = {(name, v.name.decode()): v.reference for name, i in index.items()
           for v in execution.slave_variables(i)}
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer=observer)

    def real(component: str, variable: str) -> float:
        return observer.last_real_values(index[component], [ref[(component, variable)]])[0]

    moving = []
    for k in range(1, round(stop_time * 1e9 / STEP_NS) + 1):
        execution.step()
        if real("drive", "speed") > 0:
            moving.append(k * STEP_NS / 1e9)
    print(f"libcosim on {ssp.name} (parameter set {args.set}), {stop_time:g} s")
    print(f"moving {moving[0]:.2f} s to {moving[-1]:.2f} s" if moving else "standing still")
    print(f"distance {real('scooter', 'distance'):.3f} m")
    for name in ("feet.awz_rms", "feet.awx_rms", "comfort.index"):
        print(f"{name} {real('scooter', name):.6f} m/s2")


if __name__ == "__main__":
    main()
