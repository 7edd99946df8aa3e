import os
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def fmu_path():
    p = pathlib.Path(os.environ.get("PARACHUTE_FMU", ROOT / "target/fmu/Parachute.fmu"))
    assert p.exists(), f"{p} is missing: run `cargo xtask fmu`"
    return str(p)
