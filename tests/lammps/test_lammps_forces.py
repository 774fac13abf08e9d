"""compute dissipation on LAMMPS re-evaluates the contact forces LAMMPS
applied: at post_force of every sampled step, the per-atom sums of the
compute's contact forces and torques equal LAMMPS' atom->f and atom->torque
(fix dissipation/forcecheck of lammps-friction-check) to 1e-12 relative, with
tangential damping on and off, newton on and off, on 1 and 2 ranks, and with
limit_damping; contacts both stick and slide (the torques check the lever arm).

Two cells. A dense box of 343 grains held by fix wall/reflect (no periodic
images, no force but the contacts'): every case to 1e-12. A sheared periodic
cell (fix pressure/wall): newton on to 1e-12; with newton off LAMMPS itself
evaluates a contact across a periodic boundary twice, once from each grain,
with positions that differ by the rounding of the image shift (~ulp(L)), so
its two forces differ by ~ulp(L)/overlap relative (measured up to 8e-12 for
the weakest contacts); the compute evaluates each contact once, and the bound
there is 1e-10.
"""
import lmp_harness as h

CHECK = """
compute diss all dissipation every 5 {keywords}
fix check all dissipation/forcecheck diss
thermo_style custom step f_check[1] f_check[2] f_check[3] f_check[4] f_check[5]
thermo_modify format float %.6e
"""
# 7^3 grains on a lattice 0.1 % closer than touching, random velocities and
# spins, in a box whose reflecting walls (on the centres) keep them pressed
BOX = """
units si
atom_style sphere
atom_modify map array
boundary f f f
newton {newton}
comm_modify vel yes
region box block -1e-6 0.005995 -1e-6 0.005995 -1e-6 0.005995 units box
create_box 1 box
lattice sc 0.000999
region fill block 0 0.006 0 0.006 0 0.006 units box
create_atoms 1 region fill
set group all diameter 0.001
set group all density 2500
{law}timestep 2e-7
neighbor 0.0002 bin
neigh_modify delay 0
group flow region box
{velocities}fix integ all nve/sphere
fix box all wall/reflect xlo EDGE xhi EDGE ylo EDGE yhi EDGE zlo EDGE zhi EDGE
{check}
thermo 100
run 400
"""
VELOCITIES = h.RANDOM_VELOCITIES.replace("create 1.5e16", "create 3e15")

checks = h.Checks("test_lammps_forces")
cases = [(cell, damping, newton, np, False) for cell in ("box", "periodic") for damping in (True, False)
         for newton in ("off", "on") for np in (1, 2)]
cases += [("box", True, "off", 2, True), ("periodic", True, "on", 2, True)]
for cell, damping, newton, np, limit in cases:
    name = (f"{cell}: damping {'on' if damping else 'off'}, newton {newton}, {np} rank{'s' if np > 1 else ''}"
            f"{', limit_damping' if limit else ''}")
    law = h.contact_law(damping=damping, limit_damping=limit)
    check = CHECK.format(keywords="limit_damping on" if limit else "")
    if cell == "box":
        script = BOX.format(newton=newton, law=law, velocities=VELOCITIES, check=check)
    else:
        script = h.lattice_script(newton=newton, law=law, velocities=h.RANDOM_VELOCITIES, spacing=0.00101,
                                  walls_fix="fix walls all pressure/wall bottom bot top top pressure 20000 vx 0.2",
                                  steps=400, extra=check)
    r = h.run(script, np=np, exe=h.CHECK, timeout=120)
    if not checks.check(r.returncode == 0, f"{name}: run ({r.errors()[:1] or r.output[-500:] if r.returncode else 'ok'})"):
        continue
    t = r.runs()[-1]
    ferr, terr, nc, ns, samples = (t[f"f_check[{k}]"][-1] for k in range(1, 6))
    bound = 1e-10 if cell == "periodic" and newton == "off" else 1e-12
    print(f"{name}: {samples:.0f} samples, last {nc:.0f} contacts ({ns:.0f} sliding): max relative error "
          f"force {ferr:.2e}, torque {terr:.2e}")
    checks.check(samples >= 80 and nc > 100, f"{name}: contacts re-evaluated ({samples:.0f} samples, {nc:.0f})")
    checks.check(0 < ns < nc, f"{name}: some contacts slide, some stick ({ns:.0f} of {nc:.0f})")
    checks.check(ferr < bound and terr < bound, f"{name}: forces {ferr:.1e}, torques {terr:.1e} < {bound:g}")
checks.done()
