"""LAMMPS scenes whose grains touch `fix wall/gran` and `fix wall/gran/region`
walls, with compute dissipation added: the classic laws on the pair style and
every wall, the forces re-evaluated against LAMMPS' own (check_forces, at most
1e-11 of the largest force), and the energy balance of the grains over a window
closes within 1 % on 1 and 2 MPI ranks. (The force bound, 1e-11, is relative
to the largest net force on a grain, which in a resting pile is ~100 times
smaller than its contact forces: round-off of their sum shows as up to 2e-13
in the drum.)

    test_lammps_walls.py SCENE LAW [OPTION]

LAW: hooke, hooke/history or hertz/history: `pair_style gran/LAW` and every
wall's law (`fix wall/gran LAW ...`), with tangential damping (dampflag 1,
gammat = gamman / 2); or granular/NAME: `pair_style granular` with one of the
sub-model sets of GRANULAR below on the pair (`pair_coeff * * ...`) and every
wall (`fix wall/gran granular ...`).
SCENE (lj units, after LAMMPS' examples/pour and examples/granregion, ~300
grains on a lattice with random velocities, fix gravity 1):
- pour: the grains fall into a container of a zplane floor and a zcylinder
  (`fix wall/gran ... zplane 0.0 NULL`, `... zcylinder 5.0`) and pile up.
- shaker: the same container whose floor wiggles (`wiggle z 0.05 0.25`): it
  puts energy in (wg_power_in, checked large).
- drum: a closed cylinder region turning about its axis (`region ... cylinder
  y ... rotate v_theta`) as `fix wall/gran/region`: the wall velocity at each
  contact is the region's rotation (Region::velocity_contact), and the turning
  drum puts energy in through friction (checked).
OPTION: hybrid (the pair style as `pair_style hybrid gran/LAW ...`,
`pair_coeff * * gran/LAW`), hybrid_none (granular only: two atom types and
`pair_coeff 1 2 none`, which LAMMPS 20210929 computes all the same: both
types' own pairs are the sub-style's), freeze (the lowest layer of grains held by `fix
freeze`: LAMMPS' effective mass of a contact with a frozen grain is the other
grain's), limit_damping (on the pair style and the walls).

Over the window the work of gravity on the grains, sum over steps of sum m
g.v(t+dt) dt (an atom-style variable reduced and averaged every step), plus
the power the walls put in (wg_power_in) must equal the integral of the
contact work, grain-grain (diss + stick_power) and grain-wall (wg_diss +
wg_stick_power), plus the change of the grains' kinetic energy (LAMMPS'
compute ke and erotate/sphere) and of the elastic energies (last_elastic +
last_wg_elastic). The walls' share is large (checked), so the balance does not
close without them.
"""
import re
import sys

import lmp_harness as h

# pair_style granular's sub-model sets (lj units; E, kt in force/length or force/area)
GRANULAR = {
    # after examples/granular/in.pour.drum's grains
    "hertz_material_mindlin": "hertz/material 1e5 0.2 0.3 tangential mindlin NULL 1.0 0.5 damping tsuji",
    # after examples/multi/in.granular
    "hooke_linear": "hooke 2000 50 tangential linear_history 600 0.5 0.5 damping mass_velocity",
    "hooke_nohistory": "hooke 2000 50 tangential linear_nohistory 1.0 0.5 damping velocity",
    "hertz_rolling_twisting": "hertz 1e5 20 tangential linear_history 3e4 0.5 0.5 rolling sds 3e3 10 0.1 "
                              "twisting marshall damping viscoelastic",
    "dmt_rescale_force": "dmt 1e5 0.3 0.3 0.5 tangential mindlin_rescale/force NULL 1.0 0.5 rolling sds 3e3 10 0.2 "
                         "twisting sds 500 5 0.05 damping tsuji",
}
SCENE, LAW = sys.argv[1], sys.argv[2]
OPTION = sys.argv[3] if len(sys.argv) > 3 else ""
GRAN = LAW.split("/", 1)[1] if LAW.startswith("granular/") else None
if SCENE not in ("pour", "shaker", "drum") or (LAW not in ("hooke", "hooke/history", "hertz/history") and
                                               GRAN not in GRANULAR) or \
        OPTION not in ("", "hybrid", "hybrid_none", "freeze", "limit_damping"):
    sys.exit(f"test_lammps_walls: unknown scene, law or option: {sys.argv[1:]}")
