"""The timed rides the benchmarks share, on the project's fmpy wrapper (escooter_tools.fmu).

The hot loops call fmpy's FMU2Slave methods directly (bound once, value references resolved
once), so what is timed is fmpy and the FMU, not a Python layer of this package.
"""

from __future__ import annotations

import time
from collections.abc import Mapping, Sequence

from ..fmu import Instance, Model

SPEED = 20 / 3.6  # m/s
READ = ["feet.a_z", "comfort.index", "distance"]  # outputs read at every communication point
ONE_STEP_NAMES = ["comfort.index", "feet.awz_rms", "feet.awx_rms", "distance"]


def start(model: Model, stop: float, values: Mapping[str, object] | None = None) -> Instance:
    """An initialized instance: start values set, setupExperiment(0, stop), initialization."""
    inst = model.instantiate(f"bench-{model.identifier}")
    inst.initialize(stop_time=stop, start_values=values)
    return inst


def one_step_ride(model: Model, duration: float, liftoff: bool = True,
                  names: Sequence[str] = ONE_STEP_NAMES) -> tuple[float, float, dict[str, float]]:
    """A whole ride in one doStep, instantiate to freeInstance: (wall s, doStep s, values)."""
    t0 = time.perf_counter()
    inst = start(model, duration, {"speed": SPEED, "tire.liftoff": liftoff})
    t1 = time.perf_counter()
    inst.slave.doStep(0.0, duration)
    t2 = time.perf_counter()
    values = dict(zip(names, inst.slave.getReal(model.vrs(names))))
    inst.terminate()
    inst.free()
    t3 = time.perf_counter()
    return t3 - t0, t2 - t1, values


def comm_loop_ride(model: Model, vrs: Sequence[int], steps: int, h: float,
                   values: Mapping[str, object] | None = None) -> float:
    """doStep(h) + getReal(vrs) at every point, timed from instantiate to freeInstance."""
    t0 = time.perf_counter()
    inst = start(model, steps * h, values)
    do, get = inst.slave.doStep, inst.slave.getReal
    vr = list(vrs)
    for i in range(steps):
        do(i * h, h)
        get(vr)
    inst.terminate()
    inst.free()
    return time.perf_counter() - t0
