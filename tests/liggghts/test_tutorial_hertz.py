"""A user's `pair_style gran model hertz` script in the style of LIGGGHTS'
tutorials (examples/LIGGGHTS/Tutorials_public/packing: youngsModulus,
poissonsRatio, coefficientRestitution, coefficientFriction; atom_style
granular; fix insert/pack of a two-size particle distribution; gravity), left
as it is, with compute dissipation added: grains poured onto a floor of
frozen grains (not integrated, so no fix wall/gran whose contacts the compute
would not count) in a box periodic in x and y.

Over a window of the pouring (grains falling, landing and piling up) the work of
gravity on the poured grains, sum over steps of sum m g.v(t+dt) dt (an
atom-style variable reduced and averaged every step), must equal the integral
of the compute's contact work (dissipation + sticking-spring work) plus the
change of their kinetic energy (LIGGGHTS' compute ke and erotate/sphere) and
of the compute's elastic energy, within 1 %, on 1 and 2 MPI ranks. At the
end, the contact sigma_yy V of the whole packing (grains and floor, sliding
and sticking contacts) equals LIGGGHTS' `compute stress/atom pair` sum of the
same step to 1e-12.

    test_tutorial_hertz.py
"""
import harness

SCRIPT = """
#Particles poured onto a floor of grains (after LIGGGHTS' packing tutorial)
atom_style	granular
atom_modify	map array
boundary	p p f
newton		off
communicate	single vel yes
units		si

region		reg block 0 0.04 0 0.04 0 0.08 units box
create_box	2 reg

neighbor	0.002 bin
neigh_modify	delay 0

#Material properties required for new pair styles
fix 		m1 all property/global youngsModulus peratomtype 5.e6 5.e6
fix 		m2 all property/global poissonsRatio peratomtype 0.45 0.45
fix 		m3 all property/global coefficientRestitution peratomtypepair 2 0.3 0.3 0.3 0.3
fix 		m4 all property/global coefficientFriction peratomtypepair 2 0.5 0.5 0.5 0.5

#New pair style
pair_style gran model hertz tangential history #Hertzian without cohesion
pair_coeff	* *

timestep	0.00001

fix		gravi all gravity 9.81 vector 0.0 0.0 -1.0

#the floor: one layer of grains that are not integrated
lattice		sc 0.005 origin 0.5 0.5 0.5
region		floor block 0 0.04 0 0.04 0 0.005 units box
create_atoms	2 region floor
set		type 2 diameter 0.005 density 2500

#distributions for insertion
fix		pts1 all particletemplate/sphere 15485863 atom_type 1 density constant 2500 radius constant 0.002
fix		pts2 all particletemplate/sphere 15485867 atom_type 1 density constant 2500 radius constant 0.0025
fix		pdd1 all particledistribution/discrete 32452843 2 pts1 0.3 pts2 0.7

#region and insertion
region		ins block 0 0.04 0 0.04 0.008 0.07 units box
group		nve_group region ins
fix		ins nve_group insert/pack seed 32452867 distributiontemplate pdd1 &
			maxattempt 200 insert_every once overlapcheck yes all_in yes vel constant 0. 0. -0.3 &
			region ins volumefraction_region 0.25

#apply nve integration to all particles that are inserted as single particles
fix		integr nve_group nve/sphere

#output settings, include total thermal energy
compute		1 all erotate/sphere
thermo_style	custom step atoms ke c_1 vol
thermo		1000
thermo_modify	lost ignore norm no

#insert the particles and let them fall
run		1
unfix		ins
run		2000

#---- added: compute dissipation and the energy balance over a window
compute		diss nve_group dissipation every 1 start $(step+1)
compute		ke nve_group ke
compute		rke nve_group erotate/sphere
variable	ekin equal c_ke+c_rke
variable	pg atom -mass*9.81*vz
compute		pg nve_group reduce sum v_pg
fix		pgavg all ave/time 1 1 1 c_pg ave running
thermo_style	custom step atoms v_ekin c_diss[{elastic}] c_diss[{nc}]
thermo_modify	format float %.17g
thermo		1
run		1
thermo		${nwin}
run		$(v_nwin-1)
thermo_style	custom step v_ekin c_diss[{elastic}] c_diss[{diss}] c_diss[{stick}] c_diss[{samples}] f_pgavg &
		c_diss[{gn}] c_diss[{gs}] c_diss[{slide}] c_diss[{nc}]
thermo_modify	format float %.17g
run		0

#---- Eq. 7 of the whole packing against LIGGGHTS' own virial of the same step
compute		dall all dissipation every 1 start $(step+1)
compute		sa all stress/atom pair
compute		st all reduce sum c_sa[2]
variable	lig equal -c_st
variable	ours equal c_dall[{syy}]*vol
thermo_style	custom step v_lig v_ours c_dall[{nc}] c_dall[{slide}]
thermo_modify	format float %.17g
thermo		1
run		1
"""
for key, column in dict(elastic="last_elastic", nc="nc", diss="diss", stick="stick_power", samples="samples",
                       gn="gn_sum", gs="gs_act_sum", slide="sliding_fraction", syy="sigma_yy").items():
    SCRIPT = SCRIPT.replace("{" + key + "}", str(harness.diss(column)))
