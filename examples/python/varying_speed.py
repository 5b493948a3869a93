"""A ride whose speed changes, fed to fmpy's simulate_fmu as an input table: from standstill to
20 km/h at 1 m/s2, a cruise, a brake at 3 m/s2 to a stop, on a flat road with the paper's
linear tyre. Without input derivatives the FMU takes each step's change of speed as the
vehicle's acceleration, felt over the next step (docs/inputs.md#speed): `vehicle.a_x` is the
profile's slope, one step late; braking moves load from the rear tyre to the front, by
Q_a |a| / wheelbase with Q_a = M (z_cg + r) + 2 m_t r (docs/model.md#varying-speed).

    python examples/python/varying_speed.py [path/to/escooter.fmu]
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
from fmpy import simulate_fmu

FMU = Path(__file__).resolve().parents[2] / "target" / "fmu" / "escooter.fmu"
V = 20 / 3.6
ACCEL, BRAKE = 1.0, -3.0  # [m/s2]
T_CRUISE, T_BRAKE = 1.0 + V / ACCEL, 12.0  # end of the speed-up, start of the brake [s]
T_STOP = T_BRAKE + V / -BRAKE
STOP, STEP = 16.0, 0.01
START = {"road.phi0": 0.0, "tire.liftoff": False}
OUTPUTS = ["vehicle.a_x", "tire.rear_force", "tire.front_force", "distance", "feet.awx_rms"]


def profile() -> np.ndarray:
    """The speed table: still for 1 s, up at ACCEL, cruise, down at BRAKE, still."""
    rows = [(0.0, 0.0), (1.0, 0.0), (T_CRUISE, V), (T_BRAKE, V), (T_STOP, 0.0), (STOP, 0.0)]
    return np.array(rows, dtype=[("time", np.float64), ("speed", np.float64)])


def ride(fmu: Path = FMU) -> np.ndarray:
    """Every output in OUTPUTS at every communication point."""
    return simulate_fmu(str(fmu), stop_time=STOP, output_interval=STEP, start_values=START,
                        input=profile(), output=OUTPUTS)


def load_transfer(a: float) -> float:
    """The rear tyre's steady loss of load at a vehicle acceleration a < 0 [N], defaults."""
    m, z_cg, r, m_t, wheelbase = 10.741 + 71.0, 0.6726, 0.125, 1.0, 1.083
    return (m * (z_cg + r) + 2 * m_t * r) * -a / wheelbase


if __name__ == "__main__":
    res = ride(Path(sys.argv[1]) if len(sys.argv) > 1 else FMU)
    t = res["time"]
    cruise = (t > T_CRUISE + 1) & (t < T_BRAKE)
    late_brake = (t > T_STOP - 0.5) & (t < T_STOP - STEP)
    drop = res["tire.rear_force"][cruise].mean() - res["tire.rear_force"][late_brake].mean()
    up = (t > 2) & (t < T_CRUISE)
    print(f"vehicle.a_x speeding up  {res['vehicle.a_x'][up].mean():.4f} m/s2")
    print(f"vehicle.a_x braking      {res['vehicle.a_x'][late_brake].mean():.4f} m/s2")
    print(f"rear tyre unloaded by    {drop:.1f} N (steady, by hand {load_transfer(BRAKE):.1f} N)")
    print(f"distance                 {res['distance'][-1]:.3f} m")
    print(f"feet.awx_rms             {res['feet.awx_rms'][-1]:.4f} m/s2")
