"""Feed a road of your own to the FMU through fmpy's simulate_fmu(input=...), sampled as
docs/inputs.md#road-sampling recommends, and compare it with the same road built in: the
default AB road at 20 km/h for 60 s, written by the project's road_profile tool as a time
signal, fed to `road_height` with the built-in road switched off (road.phi0 = 0).

fmpy sets the input at each communication point and the FMU holds it over the step, so the
communication step (the output interval) is the road's sampling, and a held road has no rate
for the tyre damper: at 1 ms the comfort index is 0.8 % off the built-in road's, at 10 ms
0.9 %. Fed step by step with its rate (FMI 2.0's fmi2SetRealInputDerivatives) it is within
0.1 % at 1 ms. The table printed is docs/inputs.md#road-sampling's.

    python examples/python/road_input.py [escooter.fmu] [road_profile binary]
"""

from __future__ import annotations

import io
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave

ROOT = Path(__file__).resolve().parents[2]
FMU = ROOT / "target" / "fmu" / "escooter.fmu"
ROAD_PROFILE = ROOT / "target" / "release" / "road_profile"
SPEED, STOP = 20 / 3.6, 60.0
ROW = 0.01  # metres between the table's rows: well below the shortest wavelength, 0.33 m
INTERVALS = [0.01, 0.001, 0.0005]  # communication steps [s]


def road_table(road_profile: Path = ROAD_PROFILE) -> np.ndarray:
    """The built-in road as a time signal: time [s], road_height [m], road_height_rate [m/s]."""
    distance = SPEED * STOP + 2.0  # the rear wheel's last wheelbase included, with a margin
    text = subprocess.run([str(road_profile), "--speed", repr(SPEED), "--step", repr(ROW),
                           "--distance", repr(distance), "--slope"],
                          capture_output=True, text=True, check=True).stdout
    return np.genfromtxt(io.StringIO(text), delimiter=",", names=True)


def comfort(fmu: Path, interval: float, road: np.ndarray | None = None) -> float:
    """comfort.index at the end of the ride: the built-in road, or `road` fed as an input."""
    start: dict[str, float] = {"speed": SPEED}
    if road is not None:
        start["road.phi0"] = 0.0
    signal = None if road is None else road[["time", "road_height"]]
    res = simulate_fmu(str(fmu), stop_time=STOP, output_interval=interval, start_values=start,
                       input=signal, output=["comfort.index"])
    return float(res["comfort.index"][-1])


def comfort_with_rates(fmu: Path, interval: float, road: np.ndarray) -> float:
    """comfort.index with `road` fed step by step through FMU2Slave together with its time
    derivative (fmi2SetRealInputDerivatives), which the FMU ramps over each step."""
    md = read_model_description(str(fmu))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    unzipped = extract(str(fmu))
    slave = FMU2Slave(guid=md.guid, unzipDirectory=unzipped,
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName="road")
    try:
        slave.instantiate()
        slave.setupExperiment(startTime=0.0, stopTime=STOP)
        slave.setReal([vr["road.phi0"], vr["speed"]], [0.0, SPEED])
        t, height, rate = road["time"], road["road_height"], road["road_height_rate"]
        slave.setReal([vr["road_height"]], [float(height[0])])
        slave.enterInitializationMode()
        slave.exitInitializationMode()
        for k in range(round(STOP / interval)):
            now = k * interval
            slave.setReal([vr["road_height"]], [float(np.interp(now, t, height))])
            dz = float(np.interp(now, t, rate))
            slave.setRealInputDerivatives([vr["road_height"]], [1], [dz])
            slave.doStep(currentCommunicationPoint=now, communicationStepSize=interval)
        value = slave.getReal([vr["comfort.index"]])[0]
        slave.terminate()
        slave.freeInstance()
    finally:
        shutil.rmtree(unzipped, ignore_errors=True)
    return value


def compare(fmu: Path = FMU, road_profile: Path = ROAD_PROFILE,
            intervals: list[float] = INTERVALS) -> list[tuple[float, float, float, float]]:
    """(interval, comfort.index on the built-in road, fed by input=, fed with its rate)."""
    road = road_table(road_profile)
    return [(h, comfort(fmu, h), comfort(fmu, h, road), comfort_with_rates(fmu, h, road))
            for h in intervals]


if __name__ == "__main__":
    fmu = Path(sys.argv[1]) if len(sys.argv) > 1 else FMU
    tool = Path(sys.argv[2]) if len(sys.argv) > 2 else ROAD_PROFILE
    print("| communication step | built in | fed by input= | fed with its rate |")
    print("|---|---|---|---|")
    for h, built_in, fed, ramped in compare(fmu, tool):
        off = 100 * (fed / built_in - 1), 100 * (ramped / built_in - 1)
        print(f"| {1000 * h:g} ms | {built_in:.4f} | {fed:.4f} ({off[0]:+.2f} %) | "
              f"{ramped:.4f} ({off[1]:+.2f} %) |")
