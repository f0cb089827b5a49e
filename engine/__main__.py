"""``python -m engine``: the ``bt-action`` command line."""

import sys

from .cli import main

sys.exit(main())
