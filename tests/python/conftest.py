"""Shared fixtures: the built FMU, its outputs, and cached rides through every master."""

import os
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))

import masters


@pytest.fixture(scope="session")
def fmu() -> Path:
    path = Path(os.environ.get("ESCOOTER_FMU", masters.FMU_PATH))
    if not path.is_file():
        pytest.fail(f"{path} is missing: build it first with tools/build-fmu", pytrace=False)
    return path


@pytest.fixture(scope="session")
def fmu3() -> Path:
    """The FMI 3.0 archive (Co-Simulation and Model Exchange)."""
    path = masters.FMU_PATH.parent / "escooter-fmi3.fmu"
    if not path.is_file():
        pytest.fail(f"{path} is missing: build it first with tools/build-fmu", pytrace=False)
    return path


@pytest.fixture(scope="session")
def outputs(fmu) -> list:
    names = masters.output_names(fmu)
    assert names, "the FMU declares no outputs"
    return names


@pytest.fixture(scope="session")
def rust_master() -> Path:
    return masters.fmi_master_binary()


@pytest.fixture(scope="session")
def ride(fmu, outputs, rust_master, tmp_path_factory):
    """ride(master_name, scenario) -> Result, each ride run once per session."""
    workdir = tmp_path_factory.mktemp("rides")
    runners = {
        "simulate_fmu": masters.run_simulate_fmu,
        "fmu2slave": masters.run_fmu2slave,
        "libcosim": masters.run_libcosim,
        "rust_fmi": lambda f, s, n: masters.run_rust_fmi(f, s, n, workdir, rust_master),
    }
    cache = {}

    def get(master: str, scenario: masters.Scenario) -> masters.Result:
        key = (master, scenario.name)
        if key not in cache:
            cache[key] = runners[master](fmu, scenario, outputs)
        return cache[key]

    return get
