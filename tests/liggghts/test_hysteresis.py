"""Head-on collisions under `model hooke/hysteresis` (the Walton-Braun
loading/unloading law with Luding's adhesion), with compute dissipation
counting the contact: the restitution against the closed form, the loss in
the plastic channel Gamma_p.

    test_hysteresis.py TARGET

TARGET: pair (two grains approaching each other) or primitive (a grain
hitting a zplane `fix wall/gran model hooke/hysteresis ...`) or mesh (the same
on a plate of two triangles).

No damping (coefficientRestitution 1: LIGGGHTS' gamman is 0), no gravity,
coefficientMaxElasticStiffness K2 (k2Max = K2 kn), coefficientPlasticityDepth
PHI (deltaMaxLim = k2Max / (k2Max - kn) PHI 2 R*), the hooke stiffness kn of
characteristicVelocity VC. The grains load along kn and unload along
k2 = kn + (k2Max - kn) deltaMax / deltaMaxLim, so (Walton & Braun 1986)

    below deltaMaxLim:  deltaMax = v sqrt(m*/kn),  e^2 = kn / k2
    beyond it: loading kn to deltaMaxLim, then k2Max; the energy given back
               is k2Max (deltaMax - delta0)^2 / 2, delta0 = deltaMaxLim (1 - kn/k2Max)

Cases: slow (deltaMax 0.3 of deltaMaxLim), fast (1.6 of it: beyond), and
adhesive (coefficientAdhesionStiffness 0.5, slow: the contact pulls on the way
out and the adhesive branch dissipates too). Checks, on 1 and 2 MPI ranks:
- slow and fast: e (the relative speed after over before, LIGGGHTS'
  velocities) equals the closed form within 2e-3 (measured: 2e-7);
- the kinetic energy lost equals the dissipation integrated (diss + wg_diss
  + the sticking springs' work over the samples) within 2e-3 (measured at
  this dt, t_c/2600: 6e-7 slow, 1.5e-4 .. 1.15e-3 fast, 1.2e-4 .. 3.5e-4
  adhesive; the rectangle rule's first-order error where the plastic power
  jumps, at the turn and at deltaMaxLim: 6e-4, 2.9e-3, 1.15e-3, 2.8e-4 for
  the fast pair at dt = 1e-7, 5e-8, 2.5e-8, 1.25e-8), and the plastic channel
  (gp_sum, wg_gp_sum) holds all of it (no damping, head-on);
- at every step KE + U_hys (last_elastic, last_wg_elastic) + the loss so far
  stays at KE_0 within 2e-3 of KE_0 (measured 1.4e-4 .. 4.5e-4, halving with
  dt): the stored energy is the unloading line's, f^2 / 2 k2;
- adhesive: e below the non-adhesive slow case's;
- check_forces: the re-evaluated forces equal LIGGGHTS' (the compute stops
  with an ERROR otherwise).
"""
import math
import os
import sys

import harness

TARGET = sys.argv[1]
R, RHO, Y, NU, VC = 0.0005, 2500.0, 5e7, 0.3, 0.5
K2, PHI, DT = 3.0, 0.01, 2.5e-8
checks = harness.Checks(f"test_hysteresis {TARGET}")
D = harness.diss
COLS = ["step", "ke", "vz1", "vz2", "el", "wg_el", "diss", "wg_diss", "gp", "wg_gp", "stick", "wg_stick", "samples"]
MASS = RHO * 4.0 / 3.0 * math.pi * R ** 3
MEFF, REFF = (MASS / 2, R / 2) if TARGET == "pair" else (MASS, R)
Y_WALL = Y  # the wall type's (LIGGGHTS takes Y* of the grain and the wall type)
YEFF = 1 / ((1 - NU * NU) / Y + (1 - NU * NU) / (Y if TARGET == "pair" else Y_WALL))
KN = 16. / 15. * math.sqrt(REFF) * YEFF * (15. * MEFF * VC * VC / (16. * math.sqrt(REFF) * YEFF)) ** 0.2
K2MAX = K2 * KN
DMAX_LIM = K2MAX / (K2MAX - KN) * PHI * 2 * REFF
V_LIM = DMAX_LIM * math.sqrt(KN / MEFF)  # the speed that loads to deltaMaxLim


