"""compute dissipation/atom and dissipation/local on LAMMPS: the cases of
tests/liggghts/test_dissipation_atom.py (the one script of both engines)
run with lammps-friction.

    test_lammps_dissipation_atom.py [--newton on|off] CASE
"""
import os
import runpy
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "liggghts"))
sys.argv[1:] = ["--engine", "lammps"] + sys.argv[1:]
runpy.run_path(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "liggghts", "test_dissipation_atom.py"),
               run_name="__main__")
