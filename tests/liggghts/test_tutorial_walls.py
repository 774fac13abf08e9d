"""Scenes in the style of LIGGGHTS' tutorials whose grains touch `fix wall/gran`
walls, with compute dissipation added; the energy balance of the grains over a
window closes within 1 % on 1 and 2 MPI ranks.

    test_tutorial_walls.py SCENE [OPTIONS]

OPTIONS: +-separated, for the pair style and every wall: hysteresis (model
hooke/hysteresis instead of hertz, k2Max = 5 kn, kc = 0.2 kn, phi_f 0.05: the
plastic loss gp_sum + wg_gp_sum, in diss, must be > 5 % of the energy
supplied), a cohesion model (sjkr, sjkr2), a rolling-resistance model (cdt,
epsd, epsd2, epsd3; epsd and epsd3 with coefficientRollingViscousDamping 0.5,
epsd3 with rollingStiffness 2: their dashpot, gr_visc_sum + wg_gr_visc_sum,
must take > 0.2 % of the energy), e.g. sjkr+cdt or hysteresis+sjkr+epsd2:
`rolling_friction ROLLING` with coefficientRollingFriction 0.1 (the mix of
LIGGGHTS-style scripts: hertz, history, epsd2, wall/gran walls; or sjkr +
cdt); then the rolling torques' work (gr_sum in diss, roll_spring_power,
wg_roll_spring_power) is a large share of the balance (checked). `cohesion
COHESION` with cohesionEnergyDensity 1e5 (and tangential_reduce on): its
potential (last_cohesive_energy + last_wg_cohesive_energy, in last_elastic and
last_wg_elastic) changes over the window by more than 10 times the balance's
residual (checked: the balance resolves it). (At 3e5 the grains sink into
the walls by up to a fifth of their radius, and in the drum LIGGGHTS' mesh
contacts then appear at such overlaps at once: the stored energy jumps with
no work done, check_forces agreeing on both sides, and the balance misses by
2-10 %; that is the scene's dynamics, not its measurement. The drum with
hysteresis+sjkr+epsd2 on 1 rank shows one such step too: +1.7e-5 J at once,
4e-3 of the energy supplied, the residual flat within 1e-6 J before and
after it.)

SCENE:
- packing (after examples/LIGGGHTS/Tutorials_public/packing): `model hertz`
  grains (youngsModulus, poissonsRatio, coefficientRestitution,
  coefficientFriction) of two sizes inserted by fix insert/pack and poured
  under gravity into a container of primitive walls, a zplane floor and a
  zcylinder, where they land and pile up.
- drum (after the rotating-drum examples): the grains in a drum of 24 x 2
  triangles (an STL written here) turned by fix move/mesh rotate, closed by
  two primitive yplane walls at rest; the drum lifts the grains (its power
  input) and they avalanche.

Over the window the work of gravity on the grains, sum over steps of sum m
g.v(t+dt) dt (an atom-style variable reduced and averaged every step), plus
the power the walls put in (wg_power_in, the moving drum) must equal the
integral of the contact work, grain-grain (diss + stick_power + roll_spring_power) and
grain-wall (wg_diss + wg_stick_power + wg_roll_spring_power), plus the change of the grains' kinetic
energy (LIGGGHTS' compute ke and erotate/sphere) and of the elastic energies
(last_elastic + last_wg_elastic). The walls' share is large (checked), so the
balance does not close without them.
"""
import math
import os
import sys

import harness

SCENE = sys.argv[1]
OPTIONS = sys.argv[2] if len(sys.argv) > 2 else ""
PARTS = OPTIONS.split("+") if OPTIONS else []
HYSTERESIS = "hysteresis" in PARTS  # model hooke/hysteresis instead of hertz
COHESION = next((p for p in PARTS if p in ("sjkr", "sjkr2")), "")
ROLLING = next((p for p in PARTS if p in ("cdt", "epsd", "epsd2", "epsd3")), "")
if set(PARTS) - {"hysteresis", "sjkr", "sjkr2", "cdt", "epsd", "epsd2", "epsd3"}:
    sys.exit(f"test_tutorial_walls: unknown option in {OPTIONS}")
MODEL = "hooke/hysteresis" if HYSTERESIS else "hertz"
# hooke/hysteresis's coefficients: k2Max = 5 kn, kc = 0.2 kn, phi_f 0.05 (and hooke's characteristic velocity)
HYSTERESIS_MATERIAL = """fix		h1 all property/global characteristicVelocity scalar 0.5
fix		h2 all property/global coefficientMaxElasticStiffness peratomtypepair 2 5. 5. 5. 5.
fix		h3 all property/global coefficientAdhesionStiffness peratomtypepair 2 0.2 0.2 0.2 0.2
fix		h4 all property/global coefficientPlasticityDepth peratomtypepair 2 0.05 0.05 0.05 0.05
"""
ROLL = (f" cohesion {COHESION}" if COHESION else "") + (f" rolling_friction {ROLLING}" if ROLLING else "")
REDUCE = " tangential_reduce on" if COHESION else ""  # a model setting: after the pair's models, a wall's geometry
COHESION_K = 1e5

