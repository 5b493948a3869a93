"""The e-scooter ride written the way a Python user would write it without the FMU.

Reference implementation for tools/bench-e2e (part c): the same equations as the FMU, in
numpy/scipy, for the cost comparison.

- docs/model.md#mechanics: the three-DOF linear model (body heave, body pitch, front wheel),
  both tyres always in contact (the paper's linear model, FMU `tire.liftoff = false`), the
  FMU's default parameters read from its model description (docs/model.md#parameters; d_fs
  from suspension.zeta), starting in static equilibrium (docs/model.md#initial-state).
- docs/model.md#road: the ISO 8608 road as a sum of harmonics on the pinned grid; synthesised
  once on a fine distance grid by inverse FFT and linearly interpolated (np.interp of s mod
  1 km) in the right-hand side. The rear wheel sees the same road one wheelbase later.
- integration with scipy.integrate.solve_ivp (RK45, rtol 1e-6, atol scipy's default 1e-6:
  1e-9 changes the comfort index by 1e-5 relative), sampled at 1 kHz;
- docs/model.md#iso-weighting: ISO 2631-1 Wk (z) and Wd (x) weighting at the feet, each stage
  of H_h*H_l*H_t*H_s turned into a digital biquad by the bilinear transform
  (scipy.signal.bilinear) and applied with scipy.signal.lfilter at 1 kHz; r.m.s., total
  value, comfort and health indices.

Nothing here is tuned for speed beyond what is natural in numpy: this is the baseline the
FMU is compared with, not a competitor.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray
from scipy.integrate import solve_ivp
from scipy.signal import bilinear, lfilter

from ..fmu import Model
from ..iso2631 import weighting_stages

Array = NDArray[np.float64]
Harmonics = tuple[Array, Array, Array]  # (omega [rad/m], amplitude [m], phase [rad])


@dataclass(frozen=True)
class Params:
    """The model's parameters (SI units), as the FMU declares them."""

    frame_mass: float
    rider_mass: float
    tire_mass: float
    wheelbase: float
    x_cg: float
    z_cg: float
    i_pitch: float
    alpha0: float
    tire_k: float
    tire_d: float
    suspension_k: float
    suspension_zeta: float
    feet_x: float
    feet_z: float

    @classmethod
    def from_model(cls, model: Model) -> Params:
        """The FMU's default parameters, from its model description."""
        names = {"frame_mass": "frame.mass", "rider_mass": "rider.mass",
                 "tire_mass": "tire.mass", "wheelbase": "geometry.wheelbase",
                 "x_cg": "body.x_cg", "z_cg": "body.z_cg", "i_pitch": "body.I_pitch",
                 "alpha0": "fork.alpha0", "tire_k": "tire.k", "tire_d": "tire.d",
                 "suspension_k": "suspension.k", "suspension_zeta": "suspension.zeta",
                 "feet_x": "feet.x", "feet_z": "feet.z"}
        return cls(**{field: model.real_start(name) for field, name in names.items()})


# --------------------------------------------------------------------------- road

def iso8608_harmonics(phi0: float = 2e-6, seed: int = 1, length: float = 1000.0,
                      omega_min: float = 0.02 * math.pi, omega_max: float = 6 * math.pi,
                      waviness: float = 2.0) -> Harmonics:
    """(omega, amplitude, phase) of the built-in road's harmonics, ISO amplitude convention
    A_i = sqrt(2 Phi(Omega_i) dOmega). The phases come from numpy's generator, not the FMU's
    ChaCha20 stream: a statistically equivalent road, not the same one."""
    d_omega = 2 * math.pi / length
    i = np.arange(math.ceil(omega_min / d_omega * (1 - 1e-9)),
                  math.floor(omega_max / d_omega * (1 + 1e-9)) + 1)
    omega = i * d_omega
    amplitude = np.sqrt(2 * phi0 * omega ** -waviness * d_omega)
    phase = np.random.default_rng(seed).uniform(0, 2 * math.pi, omega.size)
    return (np.asarray(omega, dtype=float), np.asarray(amplitude, dtype=float),
            np.asarray(phase, dtype=float))


def road_table(omega: Array, amplitude: Array, phase: Array, length: float = 1000.0,
               nodes: int = 1 << 18) -> tuple[Array, Array, Array]:
    """Heights and slopes z(s_k), dz/ds(s_k) of sum_i A_i sin(Omega_i s + phi_i) on the grid
    s_k = k*length/nodes, exactly, by one inverse FFT each (Omega_i = i*2*pi/length)."""
    index = np.rint(omega * length / (2 * math.pi)).astype(int)
    spectrum = np.zeros(nodes, complex)
    spectrum[index] = amplitude * np.exp(1j * phase)
    height = nodes * np.fft.ifft(spectrum).imag
    spectrum[index] *= omega
    slope = nodes * np.fft.ifft(spectrum).real
    # Close the period (node `nodes` = node 0) so np.interp of s mod length needs no wrap-around
    # (np.interp's own `period=` re-sorts the whole table at every call).
    s = np.arange(nodes + 1) * (length / nodes)
    return (np.asarray(s, dtype=float), np.append(height, height[0]).astype(float),
            np.append(slope, slope[0]).astype(float))


