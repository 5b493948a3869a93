"""Both archives (FMI 2.0 and FMI 3.0, each with Co-Simulation and Model Exchange) pass fmpy's
and fmu-manipulation-toolbox's checkers, which do reject a broken one."""

import re
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest
from fmpy import read_model_description
from fmpy.validation import validate_fmu

FMUTOOL = Path(sys.executable).parent / "fmutool"
REQUIRED = [
    "road_height", "speed", "tire.k", "tire.liftoff", "suspension.k", "road.phi0", "road.seed",
    "road.amplitude", "road.length", "health.exposure",
    "feet.a_z", "feet.a_x", "seat.a_z", "hands.a_z", "feet.awz", "feet.awx", "feet.awz_rms",
    "feet.awx_rms", "feet.a_v", "feet.vdv_z", "feet.mtvv_z", "feet.crest_z", "comfort.index",
    "comfort.category", "health.index", "health.zone", "body.z", "body.pitch", "wheel_front.z",
    "tire.front_force", "tire.rear_force", "tire.front_contact", "tire.rear_contact",
    "fork.horizontal_force", "distance", "road.front", "road.rear",
]


def fmutool_check(fmu: Path) -> tuple:
    """Run `fmutool -input FMU -check`; returns (exit code, ERROR lines, whole output)."""
    proc = subprocess.run([str(FMUTOOL), "-input", str(fmu), "-check"],
                          capture_output=True, text=True)
    output = proc.stdout + proc.stderr
    plain = re.sub(r"\x1b\[[0-9;]*m", "", output)  # strip colorama's colours
    errors = [line for line in plain.splitlines() if re.match(r"\s*(ERROR|CRITICAL)\b", line)]
    return proc.returncode, errors, plain


def with_duplicate_name(fmu: Path, out: Path) -> Path:
    """Copy of the FMU whose second ScalarVariable is renamed to the first one's name."""
    with zipfile.ZipFile(fmu) as src:
        xml = src.read("modelDescription.xml").decode()
        names = re.findall(r'<ScalarVariable\b[^>]*?\bname="([^"]*)"', xml)
        assert len(names) >= 2
        second = xml.index(f'name="{names[1]}"', xml.index(f'name="{names[0]}"') + 1)
        broken = xml[:second] + f'name="{names[0]}"' + xml[second + len(f'name="{names[1]}"'):]
        with zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as dst:
            for item in src.infolist():
                data = broken.encode() if item.filename == "modelDescription.xml" \
                    else src.read(item.filename)
                dst.writestr(item, data)
    return out


@pytest.fixture(scope="module")
def broken_fmu(fmu, tmp_path_factory) -> Path:
    return with_duplicate_name(fmu, tmp_path_factory.mktemp("broken") / "escooter.fmu")


def test_fmpy_validate_fmu_finds_no_problem(fmu):
    assert validate_fmu(str(fmu)) == []


def test_fmpy_validate_fmu_finds_no_problem_in_the_fmi3_archive(fmu3):
    assert validate_fmu(str(fmu3)) == []
    md = read_model_description(str(fmu3))
    assert md.fmiVersion == "3.0"
    assert md.modelExchange is not None and md.coSimulation is not None


def test_fmpy_validate_fmu_rejects_duplicate_name(broken_fmu):
    problems = validate_fmu(str(broken_fmu))
    assert problems, "fmpy accepted a modelDescription with a duplicate variable name"


def test_fmutool_check_passes(fmu):
    code, errors, output = fmutool_check(fmu)
    assert (code, errors) == (0, []), output
    assert "compliant with FMI-2.0" in output, output
    assert "No semantic error" in output, output


def test_fmutool_check_passes_the_fmi3_archive(fmu3):
    code, errors, output = fmutool_check(fmu3)
    assert (code, errors) == (0, []), output
    assert "compliant with FMI-3.0" in output, output
    assert "No semantic error" in output, output


def test_fmutool_check_rejects_duplicate_name(broken_fmu):
    code, errors, output = fmutool_check(broken_fmu)
    assert code != 0, output
    assert errors, output


def test_model_description_identity(fmu):
    md = read_model_description(str(fmu))
    assert md.fmiVersion == "2.0"
    assert md.coSimulation is not None and md.coSimulation.modelIdentifier == "escooter"
    assert md.variableNamingConvention == "structured"
    with zipfile.ZipFile(fmu) as z:
        assert "binaries/linux64/escooter.so" in z.namelist()


def test_model_description_has_the_documented_variables(fmu):
    """Every variable docs/model.md#fmi-interface names is declared."""
    names = {v.name for v in read_model_description(str(fmu)).modelVariables}
    assert [n for n in REQUIRED if n not in names] == []
