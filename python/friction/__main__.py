"""python3 -m friction COMMAND ...: see friction.cli."""
import sys

from .cli import main

sys.exit(main())