MATERIAL = """fix		m1 all property/global youngsModulus peratomtype 5.e6 5.e6
fix		m2 all property/global poissonsRatio peratomtype 0.45 0.45
fix		m3 all property/global coefficientRestitution peratomtypepair 2 0.3 0.3 0.3 0.3
fix		m4 all property/global coefficientFriction peratomtypepair 2 0.5 0.5 0.5 0.5
{option_material}pair_style	gran model {model} tangential history{roll}{reduce}
pair_coeff	* *
timestep	0.00001
fix		gravi all gravity 9.81 vector 0.0 0.0 -1.0
fix		pts1 all particletemplate/sphere 15485863 atom_type 1 density constant 2500 radius constant 0.002
fix		pts2 all particletemplate/sphere 15485867 atom_type 1 density constant 2500 radius constant 0.0025
fix		pdd1 all particledistribution/discrete 32452843 2 pts1 0.3 pts2 0.7
"""

PACKING = """
#Particles poured into a container of primitive walls (after LIGGGHTS' packing tutorial)
atom_style	granular
atom_modify	map array
boundary	m m m
newton		off
communicate	single vel yes
units		si
region		reg block -0.03 0.03 -0.03 0.03 0. 0.09 units box
create_box	2 reg
neighbor	0.002 bin
neigh_modify	delay 0
{material}
fix		zwalls all wall/gran model {model} tangential history{roll} primitive type 2 zplane 0.0{reduce}
fix		cylwalls all wall/gran model {model} tangential history{roll} primitive type 2 zcylinder 0.025 0. 0.{reduce}
region		ins cylinder z 0. 0. 0.022 0.005 0.08 units box
group		nve_group region ins
fix		ins nve_group insert/pack seed 32452867 distributiontemplate pdd1 maxattempt 200 insert_every once &
		overlapcheck yes all_in yes vel constant 0. 0. -0.5 region ins volumefraction_region 0.25
fix		integr nve_group nve/sphere
compute		1 all erotate/sphere
thermo_style	custom step atoms ke c_1 vol
thermo		1000
thermo_modify	lost ignore norm no
run		1
unfix		ins
run		1500
"""

DRUM = """
#Grains in a drum turned by fix move/mesh (after the rotating-drum examples)
atom_style	granular
atom_modify	map array
boundary	f f f
newton		off
communicate	single vel yes
units		si
region		reg block -0.045 0.045 -0.021 0.021 -0.045 0.045 units box
create_box	2 reg
neighbor	0.002 bin
neigh_modify	delay 0
{material}
fix		drum all mesh/surface file {stl} type 2
fix		walls all wall/gran model {model} tangential history{roll} mesh n_meshes 1 meshes drum{reduce}
fix		ends1 all wall/gran model {model} tangential history{roll} primitive type 2 yplane -0.02{reduce}
fix		ends2 all wall/gran model {model} tangential history{roll} primitive type 2 yplane 0.02{reduce}
region		incyl cylinder y 0. 0. 0.036 -0.017 0.017 units box
region		inlow block INF INF INF INF INF 0.005 units box
region		ins intersect 2 incyl inlow
group		nve_group region ins
fix		ins nve_group insert/pack seed 32452867 distributiontemplate pdd1 maxattempt 200 insert_every once &
		overlapcheck yes all_in yes vel constant 0. 0. 0. region ins volumefraction_region 0.35
fix		integr nve_group nve/sphere
compute		1 all erotate/sphere
thermo_style	custom step atoms ke c_1 vol
thermo		1000
thermo_modify	lost ignore norm no
run		1
unfix		ins
run		3000
fix		turn all move/mesh mesh drum rotate origin 0. 0. 0. axis 0. 1. 0. period 0.5
run		3000
"""

