"""``python -m ftvib``: the same as the ``ftvib`` console script."""

import sys

from ftvib.cli.main import main

sys.exit(main())
