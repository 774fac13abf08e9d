"""friction-restitution against LIGGGHTS itself: the same head-on collision of
two grains (same kn, gamma_n, dt, initial gap) run in LIGGGHTS at three impact
speeds; the restitution coefficients must agree within 0.2 % (the issue's
bound; both integrate the same law with the same scheme, so the expected
difference is round-off, and a mismatch of the law or the Verlet order shows
up at O(dt/t_c) ~ 1e-2)."""
import os
import subprocess

import harness

TOOL = os.environ.get("FRICTION_RESTITUTION", "build/friction-restitution")
KN, RHO, D, GAP = 3.16e7, 2500.0, 1e-3, 2e-6

SCRIPT = """
units si
atom_style sphere
atom_modify map array
boundary f p p
newton off
communicate single vel yes
region box block -0.003 0.003 -0.002 0.002 -0.002 0.002 units box
create_box 1 box
create_atoms 1 single $(-0.5*v_D-0.5*v_GAP) 0 0 units box
create_atoms 1 single $(0.5*v_D+0.5*v_GAP) 0 0 units box
set group all diameter ${D}
set group all density ${RHO}
set atom 1 vx $(0.5*v_V)
set atom 2 vx $(-0.5*v_V)
fix m1 all property/global kn peratomtypepair 1 ${KN}
fix m2 all property/global kt peratomtypepair 1 $(v_KN/2)
fix m3 all property/global gamman peratomtypepair 1 ${GN}
fix m4 all property/global gammat peratomtypepair 1 0.0
fix m5 all property/global coefficientFriction peratomtypepair 1 0.3
pair_style gran model hertz/stiffness tangential history tangential_damping off
pair_coeff * *
timestep ${DT}
neighbor $(0.2*v_D) bin
neigh_modify delay 0
fix integ all nve/sphere
variable gapnow equal x[2]-x[1]-${D}
thermo_style custom step v_gapnow
run ${NSTEPS}
print "collision e $((vx[2]-vx[1])/v_V) gap $(v_gapnow)"
"""


def tool(*args):
    out = subprocess.run([TOOL, *map(str, args)], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if out.returncode != 0:
        raise RuntimeError(out.stdout)
    return out.stdout.splitlines()


def main():
    checks = harness.Checks("test_restitution")
    dt = 3e-6  # t_c / 20 at 0.6 m/s: the scene's resolution
    gn = float(tool("--kn", KN, "--rho", RHO, "--d", D, "--dt", dt, "--e", 0.5, "--v-ref", 0.632)[0].split()[1])
    for v in (0.05, 0.632, 3.0):
        rows = tool("--kn", KN, "--rho", RHO, "--d", D, "--dt", dt, "--gamman", gn, "--v", v, "--gap", GAP)
        e_tool = float(rows[2].split(",")[2])
        tc = float(rows[2].split(",")[3])
        nsteps = int((GAP / v + 3 * tc) / dt) + 10
        res = harness.run(SCRIPT, variables=dict(KN=KN, RHO=RHO, D=D, GAP=GAP, V=v, GN=gn, DT=dt, NSTEPS=nsteps))
        got = res.printed("collision")
        ok = res.returncode == 0 and got.get("gap", -1) > 0
        e_lig = got.get("e", float("nan"))
        if v == 0.632:  # the inverse: the damping found for e = 0.5 gives 0.5 in LIGGGHTS
            checks.check(ok and abs(e_lig / 0.5 - 1) < 2e-3, f"inverse: LIGGGHTS e {e_lig:.6f} for target 0.5")
        checks.check(ok and abs(e_lig / e_tool - 1) < 2e-3,
                     f"v {v} m/s: e LIGGGHTS {e_lig:.6f} tool {e_tool:.6f} rel diff {e_lig / e_tool - 1:.2e} (< 2e-3)")
    checks.done()


if __name__ == "__main__":
    main()
