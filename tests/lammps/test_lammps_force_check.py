"""compute dissipation's opt-in force check on LAMMPS (keyword check_forces)
and the pair's limit_damping, which the compute reads from the pair style
(PairGranHookeHistory's setting): the check compares the re-evaluated forces
with LAMMPS' per grain at the first sample. On a heavily damped, colliding
lattice cell (contacts that end attractive):
- the pair with limit_damping, the compute not told, or told so: passes
  (<= 1e-12);
- neither: passes;
- the pair with limit_damping, the compute's keyword `limit_damping off`: an
  ERROR naming the keyword and the pair's setting, at init (before the
  compute read the setting, the keyword was the only source, and a missing
  one gave the dissipation of another law, which the check caught).
On 1 and 2 ranks (newton off and on); the contradiction on 1 rank.
"""
import re

import lmp_harness as h

checks = h.Checks("test_lammps_force_check")
LINE = re.compile(r"check_forces at step \d+: \d+ grains, the largest difference from LAMMPS's force (\S+)")
for np in (1, 2):
    for newton in ("off", "on"):
        for pair_limit, compute_opts, fails in ((True, "limit_damping on", False), (True, "", False),
                                                 (False, "", False), (True, "limit_damping off", True)):
            if fails and (np > 1 or newton == "on"):
                continue
            law = h.contact_law(damping=True, limit_damping=pair_limit, gamman=3e9)
            extra = (f"compute d flow dissipation wall walls every 1 start 2000 check_forces yes {compute_opts}\n"
                     f"thermo_style custom step c_d[{h.diss('nc')}]")
            r = h.run(h.lattice_script(law=law, newton=newton, velocities=h.RANDOM_VELOCITIES, steps=2100, extra=extra),
                      np=np, timeout=300)
            m = LINE.search(r.output)
            name = (f"{np} rank(s), newton {newton}, pair limit_damping {'on' if pair_limit else 'off'}, compute "
                    f"'{compute_opts or '-'}'")
            if fails:
                ok = r.returncode != 0 and any("keyword 'limit_damping': 'off' but pair_style gran/hertz/history has "
                                               "limit_damping on" in e for e in r.errors())
                checks.check(ok, f"{name}: an ERROR naming the keyword ({r.errors()[:1]})")
            else:
                checks.check(r.returncode == 0 and m is not None and float(m.group(1)) <= 1e-12,
                             f"{name}: passes ({m.group(0) if m else r.errors()[:1]})")
checks.done()