def restitution(v):
    """The closed form's e of a collision at relative speed v (no adhesion)."""
    e_in = 0.5 * MEFF * v * v
    d_max = v * math.sqrt(MEFF / KN)
    if d_max < DMAX_LIM:
        k2 = KN + (K2MAX - KN) * d_max / DMAX_LIM
        return math.sqrt(KN / k2), d_max
    # kn to deltaMaxLim, then the k2Max line f = k2Max (d - lim) + kn lim up to deltaMax
    e_lim = 0.5 * KN * DMAX_LIM ** 2
    f_lim = KN * DMAX_LIM
    # e_in - e_lim = f_lim x + k2Max x^2 / 2, x = deltaMax - lim
    x = (-f_lim + math.sqrt(f_lim * f_lim + 2 * K2MAX * (e_in - e_lim))) / K2MAX
    d_max = DMAX_LIM + x
    delta0 = DMAX_LIM * (1 - KN / K2MAX)
    back = 0.5 * K2MAX * (d_max - delta0) ** 2
    return math.sqrt(back / e_in), d_max


LAW = "model hooke/hysteresis tangential history"
GAP = 1e-6


def script(v, kc):
    if TARGET == "pair":
        atoms = (f"create_atoms 1 single 0 0 {-(R + GAP / 2)!r} units box\n"
                 f"create_atoms 1 single 0 0 {R + GAP / 2!r} units box\n"
                 f"set atom 1 vz {v / 2!r}\nset atom 2 vz {-v / 2!r}\n")
        wall = ""
    else:
        atoms = f"create_atoms 1 single 0 0 {R + GAP!r} units box\nset atom 1 vz {-v!r}\n"
        wall = (f"fix floor all wall/gran {LAW} primitive type 2 zplane 0.0\n" if TARGET == "primitive" else
                f"fix plate all mesh/surface file plate.stl type 2\nfix floor all wall/gran {LAW} mesh n_meshes 1 "
                "meshes plate\n")
    steps = int(round((GAP / v + 6 * math.pi * math.sqrt(MEFF / KN)) / DT))
    two = "v_vz2" if TARGET == "pair" else "v_vz1"
    pp = lambda x: " ".join([repr(x)] * 4)  # noqa: E731
    return f"""
units si
atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single vel yes
region box block -0.002 0.002 -0.002 0.002 -0.003 0.003 units box
create_box 2 box
{atoms}set group all diameter {2 * R!r} density {RHO!r}
fix m1 all property/global youngsModulus peratomtype {Y!r} {Y_WALL!r}
fix m2 all property/global poissonsRatio peratomtype {NU!r} {NU!r}
fix m3 all property/global coefficientRestitution peratomtypepair 2 1.0 1.0 1.0 1.0
fix m4 all property/global coefficientFriction peratomtypepair 2 0.5 0.5 0.5 0.5
fix m5 all property/global characteristicVelocity scalar {VC!r}
fix m6 all property/global coefficientMaxElasticStiffness peratomtypepair 2 {pp(K2)}
fix m7 all property/global coefficientAdhesionStiffness peratomtypepair 2 {pp(kc)}
fix m8 all property/global coefficientPlasticityDepth peratomtypepair 2 {pp(PHI)}
pair_style gran {LAW}
pair_coeff * *
timestep {DT!r}
neighbor 0.0002 bin
neigh_modify delay 0
{wall}fix integ all nve/sphere
compute d all dissipation every 1 check_forces yes
compute ke all ke
variable vz1 equal vz[1]
variable vz2 equal {"vz[2]" if TARGET == "pair" else "0.0"}
thermo_style custom step c_ke v_vz1 {"v_vz2" if TARGET == "pair" else "v_vz2"} c_d[{D('last_elastic')}] &
  c_d[{D('last_wg_elastic')}] c_d[{D('diss')}] c_d[{D('wg_diss')}] c_d[{D('gp_sum')}] c_d[{D('wg_gp_sum')}] &
  c_d[{D('stick_power')}] c_d[{D('wg_stick_power')}] c_d[{D('samples')}]
thermo_modify format float %.17g
thermo 1
run {steps}
""".replace("{two}", two)


