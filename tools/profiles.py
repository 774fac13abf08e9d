#!/usr/bin/python3
"""`tools/friction profiles ...` (python/friction/profiles.py)
under the name the committed results/profiles/*.csv give it."""
import os
import sys

here = os.path.dirname(os.path.abspath(__file__))
os.execv(os.path.join(here, "friction"), [os.path.join(here, "friction"), "profiles"] + sys.argv[1:])
