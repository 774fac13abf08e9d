"""The `plugin load` route (label lammps): libfriction_lammps_styles.so's
lammpsplugin_init, loaded with dlopen into a LAMMPS that was not linked with
our styles (tests/lammps/plugin_load.cpp, which registers them as LAMMPS'
PLUGIN package does; Debian's LAMMPS is built without that package). A small
sheared lattice with fix pressure/wall and compute dissipation, on 1 and 2
ranks, must print exactly the thermo numbers of lammps-friction, which has the
styles compiled in.

Environment: FRICTION_LAMMPS_PLUGIN_LOADER (lammps-plugin-load),
FRICTION_LAMMPS_STYLES_LIB (libfriction_lammps_styles.so); exit 77 (skipped)
without them."""
import os
import stat
import sys
import tempfile

import lmp_harness as h

LOADER = os.environ.get("FRICTION_LAMMPS_PLUGIN_LOADER", "")
LIB = os.environ.get("FRICTION_LAMMPS_STYLES_LIB", "")
if not (LOADER and LIB and os.path.exists(LOADER)):
    print("lammpsplugin.h was not found at build time (tools/install-deps.sh): skipped")
    sys.exit(77)

checks = h.Checks("test_lammps_plugin")
# the package's styles (src/lammps/register_styles_lammps.cpp): each must be registered by the plugin
STYLES = [("fix", "pressure/wall"), ("fix", "dissipation/sampler"), ("compute", "dissipation"),
          ("compute", "dissipation/atom"), ("compute", "dissipation/local")]
work = tempfile.mkdtemp(prefix="friction-plugin-")
wrapper = os.path.join(work, "lmp-plugin")
with open(wrapper, "w") as f:
    f.write(f'#!/bin/sh\nexec "{LOADER}" "{LIB}" "$@"\n')
os.chmod(wrapper, stat.S_IRWXU)

COMPUTE = (f"compute d flow dissipation wall walls every 5 values mu7 phi Z samples\n"
           f"thermo_style custom step f_walls[{h.harness.columns.wall_index('gap')}] c_d[1] c_d[2] c_d[3] c_d[4]\n"
           "thermo_modify format float %.17g\n")
script = h.lattice_script(extra=COMPUTE, velocities=h.RANDOM_VELOCITIES, steps=200)
for np in (1, 2):
    direct = h.run(script, np=np)
    loaded = h.run(script, np=np, exe=wrapper)
    ok = checks.check(direct.returncode == 0 and loaded.returncode == 0,
                      f"{np} rank(s): both runs complete ({direct.errors()[:1]} {loaded.errors()[:1]})")
    names = [f"registered {kind} {name} " for kind, name in STYLES]
    checks.check(f"registered styles: {len(STYLES)}" in loaded.output and all(n in loaded.output for n in names),
                 f"{np} rank(s): lammpsplugin_init registers {', '.join(f'{k} {n}' for k, n in STYLES)}")
    if ok:
        # value by value, NaN (mu7 before the contacts carry stress) equal to NaN
        a, b = (repr(r.runs()[-1]) for r in (direct, loaded))
        rows = len(next(iter(direct.runs()[-1].values())))
        checks.check(a == b and rows > 2,
                     f"{np} rank(s): the plugin's thermo output equals lammps-friction's, value by value "
                     f"({rows} rows)")
checks.done()
