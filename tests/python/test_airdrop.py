"""examples/airdrop.py, run small (h = 1e-2): a drop from a drone at 120 m and 25 m/s with the
parachute deployed after 1 s. What must hold whatever the numbers: the force always opposes
the air-relative velocity the canopy was given, the mechanical energy never grows (the
vehicle integrates each step exactly for its held force, whose work is negative), the
canopy stays stowed before the delay, and the descent ends at the terminal velocity."""

import math
import pathlib
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "examples"))
import airdrop  # noqa: E402

M, G = 100.0, 9.81


@pytest.fixture(scope="module")
def rows(force_fmu, point_mass):
    return airdrop.drop(force_fmu, point_mass, h=1e-2, delay=1.0)


def col(rows, name):
    return [r[airdrop.COLUMNS.index(name)] for r in rows]


def test_the_force_opposes_the_air_relative_velocity(rows):
    for r in rows:
        d = dict(zip(airdrop.COLUMNS, r))
        if d["F_D"] == 0.0:
            continue
        speed = math.hypot(d["va_x"], d["va_z"])
        cos = (d["F_x"] * d["va_x"] + d["F_z"] * d["va_z"]) / (d["F_D"] * speed)
        # antiparallel to rounding: F = -k v component by component
        assert cos == pytest.approx(-1.0, abs=1e-12), d


def test_the_mechanical_energy_never_grows(rows):
    E = [0.5 * M * (vx * vx + vz * vz) + M * G * h
         for vx, vz, h in zip(col(rows, "v_x"), col(rows, "v_z"), col(rows, "altitude"))]
    for a, b in zip(E, E[1:]):
        # the work of the held force over a step is negative; 1e-12 of E is rounding
        assert b <= a + 1e-12 * abs(a)
    assert E[-1] < 0.2 * E[0]


def test_stowed_until_the_delay_then_the_terminal_velocity(rows):
    t, phase = col(rows, "t"), col(rows, "phase")
    assert all(p == 0 for tk, p in zip(t, phase) if tk < 1.0 - 1e-9)
    assert phase[-1] == 2
    # sized by Eq. 8 for V_s = 10 m/s at the canopy's rho_s = rho: the vertical speed tends
    # to 10 m/s (after 6 s of inflated descent the remainder is far below 1e-4)
    assert col(rows, "v_z")[-1] == pytest.approx(10.0, rel=1e-4)
    # the horizontal speed decays under drag, and the payload lands downrange
    assert abs(col(rows, "v_x")[-1]) < 0.05 * 25.0
    assert col(rows, "altitude")[-1] <= 0.0 < col(rows, "x")[-1]


def test_the_script_writes_the_csv_and_the_png(force_fmu, tmp_path):
    import csv
    import subprocess

    subprocess.run([sys.executable, str(ROOT / "examples/airdrop.py"), "--h", "0.01",
                    "--fmu", force_fmu, "--out", str(tmp_path)], check=True)
    with open(tmp_path / "airdrop.csv") as f:
        table = list(csv.reader(f))
    assert table[0] == airdrop.COLUMNS and len(table) > 1000
    png = (tmp_path / "airdrop.png").read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 10_000


def test_the_slow_line_stretch_is_flagged_outside_eq_2s_range(rows):
    # a drone drop at 25 m/s: the lines stretch far below Eq. 2's 46 m/s
    flags = col(rows, "in_validity_range")
    phase = col(rows, "phase")
    assert all(f == 1 for f, p in zip(flags, phase) if p == 0), "in range while stowed"
    assert flags[-1] == 0, "flagged from line stretch on"
