#!/usr/bin/python3
"""`tools/friction columns ...` (python/friction/columns.py)
under the name src/core/*_columns.def and src/core/columns.h give it."""
import os
import sys

here = os.path.dirname(os.path.abspath(__file__))
os.execv(os.path.join(here, "friction"), [os.path.join(here, "friction"), "columns"] + sys.argv[1:])
