"""The dispersion tool (python/parachute_dispersion): draws that depend only on (seed,
parameter, sample) and follow their distributions' moments; the summary's percentiles and
footprint ellipses against known answers; rows identical for any workers, batch size and
engine; a study resumed after a kill equal to an uninterrupted one; refusals recorded; bad
study files refused with their line before any descent runs."""

import json
import math
import os
import pathlib
import signal
import subprocess
import sys
import textwrap
import time

import numpy as np
import pyarrow.parquet as pq
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "python"))
import parachute_dispersion as pd  # noqa: E402
from parachute_dispersion import runner, sampling, summary  # noqa: E402

N = 200_000  # draws per moment check


def study_file(tmp_path, body, name="study.toml"):
    p = tmp_path / name
    p.write_text(textwrap.dedent(body))
    return p


SMALL = """\
    [study]
    samples = 96
    seed = 11
    [nominal]
    main_use_CD0 = true
    [parameters]
    m = { dist = "normal", mean = 500.0, sd = 10.0, low = 450.0, high = 550.0 }
    main_CD0_user = { dist = "uniform", low = 0.75, high = 0.85 }
    main_Cx = { dist = "triangular", low = 1.0, mode = 1.1, high = 1.4 }
    main_canopy = { dist = "choice", values = ["Ringsail", "Ringslot"], weights = [3, 1] }
    [wind]
    scale = { dist = "lognormal", mu = 0.0, sigma = 0.3, high = 4.0 }
    rotate = { dist = "normal", mean = 0.0, sd = 20.0 }
    """


def rows(out):
    t = pq.read_table(pathlib.Path(out) / "rows").sort_by("sample")
    return {k: t.column(k).to_pylist() for k in t.column_names}


# --- draws -------------------------------------------------------------------------------

def test_a_batch_of_draws_is_its_slice_of_the_whole_stream():
    whole = sampling.uniforms(5, "m", 0, 1000)
    assert ((whole > 0) & (whole < 1)).all()
    for a, b in [(0, 1), (1, 7), (3, 4), (5, 999), (999, 1000), (400, 400)]:
        assert np.array_equal(sampling.uniforms(5, "m", a, b), whole[a:b]), (a, b)
    # another parameter, another seed: another stream
    assert not np.array_equal(sampling.uniforms(5, "h0", 0, 1000), whole)
    assert not np.array_equal(sampling.uniforms(6, "m", 0, 1000), whole)


def test_adding_a_parameter_leaves_the_others_draws(descent_fmu, tmp_path):
    one = pd.load(study_file(tmp_path, SMALL, "a.toml"), fmu=descent_fmu)
    more = SMALL.replace("[wind]", 'h0 = { dist = "uniform", low = 2900.0, high = 3100.0 }\n    [wind]')
    two = pd.load(study_file(tmp_path, more, "b.toml"), fmu=descent_fmu)
    d1, d2 = runner.draws(one.spec(), 10, 60), runner.draws(two.spec(), 10, 60)
    assert set(d2) - set(d1) == {"h0"}
    for k in d1:
        assert np.array_equal(d1[k], d2[k]), k


def _phi(x):
    return math.exp(-0.5 * x * x) / math.sqrt(2 * math.pi)


def _Phi(x):
    return 0.5 * (1 + math.erf(x / math.sqrt(2)))


def _truncated_normal(mu, sd, lo, hi):
    a, b = (lo - mu) / sd, (hi - mu) / sd
    Z = _Phi(b) - _Phi(a)
    m = (_phi(a) - _phi(b)) / Z
    return mu + sd * m, sd * sd * (1 + (a * _phi(a) - b * _phi(b)) / Z - m * m)


# (spec, theoretical mean, theoretical variance), each from its textbook closed form
MOMENTS = [
    ({"dist": "normal", "mean": 2.0, "sd": 3.0}, 2.0, 9.0),
    ({"dist": "normal", "mean": 0.0, "sd": 1.0, "low": -1.0, "high": 2.0}, *_truncated_normal(0, 1, -1, 2)),
    ({"dist": "lognormal", "mu": 0.1, "sigma": 0.3}, math.exp(0.1 + 0.045),
     (math.exp(0.09) - 1) * math.exp(0.2 + 0.09)),
    ({"dist": "uniform", "low": 1.0, "high": 4.0}, 2.5, 9.0 / 12.0),
    ({"dist": "triangular", "low": 1.0, "mode": 2.0, "high": 5.0}, 8.0 / 3.0, 13.0 / 18.0),
    ({"dist": "choice", "values": [1, 2, 3], "weights": [0.2, 0.3, 0.5]}, 2.3, 0.61),
]


