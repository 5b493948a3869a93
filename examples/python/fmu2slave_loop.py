"""Step an e-scooter ride call by call with fmpy's FMU2Slave (the FMI 2.0 archive): 10 s at
15 km/h on the built-in road with the paper's amplitudes (road.amplitude = 2), the speed set
at the top of every step, the first one included. A speed set before the first step is where
the ride starts, not an acceleration (docs/inputs.md#speed): the ride is the one simulate_fmu
gives with the speed as a start value.

    python examples/python/fmu2slave_loop.py [path/to/escooter.fmu]
"""

from __future__ import annotations

import shutil
import sys
from pathlib import Path

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

FMU = Path(__file__).resolve().parents[2] / "target" / "fmu" / "escooter.fmu"
STOP, STEP, SPEED = 10.0, 0.01, 15 / 3.6
START = {"road.amplitude": 2}
RESULTS = ["feet.awz_rms", "feet.awx_rms", "comfort.index", "health.index", "vehicle.a_x",
           "distance"]


def ride(fmu: Path = FMU) -> dict[str, float]:
    """The outputs in RESULTS at the end of the ride."""
    md = read_model_description(str(fmu))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    unzipped = extract(str(fmu))
    slave = FMU2Slave(guid=md.guid, unzipDirectory=unzipped,
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName="scooter")
    try:
        slave.instantiate()
        slave.setInteger([vr["road.amplitude"]], [2])
        slave.setupExperiment(startTime=0.0, stopTime=STOP)
        slave.enterInitializationMode()
        slave.exitInitializationMode()
        for k in range(round(STOP / STEP)):
            slave.setReal([vr["speed"]], [SPEED])
            slave.doStep(currentCommunicationPoint=k * STEP, communicationStepSize=STEP)
        values = slave.getReal([vr[name] for name in RESULTS])
        slave.terminate()
        slave.freeInstance()
    finally:
        shutil.rmtree(unzipped, ignore_errors=True)
    return dict(zip(RESULTS, values))


if __name__ == "__main__":
    for name, value in ride(Path(sys.argv[1]) if len(sys.argv) > 1 else FMU).items():
        print(f"{name:15} {value:.6g}")
