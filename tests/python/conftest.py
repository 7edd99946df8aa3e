import os
import pathlib
import subprocess
import sys

import pytest
from fmpy.validation import validate_fmu

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def fmu_path():
    p = pathlib.Path(os.environ.get("PARACHUTE_FMU", ROOT / "target/fmu/Parachute.fmu"))
    assert p.exists(), f"{p} is missing: run `cargo xtask fmu`"
    return str(p)


@pytest.fixture(scope="session")
def load_cell(tmp_path_factory):
    """LoadCell.fmu, a second FMU with a Real input F (a payload load cell and g-load
    monitor), built from tests/python/fmus/LoadCell.py by pythonfmu."""
    dest = tmp_path_factory.mktemp("loadcell")
    subprocess.run([sys.executable, "-m", "pythonfmu", "build", "-f",
                    str(ROOT / "tests/python/fmus/LoadCell.py"), "-d", str(dest)], check=True)
    fmu = str(dest / "LoadCell.fmu")
    assert validate_fmu(fmu) == []  # the second FMU is a valid FMU too
    return fmu
