"""The commute system once: its components, connections and parameter sets.

Three FMUs: `drive` (drive cycle: speed profile), `scooter` (this project's FMU) and `road`
(road profile streamed by distance). The scooter's `distance` output depends on no input, in a
step or at initialization (its model structure lists none), so the loop scooter -> road ->
scooter is not algebraic: `check_no_algebraic_loop` asserts that from the model descriptions.

No component is named like the first part of one of its own variables (`cycle` would be, with
`cycle.v_cruise`): OMSimulator reads a component's parameter `cycle.repeat` bound to component
`cycle` as `repeat`, an unknown variable.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path

from fmpy import read_model_description

from ..paths import ROOT

FMU_DIR = ROOT / "target" / "fmu"
SSP_DIR = ROOT / "target" / "ssp"
SSP = SSP_DIR / "commute.ssp"
"""The system with the default parameter set (`commute`)."""
OSP_DIR = SSP_DIR / "commute-osp"
SYSTEM = "commute"
STEP = 0.01
"""Communication step of the system [s] (the scooter's default internal step divides it)."""

# ISO 8608 road classes: Phi(Omega0) at Omega0 = 1 rad/m [m3], the scooter's road.phi0
ROAD_CLASSES: dict[str, float] = {"AB": 2e-6, "BC": 8e-6, "CD": 32e-6, "DE": 128e-6,
                                  "EF": 512e-6}

# The 2 km trip: stand 1 s, accelerate at 1 m/s2 to 20 km/h, cruise, brake hard (4 m/s2) to
# stop at 2000 m, stand 5 s
TRIP_LENGTH = 2000.0
V_CRUISE = 20.0 / 3.6
ACCEL = 1.0
DECEL = 4.0
TRIP: dict[str, float | int | bool] = {
    "cycle.v_cruise": V_CRUISE,
    "cycle.accel": ACCEL,
    "cycle.decel": DECEL,
    "cycle.t_start": 1.0,
    # the distance at cruise speed: the trip less the accelerating and the braking distance
    "cycle.cruise_distance": TRIP_LENGTH - V_CRUISE**2 / (2 * ACCEL) - V_CRUISE**2 / (2 * DECEL),
    "cycle.t_stop": 5.0,
    "cycle.repeat": False,
}

AT_REST: dict[tuple[str, str], float] = {("drive", "speed"): 0.0, ("scooter", "distance"): 0.0,
                                         ("road", "road_height"): 0.0}
"""Every connected output at t = 0: the trip stands still (cycle.t_start > 0) at distance 0, on
a road at height 0 (the commute profile starts there; the road-class sets scale it to 0)."""


@dataclass(frozen=True)
class Component:
    name: str
    fmu: str
    """File name in target/fmu/ (and under resources/ in the SSP)."""


@dataclass(frozen=True)
class Connection:
    start: tuple[str, str]
    end: tuple[str, str]


@dataclass
class ParameterSet:
    """Start values per component: component -> variable -> value."""
    name: str
    description: str
    values: dict[str, dict[str, float | int | bool]] = field(default_factory=dict)


COMPONENTS = (Component("drive", "drive_cycle.fmu"), Component("scooter", "escooter.fmu"),
              Component("road", "road_profile.fmu"))

CONNECTIONS = (
    Connection(("drive", "speed"), ("scooter", "speed")),
    Connection(("scooter", "distance"), ("road", "distance")),
    Connection(("road", "road_height"), ("scooter", "road_height")),
)


def parameter_sets() -> dict[str, ParameterSet]:
    """`commute` (the default: built-in road flat, the road unit's profile) and one set per
    ISO 8608 class (the scooter's built-in road of that class, the road unit scaled to 0)."""
    sets = {"commute": ParameterSet(
        "commute", "the road unit's profile (1 km AB then 1 km CD); built-in road flat",
        {"drive": dict(TRIP), "scooter": {"road.phi0": 0.0}, "road": {"profile.scale": 1.0}})}
    for cls, phi0 in ROAD_CLASSES.items():
        sets[cls] = ParameterSet(
            cls, f"the scooter's built-in ISO 8608 class {cls} road; road unit scaled to 0",
            {"drive": dict(TRIP), "scooter": {"road.phi0": phi0},
             "road": {"profile.scale": 0.0}})
    return sets


def ssp_path(set_name: str = "commute", folder: Path = SSP_DIR) -> Path:
    """The archive whose SSD binds `set_name`: commute.ssp for the default set, else
    commute-<set>.ssp (one per road class, so that every SSP engine can select a class)."""
    return folder / ("commute.ssp" if set_name == "commute" else f"commute-{set_name}.ssp")


def fmu_paths(fmu_dir: Path = FMU_DIR) -> dict[str, Path]:
    return {c.name: fmu_dir / c.fmu for c in COMPONENTS}


def missing_fmus(fmu_dir: Path = FMU_DIR) -> list[Path]:
    return [p for p in fmu_paths(fmu_dir).values() if not p.is_file()]


def feedthrough(fmu: Path, initial: bool = False) -> dict[str, set[str]]:
    """output name -> the input names it depends on directly: in a step (ModelStructure/
    Outputs) or, with `initial`, at initialization (ModelStructure/InitialUnknowns)."""
    md = read_model_description(str(fmu))
    out: dict[str, set[str]] = {}
    for unknown in md.initialUnknowns if initial else md.outputs:
        if unknown.variable.causality != "output":
            continue
        deps = unknown.dependencies
        if deps is None:  # no dependencies attribute: depends on every input
            inputs = {v.name for v in md.modelVariables if v.causality == "input"}
        else:
            inputs = {v.name for v in deps if v.causality == "input"}
        out[unknown.variable.name] = inputs
    return out


def check_no_algebraic_loop(fmus: Mapping[str, Path],
                            connections: Sequence[Connection] = CONNECTIONS) -> None:
    """Raise ValueError if the connections close a loop of direct feedthroughs, in a step or
    at initialization (where OMSimulator looks for loops too)."""
    for initial in (False, True):
        through = {name: feedthrough(path, initial) for name, path in fmus.items()}
        find_loop(through, connections, "initialization" if initial else "step")


def find_loop(through: Mapping[str, Mapping[str, set[str]]],
              connections: Sequence[Connection], phase: str) -> None:
    # edges between ports: an input feeds the outputs depending on it; a connection feeds
    # its end input from its start output
    edges: dict[tuple[str, str], set[tuple[str, str]]] = {}
    for comp, outs in through.items():
        for out, ins in outs.items():
            for i in ins:
                edges.setdefault((comp, i), set()).add((comp, out))
    for c in connections:
        edges.setdefault(c.start, set()).add(c.end)
    state: dict[tuple[str, str], int] = {}

    def visit(node: tuple[str, str], path: list[tuple[str, str]]) -> None:
        state[node] = 1
        for nxt in sorted(edges.get(node, ())):
            if state.get(nxt) == 1:
                loop = " -> ".join(".".join(n) for n in [*path, node, nxt])
                raise ValueError(f"algebraic loop ({phase}): {loop}")
            if nxt not in state:
                visit(nxt, [*path, node])
        state[node] = 2

    for node in sorted(edges):
        if node not in state:
            visit(node, [])
