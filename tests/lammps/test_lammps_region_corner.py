"""A grain in the corner of a `fix wall/gran/region` block: LAMMPS 20210929's
FixWallGranRegion keeps one history slot per face it touches, and for three
faces at once its update_contacts and post_force disagree on which slot is
whose (c2r is filled by slot and read by contact: a 3-cycle gives each face
another face's history). The compute reads the slot LAMMPS reads. The grain
slides along the (ylo, zlo) edge into the xlo face (contacts made in the order
ylo, zlo, xlo: the 3-cycle), then rests in the corner; check_forces compares
the re-evaluated forces and torques with LAMMPS' at every step of the
three-contact phase (`run 1` each) and at rest (where the grain's net force is
near 0: the tolerance's scale is the largest contact force), for a classic and
a granular law. Found by a review: before, the compute matched slots by face
and was off by 15-48 % of the force; at rest the check stopped on round-off.
"""
import re

import lmp_harness as h

SCRIPT = """
units lj
atom_style sphere
atom_modify map array
boundary f f f
newton off
comm_modify vel yes
region box block -1 11 -1 11 -1 11 units box
create_box 1 box
create_atoms 1 single 0.9 0.499815 0.499815 units box
set group all diameter 1.0
set group all density 1.0
{pair}
region corner block 0 10 0 10 0 10 side in units box
neighbor 0.2 bin
timestep 0.001
velocity all set -1.0 0 0
fix 1 all nve/sphere
fix 2 all gravity 1.0 vector 0 -1 -1
fix w all wall/gran/region {law} region corner
compute diss all dissipation every 1 start 1 check_forces yes
variable px equal x[1]
variable py equal y[1]
variable pz equal z[1]
thermo_style custom step v_px v_py v_pz
thermo_modify format float %.12g
thermo 1
run 440
variable i loop 120
label loop
run 1 post no
next i
jump SELF loop
run 20000
"""
LAWS = {
    "hooke/history": ("pair_style gran/hooke/history 2000 NULL 50 NULL 0.5 1\npair_coeff * *",
                      "hooke/history 2000 NULL 50 NULL 0.5 1"),
    "granular hertz/material mindlin": (
        "pair_style granular\npair_coeff * * hertz/material 1e5 0.2 0.3 tangential mindlin NULL 1.0 0.5 damping tsuji",
        "granular hertz/material 1e5 0.2 0.3 tangential mindlin NULL 1.0 0.5 damping tsuji"),
}
LINE = re.compile(r"check_forces at step (\d+): \d+ grains, the largest difference from LAMMPS's force (\S+) .*?"
                  r"from its torque (\S+) of")
checks = h.Checks("test_lammps_region_corner")
for name, (pair, law) in LAWS.items():
    r = h.run(SCRIPT.format(pair=pair, law=law), timeout=300)
    found = [(int(s), float(f), float(t)) for s, f, t in LINE.findall(r.output)]
    if not checks.check(r.returncode == 0, f"{name}: runs, every check passing ({r.errors()[:1]})"):
        continue
    worst_f = max(f for _, f, _ in found)
    worst_t = max(t for _, _, t in found)
    # three faces at once: the centre within a radius (0.5) of xlo, ylo and zlo
    three = {int(s) for t in r.runs(["step", "x", "y", "z"]) for s, x, y, z in zip(t["step"], t["x"], t["y"], t["z"])
             if max(x, y, z) < 0.5}
    checked_three = sum(1 for s, _, _ in found if s in three)
    checks.check(len(found) >= 120 and checked_three >= 5,
                 f"{name}: {len(found)} checks, {checked_three} of them with three wall contacts")
    checks.check(worst_f <= 1e-12 and worst_t <= 1e-12,
                 f"{name}: the largest differences from LAMMPS' force {worst_f:.2g} and torque {worst_t:.2g} "
                 f"(<= 1e-12), through the three-contact phase and at rest")
checks.done()