@pytest.mark.parametrize("spec,mean,var", MOMENTS, ids=[m[0]["dist"] + str(i) for i, m in enumerate(MOMENTS)])
def test_each_distribution_has_its_moments(spec, mean, var):
    d = sampling.Distribution.of(spec)
    x = d.draw(20261224, "p", 0, N).astype(float)
    lo, hi = (min(d.support), max(d.support)) if spec["dist"] == "choice" else d.support
    assert x.min() >= lo and x.max() <= hi
    # 5 standard errors (estimated from the draws): a correct sampler fails with p < 1e-6
    se_mean = math.sqrt(var / N)
    se_var = np.std((x - x.mean()) ** 2) / math.sqrt(N)
    assert abs(x.mean() - mean) < 5 * se_mean
    assert abs(x.var(ddof=1) - var) < 5 * se_var
    if spec["dist"] == "choice":
        for v, w in zip(spec["values"], spec["weights"]):
            f = np.mean(x == v)
            assert abs(f - w) < 5 * math.sqrt(w * (1 - w) / N)


# --- the summary -------------------------------------------------------------------------

def test_percentiles_interpolate_between_order_statistics():
    # n = 5: P_p sits at order statistic (n - 1)·p/100 (zero-based), interpolated linearly
    got = summary.percentiles([10.0, 1.0, 4.0, 3.0, 2.0])
    assert got == pytest.approx({"P50": 3.0, "P90": 4 + 0.6 * 6, "P99": 4 + 0.96 * 6,
                                 "P99.865": 4 + 0.9946 * 6}, rel=1e-14)
    assert summary.percentiles([]) is None


@pytest.mark.parametrize("azimuth", [30.0, 150.0])
def test_the_footprint_of_a_known_bivariate_normal(azimuth):
    a = math.radians(azimuth)
    major, minor = np.array([math.sin(a), math.cos(a)]), np.array([math.cos(a), -math.sin(a)])
    cov = 300.0**2 * np.outer(major, major) + 100.0**2 * np.outer(minor, minor)
    n = 100_000
    p = np.random.default_rng(3).multivariate_normal([1000.0, -200.0], cov, size=n)
    f = summary.footprint(p[:, 0], p[:, 1])
    assert f["n"] == n
    # the sd estimates' standard error is sd/sqrt(2n) = 0.22 %: 1 % is 4.5 of them
    assert f["mean"] == pytest.approx([1000.0, -200.0], abs=5 * 300 / math.sqrt(n))
    for el, k in zip(f["ellipses"], (1, 2, 3)):
        assert el["sigma"] == k
        assert el["semi_major"] == pytest.approx(300.0 * k, rel=0.01)
        assert el["semi_minor"] == pytest.approx(100.0 * k, rel=0.01)
        # the axis's standard error is about sd1·sd2/(sd1² - sd2²)/sqrt(n) = 0.07 deg
        assert el["azimuth_deg"] == pytest.approx(azimuth, abs=0.5)
        q = 1 - math.exp(-k * k / 2)
        assert el["normal_inside"] == pytest.approx(q, rel=1e-15)
        assert abs(el["inside"] - q) < 5 * math.sqrt(q * (1 - q) / n)
    assert np.allclose(f["cov"], np.cov(p.T), rtol=0, atol=0)


def test_the_wind_is_scaled_and_turned_clockwise(descent_fmu, tmp_path):
    st = pd.load(study_file(tmp_path, """\
        [nominal]
        wind_levels = 2
        wind_e_1 = 0.0
        wind_n_1 = 10.0
        wind_e_2 = 3.0
        wind_n_2 = 4.0
        [wind]
        scale = { dist = "uniform", low = 0.5, high = 3.0 }
        rotate = { dist = "uniform", low = -180.0, high = 180.0 }
        """), fmu=descent_fmu)
    spec = st.spec()
    drawn = {"wind.scale": np.array([2.0, 1.0]), "wind.rotate": np.array([90.0, -90.0])}
    m = runner.settings(spec, drawn, 2)["Real"]
    names = [n for n, _ in spec["sets"]["Real"]]
    col = {n: m[:, names.index(n)] for n in names}
    # a north wind turned 90 deg clockwise blows east; (3, 4) turned -90 deg is (-4, 3)
    assert col["wind_e_1"] == pytest.approx([20.0, -10.0], abs=1e-12)
    assert col["wind_n_1"] == pytest.approx([0.0, 0.0], abs=1e-12)
    assert col["wind_e_2"] == pytest.approx([8.0, -4.0], abs=1e-12)
    assert col["wind_n_2"] == pytest.approx([-6.0, 3.0], abs=1e-12)


