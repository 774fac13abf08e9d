"""CTest fixture `packings` (setup): packs each cell of cells.PACKED once, on
one rank (deterministic), into FRICTION_PACKINGS/<key>/packed.restart, where
harness.use_packing finds it for any script with the same packing
parameters. A packing made by the same executables from the same input
scripts is kept (stamp.json); two cells are packed at a time (PROCESSORS 2).

    FRICTION_PACKINGS=DIR pack_cells.py
"""
import hashlib
import json
import os
import shutil
import sys

import cells
import harness
from friction import engine as friction_env  # python/, on sys.path through harness

ROOT = os.environ.get("FRICTION_PACKINGS")
PACK = {"liggghts": "include ${inputs}/shear_params.lmp\ninclude ${inputs}/shear_pack.lmp\n",
        "lammps": "include ${inputs}/shear_params.lmp\ninclude ${inputs}/lammps/shear_pack.lmp\n"}
WRITE = "run 0\nwrite_restart packed.restart\n"  # run 0: a fresh neighbour list (LAMMPS' contact history)
EXE = {"liggghts": harness.EXE, "lammps": friction_env.LAMMPS_EXE}


def stamp(engine):
    """What a packing depends on besides its parameters: the executable and the input scripts."""
    h = hashlib.sha1()
    exe = os.path.realpath(EXE[engine])
    st = os.stat(exe)
    h.update(f"{exe} {st.st_size} {st.st_mtime_ns}".encode())
    for sub in ("", "lammps"):
        d = os.path.join(harness.INPUTS, sub)
        for name in sorted(os.listdir(d)):
            if name.endswith(".lmp"):
                h.update(name.encode() + open(os.path.join(d, name), "rb").read())
    return h.hexdigest()


def main():
    checks = harness.Checks("pack_cells")
    if not checks.check(bool(ROOT), "FRICTION_PACKINGS names the directory of the packings"):
        checks.done()
    os.makedirs(ROOT, exist_ok=True)
    todo = []
    for engine, cell in cells.PACKED:
        if not os.path.exists(EXE[engine]):
            print(f"{engine}: no executable ({EXE[engine]}), its packing is not made")
            continue
        key, params = harness.packing_key(cell, engine)
        want = dict(engine=engine, params=params, stamp=stamp(engine))
        d = os.path.join(ROOT, key)
        try:
            have = json.load(open(os.path.join(d, "stamp.json")))
        except (OSError, ValueError):
            have = None
        if have == want and os.path.exists(os.path.join(d, "packed.restart")):
            print(f"{key}: up to date ({params})")
            continue
        todo.append((key, want, cell))
    results = harness.run_many([dict(script=PACK[w["engine"]] + WRITE, np=1, variables=cell, exe=EXE[w["engine"]],
                                     timeout=1500, packing=False) for _, w, cell in todo])
    for (key, want, cell), res in zip(todo, results):
        ok = res.returncode == 0 and os.path.exists(os.path.join(res.workdir, "packed.restart"))
        if checks.check(ok, f"{key}: packed {want['engine']} cell {cell} ({res.errors()[:1]})"):
            d = os.path.join(ROOT, key)
            tmp = d + ".new"
            shutil.rmtree(tmp, ignore_errors=True)
            os.makedirs(tmp)
            shutil.copy(os.path.join(res.workdir, "packed.restart"), tmp)
            shutil.copy(os.path.join(res.workdir, "log.test"), os.path.join(tmp, "pack.log"))
            json.dump(want, open(os.path.join(tmp, "stamp.json"), "w"), indent=1)
            shutil.rmtree(d, ignore_errors=True)
            os.rename(tmp, d)
    checks.done()


if __name__ == "__main__":
    sys.exit(main())
