"""The Python examples (examples/python/commute_*.py) run as a user runs them, on the archives
test_system builds, and print the numbers the engines give through escooter_tools."""

import re
import subprocess
import sys

import pytest

from escooter_tools.paths import ROOT
from escooter_tools.system.engines import RUNNERS
from escooter_tools.system.structure import STEP, TRIP
from test_system import fmus, ssps  # noqa: F401  (module fixtures)

T_END = 20.0
NUMBER = r"(-?[0-9.]+)"


def run_example(engine: str, *args: str) -> str:
    script = ROOT / "examples" / "python" / f"commute_{engine}.py"
    proc = subprocess.run([sys.executable, str(script), *args], capture_output=True,
                          text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr
    return proc.stdout


def printed(text: str, name: str) -> float:
    match = re.search(rf"^{re.escape(name)} {NUMBER}", text, re.MULTILINE)
    assert match, f"{name} not in:\n{text}"
    return float(match.group(1))


@pytest.mark.parametrize("set_name", ["commute", "CD"])
@pytest.mark.parametrize("engine", sorted(RUNNERS))
def test_example_prints_the_engines_numbers(ssps, engine, set_name):  # noqa: F811
    ssp = ssps[set_name]
    text = run_example(engine, "--set", set_name, "--ssp", str(ssp), "--stop-time", str(T_END))
    assert text.startswith(f"{engine} on {ssp.name} (parameter set {set_name}), 20 s\n")
    names = ["distance", "feet.awz_rms", "feet.awx_rms", "comfort.index"]
    run = RUNNERS[engine](ssp, [("scooter", n) for n in names], T_END, STEP)
    for name in names:
        # printed to 3 (distance) or 6 decimals
        want = float(run[f"scooter.{name}"][-1])
        assert printed(text, name) == pytest.approx(want, abs=6e-4 if name == "distance"
                                                    else 6e-7), name
    moving = re.search(rf"^moving {NUMBER} s to {NUMBER} s$", text, re.MULTILINE)
    assert moving, text
    # the trip starts after 1 s standing; ecos's clock is a rounding past 1 s at step 100
    assert float(moving.group(1)) == (1.0 if engine != "libcosim" else 1.01)
    assert float(moving.group(2)) == T_END


def test_ecos_example_rides_the_whole_trip_to_the_ssds_stop_time(ssps):  # noqa: F811
    """Without --stop-time the example reads the SSD's (380 s): the trip stands 1 s,
    accelerates 20/3.6 s at 1 m/s2, cruises, brakes at 4 m/s2 to a stop at 2000 m."""
    text = run_example("ecos", "--ssp", str(ssps["commute"]))
    assert text.startswith("ecos on commute.ssp (parameter set commute), 380 s\n")
    v = TRIP["cycle.v_cruise"]
    end = 1.0 + v / 1.0 + TRIP["cycle.cruise_distance"] / v + v / 4.0
    moving = re.search(rf"^moving {NUMBER} s to {NUMBER} s$", text, re.MULTILINE)
    assert moving, text
    assert float(moving.group(2)) == pytest.approx(end, abs=STEP)
    assert end == pytest.approx(364.47, abs=5e-3)
    assert printed(text, "distance") == pytest.approx(2000.0, abs=1e-3)