# --- runs --------------------------------------------------------------------------------

def test_a_sample_equals_a_plain_fmpy_run(descent_fmu, tmp_path):
    from fmpy import simulate_fmu
    st = pd.load(study_file(tmp_path, SMALL), fmu=descent_fmu)
    spec = st.spec()
    cols = runner.run_batch(spec, 5, 8)
    sets = runner.settings(spec, runner.draws(spec, 5, 8), 3)
    outs = ["t_td", "x_td", "y_td", "v_td", "main_F_max_1", "main_F_max_2", "main_F_max_3"]
    for i in range(3):
        start = {}
        for kind, conv in (("Real", float), ("Integer", int), ("Boolean", bool)):
            for j, (name, _) in enumerate(spec["sets"][kind]):
                start[name] = conv(sets[kind][i, j])
        res = simulate_fmu(descent_fmu, stop_time=1e3, output_interval=1.0, output=outs,
                           start_values=start)
        assert cols["status"][i] == "ok"
        for name in outs:
            # the same FMU on the same values, with fmpy's own calls and steps (its results
            # do not depend on the communication step): the same doubles
            assert cols[name][i] == res[name][-1], name


def test_rows_do_not_depend_on_workers_batches_or_engine(descent_fmu, tmp_path):
    st = pd.load(study_file(tmp_path, SMALL), fmu=descent_fmu)
    pd.run(st, tmp_path / "w1", workers=1, batch=32, progress=False)
    pd.run(st, tmp_path / "w2", workers=2, batch=20, progress=False)
    cluster, client = pd.local_cluster(2)
    try:
        pd.run(st, tmp_path / "dask", client=client, batch=50, progress=False)
        imported = client.run(lambda: "parachute_dispersion.runner" in sys.modules)
        assert all(imported.values()), imported  # the tasks ran on the workers
    finally:
        client.close()
        cluster.close()
    ref = rows(tmp_path / "w1")
    assert ref["sample"] == list(range(96))
    assert set(ref["status"]) == {"ok"}
    assert len(set(ref["main_canopy"])) == 2
    for other in ("w2", "dask"):
        assert rows(tmp_path / other) == ref, other
        assert (tmp_path / other / "summary.json").read_text() == (tmp_path / "w1" / "summary.json").read_text()
    # a larger study of the same seed keeps the rows it has and adds the rest
    st.samples = 120
    pd.run(st, tmp_path / "w1", workers=2, batch=32, progress=False)
    grown = rows(tmp_path / "w1")
    assert {k: v[:96] for k, v in grown.items()} == ref and grown["sample"] == list(range(120))


def _cli(*args, **kw):
    env = dict(os.environ, PYTHONPATH=str(ROOT / "python"))
    return subprocess.Popen([sys.executable, "-m", "parachute_dispersion", *map(str, args)],
                            env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            start_new_session=True, **kw)


def _parts(out):
    d = pathlib.Path(out) / "rows"
    return sorted(d.glob("part-*.parquet")) if d.exists() else []


def _interrupt(p, out, parts, sig):
    """Sends `sig` to the command `p`'s process group once `out` holds `parts` parts."""
    deadline = time.time() + 120
    while len(_parts(out)) < parts and time.time() < deadline and p.poll() is None:
        time.sleep(0.005)
    os.killpg(p.pid, sig)


