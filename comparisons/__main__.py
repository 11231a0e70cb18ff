"""``python -m comparisons`` is the ``bearing-xcheck`` command."""

import sys

from comparisons.cli.commands import main

sys.exit(main())