NWIN = 6000
DT = 1e-5

checks = harness.Checks("test_tutorial_hertz")
for np in (1, 2):
    res = harness.run(SCRIPT, np=np, variables=dict(nwin=NWIN), timeout=1500)
    if not checks.check(res.returncode == 0, f"{np} ranks: the tutorial script with the compute runs "
                                             f"({res.errors()[:2] or res.output[-500:]})"):
        continue
    # keyed by the thermo_style keywords (LIGGGHTS cuts its header names to 8 characters)
    first = res.runs(["step", "atoms", "ekin", "last_elastic", "nc"])[-4]  # run 1: the row before the window
    last = res.runs(["step", "ekin", "last_elastic", "diss", "stick_power", "samples", "pgavg", "gn_sum",
                     "gs_act_sum", "sliding_fraction", "nc"])[-2]  # run 0 at the window's end
    virial = res.runs(["step", "lig", "ours", "nc", "sliding_fraction"])[-1]  # one sampled step of the packing
    ekin0, el0 = first["ekin"][0], first["last_elastic"][1]
    end = {k: v[-1] for k, v in last.items()}
    col = lambda c: end[c]  # noqa: E731
    samples = col("samples")
    gravity = end["pgavg"] * samples * DT
    work = (col("diss") + col("stick_power")) * samples * DT
    d_kin = end["ekin"] - ekin0
    d_el = col("last_elastic") - el0
    bal = (work + d_kin + d_el) / gravity - 1
    print(f"{np} ranks: {first['atoms'][0]:.0f} atoms, window {samples:.0f} steps; gravity work {gravity:.6e} J = "
          f"contact work {work:.6e} J (normal {col('gn_sum') * samples * DT:.3e}, sliding "
          f"{col('gs_act_sum') * samples * DT:.3e}) + dKE {d_kin:+.6e} J + dU {d_el:+.3e} J; balance {bal:+.3e}; "
          f"contacts at the end {col('nc'):.0f}, sliding fraction (mean) {col('sliding_fraction'):.3f}")
    checks.check(samples == NWIN, f"{np} ranks: {samples:.0f} samples in the window")
    checks.check(work > 0.2 * gravity and col("nc") > 50,
                 f"{np} ranks: the window is one of active settling (contact work {work / gravity:.0%} of gravity's)")
    checks.check(abs(bal) < 0.01, f"{np} ranks: energy balance closes within 1 % ({bal:+.2e})")
    lig, ours = virial["lig"][-1], virial["ours"][-1]
    nc, slide = virial["nc"][-1], virial["sliding_fraction"][-1]
    checks.check(abs(ours / lig - 1) < 1e-12 and nc > 100 and 0 < slide < 1,
                 f"{np} ranks: sum l_y f_y of the packing ({nc:.0f} contacts, {slide:.0%} sliding) = LIGGGHTS' "
                 f"stress/atom sum to {abs(ours / lig - 1):.1e} (< 1e-12)")
checks.done()
