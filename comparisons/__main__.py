"""``python -m comparisons`` is the ``bearing-xcheck`` command."""

import sys

from comparisons.cli import main

sys.exit(main())