WINDOW = """
#---- added: compute dissipation and the energy balance over a window
compute		diss nve_group dissipation every 1 start $(step+1) check_forces yes
compute		ke nve_group ke
compute		rke nve_group erotate/sphere
variable	ekin equal c_ke+c_rke
variable	pg atom -mass*9.81*vz
compute		pg nve_group reduce sum v_pg
fix		pgavg all ave/time 1 1 1 c_pg ave running
thermo_style	custom step atoms v_ekin c_diss[{last_elastic}] c_diss[{last_wg_elastic}] &
		c_diss[{last_cohesive_energy}] c_diss[{last_wg_cohesive_energy}]
thermo_modify	format float %.17g
thermo		1
run		1
thermo		${nwin}
run		$(v_nwin-1)
thermo_style	custom step v_ekin c_diss[{last_elastic}] c_diss[{last_wg_elastic}] c_diss[{diss}] &
		c_diss[{stick_power}] c_diss[{wg_diss}] c_diss[{wg_stick_power}] c_diss[{wg_power_in}] &
		c_diss[{samples}] f_pgavg c_diss[{nc}] c_diss[{wg_nc}] c_diss[{wg_gs_act_sum}] c_diss[{wg_sliding_fraction}] &
		c_diss[{roll_spring_power}] c_diss[{wg_roll_spring_power}] c_diss[{gr_sum}] c_diss[{wg_gr_sum}] &
		c_diss[{last_cohesive_energy}] c_diss[{last_wg_cohesive_energy}] c_diss[{gp_sum}] c_diss[{wg_gp_sum}] &
		c_diss[{gr_visc_sum}] c_diss[{wg_gr_visc_sum}]
thermo_modify	format float %.17g
run		0
"""
LAST = ["step", "ekin", "last_elastic", "last_wg_elastic", "diss", "stick_power", "wg_diss", "wg_stick_power",
        "wg_power_in", "samples", "pgavg", "nc", "wg_nc", "wg_gs_act_sum", "wg_sliding_fraction", "roll_spring_power",
        "wg_roll_spring_power", "gr_sum", "wg_gr_sum", "last_cohesive_energy", "last_wg_cohesive_energy", "gp_sum", "wg_gp_sum",
        "gr_visc_sum", "wg_gr_visc_sum"]
for key in set(LAST) - {"step", "ekin", "pgavg"}:
    WINDOW = WINDOW.replace("{" + key + "}", str(harness.diss(key)))
NWIN = 3000
DT = 1e-5


def drum_stl(path, radius=0.04, half_length=0.021, facets=24):
    """The drum's lateral surface: `facets` quads of two triangles each, normals inwards."""
    tris = []
    for k in range(facets):
        a, b = 2 * math.pi * k / facets, 2 * math.pi * (k + 1) / facets
        p = [(radius * math.cos(a), -half_length, radius * math.sin(a)),
             (radius * math.cos(b), -half_length, radius * math.sin(b)),
             (radius * math.cos(b), half_length, radius * math.sin(b)),
             (radius * math.cos(a), half_length, radius * math.sin(a))]
        mid = (a + b) / 2
        n = (-math.cos(mid), 0.0, -math.sin(mid))
        tris += [(n, (p[0], p[1], p[2])), (n, (p[0], p[2], p[3]))]
    harness.write_stl(path, "drum", tris)


checks = harness.Checks(f"test_tutorial_walls {SCENE} {OPTIONS}".strip())
NAME = SCENE + (", model hooke/hysteresis" if HYSTERESIS else "") + \
    ROLL.replace(" cohesion", ", cohesion").replace(" rolling_friction", ", rolling_friction")