def test_a_killed_study_resumes_to_the_same_rows(descent_fmu, tmp_path):
    path = study_file(tmp_path, SMALL.replace("samples = 96", "samples = 4000"))
    args = [path, "--fmu", descent_fmu, "--workers", "1", "--batch", "40"]
    p = _cli(*args, "--out", tmp_path / "killed")
    _interrupt(p, tmp_path / "killed", 3, signal.SIGKILL)  # the command, its worker, the forkserver
    p.wait()
    written = len(_parts(tmp_path / "killed"))
    assert 3 <= written < 100
    again = _cli(*args, "--out", tmp_path / "killed", "--quiet")
    out, err = again.communicate(timeout=300)
    assert again.returncode == 0, err
    whole = _cli(*args, "--out", tmp_path / "whole")
    out2, err2 = whole.communicate(timeout=300)
    assert whole.returncode == 0, err2
    assert "4000 samples, 0 already done" in err2 and "4000/4000 samples (100 %)" in err2
    assert rows(tmp_path / "killed") == rows(tmp_path / "whole")
    for f in ("summary.json", "summary.md"):
        assert (tmp_path / "killed" / f).read_text() == (tmp_path / "whole" / f).read_text()
    assert out.split("\nwrote ")[0] == out2.split("\nwrote ")[0]  # the summary printed


def test_ctrl_c_stops_the_study_and_a_rerun_does_the_rest(descent_fmu, tmp_path):
    path = study_file(tmp_path, SMALL.replace("samples = 96", "samples = 4000"))
    args = [path, "--fmu", descent_fmu, "--workers", "2", "--batch", "25"]
    p = _cli(*args, "--out", tmp_path / "out")
    _interrupt(p, tmp_path / "out", 2, signal.SIGINT)  # a terminal's Ctrl-C: the process group
    _, err = p.communicate(timeout=60)
    assert p.returncode == 130 and "interrupted: the finished batches are in" in err, err
    assert 2 <= len(_parts(tmp_path / "out")) < 160
    st = pd.load(path, fmu=descent_fmu)
    pd.run(st, tmp_path / "out", workers=2, batch=25, progress=False)
    pd.run(st, tmp_path / "whole", workers=1, progress=False)
    assert rows(tmp_path / "out") == rows(tmp_path / "whole")
    assert (tmp_path / "out" / "summary.json").read_text() == (tmp_path / "whole" / "summary.json").read_text()


def test_a_lost_dask_worker_costs_nothing_but_its_tasks(descent_fmu, tmp_path):
    import threading
    st = pd.load(study_file(tmp_path, SMALL.replace("samples = 96", "samples = 4000")), fmu=descent_fmu)
    cluster, client = pd.local_cluster(2)
    try:
        def kill_a_worker():
            while len(_parts(tmp_path / "dask")) < 2:
                time.sleep(0.005)
            pids = client.run(os.getpid)
            os.kill(next(iter(pids.values())), signal.SIGKILL)  # its nanny starts another

        t = threading.Thread(target=kill_a_worker, daemon=True)
        t.start()
        s = pd.run(st, tmp_path / "dask", client=client, batch=25, progress=False)
        t.join(timeout=10)
        assert not t.is_alive()
    finally:
        client.close()
        cluster.close()
    assert s["ok"] == 4000
    pd.run(st, tmp_path / "embedded", workers=2, progress=False)
    assert rows(tmp_path / "dask") == rows(tmp_path / "embedded")


def test_a_killed_worker_stops_the_study_and_a_rerun_completes(descent_fmu, tmp_path):
    import threading
    st = pd.load(study_file(tmp_path, SMALL.replace("samples = 96", "samples = 4000")), fmu=descent_fmu)

    def kill_a_worker():
        while len(_parts(tmp_path / "out")) < 2:
            time.sleep(0.005)
        import psutil
        # the pool's workers are the children of its forkserver
        server = [c for c in psutil.Process().children() if "forkserver" in " ".join(c.cmdline())]
        os.kill(server[0].children()[0].pid, signal.SIGKILL)

    t = threading.Thread(target=kill_a_worker, daemon=True)
    t.start()
    with pytest.raises(pd.WorkerLost, match="run the study again"):
        pd.run(st, tmp_path / "out", workers=2, batch=25, progress=False)
    t.join(timeout=10)
    assert 2 <= len(_parts(tmp_path / "out")) < 160
    s = pd.run(st, tmp_path / "out", workers=2, batch=25, progress=False)
    assert s["samples"] == 4000 and s["ok"] == 4000
    assert rows(tmp_path / "out")["sample"] == list(range(4000))


