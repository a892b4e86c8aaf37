"""``python -m flexwing``: see flexwing.cli."""

import sys

from .cli import main

sys.exit(main())