LIMIT = " limit_damping" if OPTION == "limit_damping" else ""
if GRAN:
    COEFFS = GRANULAR[GRAN] + LIMIT
    PAIR = (f"pair_style hybrid granular\npair_coeff * * granular {COEFFS}\n" if OPTION == "hybrid" else
            # two types whose grains pass through each other (`none`): the granular style computes 1 1 and 2 2 only
            f"pair_style hybrid granular\npair_coeff * * granular {COEFFS}\npair_coeff 1 2 none\n"
            if OPTION == "hybrid_none" else f"pair_style granular\npair_coeff * * {COEFFS}\n")
    WALL_LAW = "granular"
else:
    COEFFS = f"2000.0 NULL 50.0 NULL 0.5 1{LIMIT}"  # kn kt gamman gammat xmu dampflag, after examples/pour
    PAIR = (f"pair_style hybrid gran/{LAW} {COEFFS}\npair_coeff * * gran/{LAW}\n" if OPTION == "hybrid" else
            f"pair_style gran/{LAW} {COEFFS}\npair_coeff * *\n")
    WALL_LAW = LAW
WALL = f"wall/gran {WALL_LAW} {COEFFS}"

# newton on with rolling or twisting: with newton off LAMMPS 20210929 negates
# the rolling and twisting history of a pair's second copy (the compute warns)
NEWTON = "on" if GRAN and ("rolling" in GRANULAR[GRAN] or "twisting" in GRANULAR[GRAN]) else "off"
HEAD = f"""
units lj
atom_style sphere
atom_modify map array
boundary f f f
newton {NEWTON}
comm_modify vel yes
region reg block -6 6 -6 6 -6 14 units box
create_box {2 if OPTION == "hybrid_none" else 1} reg
neighbor 0.2 bin
neigh_modify delay 0
{PAIR}timestep 0.001
lattice sc 0.5787
"""
POUR = """region fill cylinder z 0 0 3.9 0.6 7 units box
create_atoms 1 region fill
{types}{groups}velocity mobile create 0.5 4928459 dist gaussian
fix 1 all nve/sphere
fix 2 all gravity 1.0 vector 0 0 -1
{freeze}fix zlower all {wall} zplane 0.0 NULL{wiggle}
fix cyl all {wall} zcylinder 5.0
"""
DRUM = """variable theta equal step*0.001*0.6
region drum cylinder y 0 0 5.5 -3 3 side in rotate v_theta 0 0 0 0 1 0 units box
region incyl cylinder y 0 0 4.6 -2.4 2.4 units box
region inlow block INF INF INF INF INF 1.0 units box
region fill intersect 2 incyl inlow
create_atoms 1 region fill
{types}{groups}velocity mobile create 0.5 4928459 dist gaussian
fix 1 all nve/sphere
fix 2 all gravity 1.0 vector 0 0 -1
{freeze}fix drumwall all wall/gran/region {law} {coeffs} region drum
"""
GROUPS = """region low block INF INF INF INF INF 1.3 units box
group frozen region low
group mobile subtract all frozen
"""
FREEZE = "fix fr frozen freeze\n"  # after fix gravity: it zeroes the forces of the fixes before it
SETTLE = """thermo 1000
run 3000
"""
WINDOW = """
compute diss all dissipation every 1 start $(step+1) check_forces yes
compute ke all ke
compute rke all erotate/sphere
variable ekin equal c_ke+c_rke
variable pg atom -mass*vz
compute pg all reduce sum v_pg
fix pgavg all ave/time 1 1 1 c_pg ave running
thermo_style custom step atoms v_ekin c_diss[{last_elastic}] c_diss[{last_wg_elastic}]
thermo_modify format float %.17g norm no
thermo 1
run 1
thermo ${nwin}
run $(v_nwin-1)
thermo_style custom step v_ekin c_diss[{last_elastic}] c_diss[{last_wg_elastic}] c_diss[{diss}] &
  c_diss[{stick_power}] c_diss[{wg_diss}] c_diss[{wg_stick_power}] c_diss[{wg_power_in}] &
  c_diss[{samples}] f_pgavg c_diss[{nc}] c_diss[{wg_nc}] c_diss[{sliding_fraction}] c_diss[{wg_sliding_fraction}] &
  c_diss[{gamma_t}] c_diss[{wg_gamma_t}] c_diss[{roll_spring_power}] c_diss[{twist_spring_power}] &
  c_diss[{wg_roll_spring_power}] c_diss[{wg_twist_spring_power}] c_diss[{gr_sum}] c_diss[{gr_visc_sum}] &
  c_diss[{gtw_sum}] c_diss[{gtw_visc_sum}] c_diss[{wg_gr_sum}] c_diss[{wg_gtw_sum}] c_diss[{cohesive_energy}]
thermo_modify format float %.17g norm no
run 0
"""
LAST = ["step", "ekin", "last_elastic", "last_wg_elastic", "diss", "stick_power", "wg_diss", "wg_stick_power",
        "wg_power_in", "samples", "pgavg", "nc", "wg_nc", "sliding_fraction", "wg_sliding_fraction", "gamma_t",
        "wg_gamma_t", "roll_spring_power", "twist_spring_power", "wg_roll_spring_power", "wg_twist_spring_power",
        "gr_sum", "gr_visc_sum", "gtw_sum", "gtw_visc_sum", "wg_gr_sum", "wg_gtw_sum", "cohesive_energy"]
