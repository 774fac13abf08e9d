"""compute dissipation's opt-in force check (keyword check_forces; labels
dissipation, walls, mpi): at the first sample of a run, the re-evaluated
contact forces summed per grain (pair contacts, fix wall/gran walls, gravity)
against LIGGGHTS' own force on each grain (issue 23).

- A pour of 275 grains into a box of five primitive fix wall/gran walls under
  fix gravity, settling (pair and wall contacts): the check passes on 1 and 2
  ranks, to round-off (<= 1e-12 of the largest force, tolerance 1e-9).
- A fix that adds forces the compute does not re-evaluate (fix viscous),
  defined before it: a WARNING naming that fix, and no check.
- Without the keyword: no check line.
The check's failing side (a setting declared otherwise than the pair style's)
is test_lammps_force_check (LAMMPS' limit_damping cannot be read from the pair).
"""
import re

import harness

checks = harness.Checks("test_force_check")
POUR = """units si
atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single vel yes
region box block 0 0.006 0 0.006 0 0.02 units box
create_box 1 box
lattice sc 0.00105
region fill block 0.0005 0.0055 0.0005 0.0055 0.001 0.012 units box
create_atoms 1 region fill
set group all diameter 0.001
set group all density 2500
fix m1 all property/global youngsModulus peratomtype 5e7
fix m2 all property/global poissonsRatio peratomtype 0.3
fix m3 all property/global coefficientRestitution peratomtypepair 1 0.5
fix m4 all property/global coefficientFriction peratomtypepair 1 0.5
pair_style gran model hertz tangential history
pair_coeff * *
timestep 4e-7
neighbor 0.0002 bin
neigh_modify delay 0
fix grav all gravity 9.81 vector 0 0 -1
fix zw all wall/gran model hertz tangential history primitive type 1 zplane 0.0
fix xw1 all wall/gran model hertz tangential history primitive type 1 xplane 0.0
fix xw2 all wall/gran model hertz tangential history primitive type 1 xplane 0.006
fix yw1 all wall/gran model hertz tangential history primitive type 1 yplane 0.0
fix yw2 all wall/gran model hertz tangential history primitive type 1 yplane 0.006
fix integ all nve/sphere
variable wx atom random(-0.05,0.05,15485863)
variable wy atom random(-0.05,0.05,15485867)
velocity all set v_wx v_wy 0 units box
{before}
run 150000
compute d all dissipation every 100 {opts}
variable nc equal c_d[{nc}]
variable wg_nc equal c_d[{wg_nc}]
run 200
print "pour nc $(v_nc) wg_nc $(v_wg_nc)"
"""
LINE = re.compile(r"check_forces at step \d+: (\d+) grains, the largest difference from LIGGGHTS's force (\S+) of the "
                  r"largest force")


def run(np, opts="check_forces yes", before=""):
    return harness.run(POUR.format(before=before, opts=opts, nc=harness.diss("nc"), wg_nc=harness.diss("wg_nc")),
                       np=np, timeout=600)


for np in (1, 2):
    r = run(np)
    m = LINE.search(r.output)
    p = r.printed("pour")
    contacts = [p.get("nc", 0.0), p.get("wg_nc", 0.0)]
    ok = r.returncode == 0 and m is not None and int(m.group(1)) == 275 and float(m.group(2)) <= 1e-12
    checks.check(ok and contacts[0] > 100 and contacts[1] > 10,
                 f"{np} rank(s): the check passes on the settling pour: {m.group(0) if m else r.errors()[:1]}; "
                 f"pair and wall contacts {contacts}")
r = run(1, before="fix drag all viscous 1e-6")
warned = [l for l in r.output.splitlines() if l.startswith("WARNING") and "check_forces: not checked" in l]
checks.check(r.returncode == 0 and warned and "fix drag (viscous)" in warned[0] and not LINE.search(r.output),
             f"a fix viscous before the compute: a WARNING naming it, no check ({warned[:1]})")
r = run(1, opts="")
checks.check(r.returncode == 0 and "check_forces" not in r.output, "without the keyword: no check")
checks.done()