# --------------------------------------------------------------------------- ISO 2631-1

def weight(signal: Array, kind: str, fs: float) -> Array:
    """ISO 2631-1 frequency-weighted signal: each stage bilinear-transformed and lfiltered."""
    out = signal
    for b, a in weighting_stages(kind):
        bz, az = bilinear(b, a, fs=fs)
        out = lfilter(bz, az, out)
    return out


# --------------------------------------------------------------------------- the ride

def ride(p: Params, speed: float = 20 / 3.6, duration: float = 180.0,
         harmonics: Harmonics | None = None, fs: float = 1000.0, rtol: float = 1e-6,
         atol: float = 1e-6, road_length: float = 1000.0,
         method: str = "RK45") -> dict[str, Any]:
    """Rides `duration` seconds at constant `speed` on the road of `harmonics` ((omega,
    amplitude, phase), default: iso8608_harmonics()) and returns the ISO 2631-1 results at the
    feet plus solver statistics."""
    if harmonics is None:
        harmonics = iso8608_harmonics(length=road_length)
    grid, height, slope = road_table(*harmonics, length=road_length)

    # Derived quantities (docs/model.md#mechanics).
    m = p.frame_mass + p.rider_mass
    mt = p.tire_mass
    lb = p.wheelbase / 2 + p.x_cg      # rear axle to CG
    lf = p.wheelbase / 2 - p.x_cg      # CG to the front suspension anchorage
    ca = math.cos(p.alpha0)
    k_fs = p.suspension_k
    d_fs = 2 * p.suspension_zeta * math.sqrt(k_fs * m / 2)
    k_t, d_t = p.tire_k, p.tire_d
    mass = np.array([[m + mt, -mt * lb, 0.0],
                     [-mt * lb, p.i_pitch + mt * lb ** 2, 0.0],
                     [0.0, 0.0, mt]])
    mass_inv = np.linalg.inv(mass)
    wheels = np.array([0.0, -p.wheelbase])  # front, rear: distance offsets of the road

    def road(t: Any) -> tuple[Array, Array]:
        """Road heights and their time derivatives under (front, rear) wheel at time t."""
        s = (speed * t + wheels[:, None] if np.ndim(t) else speed * t + wheels) % road_length
        z = np.interp(s, grid, height)
        dz = speed * np.interp(s, grid, slope)
        return z, dz

    def accelerations(y: Array, z: Array, dz: Array) -> Array:
        """Generalised accelerations from state(s) y = [z_b, pitch, z_w, dz_b, dpitch, dz_w]."""
        zb, pitch, zw, vb, vp, vw = y
        f_s = ca * (k_fs * (zb + lf * pitch - zw) + d_fs * (vb + lf * vp - vw))  # tension > 0
        df_front = -k_t * (zw - z[0]) - d_t * (vw - dz[0])                          # F_c - N0
        df_rear = -k_t * (zb - lb * pitch - z[1]) - d_t * (vb - lb * vp - dz[1])
        forces = np.array([-f_s + df_rear, -lf * f_s - lb * df_rear, f_s + df_front])
        return mass_inv @ forces

    def rhs(t: Any, y: Any) -> Any:
        z, dz = road(t)
        return np.concatenate((y[3:], accelerations(y, z, dz)))

    # Static equilibrium on the road at t = 0 (zero velocities): the suspension is unloaded
    # (F_s = 0) and each tyre sits at its road height, so the body line passes through both.
    z0, _ = road(0.0)
    pitch0 = (z0[0] - z0[1]) / (lf + lb)
    y0 = np.array([z0[1] + lb * pitch0, pitch0, z0[0], 0.0, 0.0, 0.0])

    t = np.arange(int(round(duration * fs)) + 1) / fs
    # `method` is a plain str here; scipy-stubs only accept the Literal names
    sol = solve_ivp(rhs, (0.0, duration), y0, method=method, t_eval=t, rtol=rtol, atol=atol)  # type: ignore[call-overload]
    if not sol.success:
        raise RuntimeError(sol.message)

    # Feet accelerations at 1 kHz (docs/model.md#point-kinematics), weighted, r.m.s.
    # (docs/model.md#iso-metrics).
    ddq = accelerations(sol.y, *road(t))
    a_z = ddq[0] + (p.feet_x - p.x_cg) * ddq[1]
    a_x = -(p.feet_z - p.z_cg) * ddq[1]
    awz_rms = math.sqrt(np.mean(weight(a_z, "Wk", fs) ** 2))
    awx_rms = math.sqrt(np.mean(weight(a_x, "Wd", fs) ** 2))
    return {
        "feet.awz_rms": awz_rms,
        "feet.awx_rms": awx_rms,
        "comfort.index": math.hypot(awx_rms, awz_rms),
        "health.index": max(awz_rms, 1.4 * awx_rms),
        "rhs_evaluations": int(sol.nfev),
    }