def test_refused_samples_are_recorded_and_counted(descent_fmu, tmp_path):
    st = pd.load(study_file(tmp_path, """\
        [study]
        samples = 40
        [parameters]
        h0 = { dist = "uniform", low = 1000.0, high = 2500.0 }
        """), fmu=descent_fmu)
    s = pd.run(st, tmp_path / "out", workers=1, batch=16, progress=False)
    r = rows(tmp_path / "out")
    below = [h <= 1500.0 for h in r["h0"]]  # at or below main_h_trigger: refused at initialization
    assert any(below) and not all(below)
    assert [st_ == "refused" for st_ in r["status"]] == below
    msgs = {m for m, b in zip(r["message"], below) if b}
    assert all("main_h_trigger" in m for m in msgs), msgs
    assert s["status"] == {"ok": below.count(False), "refused": below.count(True)}
    assert s["stages"]["main"][1]["n"] == below.count(False)
    assert s["stages"]["main"][1]["left_out"] == below.count(True)
    assert s["footprint"]["n"] == below.count(False)
    # one group: the same message but for the values it quotes
    assert s["refusals"] == [{"message": r["message"][below.index(True)], "count": below.count(True)}]
    assert "refused: " in (tmp_path / "out" / "summary.md").read_text()


BAD = [
    ('[parameters]\nmain_Cxx = { dist = "uniform", low = 1.0, high = 2.0 }\n', 2, "'main_Cxx' is not a variable.*did you mean main_Cx"),
    ('[study]\nseed = 1\n\n[parameters]\nh0 = { dist = "normal", mean = 3000.0, sd = 30.0 }\n', 5,
     "support \\[-inf, inf\\] leaves its declared range \\[0.001, 100000\\]; truncate"),
    ('[parameters]\nm = { dist = "lognormal", mu = 6.0, sigma = 0.1, low = 0.0, high = 2e7 }\n', 2, "declared range"),
    ('[parameters]\nx_td = { dist = "uniform", low = 1.0, high = 2.0 }\n', 2, "'x_td' is a output.*not a parameter"),
    ('[nominal]\nmain_D0 = 3.0\n', 2, "'main_D0' is a calculatedParameter.*not a parameter"),
    ('[nominal]\nm = -1.0\n', 2, "declared range \\[0.001"),
    ('[nominal]\nmain_canopy = "Parasail"\n', 2, "not a value of the Enumeration main_canopy.*Ringsail \\(5\\)"),
    ('[parameters]\nwind_levels = { dist = "normal", mean = 3.0, sd = 1.0 }\n', 2, "only a choice"),
    ('[parameters]\nm = { dist = "gamma", k = 2.0 }\n', 2, "dist = 'gamma': expected one of"),
    ('[parameters]\nm = { dist = "normal", mean = 500.0 }\n', 2, "normal takes mean, sd.*missing sd"),
    ('[wind]\nscale = { dist = "lognormal", mu = 0.0, sigma = 0.3 }\n', 2, "beyond its declared range"),
    ('[study]\nsamples = 0\n', 2, "samples = 0"),
    ('[studdy]\nsamples = 3\n', 1, "unknown section \\[studdy\\]"),
    ('[parameters]\nm = { dist = "normal", mean = 500.0, sd = 5.0\n', None, "malformed TOML.*line 2"),
]


@pytest.mark.parametrize("body,line,match", BAD, ids=[str(i) for i in range(len(BAD))])
def test_a_bad_study_is_refused_with_its_line(descent_fmu, tmp_path, body, line, match):
    path = tmp_path / "bad.toml"
    path.write_text(body)
    with pytest.raises(pd.StudyError, match=match) as e:
        pd.load(path, fmu=descent_fmu)
    if line is not None:
        assert str(e.value).startswith(f"{path}:{line}: "), e.value


def test_the_command_line_refuses_a_bad_study_before_any_descent(descent_fmu, tmp_path):
    path = tmp_path / "bad.toml"
    path.write_text('[parameters]\nmass = { dist = "uniform", low = 1.0, high = 2.0 }\n')
    p = _cli(path, "--fmu", descent_fmu, "--out", tmp_path / "out")
    _, err = p.communicate(timeout=60)
    assert p.returncode == 2 and f"error: {path}:2: 'mass' is not a variable" in err
    assert not (tmp_path / "out").exists()


def test_another_study_into_the_same_directory_is_refused(descent_fmu, tmp_path):
    st = pd.load(study_file(tmp_path, SMALL.replace("samples = 96", "samples = 8")), fmu=descent_fmu)
    pd.run(st, tmp_path / "out", workers=1, progress=False)
    st.seed += 1
    with pytest.raises(FileExistsError, match="another study"):
        pd.run(st, tmp_path / "out", workers=1, progress=False)
    s = pd.run(st, tmp_path / "out", workers=1, fresh=True, progress=False)
    assert s["ok"] == 8


