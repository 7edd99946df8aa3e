#!/usr/bin/env python3
"""Monte Carlo dispersion of the opening shock and the steady distance, with fmpy on Dask.

Each sample draws a canopy (Table 1, uniform over the 16 types), its drag coefficient CD0
(uniform within that canopy's Table 1 range), the mass m and the line-stretch velocity V0; the
parachute is sized for the steady descent velocity V_s (Eq. 8) and run through Parachute.fmu
(Co-Simulation) until steady descent. The results are

- dispersion.csv: one row per sample (inputs, t_f, F_max, a_max_g, t_O, t_steady, x_steady);
- dispersion.png: histograms of the opening shock F_max and the steady distance x_steady,
  slotted and solid textile canopies apart.

The sweep runs on a dask.distributed LocalCluster by default, or on any running Dask scheduler
given with --scheduler (for example tcp://10.0.0.5:8786, started with `dask scheduler` and
`dask worker` on other machines; each worker needs this venv's packages and the FMU file at
the same path, or pass --fmu to a shared path). Results do not depend on where or in which
order the chunks run: the samples are drawn up front from one seeded generator, and the FMU's
outputs do not depend on its communication step.

    cargo xtask examples                                # installs examples/requirements.txt, runs every example
    python examples/dispersion.py                       # 2000 samples, 2 local workers
    python examples/dispersion.py --samples 200 --workers 1
    python examples/dispersion.py --scheduler tcp://host:8786
    python examples/dispersion.py --speedup             # time 1 and 2 local workers
"""

import argparse
import csv
import os
import pathlib
import shutil
import sys
import tempfile
import time

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
DEFAULT_FMU = ROOT / "target" / "fmu" / "Parachute.fmu"
OUTPUTS = ["t_f", "F_max", "a_max_g", "t_O", "t_steady", "x_steady"]

# Sampling ranges: Eq. 2 is stated for 46 <= V0 <= 152 m/s; the masses span the paper's
# Tables 2-6 (20-200 kg) and light drone payloads.
M_RANGE = (20.0, 200.0)  # kg
V0_RANGE = (50.0, 150.0)  # m/s
V_S = 10.0  # m/s, design steady velocity (Eq. 8)


def table1(path=ROOT / "data" / "canopies.csv"):
    """Table 1: {canopy_no: (name, class, CD0_min, CD0_max)}."""
    rows = {}
    with open(path) as f:
        for r in csv.DictReader(line for line in f if not line.startswith("#")):
            rows[int(r["canopy_no"])] = (r["canopy"], r["class"], float(r["CD0_min"]),
                                         float(r["CD0_max"]))
    return rows


def draw(n, seed):
    """n samples as a structured array (canopy, CD0, m, V0), from one seeded generator."""
    rng = np.random.default_rng(seed)
    t1 = table1()
    canopy = rng.integers(1, 17, size=n)
    u = rng.random(n)
    lo = np.array([t1[c][2] for c in canopy])
    hi = np.array([t1[c][3] for c in canopy])
    s = np.zeros(n, dtype=[("canopy", "i4"), ("CD0", "f8"), ("m", "f8"), ("V0", "f8")])
    s["canopy"] = canopy
    s["CD0"] = lo + u * (hi - lo)
    s["m"] = rng.uniform(*M_RANGE, size=n)
    s["V0"] = rng.uniform(*V0_RANGE, size=n)
    return s


_FMU_CACHE = {}


def _slave(fmu_path):
    """One extracted FMU and instance per worker process, reused across samples (fmi2Reset)."""
    if fmu_path not in _FMU_CACHE:
        from fmpy import extract, read_model_description
        from fmpy.fmi2 import FMU2Slave
        md = read_model_description(fmu_path)
        unzipdir = extract(fmu_path, unzipdir=tempfile.mkdtemp(prefix="parachute-"))
        slave = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir,
                          modelIdentifier=md.coSimulation.modelIdentifier,
                          instanceName="dispersion")
        slave.instantiate()
        vr = {v.name: v.valueReference for v in md.modelVariables}
        _FMU_CACHE[fmu_path] = (slave, vr, unzipdir)
    return _FMU_CACHE[fmu_path]


def _slave_ready(fmu_path):
    _slave(fmu_path)