for key in set(LAST) - {"step", "ekin", "pgavg"}:
    WINDOW = WINDOW.replace("{" + key + "}", str(h.diss(key)))
NWIN = 3000
DT = 0.001
CHECKED = re.compile(r"check_forces at step \d+: (\d+) grains, the largest difference from LAMMPS's force (\S+)")

body = DRUM if SCENE == "drum" else POUR
script = HEAD + body.replace("{wall}", WALL).replace("{law}", WALL_LAW).replace("{coeffs}", COEFFS).replace("{wiggle}", " wiggle z 0.05 0.25" if SCENE == "shaker" else "")
script = script.replace("{groups}", GROUPS if OPTION == "freeze" else "group mobile union all\n")
script = script.replace("{freeze}", FREEZE if OPTION == "freeze" else "")
script = script.replace("{types}", "set group all type/fraction 2 0.5 20261222\n" if OPTION == "hybrid_none" else "")
script += SETTLE + WINDOW
NAME = f"{SCENE}, {LAW}" + (f", {OPTION}" if OPTION else "")
checks = h.Checks(f"test_lammps_walls {SCENE} {LAW} {OPTION}".strip())
for np in (1, 2):
    res = h.run(script, np=np, variables=dict(nwin=NWIN), timeout=900)
    if not checks.check(res.returncode == 0, f"{NAME}, {np} ranks: the script with the compute runs "
                                             f"({res.errors()[:2] or res.output[-500:]})"):
        continue
    checks.check("not counted" not in res.output, f"{NAME}, {np} ranks: every wall's contacts are counted")
    if OPTION == "hybrid_none":
        checks.check("is `none`, but LAMMPS 20210929 keeps it" in res.output,
                     f"{NAME}, {np} ranks: a WARNING says LAMMPS computes the `none` type pair 1 2")
    first = res.runs(["step", "atoms", "ekin", "last_elastic", "last_wg_elastic"])[-3]  # run 1
    end = {k: v[-1] for k, v in res.runs(LAST)[-1].items()}
    samples = end["samples"]
    gravity = end["pgavg"] * samples * DT
    walls_in = end["wg_power_in"] * samples * DT
    pair_work = (end["diss"] + end["stick_power"] + end["roll_spring_power"] + end["twist_spring_power"]) * samples * DT
    wall_work = (end["wg_diss"] + end["wg_stick_power"] + end["wg_roll_spring_power"] +
                 end["wg_twist_spring_power"]) * samples * DT
    rolling = (end["gr_sum"] + end["gr_visc_sum"] + end["roll_spring_power"] + end["wg_gr_sum"] +
               end["wg_roll_spring_power"]) * samples * DT
    twisting = (end["gtw_sum"] + end["gtw_visc_sum"] + end["twist_spring_power"] + end["wg_gtw_sum"] +
                end["wg_twist_spring_power"]) * samples * DT
    damping = (end["gamma_t"] + end["wg_gamma_t"]) * samples * DT
    d_kin = end["ekin"] - first["ekin"][0]
    d_el = (end["last_elastic"] - first["last_elastic"][1]) + (end["last_wg_elastic"] - first["last_wg_elastic"][1])
    supplied = gravity + walls_in
    bal = (pair_work + wall_work + d_kin + d_el) / supplied - 1
    m = CHECKED.search(res.output)
    print(f"{NAME}, {np} ranks: {first['atoms'][0]:.0f} atoms, window {samples:.0f} steps; gravity work "
          f"{gravity:.6e} + walls' power input {walls_in:.6e} = contact work grain-grain {pair_work:.6e} + "
          f"grain-wall {wall_work:.6e} (tangential damping {damping:.3e}) + dKE {d_kin:+.6e} + dU {d_el:+.3e}; "
          f"rolling {rolling:.3e}, twisting {twisting:.3e}; balance {bal:+.3e}; contacts at the end: {end['nc']:.0f} grain-grain, {end['wg_nc']:.0f} grain-wall "
          f"(sliding fractions {end['sliding_fraction']:.3f}, {end['wg_sliding_fraction']:.3f}); "
          f"{m.group(0) if m else 'no check_forces line'}")
    checks.check(samples == NWIN, f"{NAME}, {np} ranks: {samples:.0f} samples in the window")
    checks.check(m is not None and int(m.group(1)) > 50 and float(m.group(2)) <= 1e-11,
                 f"{NAME}, {np} ranks: forces and torques of pair and walls as LAMMPS' "
                 f"({m.group(0) if m else res.errors()[:1]})")
    checks.check(wall_work > 0.05 * supplied and end["wg_nc"] > 0,
                 f"{NAME}, {np} ranks: the walls carry a large share (grain-wall work {wall_work / supplied:.0%} of "
                 f"the energy supplied, {end['wg_nc']:.0f} contacts)")
    if SCENE in ("shaker", "drum"):
        checks.check(walls_in > 0.2 * supplied, f"{NAME}, {np} ranks: the moving wall puts in "
                                                f"{walls_in / supplied:.0%} of the energy (> 20 %)")
    checks.check(damping > 0.001 * supplied, f"{NAME}, {np} ranks: tangential damping counted "
                                             f"({damping / supplied:.2%} of the energy)")
    spec = GRANULAR.get(GRAN, "")
    if "rolling" in spec:
        checks.check(abs(rolling) > 0.01 * supplied, f"{NAME}, {np} ranks: the rolling torques' work is "
                                                     f"{rolling / supplied:+.1%} of the energy supplied (|.| > 1 %)")
    if "twisting" in spec:
        checks.check(twisting != 0.0, f"{NAME}, {np} ranks: the twisting torques' work is counted "
                                      f"({twisting / supplied:.2%} of the energy supplied)")
    if "dmt" in spec:
        checks.check(end["cohesive_energy"] < 0.0, f"{NAME}, {np} ranks: dmt's adhesion potential is counted "
                                                   f"({end['cohesive_energy']:.3e})")
    checks.check(abs(bal) < 0.01, f"{NAME}, {np} ranks: energy balance closes within 1 % ({bal:+.2e})")
checks.done()
