"""examples/dispersion.py (issue 6): a small Monte Carlo sweep on a 2-worker Dask LocalCluster
equals the serial run bit for bit, and the command line (given a scheduler address) writes the
CSV and the PNG histograms."""

import csv
import pathlib
import sys

import numpy as np
import pytest
from fmpy import simulate_fmu

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "examples"))
import dispersion  # noqa: E402


@pytest.fixture(scope="module")
def cluster():
    cluster, client = dispersion.local_cluster(2)
    assert len(client.scheduler_info()["workers"]) == 2
    yield cluster, client
    client.close()
    cluster.close()


def test_samples_stay_in_table_1_ranges():
    s = dispersion.draw(500, seed=1)
    t1 = dispersion.table1()
    assert set(s["canopy"]) == set(range(1, 17))
    for row in s:
        _, _, lo, hi = t1[int(row["canopy"])]
        assert lo <= row["CD0"] <= hi
    assert (s["m"] >= dispersion.M_RANGE[0]).all() and (s["m"] <= dispersion.M_RANGE[1]).all()
    assert (s["V0"] >= dispersion.V0_RANGE[0]).all() and (s["V0"] <= dispersion.V0_RANGE[1]).all()
    # one seed, one sample set
    assert np.array_equal(s, dispersion.draw(500, seed=1))


def test_two_workers_equal_the_serial_run(fmu_path, cluster):
    _, client = cluster
    samples = dispersion.draw(64, seed=7)
    serial = dispersion.sweep(samples, fmu_path, chunk=8)
    parallel = dispersion.sweep(samples, fmu_path, client, chunk=8, progress=False)
    assert np.isfinite(serial).all()
    # the same FMU on the same inputs, whichever worker and order: identical bits
    assert np.array_equal(serial, parallel)
    # the tasks ran on the workers: a worker imports the example's module only to run a task
    imported = client.run(lambda: "dispersion" in sys.modules)
    assert any(imported.values()), imported


def test_a_sample_equals_a_plain_fmpy_run(fmu_path):
    s = dispersion.draw(3, seed=3)
    got = dispersion.sweep(s, fmu_path, chunk=3)
    for row, out in zip(s, got):
        res = simulate_fmu(fmu_path, stop_time=30.0, output_interval=0.01,
                           output=dispersion.OUTPUTS,
                           start_values=dict(canopy=int(row["canopy"]), use_CD0=True,
                                             CD0_user=float(row["CD0"]), m=float(row["m"]),
                                             V0=float(row["V0"]), V_s=dispersion.V_S))
        for k, name in enumerate(dispersion.OUTPUTS):
            # the FMU's outputs do not depend on the communication step (1e-9, test_fmpy.py);
            # the sweep polls every 0.25 s, this run every 0.01 s
            assert out[k] == pytest.approx(res[name][-1], rel=1e-9), name


def test_the_command_line_on_a_scheduler_address(fmu_path, cluster, tmp_path):
    cl, _ = cluster
    rc = dispersion.main(["--samples", "40", "--chunk", "10", "--scheduler",
                          cl.scheduler_address, "--fmu", fmu_path, "--out", str(tmp_path)])
    assert rc == 0
    with open(tmp_path / "dispersion.csv") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 40
    assert all(float(r["F_max"]) > 0 and float(r["x_steady"]) > 0 for r in rows)
    png = (tmp_path / "dispersion.png").read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 10_000


def test_the_command_line_defaults_to_a_local_cluster(fmu_path, tmp_path, capsys):
    rc = dispersion.main(["--samples", "20", "--chunk", "5", "--fmu", fmu_path,
                          "--out", str(tmp_path)])
    assert rc == 0
    err = capsys.readouterr().err
    assert "[dispersion] 4/4 chunks of 5 samples done" in err
    assert (tmp_path / "dispersion.png").stat().st_size > 10_000
    with open(tmp_path / "dispersion.csv") as f:
        assert len(list(csv.DictReader(f))) == 20
