"""``python -m tiltwing``: the command line (tiltwing.cli)."""

import sys

from .cli import main

sys.exit(main())
