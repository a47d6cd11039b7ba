"""``python -m rotorsim.cli``: the ``rotorsim`` command."""

import sys

from rotorsim.cli import main

if __name__ == "__main__":
    sys.exit(main())
