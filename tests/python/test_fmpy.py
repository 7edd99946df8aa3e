"""The packaged FMU through fmpy and fmutool, against an independent scipy reference."""
import csv
import math
import pathlib
import subprocess
import sys

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.validation import validate_fmu
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

ROOT = pathlib.Path(__file__).resolve().parents[2]
RHO, G = 1.2, 9.81
# Table 1: (CD0_min, CD0_max, n, beta), copied independently of the Rust catalogue.
TABLE1 = {}
with open(ROOT / "data/canopies.csv") as f:
    for row in csv.DictReader(l for l in f if not l.startswith("#")):
        TABLE1[int(row["canopy_no"])] = (
            float(row["CD0_min"]), float(row["CD0_max"]), float(row["n"]), float(row["beta"]))


def paper_rows(table):
    with open(ROOT / "data/paper-tables.csv") as f:
        rows = list(csv.DictReader(l for l in f if not l.startswith("#")))
    return [r for r in rows if int(r["table"]) == table]


def test_fmpy_validation_reports_no_problems(every_fmu):
    fmu_path = every_fmu
    assert validate_fmu(fmu_path) == []


def test_fmpy_cli_validate(every_fmu):
    fmu_path = every_fmu
    r = subprocess.run([sys.executable, "-m", "fmpy", "validate", fmu_path], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr


def test_fmutool_check(every_fmu):
    fmu_path = every_fmu
    exe = pathlib.Path(sys.executable).with_name("fmutool")
    r = subprocess.run([str(exe), "-input", fmu_path, "-check"], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    out = r.stdout + r.stderr
    assert "compliant with FMI-2.0" in out and "No semantic error" in out, out


def reference(canopy, m=100.0, V0=100.0, V_s=10.0, SF=1.01):
    """Eq. 6 solved by scipy's DOP853 at rtol 1e-13, in two pieces split at t_f."""
    cmin, cmax, n, beta = TABLE1[canopy]
    CD0 = 0.5 * (cmin + cmax)
    D0 = math.sqrt(8 * m * G / (math.pi * RHO * CD0 * V_s ** 2))
    CDA0 = CD0 * math.pi * D0 ** 2 / 4
    t_f = n * D0 / V0
    cda = lambda t: CDA0 * min(t / t_f, 1.0) ** beta
    rhs = lambda t, y: [G - 0.5 * RHO * cda(t) * y[0] ** 2 / m, y[0]]
    opts = dict(method="DOP853", rtol=1e-13, atol=1e-12, dense_output=True)
    fill = solve_ivp(rhs, (0, t_f), [V0, 0.0], **opts)
    post = solve_ivp(rhs, (t_f, 60.0), fill.y[:, -1], **opts)
    y = lambda t: fill.sol(t) if t <= t_f else post.sol(t)
    F = lambda t: 0.5 * RHO * cda(t) * y(t)[0] ** 2
    dF = lambda t: beta / t_f * (t / t_f) ** (beta - 1) * CDA0 * y(t)[0] + 2 * cda(t) * (G - F(t) / m)
    t_O = brentq(dF, 1e-9 * t_f, t_f, xtol=1e-15, rtol=1e-15)
    V_t = math.sqrt(2 * m * G / (RHO * CDA0))
    t_s = brentq(lambda t: y(t)[0] - SF * V_t, t_f, 60.0, xtol=1e-15, rtol=1e-15)
    return dict(y=y, F=F, t_f=t_f, t_O=t_O, F_max=F(t_O), t_s=t_s, x_s=y(t_s)[1])


OUT = ["V", "x", "F_D", "F_max", "t_O", "x_steady", "t_steady"]


def run(fmu_path, h, canopy=3, stop=10.0, **start):
    return simulate_fmu(fmu_path, fmi_type="CoSimulation", stop_time=stop, output_interval=h,
                        output=OUT, start_values=dict(canopy=canopy, **start))


def at(res, t):
    i = int(np.argmin(np.abs(res["time"] - t)))
    assert abs(res["time"][i] - t) < 1e-9
    return res[i]


@pytest.mark.parametrize("canopy", [3, 8])
def test_outputs_are_independent_of_the_output_interval(fmu_path, canopy):
    runs = {h: run(fmu_path, h, canopy, stop=4.0) for h in (1e-3, 1e-2, 0.1, 1.0)}
    for t in (1.0, 2.0, 3.0, 4.0):
        base = at(runs[1e-3], t)
        for h, r in runs.items():
            row = at(r, t)
            for name in ("V", "x", "F_D", "F_max", "t_O", "x_steady"):
                assert row[name] == pytest.approx(base[name], rel=1e-9, abs=1e-12), (h, t, name)


@pytest.mark.parametrize("canopy", [3, 8])
def test_an_importers_tolerance_changes_no_co_simulation_output(fmu_path, canopy):
    # fmpy passes relative_tolerance to fmi2SetupExperiment (OMSimulator passes 1e-4): it is
    # for the importer's solver, so Co-Simulation gives the same values to the last bit.
    def run_at(tol):
        return simulate_fmu(fmu_path, fmi_type="CoSimulation", stop_time=6.0, output_interval=0.05,
                            output=OUT, start_values=dict(canopy=canopy), relative_tolerance=tol)
    loose, tight = run_at(1e-4), run_at(1e-12)
    for name in OUT:
        assert np.array_equal(loose[name], tight[name]), name


@pytest.mark.parametrize("canopy", [1, 3, 5, 8, 13, 15])
def test_matches_the_scipy_reference(fmu_path, canopy):
    ref = reference(canopy)
    res = run(fmu_path, 0.01, canopy, stop=6.0)
    # The reference's accuracy (DOP853 at rtol 1e-13) bounds what can be checked: 1e-9.
    for t in (0.05, 0.2, ref["t_f"] / 2, 1.0, 2.5, 6.0):
        t = round(t / 0.01) * 0.01
        row = at(res, t)
        V, x = ref["y"](t)
        assert row["V"] == pytest.approx(V, rel=1e-9)
        assert row["x"] == pytest.approx(x, rel=1e-9)
        assert row["F_D"] == pytest.approx(ref["F"](t), rel=1e-9)
    end = res[-1]
    assert end["F_max"] == pytest.approx(ref["F_max"], rel=1e-10)
    assert end["t_O"] == pytest.approx(ref["t_O"], rel=1e-8)
    assert end["t_steady"] == pytest.approx(ref["t_s"], rel=1e-9)
    assert end["x_steady"] == pytest.approx(ref["x_s"], rel=1e-9)


# Rows where the paper disagrees with itself (../shared/README.md, crates/validation/src/paper.rs).
OUTLIERS = {(8, "a"), (9, "a")}


@pytest.mark.parametrize("row", paper_rows(2), ids=lambda r: r["canopy"])
def test_table_2(fmu_path, row):
    canopy = int(row["canopy_no"])
    res = run(fmu_path, 0.01, canopy, stop=6.0)
    md = simulate_fmu(fmu_path, stop_time=0.01, output_interval=0.01, output=["t_f", "a_max_g"],
                      start_values=dict(canopy=canopy))
    end = res[-1]
    dx = end["x_steady"] / float(row["steady_distance_m"]) - 1
    dt = md[-1]["t_f"] / float(row["filling_time_s"]) - 1
    m = 100.0
    a = end["F_max"] / (m * G) - 1
    da = a / float(row["max_acceleration_g"]) - 1
    assert abs(dx) <= 5e-3, dx
    assert abs(dt) <= 5e-3, dt
    assert abs(end["t_O"] - float(row["t_O_s"])) <= 0.01
    if canopy == 8:
        # Flat circular: printed 23.48 g against an accurate 23.01 g, the paper's own outlier:
        # -2.00 %. The printed value's last digit is worth 0.02 %; the bound is 0.05 pp, as
        # in tests/integration/paper_tables.rs.
        assert abs(da - (-0.0200)) <= 5e-4, da
    else:
        assert abs(da) <= 1e-2, da


def test_the_readmes_descent_example_runs(descent_fmu, monkeypatch, capsys):
    # the README's ParachuteDescent block, as a user would paste it (from the root)
    text = (ROOT / "README.md").read_text()
    block = next(b.split("```")[0] for b in text.split("```python\n")[1:]
                 if "ParachuteDescent.fmu" in b.split("```")[0])
    monkeypatch.chdir(ROOT)
    code = "from fmpy import simulate_fmu\n" + block.replace("target/fmu/ParachuteDescent.fmu",
                                                            descent_fmu)
    exec(compile(code, "README.md", "exec"), {})
    t_td, x_td, y_td, F_1 = map(float, capsys.readouterr().out.split())
    # the touchdown, downwind of the release; the first stage's peak load
    assert 100 < t_td < 400 and x_td > 0 and y_td > 0 and F_1 > 0
