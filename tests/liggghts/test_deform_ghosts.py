"""compute dissipation in a box that `fix deform ... remap v` deforms: the
image of a grain across a deforming periodic boundary moves with it (velocity
+ the box's rate of change), as LIGGGHTS' own ghosts do.

1. One contact across the deforming x boundary books the same dissipation as
   the same contact (same relative position and relative velocity) inside the
   box (before the fix: 12 % off here). Not to round-off: LIGGGHTS changes the
   box at the end of a step, so in the force pass the image sits dL/dt dt
   closer than the moved partner of the inside pair; the overlap, the forces
   and so the full-step velocities differ by O(dL/dt dt / overlap) = 6e-6 at
   dt = 2e-8 s (times factors 0.5-3 of the Hertz law). Tolerance 1e-4: well
   above that, and 1000 times below the error of an unshifted image.
2. Energy balance of a pure shear at constant volume (x trate r, y trate -r,
   remap v), fully periodic, no walls: over a window, the work of the
   deformation, -int V P:D dt with P the total stress (LIGGGHTS' own contact
   virial from `compute stress/atom` plus the kinetic part of the peculiar
   velocities v' = v - D (x - x_c)) and the term -sum m v'.D D (x - x_c) of a
   mean flow that is not affine (d v'/dt = F/m - D v), equals the integral of
   the compute's contact work plus the change of the peculiar kinetic
   (translation + rotation) and elastic energy, within 1 % (an identity of
   the dynamics up to the integrator's error, like test_dissipation_shear's),
   on 1 and 2 ranks, in a grain gas where the contact work is of the order of
   the input.

    test_deform_ghosts.py
"""
import harness

D = harness.diss
checks = harness.Checks("test_deform_ghosts")
L = 0.006
HEAD = f"""
units si
atom_style sphere
atom_modify map array
boundary p p p
newton off
communicate single vel yes
region box block 0 {L} 0 {L} 0 {L} units box
create_box 1 box
{harness.LATTICE_CONTACT_LAW}neighbor 0.0002 bin
neigh_modify delay 0
"""


def pair(x1, x2, v2x):
    return HEAD + f"""
create_atoms 1 single {x1} 0.003 0.003 units box
create_atoms 1 single {x2} 0.003 0.003 units box
set group all diameter 0.001
set group all density 2500
group a id 1
group b id 2
velocity a set 0.0 0.0 0.0 units box
velocity b set {v2x} 0.0 0.0 units box
timestep 2e-8
fix integ all nve/sphere
fix def all deform 1 x erate 0.5 remap v
compute diss all dissipation every 1 start 1
thermo_style custom step c_diss[{D('gn_sum')}] c_diss[{D('nc')}]
thermo_modify format float %.17g
thermo 1
run 1
"""


# ---- 1: across the boundary (atom 2's image at x2 + L moves at v2 + dL/dt) vs inside
r = 0.495e-3  # half the centre distance: overlap 1e-5 m
ldot = 0.5 * L  # erate 0.5: dL/dt = 0.5 L0
across = harness.run(pair(L - r, r, -0.05), timeout=120)
inside = harness.run(pair(L / 2 - r, L / 2 + r, -0.05 + ldot), timeout=120)
if checks.check(across.returncode == 0 and inside.returncode == 0,
                f"two-grain runs ({across.errors()[:1]} {inside.errors()[:1]})"):
    a, b = across.runs()[-1], inside.runs()[-1]
    ga, gb = list(a.values())[1][-1], list(b.values())[1][-1]
    na, nb = list(a.values())[2][-1], list(b.values())[2][-1]
    rel = abs(ga - gb) / abs(gb)
    tol = 1e-4
    checks.check(na == 1 and nb == 1 and gb > 0 and rel < tol,
                 f"one contact across the deforming boundary: Gamma_n {ga:.12g} = {gb:.12g} inside "
                 f"(rel {rel:.1e} < {tol:.1e}, the image's one-step lag)")

# ---- 2: energy balance of a pure shear at constant volume
RATE = 100.0
shear = HEAD + f"""
lattice sc 0.001
create_atoms 1 box
set group all diameter 0.00098
set group all density 2500
variable rx atom 0.2*(random(0,1,4928461)-0.5)
variable ry atom 0.2*(random(0,1,6180341)-0.5)
variable rz atom 0.2*(random(0,1,2718281)-0.5)
set group all vx v_rx
set group all vy v_ry
set group all vz v_rz
fix integ all nve/sphere
fix def all deform 1 x trate {RATE} y trate -{RATE} remap v
run 20000
compute diss all dissipation every 1 start $(step+1) tangential_damping off
compute sa all stress/atom pair
compute st all reduce sum c_sa[1] c_sa[2]
variable xc equal (xlo+xhi)/2
variable yc equal (ylo+yhi)/2
variable vpx atom vx-{RATE}*(x-v_xc)
variable vpy atom vy+{RATE}*(y-v_yc)
variable kxx atom mass*v_vpx*v_vpx
variable kyy atom mass*v_vpy*v_vpy
variable kpe atom 0.5*mass*(v_vpx*v_vpx+v_vpy*v_vpy+vz*vz)
compute kx all reduce sum v_kxx
compute ky all reduce sum v_kyy
compute kp all reduce sum v_kpe
# m v'.D.D (x - xc): d(v')/dt = F/m - D v, and D v = D v' + D D (x - xc)
variable kdd atom mass*(v_vpx*(x-v_xc)+v_vpy*(y-v_yc))*{RATE}*{RATE}
compute kd all reduce sum v_kdd
compute rke all erotate/sphere
# P_ij V = -sum stress/atom (contact virial) + sum m v'_i v'_j; D = diag(RATE, -RATE, 0)
variable power equal -((-c_st[1]+c_kx)*{RATE}-(-c_st[2]+c_ky)*{RATE})-c_kd
fix pw all ave/time 1 1 1 v_power ave running
variable epec equal c_kp+c_rke
thermo_style custom step v_epec c_diss[{D('last_elastic')}] f_pw c_diss[{D('diss')}] c_diss[{D('stick_power')}] c_diss[{D('samples')}]
thermo_modify format float %.17g
thermo 1
run 1
thermo 10000
run 9999
"""
for np_ in (1, 2):
    res = harness.run(shear, np=np_, timeout=900)
    if not checks.check(res.returncode == 0, f"pure shear on {np_} ranks ({res.errors()[:1]})"):
        continue
    t0, t1 = res.runs(["step", "epec", "el", "pw", "diss", "stick", "n"])[-2:]
    dt = 2e-7
    n = t1["n"][-1]
    # the window: from the first sampled step (end of run 1) to the last
    work = t1["pw"][-1] * n * dt
    diss = (t1["diss"][-1] + t1["stick"][-1]) * n * dt
    d_e = (t1["epec"][-1] - t0["epec"][-1]) + (t1["el"][-1] - t0["el"][-1])
    bal = (diss + d_e) / work - 1
    print(f"{np_} ranks: deformation work {work:.6e} J, contact work {diss:.6e} J, d(E_pec + U) {d_e:+.3e} J")
    share = diss / work
    checks.check(work > 0 and abs(bal) < 0.01 and share > 0.3,
                 f"{np_} ranks: energy balance of the deforming box closes ({bal:+.2e}, < 1 %; the contact work is "
                 f"{share:.0%} of the input, so a 3 % error in it would show)")
checks.done()
