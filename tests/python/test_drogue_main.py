"""examples/drogue_main.py, run small (h = 1e-2): a drogue from the release, cut away when the
main deploys at 1500 m, the main reefed in two stages, and the same sequence with the main
unreefed. What must hold whatever the numbers: the drogue pulls exactly nothing from its
release on, the main nothing before its deploy; the main's stage only moves forward, and
each stage's peak lies in its stage and below the unreefed main's; the descent ends at the
main's terminal velocity. And the explicit coupling converges to ParachuteDescent.fmu, which
runs the same design with every event located exactly, at first order in its step."""

import math
import pathlib
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "examples"))
import drogue_main  # noqa: E402


@pytest.fixture(scope="module")
def run(force_fmu, descent_fmu):
    return drogue_main.both(force_fmu, h=1e-2, descent_fmu=descent_fmu)


def col(rows, name):
    return [r[drogue_main.COLUMNS.index(name)] for r in rows]


def deployed_at(rows):
    """The index of the first step the main's line stretch is in."""
    return next(i for i, p in enumerate(col(rows, "main_phase")) if p != 0)


def test_the_drogue_is_cut_away_as_the_main_deploys(run):
    rows, _, _ = run
    k = deployed_at(rows)
    assert all(a > 1500.0 for a in col(rows, "altitude")[:k - 1])
    assert col(rows, "altitude")[k - 1] <= 1500.0
    drogue, phase = col(rows, "drogue_F_D"), col(rows, "drogue_phase")
    assert all(F > 0.0 for F in drogue[:k])
    assert all(F == 0.0 for F in drogue[k:]) and all(p == 4 for p in phase[k:])
    assert all(F == 0.0 for F in col(rows, "main_F_D")[:k])


def test_the_main_opens_stage_by_stage_below_the_unreefed_peak(run):
    rows, peaks, plain = run
    stages = col(rows, "main_stage")
    assert stages[-1] == 3
    assert all(b in (a, a + 1) for a, b in zip(stages, stages[1:]))
    cuts = [0.0, drogue_main.REEFING["reef_time_1"], drogue_main.REEFING["reef_time_2"]]
    ends = cuts[1:] + [math.inf]
    for F, t_O, lo, hi in zip(peaks["main"], peaks["main_t_O"], cuts, ends):
        assert lo <= t_O <= hi
        assert 0.0 < F < plain["main_F_max"]
    assert peaks["main_F_max"] == max(peaks["main"])
    # the unreefed run's main is the plain canopy: one stage
    assert plain["main"][1:] == [0.0, 0.0]


def test_the_descent_ends_at_the_mains_terminal_velocity(run):
    rows, _, _ = run
    v_z, v_x = col(rows, "v_z")[-1], col(rows, "v_x")[-1]
    # sized by Eq. 8 for 7 m/s at rho_s = 1.2: at the ground's US76 density the terminal
    # velocity is 7*sqrt(1.2/rho). The air thickens as the capsule sinks, so its speed lags
    # the falling terminal velocity by the time scale V_t/(2g) = 0.35 s times the rate
    # V_t/(2H), H = 8.5 km the density's scale height: 1.4e-4 of it (measured 1.1e-4);
    # 1e-3 bounds that, and a wrong force or density misses by far more
    rho = col(rows, "rho")[-1]
    assert v_z == pytest.approx(7.0 * math.sqrt(1.2 / rho), rel=1e-3)
    assert v_z > 7.0 * math.sqrt(1.2 / rho)
    assert abs(v_x) < 1e-3
    assert col(rows, "altitude")[-1] <= 0.0


def test_the_coupling_converges_to_the_descent_fmu_at_first_order(force_fmu, descent_fmu):
    # the explicit coupling holds each force over its step and deploys the main at the first
    # step end below its altitude: errors O(h) (measured: 6e-4 to 3e-5 from h = 0.04 to
    # 0.005 s on the main's stages). An eighth of the step must cut each main stage's peak
    # error and the landing time's by at least 4 (first order gives 8; a sampled start
    # scatters it), and leave each within 1e-3; the drogue opens in the first few steps of
    # the run, where the scatter is larger: held to 1e-3 only.
    ref = drogue_main.exact(descent_fmu)
    air = drogue_main.Atmosphere(descent_fmu)

    def errors(h):
        _, p = drogue_main.sequence(force_fmu, True, h=h, atmosphere=air)
        main = [abs(F / R - 1.0) for F, R in zip(p["main"], ref["main"])]
        return main + [abs(p["t_land"] / ref["t_land"] - 1.0)], abs(p["drogue"] / ref["drogue"] - 1.0)

    coarse, _ = errors(0.04)
    fine, drogue = errors(0.005)
    for c, f in zip(coarse, fine):
        assert f < 1e-3 and f <= c / 4.0, (coarse, fine)
    assert drogue < 1e-3