def run_chunk(fmu_path, samples, h=0.25, t_max=120.0):
    """Runs each sample to its steady instant; returns an (n, len(OUTPUTS)) array. The step h
    only sets how often `steady` is polled: the FMU locates t_O, t_f and t_steady exactly."""
    slave, vr, _ = _slave(fmu_path)
    out = np.full((len(samples), len(OUTPUTS)), np.nan)
    for i, s in enumerate(samples):
        slave.reset()
        slave.setInteger([vr["canopy"]], [int(s["canopy"])])
        slave.setBoolean([vr["use_CD0"]], [True])
        slave.setReal([vr["CD0_user"], vr["m"], vr["V0"], vr["V_s"]],
                      [float(s["CD0"]), float(s["m"]), float(s["V0"]), V_S])
        slave.setupExperiment(startTime=0.0)
        slave.enterInitializationMode()
        slave.exitInitializationMode()
        t = 0.0
        while not slave.getBoolean([vr["steady"]])[0]:
            if t >= t_max:
                raise RuntimeError(f"sample {s}: no steady descent within {t_max} s")
            slave.doStep(t, h)
            t += h
        out[i] = slave.getReal([vr[n] for n in OUTPUTS])
    return out


def sweep(samples, fmu_path, client=None, chunk=50, progress=True):
    """All samples, in order. With a Dask client the chunks run on its workers."""
    chunks = [samples[i:i + chunk] for i in range(0, len(samples), chunk)]
    if client is None:
        return np.vstack([run_chunk(fmu_path, c) for c in chunks])
    from distributed import as_completed
    mod = _as_module(client)
    futures = [client.submit(mod.run_chunk, fmu_path, c, pure=False) for c in chunks]
    index = {f.key: k for k, f in enumerate(futures)}
    results = [None] * len(chunks)
    tty = sys.stderr.isatty()
    for done, f in enumerate(as_completed(futures), start=1):
        results[index[f.key]] = f.result()
        # a live line on a terminal; in a log, about every 10 %
        if progress and (tty or done == len(chunks) or done % max(1, len(chunks) // 10) == 0):
            print(f"{chr(13) if tty else ''}[dispersion] {done}/{len(chunks)} chunks of {chunk} "
                  f"samples done", end="" if tty and done < len(chunks) else "\n",
                  file=sys.stderr, flush=True)
    return np.vstack(results)


def _as_module(client):
    """This file as the module `dispersion`, uploaded to every worker, so that tasks refer to
    its functions by name and each worker keeps its own FMU cache (a function pickled by value
    from __main__ would drag this process's cache along)."""
    import importlib
    here = str(pathlib.Path(__file__).resolve().parent)
    if here not in sys.path:
        sys.path.insert(0, here)
    mod = importlib.import_module("dispersion")
    # load=False: not imported where the scheduler runs (in this process for a LocalCluster);
    # workers import it from their directory when a task names it
    client.upload_file(mod.__file__, load=False)
    return mod


def local_cluster(workers):
    from distributed import Client, LocalCluster
    cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                           dashboard_address=":0")  # any free port: clusters may coexist
    return cluster, Client(cluster)


def write_csv(path, samples, results):
    t1 = table1()
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["canopy_no", "canopy", "class", "CD0", "m", "V0"] + OUTPUTS)
        for s, r in zip(samples, results):
            name, cls, _, _ = t1[int(s["canopy"])]
            w.writerow([int(s["canopy"]), name, cls] +
                       [repr(float(s[k])) for k in ("CD0", "m", "V0")] +
                       [repr(float(v)) for v in r])


