"""The command line: a study file (the default: examples/studies/descent.toml) in, the rows
(Parquet), the summary (JSON, Markdown) and the PNGs out; the summary printed at the end."""

import argparse
import pathlib
import sys

from . import DEFAULT_STUDY, StudyError, WorkerLost, load, local_cluster, run
from .study import ROOT


def parser():
    p = argparse.ArgumentParser(prog="python -m parachute_dispersion",
                                description="Runs a dispersion study of an FMU's descents.")
    p.add_argument("study", nargs="?", default=str(DEFAULT_STUDY), help="the study file (TOML)")
    p.add_argument("--out", help="the results directory (default target/dispersion/<study>)")
    p.add_argument("--workers", type=int, help="local worker processes (default: one per CPU)")
    p.add_argument("--scheduler", help="a Dask scheduler's address (tcp://host:8786) to run on")
    p.add_argument("--local-cluster", type=int, metavar="N",
                   help="start a Dask LocalCluster of N workers and run on it")
    p.add_argument("--batch", type=int, help="samples per task (default: see the README)")
    p.add_argument("--samples", type=int, help="override the study's number of samples")
    p.add_argument("--seed", type=int, help="override the study's seed")
    p.add_argument("--fmu", help="override the study's FMU")
    p.add_argument("--fresh", action="store_true", help="discard earlier results in --out")
    p.add_argument("--quiet", action="store_true", help="no progress line")
    return p


def main(argv=None):
    a = parser().parse_args(argv)
    try:
        study = load(a.study, fmu=a.fmu, samples=a.samples, seed=a.seed)
    except StudyError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    out = pathlib.Path(a.out or ROOT / "target" / "dispersion" / pathlib.Path(a.study).stem)
    cluster = client = None
    try:
        if a.scheduler or a.local_cluster:
            from distributed import Client
            if a.scheduler:
                client = Client(a.scheduler)
            else:
                cluster, client = local_cluster(a.local_cluster)
        s = run(study, out, workers=a.workers, client=client, batch=a.batch, fresh=a.fresh,
                progress=not a.quiet)
    except (FileExistsError, WorkerLost) as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print(f"\ninterrupted: the finished batches are in {out}; run again to do the rest",
              file=sys.stderr)
        return 130
    finally:
        if client is not None:
            client.close()
        if cluster is not None:
            cluster.close()
    print((out / "summary.md").read_text())
    print(f"wrote {out}/rows (Parquet), summary.json, summary.md, footprint.png, exceedance.png")
    return 0
