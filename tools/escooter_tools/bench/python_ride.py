"""The e-scooter ride written the way a Python user would write it without the FMU.

Reference implementation for tools/bench-e2e (issue #8, point 2c): the same equations as the
FMU, in numpy/scipy, for the cost comparison.

- SPEC §1: the three-DOF linear model (body heave, body pitch, front wheel), both tyres always
  in contact (the paper's linear model, FMU `tire.liftoff = false`), SPEC default parameters
  (I_pitch 17.2 kg m2, alpha0 15 deg, d_fs from zeta 0.25), starting in static equilibrium.
- SPEC §2: the ISO 8608 road as a sum of harmonics on the pinned grid; synthesised once on a
  fine distance grid by inverse FFT and linearly interpolated (np.interp of s mod 1 km) in the
  right-hand side. The rear wheel sees the same road one wheelbase later.
- integration with scipy.integrate.solve_ivp (RK45, rtol 1e-6, atol scipy's default 1e-6:
  1e-9 changes the comfort index by 1e-5 relative), sampled at 1 kHz;
- SPEC §3: ISO 2631-1 Wk (z) and Wd (x) weighting at the feet, each stage of H_h*H_l*H_t*H_s
  turned into a digital biquad by the bilinear transform (scipy.signal.bilinear) and applied
  with scipy.signal.lfilter at 1 kHz; r.m.s., total value, comfort and health indices.

Nothing here is tuned for speed beyond what is natural in numpy: this is the baseline the
FMU is compared with, not a competitor.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.integrate import solve_ivp
from scipy.signal import bilinear, lfilter


@dataclass(frozen=True)
class Params:
    """SPEC §1 default parameters (SI units)."""
    frame_mass: float = 10.741
    rider_mass: float = 71.0
    tire_mass: float = 1.0
    wheelbase: float = 1.083
    x_cg: float = 0.0198
    z_cg: float = 0.6726
    i_pitch: float = 17.2
    alpha0: float = math.radians(15.0)
    tire_k: float = 1.3e5
    tire_d: float = 100.0
    suspension_k: float = 2.4e5
    suspension_zeta: float = 0.25
    feet_x: float = 0.0
    feet_z: float = 0.025


# --------------------------------------------------------------------------- road (SPEC §2)

def iso8608_harmonics(phi0=2e-6, seed=1, length=1000.0, omega_min=0.02 * math.pi,
                      omega_max=6 * math.pi, waviness=2.0):
    """(omega, amplitude, phase) of the built-in road's harmonics, ISO amplitude convention
    A_i = sqrt(2 Phi(Omega_i) dOmega). The phases come from numpy's generator, not the FMU's
    ChaCha20 stream: a statistically equivalent road, not the same one."""
    d_omega = 2 * math.pi / length
    i = np.arange(math.ceil(omega_min / d_omega * (1 - 1e-9)),
                  math.floor(omega_max / d_omega * (1 + 1e-9)) + 1)
    omega = i * d_omega
    amplitude = np.sqrt(2 * phi0 * omega ** -waviness * d_omega)
    phase = np.random.default_rng(seed).uniform(0, 2 * math.pi, omega.size)
    return omega, amplitude, phase


def road_table(omega, amplitude, phase, length=1000.0, nodes=1 << 18):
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
    return s, np.append(height, height[0]), np.append(slope, slope[0])


# --------------------------------------------------------------------------- ISO 2631-1 (SPEC §3)

def weighting_stages(kind: str):
    """Continuous-time stages (b, a) in s of Wk or Wd: H_h, H_l, H_t (and H_s for Wk)."""
    w = lambda f: 2 * math.pi * f  # noqa: E731
    q1 = q2 = 1 / math.sqrt(2)
    if kind == "Wk":
        f3, f4, q4, step = 12.5, 12.5, 0.63, (2.37, 0.91, 3.35, 0.91)
    elif kind == "Wd":
        f3, f4, q4, step = 2.0, 2.0, 0.63, None
    else:
        raise ValueError(kind)
    w1, w2, w3, w4 = w(0.4), w(100.0), w(f3), w(f4)
    stages = [
        ([1.0, 0.0, 0.0], [1.0, w1 / q1, w1 ** 2]),           # high-pass H_h
        ([w2 ** 2], [1.0, w2 / q2, w2 ** 2]),                   # low-pass H_l
        ([1 / w3, 1.0], [1 / w4 ** 2, 1 / (q4 * w4), 1.0]),      # transition H_t (K = 1)
    ]
    if step is not None:                                        # upward step H_s
        f5, q5, f6, q6 = step
        w5, w6 = w(f5), w(f6)
        stages.append(([1.0, w5 / q5, w5 ** 2], [1.0, w6 / q6, w6 ** 2]))
    return stages


def weight(signal, kind: str, fs: float):
    """ISO 2631-1 frequency-weighted signal: each stage bilinear-transformed and lfiltered."""
    out = signal
    for b, a in weighting_stages(kind):
        bz, az = bilinear(b, a, fs=fs)
        out = lfilter(bz, az, out)
    return out


# --------------------------------------------------------------------------- the ride (SPEC §1)

def ride(speed=20 / 3.6, duration=180.0, harmonics=None, p: Params = Params(), fs=1000.0,
         rtol=1e-6, atol=1e-6, road_length=1000.0, method="RK45"):
    """Rides `duration` seconds at constant `speed` on the road of `harmonics` ((omega,
    amplitude, phase), default: iso8608_harmonics()) and returns the ISO 2631-1 results at the
    feet plus solver statistics."""
    if harmonics is None:
        harmonics = iso8608_harmonics(length=road_length)
    grid, height, slope = road_table(*harmonics, length=road_length)

    # Derived quantities (SPEC §1).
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

    def road(t):
        """Road heights and their time derivatives under (front, rear) wheel at time t."""
        s = (speed * t + wheels[:, None] if np.ndim(t) else speed * t + wheels) % road_length
        z = np.interp(s, grid, height)
        dz = speed * np.interp(s, grid, slope)
        return z, dz

    def accelerations(y, z, dz):
        """Generalised accelerations from state(s) y = [z_b, pitch, z_w, dz_b, dpitch, dz_w]."""
        zb, pitch, zw, vb, vp, vw = y
        f_s = ca * (k_fs * (zb + lf * pitch - zw) + d_fs * (vb + lf * vp - vw))  # tension > 0
        df_front = -k_t * (zw - z[0]) - d_t * (vw - dz[0])                          # F_c - N0
        df_rear = -k_t * (zb - lb * pitch - z[1]) - d_t * (vb - lb * vp - dz[1])
        forces = np.array([-f_s + df_rear, -lf * f_s - lb * df_rear, f_s + df_front])
        return mass_inv @ forces

    def rhs(t, y):
        z, dz = road(t)
        return np.concatenate((y[3:], accelerations(y, z, dz)))

    # Static equilibrium on the road at t = 0 (zero velocities): the suspension is unloaded
    # (F_s = 0) and each tyre sits at its road height, so the body line passes through both.
    z0, _ = road(0.0)
    pitch0 = (z0[0] - z0[1]) / (lf + lb)
    y0 = np.array([z0[1] + lb * pitch0, pitch0, z0[0], 0.0, 0.0, 0.0])

    t = np.arange(int(round(duration * fs)) + 1) / fs
    sol = solve_ivp(rhs, (0.0, duration), y0, method=method, t_eval=t, rtol=rtol, atol=atol)
    if not sol.success:
        raise RuntimeError(sol.message)

    # Feet accelerations at 1 kHz (SPEC §1 point kinematics), weighted, r.m.s. (SPEC §3).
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


if __name__ == "__main__":
    import time
    t0 = time.perf_counter()
    r = ride()
    print(r, f"{time.perf_counter() - t0:.2f} s")
