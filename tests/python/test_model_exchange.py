"""Model Exchange through fmpy: CVode and Euler drive the same FMU, and the events (opening
shock, t_f, steady instant) come out as exact as the importer's solver and root-finding."""
import numpy as np
import pytest
from fmpy import simulate_fmu

OUT = ["V", "x", "F_D", "F_max", "t_O", "a_max_g", "t_steady", "x_steady"]
EVENTS = ["F_max", "t_O", "a_max_g", "x_steady"]
V_S, SF, G = 10.0, 1.01, 9.81


def sim(fmu_path, canopy, fmi_type, stop=6.0, **kw):
    return simulate_fmu(fmu_path, fmi_type=fmi_type, stop_time=stop, output_interval=0.01,
                        output=OUT, start_values=dict(canopy=canopy), **kw)


def at(res, t):
    i = int(np.argmin(np.abs(res["time"] - t)))
    assert abs(res["time"][i] - t) < 1e-9, (t, res["time"][i])
    return res[i]


@pytest.mark.parametrize("canopy", range(1, 17))
def test_cvode_agrees_with_co_simulation(fmu_path, canopy):
    # CVode at rtol 1e-8 (its global error is a few times that) against the CS run, whose own
    # error is 1e-10 (test_fmpy.py): 1e-6 relative leaves CVode room for its error growth.
    me = sim(fmu_path, canopy, "ModelExchange", relative_tolerance=1e-8)
    cs = sim(fmu_path, canopy, "CoSimulation")
    for t in (0.1, 0.3, 0.7, 1.0, 2.0, 4.0, 6.0):
        a, b = at(me, t), at(cs, t)
        for name in ("V", "x", "F_D", "F_max"):
            assert a[name] == pytest.approx(b[name], rel=1e-6), (t, name)
    for name in EVENTS:
        assert me[-1][name] == pytest.approx(cs[-1][name], rel=1e-6), name
    # t_steady is where V crosses SF·V_t, and V creeps there at |dV/dt| = g·(SF² - 1) = 0.2
    # m/s²: the 1e-6 relative bound on V becomes 1e-6·V_t/0.2 = 5e-5 s on the instant.
    dt = 1e-6 * V_S / (G * (SF ** 2 - 1))
    assert abs(me[-1]["t_steady"] - cs[-1]["t_steady"]) <= dt
    assert cs[-1]["t_steady"] > 0


def test_euler_runs_too(fmu_path):
    # fmpy's forward Euler steps from output point to output point, so the output interval is
    # its step: 1e-4 s. First order and events at the steps: agreement to its own accuracy,
    # 1e-3 relative, is asserted.
    kw = dict(stop_time=4.0, output=OUT, start_values=dict(canopy=3))
    me = simulate_fmu(fmu_path, fmi_type="ModelExchange", solver="Euler", step_size=1e-4,
                      output_interval=1e-4, **kw)
    cs = simulate_fmu(fmu_path, fmi_type="CoSimulation", output_interval=0.01, **kw)
    assert np.all(np.isfinite([me[-1][n] for n in OUT]))
    for name in ("V", "x", "F_max", "x_steady"):
        assert me[-1][name] == pytest.approx(cs[-1][name], rel=1e-3), name
