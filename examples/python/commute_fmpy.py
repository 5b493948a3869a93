"""The 2 km e-scooter commute (target/ssp/commute.ssp) under fmpy's SSP runner.

    .venv/bin/python examples/python/commute_fmpy.py [--set CD] [--stop-time 20]

fmpy's simulate_ssp applies no ParameterBinding of the SSD, ignores its DefaultExperiment and
starts every connection at 0. Each archive therefore also carries its parameter set as one
system-level file, resources/system.ssv (names `<component>.<variable>`, with the connected
inputs at their values at t = 0), which is passed as `parameter_set`; the stop time is read
here. fmpy records connector values only: parameters read 0 in its result.
"""

import argparse
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

from fmpy.ssp.simulation import simulate_ssp
from fmpy.ssp.ssd import read_ssv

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

    steps = round(stop_time / STEP)
    # it steps while time < stop_time, time += STEP: half a step short gives exactly `steps`
    result = simulate_ssp(str(ssp), stop_time=(steps - 0.5) * STEP, step_size=STEP,
                          parameter_set=read_ssv(str(ssp), "resources/system.ssv"))
    # row k: the time a step starts, the values at its end
    end = result["time"] + STEP
    moving = end[result["drive.speed"] > 0]
    last = result[-1]
    print(f"fmpy on {ssp.name} (parameter set {args.set}), {stop_time:g} s")
    print(f"moving {moving[0]:.2f} s to {moving[-1]:.2f} s" if len(moving) else "standing still")
    print(f"distance {last['scooter.distance']:.3f} m")
    for name in ("feet.awz_rms", "feet.awx_rms", "comfort.index"):
        print(f"{name} {last[f'scooter.{name}']:.6f} m/s2")


if __name__ == "__main__":
    main()
