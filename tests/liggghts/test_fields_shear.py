"""tools/friction fields shear on the engine: the pictures are drawn from
numbers that close (docs/compute-dissipation-atom.md, "Pictures").

Continues point 21 of the committed state results/sweep-state/ds1-fast (1000
grains, I = 0.33) for 400 steps with a sample every 100, on 1 and 2 MPI
ranks, through the tool itself, and then reads its dumps and its log here
(independently of friction.fields): at each of the 4 samples the dumped
per-grain total rate (dissipation/atom column diss) summed over all grains,
and the dumped per-contact total rate (dissipation/local column diss) summed
over all rows, equal the compute's global diss + wg_diss of that sample
(n m_n - (n-1) m_(n-1) of the running means printed at %.17g) to 1e-9
relative; every dump holds all 1000 grains; both PNGs are written.
"""
import os
import re
import subprocess
import sys
import tempfile

import harness  # noqa: F401  (puts python/ on the path)
from friction import columns

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
STATE = os.path.join(ROOT, "results", "sweep-state", "ds1-fast")
failures = []


def check(ok, what):
    print("PASS" if ok else "FAIL", what, flush=True)
    if not ok:
        failures.append(what)


def dump(path, item):
    lines = open(path).read().splitlines()
    step = int(lines[lines.index("ITEM: TIMESTEP") + 1])
    at = next(n for n, line in enumerate(lines) if line.startswith(item))
    names = lines[at].split()[2:]
    rows = [list(map(float, line.split())) for line in lines[at + 1:] if line.strip()]
    return step, names, rows


def global_per_sample(log):
    """{step: this sample's diss + wg_diss} from the thermo rows step atoms samples diss wg_diss ..."""
    keys = ["step", "atoms", "samples", "diss", "wg_diss"]
    rows = {}
    for line in open(log, errors="replace").read().splitlines():
        w = line.split()
        if len(w) == 12 and re.fullmatch(r"\d+", w[0]):
            rows[int(w[0])] = dict(zip(keys, map(float, w[:5])))
    out, prev = {}, (0, 0.0)
    for s in sorted(rows):
        n = int(rows[s]["samples"])
        m = rows[s]["diss"] + rows[s]["wg_diss"]
        if n == prev[0] + 1:
            out[s] = n * m - prev[0] * prev[1]
            prev = (n, m)
    return out


for np_ in (1, 2):
    with tempfile.TemporaryDirectory(prefix="fields-") as tmp:
        cmd = [sys.executable, "-m", "friction", "fields", "shear", "--point", "21", "--state", STATE,
               "--steps", "400", "--every", "100", "--np", str(np_), "--work", tmp, "--out", os.path.join(tmp, "png")]
        p = subprocess.run(cmd, capture_output=True, text=True, errors="replace", timeout=600)
        check(p.returncode == 0, f"np {np_}: the tool ran (exit {p.returncode}; {p.stderr.strip()[-300:]})")
        if p.returncode != 0:
            continue
        run = os.path.join(tmp, "ds1-fast-p21")
        per = global_per_sample(os.path.join(run, "log.fields"))
        atoms = sorted(f for f in os.listdir(run) if f.startswith("atoms."))
        local = sorted(f for f in os.listdir(run) if f.startswith("contacts."))
        check(len(atoms) == 4 and len(local) == 4 and len(per) >= 4,
              f"np {np_}: 4 samples dumped ({len(atoms)} atom dumps, {len(local)} local, {len(per)} in the log)")
        worst = 0.0
        for fa, fl in zip(atoms, local):
            step, names, rows = dump(os.path.join(run, fa), "ITEM: ATOMS")
            col = names.index(f"c_fld_a[{columns.rate_index('diss')}]")
            s_atoms = sum(r[col] for r in rows)
            lstep, lnames, lrows = dump(os.path.join(run, fl), "ITEM: ENTRIES")
            lcol = lnames.index(f"c_fld_l[{columns.local_index('diss')}]")
            s_local = sum(r[lcol] for r in lrows)
            g = per.get(step, float("nan"))
            rel = max(abs(s_atoms - g), abs(s_local - g)) / abs(g)
            worst = max(worst, rel) if rel == rel else float("nan")
            check(len(rows) == 1000 and lstep == step and rel <= 1e-9,
                  f"np {np_} step {step}: {len(rows)} grains, sum diss {s_atoms:.12g} (atoms), {s_local:.12g} "
                  f"({len(lrows)} contacts) = global {g:.12g} (relative {rel:.1e} <= 1e-9)")
        pngs = [os.path.join(tmp, "png", n) for n in ("fields-shear.png", "contacts-shear.png")]
        check(all(os.path.exists(f) for f in pngs), f"np {np_}: both PNGs written")
print(f"test_fields_shear: {len(failures)} failed")
sys.exit(1 if failures else 0)