for np in (1, 2):
    workdir = None
    if SCENE == "drum":
        workdir = harness.tmpdir()
        drum_stl(os.path.join(workdir, "drum.stl"))
        script = DRUM.replace("{stl}", "drum.stl")
    else:
        script = PACKING
    option_material = ("fix\t\tm5 all property/global coefficientRollingFriction peratomtypepair 2 0.1 0.1 0.1 0.1\n"
                        if ROLLING else "")
    if COHESION:
        option_material += f"fix\t\tm6 all property/global cohesionEnergyDensity peratomtypepair 2 {' '.join([repr(COHESION_K)] * 4)}\n"
    if ROLLING in ("epsd", "epsd3"):  # the rolling dashpot's coefficient; epsd3's stiffness factor
        option_material += "fix\t\tm7 all property/global coefficientRollingViscousDamping peratomtypepair 2 " \
                            "0.5 0.5 0.5 0.5\n"
    if ROLLING == "epsd3":
        option_material += "fix\t\tm8 all property/global rollingStiffness scalar 2.0\n"
    if HYSTERESIS:
        option_material += HYSTERESIS_MATERIAL
    script = script.replace("{material}", MATERIAL).replace("{option_material}", option_material)
    script = script.replace("{model}", MODEL)
    script = script.replace("{roll}", ROLL).replace("{reduce}", REDUCE) + WINDOW
    res = harness.run(script, np=np, variables=dict(nwin=NWIN), workdir=workdir, timeout=1500)
    if not checks.check(res.returncode == 0, f"{NAME}, {np} ranks: the script with the compute runs "
                                             f"({res.errors()[:2] or res.output[-500:]})"):
        continue
    checks.check("not counted" not in res.output, f"{NAME}, {np} ranks: every wall's contacts are counted")
    first = res.runs(["step", "atoms", "ekin", "last_elastic", "last_wg_elastic", "last_coh", "last_wg_coh"])[-3]  # run 1
    end = {k: v[-1] for k, v in res.runs(LAST)[-1].items()}
    samples = end["samples"]
    gravity = end["pgavg"] * samples * DT
    walls_in = end["wg_power_in"] * samples * DT
    pair_work = (end["diss"] + end["stick_power"] + end["roll_spring_power"]) * samples * DT
    wall_work = (end["wg_diss"] + end["wg_stick_power"] + end["wg_roll_spring_power"]) * samples * DT
    dashpot = (end["gr_visc_sum"] + end["wg_gr_visc_sum"]) * samples * DT
    rolling = (end["gr_sum"] + end["roll_spring_power"] + end["wg_gr_sum"] + end["wg_roll_spring_power"] +
               end["gr_visc_sum"] + end["wg_gr_visc_sum"]) * samples * DT
    d_kin = end["ekin"] - first["ekin"][0]
    d_el = (end["last_elastic"] - first["last_elastic"][1]) + (end["last_wg_elastic"] - first["last_wg_elastic"][1])
    supplied = gravity + walls_in
    plastic = (end["gp_sum"] + end["wg_gp_sum"]) * samples * DT
    d_coh = (end["last_cohesive_energy"] - first["last_coh"][1]) + (end["last_wg_cohesive_energy"] - first["last_wg_coh"][1])
    bal = (pair_work + wall_work + d_kin + d_el) / supplied - 1
    print(f"{NAME}, {np} ranks: {first['atoms'][0]:.0f} atoms, window {samples:.0f} steps; gravity work "
          f"{gravity:.6e} J + walls' power input {walls_in:.6e} J = contact work grain-grain {pair_work:.6e} J + "
          f"grain-wall {wall_work:.6e} J (sliding {end['wg_gs_act_sum'] * samples * DT:.3e}) + dKE {d_kin:+.6e} J + "
          f"dU {d_el:+.3e} J; balance {bal:+.3e}; contacts at the end: {end['nc']:.0f} grain-grain, "
          f"{end['wg_nc']:.0f} grain-wall (sliding fraction, mean {end['wg_sliding_fraction']:.3f}); rolling "
          f"resistance's work {rolling:.6e} J; the cohesion's potential changed by {d_coh:+.3e} J")
    checks.check(samples == NWIN, f"{NAME}, {np} ranks: {samples:.0f} samples in the window")
    checks.check(wall_work > 0.05 * supplied and end["wg_nc"] > 20,
                 f"{NAME}, {np} ranks: the walls carry a large share (grain-wall work {wall_work / supplied:.0%} of "
                 f"the energy supplied, {end['wg_nc']:.0f} contacts)")
    if SCENE == "drum":
        checks.check(walls_in > 0.3 * supplied, f"{NAME}, {np} ranks: the turning drum puts in "
                                                f"{walls_in / supplied:.0%} of the energy")
    if ROLLING:
        checks.check(rolling > 0.05 * supplied, f"{NAME}, {np} ranks: the rolling resistance does "
                                                f"{rolling / supplied:.0%} of the work (> 5 %)")
    else:
        checks.check(rolling == 0.0, f"{NAME}, {np} ranks: no rolling work without a rolling model")
    if ROLLING in ("epsd", "epsd3"):
        checks.check(dashpot > 0.002 * supplied, f"{NAME}, {np} ranks: the rolling dashpot (gr_visc_sum, "
                                                 f"wg_gr_visc_sum) takes {dashpot / supplied:.2%} of the energy")
    else:
        checks.check(dashpot == 0.0, f"{NAME}, {np} ranks: no rolling dashpot without epsd or epsd3")
    if HYSTERESIS:
        checks.check(plastic > 0.05 * supplied, f"{NAME}, {np} ranks: the plastic loss (gp_sum, wg_gp_sum) is "
                                                f"{plastic / supplied:.0%} of the energy supplied (> 5 %)")
    else:
        checks.check(plastic == 0.0, f"{NAME}, {np} ranks: no plastic loss without hooke/hysteresis")
    if COHESION:
        checks.check(abs(d_coh) > 10 * abs(bal) * supplied,
                     f"{NAME}, {np} ranks: the cohesion's potential changes by {abs(d_coh) / supplied:.2%} of the "
                     f"energy supplied, > 10 times the residual ({abs(bal):.1e})")
    else:
        checks.check(d_coh == 0.0, f"{NAME}, {np} ranks: no cohesive energy without a cohesion model")
    checks.check("check_forces at step" in res.output, f"{NAME}, {np} ranks: forces and torques checked")
    checks.check(abs(bal) < 0.01, f"{NAME}, {np} ranks: energy balance closes within 1 % ({bal:+.2e})")
checks.done()