def test_the_shipped_studies_run_from_the_command_line(descent_fmu, tmp_path):
    for name in ("descent", "canopy_trade"):
        out = tmp_path / name
        p = _cli(ROOT / "examples" / "studies" / f"{name}.toml", "--fmu", descent_fmu,
                 "--samples", 60, "--workers", 2, "--out", out)
        stdout, err = p.communicate(timeout=300)
        assert p.returncode == 0, err
        assert "[dispersion] 60/60 samples (100 %)" in err
        assert "## Peak load per canopy and stage [kN]" in stdout and "| main | 3 | 60 | 0 |" in stdout
        s = json.loads((out / "summary.json").read_text())
        assert s["ok"] == 60 and set(s["stages"]) == {"drogue", "main"}
        assert [e["sigma"] for e in s["footprint"]["ellipses"]] == [1, 2, 3]
        for png in ("footprint.png", "exceedance.png"):
            data = (out / png).read_bytes()
            assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 10_000
        r = rows(out)
        assert r["sample"] == list(range(60)) and set(r["status"]) == {"ok"}


def test_the_batch_size_is_four_tasks_a_worker_within_its_bounds():
    assert pd.batch_size(96, 2) == pd.MIN_BATCH == 400
    assert pd.batch_size(100_000, 2) == pd.MAX_BATCH == 2000
    assert pd.batch_size(1_000_000, 100) == 2000
    assert pd.batch_size(200_000, 100) == 500
    assert pd.batch_size(8_001, 4) == 501


def test_the_readmes_dispersion_example_runs(descent_fmu, tmp_path, monkeypatch, capsys):
    # the README's Python block, as a user would paste it from the root (PYTHONPATH=python),
    # with its sample count cut and its directory moved into the test's
    text = (ROOT / "README.md").read_text()
    block = next(b.split("```")[0] for b in text.split("```python\n")[1:]
                 if "parachute_dispersion" in b.split("```")[0])
    monkeypatch.chdir(ROOT)
    code = block.replace("samples=2000", "samples=50").replace(
        '"target/dispersion/descent"', repr(str(tmp_path / "out")))
    assert code != block
    exec(compile(code, "README.md", "exec"), {})
    p99, ellipse = capsys.readouterr().out.split(" ", 1)
    assert 5e3 < float(p99) < 5e4 and "'sigma': 3" in ellipse
    assert (tmp_path / "out" / "summary.md").exists()


def test_the_command_line_runs_on_a_local_cluster_and_on_a_scheduler_address(descent_fmu, tmp_path):
    path = study_file(tmp_path, SMALL)
    p = _cli(path, "--fmu", descent_fmu, "--local-cluster", 2, "--batch", 30, "--out", tmp_path / "lc")
    _, err = p.communicate(timeout=300)
    assert p.returncode == 0, err
    assert "Dask at tcp://" in err and "96/96 samples (100 %)" in err
    cluster, client = pd.local_cluster(1)
    try:
        p = _cli(path, "--fmu", descent_fmu, "--scheduler", cluster.scheduler_address,
                 "--out", tmp_path / "addr")
        _, err = p.communicate(timeout=300)
        assert p.returncode == 0, err
    finally:
        client.close()
        cluster.close()
    pd.run(pd.load(path, fmu=descent_fmu), tmp_path / "embedded", workers=1, progress=False)
    assert rows(tmp_path / "lc") == rows(tmp_path / "addr") == rows(tmp_path / "embedded")


def test_a_worker_keeps_one_instance_per_fmu_content(descent_fmu, tmp_path):
    # a long-lived (Dask) worker that meets the FMU rebuilt at the same path must not reuse
    # the old instance: instances are keyed by the bytes' SHA-256, not the path
    spec = pd.load(study_file(tmp_path, SMALL), fmu=descent_fmu).spec()
    a = runner.run_batch(spec, 0, 2)
    first = runner._LOCAL.runners[spec["fmu_sha256"]]
    assert runner.run_batch(spec, 0, 2)["x_td"].tolist() == a["x_td"].tolist()
    assert runner._LOCAL.runners[spec["fmu_sha256"]] is first
    other = dict(spec, fmu_sha256="another build")
    runner.run_batch(other, 0, 1)
    assert runner._LOCAL.runners["another build"] is not first