def plot(path, samples, results):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    t1 = table1()
    slotted = np.array([t1[int(c)][1] == "slotted" for c in samples["canopy"]])
    F_max = results[:, OUTPUTS.index("F_max")] / 1e3
    x_steady = results[:, OUTPUTS.index("x_steady")]
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    for ax, v, label in [(axes[0], F_max, "opening shock F_max [kN]"),
                         (axes[1], x_steady, "steady distance x_steady [m]")]:
        bins = np.histogram_bin_edges(v, bins=40)
        ax.hist(v[slotted], bins=bins, alpha=0.6, label=f"slotted ({slotted.sum()})")
        ax.hist(v[~slotted], bins=bins, alpha=0.6, label=f"solid textile ({(~slotted).sum()})")
        for q, ls in [(50, "-"), (99, "--")]:
            ax.axvline(np.percentile(v, q), color="k", ls=ls, lw=1, label=f"P{q} = {np.percentile(v, q):.3g}")
        ax.set_xlabel(label)
        ax.set_ylabel("samples")
        ax.legend(fontsize=8)
    fig.suptitle(f"Monte Carlo dispersion, {len(samples)} samples: canopy 1-16, CD0 in Table 1's "
                 f"range, m {M_RANGE[0]:g}-{M_RANGE[1]:g} kg, V0 {V0_RANGE[0]:g}-{V0_RANGE[1]:g} m/s, "
                 f"V_s = {V_S:g} m/s", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=110, metadata={"Software": None})
    plt.close(fig)


def speedup(fmu_path, n, seed, chunk):
    """Times the same sweep serially in this process, then on 1 and 2 local workers (each
    after a warm-up chunk, so worker start-up and FMU extraction are not counted)."""
    samples = draw(n, seed)
    t0 = time.perf_counter()
    serial = sweep(samples, fmu_path, chunk=chunk)
    times = {"serial (this process)": time.perf_counter() - t0}
    for workers in (1, 2):
        cluster, client = local_cluster(workers)
        try:
            client.run(_as_module(client)._slave_ready, fmu_path)  # extract the FMU first
            t0 = time.perf_counter()
            res = sweep(samples, fmu_path, client, chunk=chunk, progress=False)
            times[f"{workers} worker(s)"] = time.perf_counter() - t0
            assert np.array_equal(res, serial), "a cluster run differs from the serial run"
        finally:
            client.close()
            cluster.close()
    one = times["1 worker(s)"]
    print(f"{n} samples in chunks of {chunk}; machine: {os.cpu_count()} logical CPUs")
    for k, v in times.items():
        print(f"  {k:24s} {v:7.2f} s   speed-up vs 1 worker: {one / v:5.2f}")
    return times


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--samples", type=int, default=2000)
    p.add_argument("--seed", type=int, default=20261213)
    p.add_argument("--workers", type=int, default=2, help="LocalCluster workers (default 2)")
    p.add_argument("--scheduler", help="address of a running Dask scheduler (instead of a LocalCluster)")
    p.add_argument("--serial", action="store_true", help="run in this process, without Dask")
    p.add_argument("--chunk", type=int, default=50, help="samples per Dask task")
    p.add_argument("--fmu", default=str(DEFAULT_FMU))
    p.add_argument("--out", default=str(ROOT / "target" / "dispersion"))
    p.add_argument("--speedup", action="store_true", help="time 1 and 2 local workers and exit")
    a = p.parse_args(argv)
    if not os.path.exists(a.fmu):
        p.error(f"{a.fmu} is missing: run `cargo xtask fmu`")
    if a.speedup:
        speedup(a.fmu, a.samples, a.seed, a.chunk)
        return 0
    samples = draw(a.samples, a.seed)
    t0 = time.perf_counter()
    if a.serial:
        results = sweep(samples, a.fmu, chunk=a.chunk)
    elif a.scheduler:
        from distributed import Client
        with Client(a.scheduler) as client:
            results = sweep(samples, a.fmu, client, chunk=a.chunk)
    else:
        cluster, client = local_cluster(a.workers)
        try:
            results = sweep(samples, a.fmu, client, chunk=a.chunk)
        finally:
            client.close()
            cluster.close()
    elapsed = time.perf_counter() - t0
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    write_csv(out / "dispersion.csv", samples, results)
    plot(out / "dispersion.png", samples, results)
    F = results[:, OUTPUTS.index("F_max")]
    x = results[:, OUTPUTS.index("x_steady")]
    print(f"{len(samples)} samples in {elapsed:.1f} s; F_max median {np.median(F) / 1e3:.2f} kN, "
          f"P99 {np.percentile(F, 99) / 1e3:.2f} kN; x_steady median {np.median(x):.1f} m, "
          f"P99 {np.percentile(x, 99):.1f} m")
    print(f"wrote {out / 'dispersion.csv'} and {out / 'dispersion.png'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