results = {}
for np in (1, 2):
    for case, v, kc in (("slow", 0.3 * V_LIM, 0.0), ("fast", 1.6 * V_LIM, 0.0), ("adhesive", 0.3 * V_LIM, 0.5)):
        workdir = harness.tmpdir()
        harness.plate_stl(os.path.join(workdir, "plate.stl"), 0.004)  # the mesh floor
        res = harness.run(script(v, kc), np=np, workdir=workdir, timeout=600)
        name = f"{TARGET}, {case} (v {v:.3g}), {np} rank(s)"
        if not checks.check(res.returncode == 0, f"{name}: runs ({res.errors()[:2] or res.output[-400:]})"):
            continue
        checks.check("check_forces at step" in res.output and "are not counted" not in res.output,
                     f"{name}: the contact is counted, its forces checked")
        t = res.runs(COLS)[-1]
        t = {k: [x for x, m in zip(col, t["samples"]) if m > 0] for k, col in t.items()}
        n = len(t["step"])
        vrel = [a - b for a, b in zip(t["vz1"], t["vz2"])]
        ke0 = t["ke"][0]
        loss = [(t["diss"][k] + t["wg_diss"][k] + t["stick"][k] + t["wg_stick"][k]) * t["samples"][k] * DT
                for k in range(n)]
        plastic = [(t["gp"][k] + t["wg_gp"][k]) * t["samples"][k] * DT for k in range(n)]
        stored = [t["el"][k] + t["wg_el"][k] for k in range(n)]
        drift = max(abs(t["ke"][k] + stored[k] + loss[k] - ke0) for k in range(n)) / ke0
        e = abs(vrel[-1] / vrel[0])
        lost = ke0 - t["ke"][-1] - stored[-1]
        bal = loss[-1] / lost - 1
        e_form, d_max = restitution(v)
        results[(np, case)] = e
        print(f"{name}: kn {KN:.6g}, deltaMax {d_max:.4e} (deltaMaxLim {DMAX_LIM:.4e}); e {e:.6f}, closed form "
              f"{e_form:.6f} ({e / e_form - 1:+.2e}); KE lost {lost:.6e} J, dissipation {loss[-1]:.6e} J (plastic "
              f"{plastic[-1]:.6e}), balance {bal:+.2e}; largest drift of KE + U + loss {drift:.2e} KE_0; "
              f"stored at the end {stored[-1]:.2e} J")
        checks.check(stored[-1] == 0.0 and abs(vrel[-1]) > 0, f"{name}: the grains separate")
        checks.check(abs(bal) < 2e-3, f"{name}: KE lost = the dissipation integrated within 2e-3 ({bal:+.2e})")
        checks.check(abs(plastic[-1] - loss[-1]) <= 1e-12 * loss[-1] and plastic[-1] > 0.2 * ke0,
                     f"{name}: the plastic channel holds the loss ({plastic[-1]:.4e} of {loss[-1]:.4e} J, "
                     f"{plastic[-1] / ke0:.0%} of KE_0)")
        checks.check(drift < 2e-3, f"{name}: KE + U_hys + the loss so far = KE_0 within 2e-3 at every step ({drift:.2e})")
        if case != "adhesive":
            checks.check(abs(e / e_form - 1) < 2e-3, f"{name}: e = the Walton-Braun closed form within 2e-3 "
                                                    f"({e:.6f} vs {e_form:.6f})")
            checks.check((d_max < DMAX_LIM) == (case == "slow"), f"{name}: deltaMax {'below' if case == 'slow' else 'beyond'} deltaMaxLim")
    if (np, "adhesive") in results and (np, "slow") in results:
        checks.check(results[(np, "adhesive")] < results[(np, "slow")],
                     f"{TARGET}, {np} rank(s): adhesion lowers e ({results[(np, 'adhesive')]:.4f} < "
                     f"{results[(np, 'slow')]:.4f})")
checks.done()
