"""Dispersion studies: many descents of an FMU (ParachuteDescent.fmu by default) with drawn
parameters, their stage loads and their landing footprint.

    from parachute_dispersion import load, run
    study = load("examples/studies/descent.toml")
    summary = run(study, "target/dispersion/descent", workers=2)

`python -m parachute_dispersion STUDY` is the command line (cargo xtask dispersion runs it).
"""

import math
import os
import shutil
import sys
import time

from .engines import Dask, Embedded, WorkerLost, local_cluster, spans
from .store import Store
from .study import DEFAULT_STUDY, Study, StudyError, load
from .summary import summarize

__all__ = ["load", "run", "Study", "StudyError", "WorkerLost", "batch_size", "local_cluster",
           "DEFAULT_STUDY"]

# Dask: "each task suffers about 1 ms of overhead"; 400 descents (about 0.13 s at 0.32 ms
# each, docs/performance.md) keep it below 1 %
MIN_BATCH = 400
# 2000 descents (about 0.6 s): the grain of progress and of what a lost worker costs
MAX_BATCH = 2000


def batch_size(samples, workers):
    """Samples per task: four tasks per worker (the last ones then leave no worker idle for
    long), within [MIN_BATCH, MAX_BATCH]."""
    return int(min(MAX_BATCH, max(MIN_BATCH, math.ceil(samples / (4 * workers)))))


def run(study, out, workers=None, client=None, batch=None, fresh=False, progress=True,
        timings=None):
    """Runs what `out` lacks of `study` (embedded on `workers` processes, or on the Dask
    `client`), then writes the summary; returns it. A dict `timings` receives the seconds
    of the descents (start-up, drawing, the FMU, the Parquet parts) and of the summary."""
    if fresh and os.path.isdir(out):
        shutil.rmtree(out)
    store = Store(out, study.fingerprint())
    workers = workers or os.cpu_count() or 1
    engine = Dask(client) if client is not None else Embedded(workers)
    n_workers = len(client.scheduler_info()["workers"]) if client is not None else workers
    batch = batch or batch_size(study.samples, max(1, n_workers))
    missing = store.missing(study.samples)
    todo = spans(missing, batch)
    left = sum(b - a for a, b in todo)
    bar = Progress(study.samples, study.samples - left, engine.name, batch, enabled=progress)
    t0 = time.perf_counter()
    for cols in engine.run(study.spec(), todo):
        store.write(cols)
        bar.add(len(cols["sample"]))
    bar.close()
    t1 = time.perf_counter()
    table = store.table(study.samples)
    cols = {name: table.column(name).to_numpy(zero_copy_only=False) for name in table.column_names}
    s = summarize(cols)
    from . import report
    report.write(store.out, study, s, cols)
    if timings is not None:
        timings.update(descents=t1 - t0, summary=time.perf_counter() - t1)
    return s


class Progress:
    """One line on stderr: samples done, rate, time left. Redrawn in place on a terminal;
    in a log, a line about every 10 %."""

    def __init__(self, total, done, engine, batch, enabled=True):
        self.total, self.done, self.start_done = total, done, done
        self.t0, self.enabled = time.perf_counter(), enabled
        self.tty = sys.stderr.isatty()
        self.next_log = done
        if enabled:
            print(f"[dispersion] {total} samples, {done} already done; {engine}, batches of {batch}",
                  file=sys.stderr, flush=True)

    def add(self, n):
        self.done += n
        if not self.enabled:
            return
        if self.tty or self.done >= self.next_log or self.done == self.total:
            self.next_log = self.done + max(1, self.total // 10)
            dt = time.perf_counter() - self.t0
            rate = (self.done - self.start_done) / dt if dt > 0 else 0.0
            left = (self.total - self.done) / rate if rate > 0 else math.nan
            line = (f"[dispersion] {self.done}/{self.total} samples ({100 * self.done / self.total:.0f} %), "
                    f"{rate:.0f}/s, {left:.1f} s left")
            print(f"\r{line}\033[K" if self.tty else line, end="" if self.tty else "\n",
                  file=sys.stderr, flush=True)

    def close(self):
        if self.enabled and self.tty:
            print(file=sys.stderr, flush=True)
