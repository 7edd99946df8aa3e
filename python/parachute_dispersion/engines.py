"""Where the batches run: local processes (embedded, the default: no server to start) or a
Dask distributed cluster. Both yield each finished batch's columns as it finishes; the
caller writes it. A batch runs in one FMU instance that its worker keeps (runner.py)."""

import io
import multiprocessing
import os
import pathlib
import zipfile
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool

from . import runner

# a worker's numpy must not start BLAS threads that spin beside the FMU
WORKER_ENV = {"OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}


class WorkerLost(RuntimeError):
    """A worker died mid-study; the finished batches are on disk."""


def spans(missing, batch):
    """The ranges `missing` cut into batches of at most `batch` samples."""
    return [(a, min(a + batch, b)) for lo, b in missing for a in range(lo, b, batch)]


class Embedded:
    """`workers` local processes, each with its FMU instance."""

    def __init__(self, workers):
        self.workers = workers
        self.name = f"embedded, {workers} worker{'s' if workers != 1 else ''}"

    def run(self, spec, batches):
        os.environ.update(WORKER_ENV)  # inherited by the workers started below
        ctx = multiprocessing.get_context("forkserver")
        ctx.set_forkserver_preload([runner.__name__])
        pool = ProcessPoolExecutor(max_workers=self.workers, mp_context=ctx)
        try:
            # at most two batches queued per worker: a Ctrl-C leaves little started
            todo, running = list(reversed(batches)), set()
            while todo or running:
                while todo and len(running) < 2 * self.workers:
                    a, b = todo.pop()
                    running.add(pool.submit(runner.run_batch, spec, a, b))
                done, running = wait(running, return_when=FIRST_COMPLETED)
                for f in done:
                    yield f.result()
        except BrokenProcessPool:
            raise WorkerLost("a worker process died; the finished batches are kept: run the "
                             "study again to do the rest") from None
        finally:
            pool.shutdown(wait=True, cancel_futures=True)


class Dask:
    """The workers of a Dask distributed scheduler (`client`); the FMU's bytes and this
    package go to each worker once, so workers need no shared files."""

    def __init__(self, client):
        self.client = client
        self.name = f"Dask at {client.scheduler.address}"

    def run(self, spec, batches):
        from distributed import as_completed
        c = self.client
        _upload_package(c)
        fmu = c.scatter(pathlib.Path(spec["fmu"]).read_bytes(), broadcast=True)
        futures = [c.submit(runner.run_batch, spec, a, b, fmu, pure=False) for a, b in batches]
        try:
            for f in as_completed(futures):
                yield f.result()
        finally:
            c.cancel(futures)


def _upload_package(client):
    """This package as a zip on every worker's sys.path."""
    pkg = pathlib.Path(__file__).resolve().parent
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w") as z:
        for p in sorted(pkg.glob("*.py")):
            z.write(p, f"{pkg.name}/{p.name}")
    path = pathlib.Path(os.environ.get("TMPDIR", "/tmp")) / f"{pkg.name}-{os.getpid()}.zip"
    path.write_bytes(buf.getvalue())
    client.upload_file(str(path), load=False)


def local_cluster(workers):
    """A Dask LocalCluster of `workers` single-threaded processes and its client."""
    from distributed import Client, LocalCluster
    cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                           dashboard_address=":0", env=WORKER_ENV)
    return cluster, Client(cluster)
