"""The rides of the table: archive, road, speed (constant or a table), duration.

Beyond a ride's chaos horizon (docs/chaos.md) two correct masters part like two rides of one
road a hair apart, so there a row is judged against an ensemble of Co-Simulation rides, not
against one reference ride.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..paths import ROOT

FMU_DIR = ROOT / "target" / "fmu"
ARCHIVES = {"fmi2": FMU_DIR / "escooter.fmu", "fmi3": FMU_DIR / "escooter-fmi3.fmu"}
SSP = ROOT / "target" / "ssp" / "commute.ssp"

ROADS = {"AB": 2e-6, "BC": 8e-6, "CD": 3.2e-5, "DE": 1.28e-4}
"""ISO 8608 classes as road.phi0 [m3]."""

HORIZON_1PCT = {"AB": math.inf, "BC": 28.8, "CD": 7.4, "DE": 4.4}
"""Mean 1 % predictability horizon [s] of docs/chaos.md at the default speed and tyre."""

RTOLS = (1e-4, 1e-6, 1e-8, 1e-10)

SPEED = 20.0 / 3.6
"""The FMU's default speed [m/s]."""

ISO_RESULTS = ("feet.awz_rms", "feet.awx_rms", "feet.vdv_z", "comfort.index", "health.index",
               "seat.awz_rms")
"""The numbers a row's deviation is taken over (the largest relative difference)."""


@dataclass(frozen=True)
class Scenario:
    archive: str
    """'fmi2' or 'fmi3'."""
    road: str
    stop_time: float
    varying: bool = False
    """Speed from `speed_points` instead of the default constant speed."""

    @property
    def fmu(self) -> str:
        return str(ARCHIVES[self.archive])

    @property
    def phi0(self) -> float:
        return ROADS[self.road]

    @property
    def start_values(self) -> dict[str, float]:
        return {"road.phi0": self.phi0}

    @property
    def inside_horizon(self) -> bool:
        """Short enough for one reference ride: at constant speed, at most half the 1 %
        horizon (ME and CS part sooner than the docs' twins, which start 1e-10 m/s apart).
        Never with a varying speed: accelerating and braking make the tyres leave the road on
        any road, and masters feed the speed differently (held over a step, or interpolated
        with its derivative), which moves the road under the wheels by millimetres."""
        return not self.varying and self.stop_time <= HORIZON_1PCT[self.road] / 2

    def speed_points(self) -> list[tuple[float, float]]:
        return speed_points(self.stop_time) if self.varying else []

    @property
    def label(self) -> str:
        speed = "accelerate, brake, stand" if self.varying else "20 km/h"
        return f"{self.road}, {speed}, {self.stop_time:g} s"


def speed_points(stop_time: float) -> list[tuple[float, float]]:
    """A ride that accelerates from 20 to 25 km/h over the first 30 %, brakes to a stop by
    80 % and stands: (time, speed) knots on whole milliseconds, linear between."""
    def knot(f: float) -> float:
        return round(f * stop_time, 3)

    return [(0.0, SPEED), (knot(0.3), 25.0 / 3.6), (knot(0.8), 0.0), (stop_time, 0.0)]


def speed_at(points: list[tuple[float, float]], t: float) -> tuple[float, float]:
    """Speed and its slope at t (the slope of the segment t starts)."""
    for (t0, v0), (t1, v1) in zip(points, points[1:]):
        if t0 <= t < t1:
            slope = (v1 - v0) / (t1 - t0)
            return v0 + slope * (t - t0), slope
    return points[-1][1], 0.0


def matrix(kind: str) -> list[Scenario]:
    """'tiny' (the pytest), 'quick' (the default: AB and CD, 3 s at constant speed, 10 s
    varying) or 'full' (4 roads, constant and varying speed, 30 s rides), both archives."""
    if kind == "tiny":
        return [Scenario("fmi2", "AB", 1.0), Scenario("fmi3", "CD", 1.0)]
    if kind == "quick":
        return [Scenario(a, r, 10.0 if v else 3.0, v) for a in ARCHIVES for r in ("AB", "CD")
                for v in (False, True)]
    if kind == "full":
        return [Scenario(a, r, 30.0, v) for a in ARCHIVES for r in ROADS for v in (False, True)]
    raise ValueError(f"unknown matrix {kind!r}")
