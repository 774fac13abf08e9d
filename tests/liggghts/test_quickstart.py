"""The README's quick start (between its `<!-- quickstart -->` markers),
pasted into LIGGGHTS' own `packing` tutorial (Debian's liggghts-doc) right
after the tutorial's thermo settings, before the first insertion, with the
runs shortened: the script runs unchanged otherwise, the log names every
published value, and the values are those of a packing (samples taken, Z > 0,
dissipation > 0, kinetic energy > 0). Skipped (77) without the tutorials."""
import os
import re
import sys

import harness

TUTORIAL = "/usr/share/doc/liggghts/examples/LIGGGHTS/Tutorials_public/packing/in.packing"
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
if not os.path.exists(TUTORIAL):
    print(f"{TUTORIAL} not found (package liggghts-doc): skipped")
    sys.exit(77)
checks = harness.Checks("test_quickstart")
readme = open(os.path.join(ROOT, "README.md")).read()
m = re.search(r"<!-- quickstart -->\s*```\n(.*?)```\s*<!-- /quickstart -->", readme, re.S)
if not checks.check(m is not None, "README.md has the quick start between its markers"):
    checks.done()
block = m.group(1)
keys = re.search(r"values (.*?)\n\S", block.replace("&\n", " "), re.S).group(1).split()
script = open(TUTORIAL).read()
at = script.index("thermo_modify")
at = script.index("\n", at) + 1
script = script[:at] + block + script[at:]
# shorter runs (the tutorial grows for 50000 and relaxes for 20000 steps), no VTK dump
script = re.sub(r"variable\s+growts\s+equal\s+\d+", "variable growts equal 3000", script)
script = re.sub(r"variable\s+relaxts\s+equal\s+\d+", "variable relaxts equal 3000", script)
script = re.sub(r"^dump.*$", "", script, flags=re.M)
res = harness.run(script, timeout=600)
checks.check(res.returncode == 0, f"the packing tutorial with the quick start runs ({res.errors()[:2]})")
named = ", ".join(f"c_diss[{n + 1}] {k}" for n, k in enumerate(keys))
checks.check(f"vector of {len(keys)} values (keyword values):" in res.output and
             all(f"c_diss[{n + 1}] {k}" in res.output for n, k in enumerate(keys)),
             f"the log names the values: {named}")
t = res.runs()[-1] if res.returncode == 0 and res.runs() else {}
if checks.check(len(t) == 3 + len(keys), f"the thermo output has the quick start's columns ({list(t)})"):
    last = {k: t[c][-1] for k, c in zip(keys, list(t)[3:])}
    print("last row:", last)
    checks.check(last["samples"] > 0 and last["Z"] > 0 and last["diss"] > 0 and last["kinetic"] > 0,
                 f"samples {last['samples']:.0f}, Z {last['Z']:.3g}, diss {last['diss']:.3g} W, "
                 f"kinetic {last['kinetic']:.3g} J: a packing was measured")
    # (thermo prints 8 significant digits: the sum of three printed means agrees to a few 1e-8)
    checks.check(abs(last["diss"] - (last["gn_sum"] + last["gs_act_sum"] + last["gamma_t"])) <=
                 1e-7 * abs(last["diss"]), "diss = gn_sum + gs_act_sum + gamma_t (its documented parts)")
checks.done()
