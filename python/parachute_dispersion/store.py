"""The results on disk: <out>/study.json (what the study is: a second run of another study
into the same directory is refused), <out>/rows/part-<first>-<end>.parquet (one finished
batch each, written to a temporary name and renamed, so a part exists whole or not at all),
and the summary files beside them."""

import json
import os
import pathlib
import re

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq

PART = re.compile(r"^part-(\d{9})-(\d{9})\.parquet$")


class Store:
    def __init__(self, out, fingerprint):
        self.out = pathlib.Path(out)
        self.rows = self.out / "rows"
        self.rows.mkdir(parents=True, exist_ok=True)
        for tmp in self.rows.glob(".part-*.tmp"):  # a write an interruption cut short
            tmp.unlink()
        meta = self.out / "study.json"
        if meta.exists():
            if json.loads(meta.read_text()) != fingerprint:
                raise FileExistsError(
                    f"{self.out} holds the results of another study (or FMU): give another "
                    f"--out, or --fresh to discard them")
        else:
            _atomic(meta, json.dumps(fingerprint, indent=1, sort_keys=True).encode())

    def done(self):
        """The sample ranges [first, end) already written."""
        spans = []
        for p in self.rows.iterdir():
            m = PART.match(p.name)
            if m:
                spans.append((int(m.group(1)), int(m.group(2))))
        return sorted(spans)

    def missing(self, samples):
        """The ranges of 0..samples-1 no part holds."""
        have = np.zeros(samples, dtype=bool)
        for a, b in self.done():
            have[a:min(b, samples)] = True
        d = np.diff(np.concatenate([[0], (~have).astype(np.int8), [0]]))
        return [(int(a), int(b)) for a, b in zip(np.flatnonzero(d == 1), np.flatnonzero(d == -1))]

    def write(self, columns):
        """One finished batch (a dict of equal-length columns, `sample` first)."""
        first, end = int(columns["sample"][0]), int(columns["sample"][-1]) + 1
        table = pa.table({k: _arrow(v) for k, v in columns.items()})
        path = self.rows / f"part-{first:09d}-{end:09d}.parquet"
        tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
        pq.write_table(table, tmp)
        os.replace(tmp, path)

    def table(self, samples):
        """Every row of samples 0..samples-1, in sample order (one row per sample)."""
        parts = [pq.read_table(self.rows / f"part-{a:09d}-{b:09d}.parquet") for a, b in self.done()]
        t = pa.concat_tables(parts).sort_by("sample")
        s = t.column("sample").to_numpy()
        keep = np.concatenate([[True], s[1:] != s[:-1]]) & (s < samples)
        return t.filter(pa.array(keep))


def _arrow(v):
    v = np.asarray(v)
    return pa.array(v.tolist() if v.dtype == object else v)


def _atomic(path, data):
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    tmp.write_bytes(data)
    os.replace(tmp, path)
