"""python -m parachute_dispersion [STUDY] [options]: see cli.py."""

import sys

from .cli import main

sys.exit(main())
