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
def force_fmu():
    p = pathlib.Path(os.environ.get("PARACHUTE_FORCE_FMU", ROOT / "target/fmu/ParachuteForce.fmu"))
    assert p.exists(), f"{p} is missing: run `cargo xtask fmu`"
    return str(p)


@pytest.fixture(scope="session")
def descent_fmu():
    p = pathlib.Path(os.environ.get("PARACHUTE_DESCENT_FMU",
                                    ROOT / "target/fmu/ParachuteDescent.fmu"))
    assert p.exists(), f"{p} is missing: run `cargo xtask fmu`"
    return str(p)


@pytest.fixture(scope="session", params=["Parachute", "ParachuteForce", "ParachuteDescent"])
def every_fmu(request, fmu_path, force_fmu, descent_fmu):
    """Each FMU the project builds, for the checks that apply to any FMU."""
    return {"Parachute": fmu_path, "ParachuteForce": force_fmu,
            "ParachuteDescent": descent_fmu}[request.param]


def pythonfmu_build(tmp_path_factory, name):
    """tests/python/fmus/<name>.py built by pythonfmu into <name>.fmu, checked by fmpy."""
    dest = tmp_path_factory.mktemp(name)
    subprocess.run([sys.executable, "-m", "pythonfmu", "build", "-f",
                    str(ROOT / f"tests/python/fmus/{name}.py"), "-d", str(dest)], check=True)
    fmu = str(dest / f"{name}.fmu")
    assert validate_fmu(fmu) == []  # an FMU of ours' peers is a valid FMU too
    return fmu


@pytest.fixture(scope="session")
def point_mass(tmp_path_factory):
    """PointMass.fmu: the vehicle that ParachuteForce pulls on (z downwards)."""
    return pythonfmu_build(tmp_path_factory, "PointMass")


@pytest.fixture(scope="session")
def load_cell(tmp_path_factory):
    """LoadCell.fmu, a second FMU with a Real input F (a payload load cell and drag-over-weight
    monitor), built from tests/python/fmus/LoadCell.py by pythonfmu."""
    return pythonfmu_build(tmp_path_factory, "LoadCell")
