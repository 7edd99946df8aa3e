"""The dispersion section of docs/performance.md: descents a second, end to end (drawing,
the FMU, writing the Parquet parts, the summary and its PNGs), of the default study embedded
on 1 and 2 local workers and on a 2-worker Dask LocalCluster; beside them, in the same run,
the first samples of the same study through the obvious fmpy loop (simulate_fmu per sample)
and through RocketPy's Flight (examples/rocketpy_descent.py's model with each sample's mass,
release, triggers and wind). The three runs must give the same rows.

usage: dispersion_bench.py OUT_MD [--quick]   (in the examples' venv: rocketpy, dask)
"""

import math
import os
import pathlib
import sys
import tempfile
import time

import numpy as np
import pyarrow.parquet as pq

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path[:0] = [str(ROOT / "python"), str(ROOT / "examples")]
import parachute_dispersion as pd  # noqa: E402
from parachute_dispersion import runner  # noqa: E402


def timed(study, out, **kw):
    """The seconds of the descents (start-up, drawing, the FMU, the Parquet parts) and of
    the summary with its PNGs."""
    t = {}
    pd.run(study, out, progress=False, fresh=True, timings=t, **kw)
    return t["descents"], t["summary"]


def inputs(study, n):
    """Each of the first n samples' values, as start values by name."""
    spec = study.spec()
    sets = runner.settings(spec, runner.draws(spec, 0, n), n)
    conv = {"Real": float, "Integer": int, "Boolean": bool}
    return [{name: conv[k](sets[k][i, j]) for k in conv for j, (name, _) in enumerate(spec["sets"][k])}
            for i in range(n)]


def fmpy_loop(study, samples):
    from fmpy import simulate_fmu
    t0 = time.perf_counter()
    for s in samples:
        simulate_fmu(str(study.fmu), start_values=s, stop_time=1e3, output_interval=1.0,
                     output=["t_td", "x_td", "y_td", "main_F_max_1"])
    return time.perf_counter() - t0


def rocketpy_loop(study, samples):
    """RocketPy's Flight of each sample (its Flight only is timed)."""
    import rocketpy_descent as rp
    seconds = 0.0
    for drawn in samples:
        s = {n: study.value(n) for n in study.start} | drawn
        rp.M, rp.H0 = s["m"], s["h0"]
        rp.V0 = (s["v_x0"], s["v_y0"], s["v_z0"])
        rp.LEVELS = [(s[f"wind_h_{i}"], s[f"wind_e_{i}"], s[f"wind_n_{i}"]) for i in range(1, 5)]
        rp.H_TRIGGER, rp.LAG, rp.DROGUE_AT = s["main_h_trigger"], s["main_lag"], s["drogue_t_deploy"]
        rp.CUTS = (s["main_reef_time_1"], s["main_reef_time_2"])
        rp.RATIOS = (s["main_reef_ratio_1"], 0.3)
        drogue = s["drogue_CD0_user"] * math.pi / 4 * 2.5**2
        main = s["main_CD0_user"] * math.pi / 4 * s["main_D0_user"] ** 2
        seconds += rp.rocketpy_run(drogue, main)[2]
    return seconds


def main():
    out_md, quick = pathlib.Path(sys.argv[1]), "--quick" in sys.argv
    os.environ.update(pd.engines.WORKER_ENV)
    study = pd.load(pd.DEFAULT_STUDY)
    study.samples = 2000 if quick else 40000
    k_fmpy, k_rp = (10, 3) if quick else (200, 200)
    tmp = pathlib.Path(tempfile.mkdtemp(prefix="dispersion-bench-"))
    rows = {}
    runs = []
    for name, workers in (("embedded", 1), ("embedded", 2)):
        runs.append((name, workers, *timed(study, tmp / f"{name}{workers}", workers=workers)))
        rows[name + str(workers)] = pq.read_table(tmp / f"{name}{workers}" / "rows").sort_by("sample")
    cluster, client = pd.local_cluster(2)
    try:
        client.run(lambda: None)
        runs.append(("Dask LocalCluster", 2, *timed(study, tmp / "dask", client=client)))
        rows["dask"] = pq.read_table(tmp / "dask" / "rows").sort_by("sample")
    finally:
        client.close()
        cluster.close()
    ref = rows["embedded1"]
    for k, t in rows.items():
        assert t.equals(ref), f"{k}: rows differ from 1 embedded worker"
    first = inputs(study, max(k_fmpy, k_rp))
    t_fmpy = fmpy_loop(study, first[:k_fmpy]) / k_fmpy
    t_rp = rocketpy_loop(study, first[:k_rp]) / k_rp
    base = study.samples / runs[0][2]
    lines = ["### Dispersion: descents a second, end to end", "",
             f"The default study (examples/studies/descent.toml, {study.samples} samples). "
             "Descents: from the call to the last Parquet part written (the workers' start-up, "
             "drawing, ParachuteDescent.fmu with one instance per worker and per sample one "
             "reset, one set per type, one step to the touchdown, one get per type, the parts); "
             "then the summary and its PNGs, apart. The three runs gave identical rows. Batch "
             f"sizes as the tool chooses them (README). {os.cpu_count()} logical CPUs.", "",
             "| run | workers | descents [s] | descents/s | per worker | / 1 embedded worker | summary and PNGs [s] |",
             "|---|---:|---:|---:|---:|---:|---:|"]
    for name, w, t, t_sum in runs:
        rate = study.samples / t
        lines.append(f"| {name} | {w} | {t:.2f} | {rate:.0f} | {rate / w:.0f} | {rate / base:.2f} | {t_sum:.2f} |")
    lines += ["", "The first samples of the same study, one at a time, in the same run:", "",
              "| loop | samples | per descent | descents/s | 1 embedded worker is faster by |",
              "|---|---:|---:|---:|---:|",
              f"| fmpy `simulate_fmu` per sample (extract, instantiate, run, free) | {k_fmpy} | "
              f"{1e3 * t_fmpy:.1f} ms | {1 / t_fmpy:.1f} | {base * t_fmpy:.0f} x |",
              f"| RocketPy 1.13 `Flight` (3 DOF, rtol 1e-9; the Flight alone) | {k_rp} | "
              f"{1e3 * t_rp:.1f} ms | {1 / t_rp:.1f} | {base * t_rp:.0f} x |", ""]
    out_md.write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
