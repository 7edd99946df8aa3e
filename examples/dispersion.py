#!/usr/bin/env python3
"""A dispersion study of the reference descent: python/parachute_dispersion on
examples/studies/descent.toml (or the study given), embedded on local processes or on a Dask
scheduler (--scheduler tcp://host:8786). Writes the rows (Parquet), summary.json,
summary.md, footprint.png and exceedance.png under --out.

    cargo xtask dispersion [STUDY] [options]        # the same, with its environment set up
    python examples/dispersion.py --samples 2000 --workers 2 --out target/dispersion/descent
"""

import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "python"))
from parachute_dispersion.cli import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
