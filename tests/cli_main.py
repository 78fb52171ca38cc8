"""`rotor-ss` as the installed console script runs it (``sys.exit(main())``), as a file the shared interpreter of
tests/run_scripts.py can run: ``python tests/cli_main.py reproduce --quick`` is ``rotor-ss reproduce --quick``."""

import sys

from rotor_ss.app.cli import main

if __name__ == "__main__":
    sys.exit(main())
