"""compute dissipation: bad input gets a LIGGGHTS ERROR naming the style and
the keyword (or the cause). Each case runs as its own LIGGGHTS process on a
tiny lattice cell (two at a time: harness.run_many)."""
import harness

C = "compute d flow dissipation"
USE = f"\nthermo_style custom step c_d[{harness.diss('mu7')}]"
CASES = [
    ("unknown keyword", C + " sample 3" + USE, "keyword 'sample': unknown keyword"),
    ("missing value", C + " every" + USE, "keyword 'every': missing value"),
    ("bad every", C + " every 0" + USE, "keyword 'every': must be >= 1"),
    ("non-integer every", C + " every 2.5" + USE, "keyword 'every': expected an integer"),
    ("negative start", C + " start -5" + USE, "keyword 'start': must be >= 0"),
    ("bad on/off", C + " tangential_damping maybe" + USE, "keyword 'tangential_damping': expected 'on' or 'off'"),
    ("unknown wall fix", C + " wall nosuch" + USE, "keyword 'wall': fix 'nosuch' does not exist"),
    ("wall fix of another style", C + " wall integ" + USE, "keyword 'wall': fix 'integ' is not a fix pressure/wall"),
    ("fix freeze", "fix fr bot freeze\n" + C + USE, "fix fr (freeze): frozen grains and rigid bodies"),
]

# Contact laws it does not support: each refused with an ERROR that names what
# the pair style uses and lists the supported laws. The extra properties are
# those the refused models need, so that LIGGGHTS itself accepts the script.
base = harness.lattice_script(extra=C + USE)
PAIR = "pair_style gran model hertz/stiffness tangential history tangential_damping off"
PROPS = """fix p1 all property/global youngsModulus peratomtype 5e7
fix p2 all property/global poissonsRatio peratomtype 0.3
fix p3 all property/global coefficientRestitution peratomtypepair 1 0.5
fix p4 all property/global characteristicVelocity scalar 1.0
fix p5 all property/global cohesionEnergyDensity peratomtypepair 1 3000
fix p6 all property/global coefficientRollingFriction peratomtypepair 1 0.1
fix p7 all property/global coefficientRollingViscousDamping peratomtypepair 1 0.1
fix p8 all property/global coefficientMaxElasticStiffness peratomtypepair 1 2.
fix p9 all property/global coefficientAdhesionStiffness peratomtypepair 1 0.2
fix p10 all property/global coefficientPlasticityDepth peratomtypepair 1 0.05
fix p11 all property/global surfaceLiquidContentInitial scalar 0.01
fix p12 all property/global surfaceTension scalar 0.07
fix p13 all property/global fluidViscosity scalar 0.001
fix p14 all property/global contactAngle peratomtype 0.5
fix p15 all property/global minSeparationDistanceRatio scalar 1.01
fix p16 all property/global maxSeparationDistanceRatio scalar 1.1
fix p17 all property/global surfaceEnergy peratomtypepair 1 0.1
fix p18 all property/global coefficientYieldRatio peratomtype 0.5
fix p19 all property/global coeffRollingStiffness peratomtypepair 1 0.5
"""
SUPPORTED = "supported: pair_style gran model hertz | hertz/stiffness | hooke | hooke/stiffness | hooke/hysteresis, " \
            "tangential history | no_history, cohesion off | sjkr | sjkr2, rolling_friction off | cdt | epsd | epsd2 | epsd3, surface default"
# (rolling_friction cdt, epsd, epsd2 and epsd3 are modelled since issue 26: tests/liggghts/test_rolling_sphere.py;
# cohesion sjkr and sjkr2 too: tests/liggghts/test_cohesion.py)
REFUSED = [
    ("hertz tangential history cohesion easo/capillary/viscous", "cohesion easo/capillary/viscous"),
    ("hooke tangential no_history cohesion washino/capillary/viscous", "cohesion washino/capillary/viscous"),
    ("hertz tangential history rolling_friction luding", "rolling_friction luding"),
    ("hertz tangential history surface multicontact", "surface multicontact"),
    ("thornton_ning tangential history", "model thornton_ning"),
    ("hertz tangential history cohesion easo/capillary/viscous rolling_friction luding",
     "cohesion easo/capillary/viscous, rolling_friction luding"),
]
nopair = base.replace("pair_style gran model hertz/stiffness tangential history tangential_damping off\npair_coeff * *\n", "")
# multicontact needs its fix (as in LIGGGHTS' hydrogel_multicontact tutorial)
scripts = ([harness.lattice_script(extra=extra) for _, extra, _ in CASES] +
           [base.replace(PAIR, PROPS + "pair_style gran model " + law +
                         ("\nfix mc all multicontact/halfspace geometric_prefactor 1.125" if "multicontact" in law else ""))
            for law, _ in REFUSED] + [nopair, base])
results = harness.run_many([dict(script=sc, timeout=120) for sc in scripts])
checks = harness.Checks("test_dissipation_bad_input")
for (name, extra, expect), res in zip(CASES, results):
    errs = res.errors()
    ok = res.returncode != 0 and any("compute dissipation" in e and expect in e for e in errs)
    checks.check(ok, f"{name}: exit {res.returncode}, {errs[:1] or res.output[-300:]}")
for (law, named), res in zip(REFUSED, results[len(CASES):]):
    errs = [e for e in res.errors() if "compute dissipation" in e]
    checks.check(res.returncode != 0 and any("contact law is not supported: " + named + " (" in e and SUPPORTED in e
                                             for e in errs),
                 f"{law}: refused naming '{named}' and the supported laws: {(errs or res.errors())[:1]}")
# Settings of the pair style or of a wall that change the force and are not
# modelled: read from LIGGGHTS' own model objects and refused by name (they
# were silently ignored: force off by 18 % with ktToKnUser, 35 % with
# absolute_damping); the compute's tangential_damping / limitForce must agree
# with the pair style's; a wall with computeElasticPotential on is refused
# before LIGGGHTS crashes in FixWallGran::post_force_primitive.
PAIRSTIFF = ("fix pa all property/global gamman_abs peratomtypepair 1 1e-3\n"
             "fix pb all property/global gammat_abs peratomtypepair 1 1e-3\n"
             "pair_style gran model hooke/stiffness tangential history")
SETTINGS = [
    ("hooke, ktToKnUser on", PROPS + "pair_style gran model hooke tangential history ktToKnUser on", C, "ERROR",
     "its setting ktToKnUser is on"),
    ("hooke/stiffness, absolute_damping on", f"{PAIRSTIFF} absolute_damping on", C, "ERROR",
     "its setting absolute_damping is on"),
    ("hooke, viscous on", PROPS + "fix pv all property/global FluidViscosity peratomtypepair 1 1e-3\nfix pw all property/global CriticalStokes peratomtypepair 1 10\nfix px all property/global MaximumRestitution peratomtypepair 1 0.9\n"
     "pair_style gran model hooke tangential history viscous on", C, "ERROR",
     "its setting viscous is on"),
    ("compute tangential_damping on, pair off", PAIR, C + " tangential_damping on", "ERROR",
     "keyword 'tangential_damping': 'on' but the pair style has tangential_damping off"),
    ("compute limitForce on, pair off", PAIR, C + " limitForce on", "ERROR",
     "keyword 'limitForce': 'on' but the pair style has limitForce off"),
    ("a wall with absolute_damping on", PAIRSTIFF + "\nfix wz all wall/gran model hooke/stiffness tangential history "
     "primitive type 1 yplane 0.0 absolute_damping on", C, "WARNING",
     "fix wz (wall/gran) are not counted: its setting absolute_damping is on"),
    ("a wall with computeElasticPotential on", PROPS + "pair_style gran model hertz tangential history\nfix wz all "
     "wall/gran model hertz tangential history primitive type 1 yplane 0.0 computeElasticPotential on", C, "ERROR",
     "fix wz (wall/gran) has computeElasticPotential on"),
]
settings_results = harness.run_many([dict(script=base.replace(PAIR, law).replace(C + USE, compute + USE), timeout=120)
                                     for _, law, compute, _, _ in SETTINGS])
for (name, law, compute, kind, named), res in zip(SETTINGS, settings_results):
    lines = [l for l in res.output.splitlines() if l.startswith(kind) and "compute dissipation" in l]
    ok = any(named in l for l in lines) and (res.returncode != 0) == (kind == "ERROR")
    checks.check(ok, f"{name}: {kind} naming it ({lines[:1] or res.errors()[:1] or res.output[-300:]})")
res = results[-2]
checks.check(res.returncode != 0 and any("compute dissipation" in e and "no pair style" in e for e in res.errors()),
             f"no pair style refused: {res.errors()[:1]}")
res = results[-1]
checks.check(res.returncode == 0, f"valid arguments run: exit {res.returncode} {res.errors()[:1]}")

# An empty group is accepted (LIGGGHTS scripts define computes before the
# first insertion): no sample is taken of it, a WARNING at the end of the run
# says so, and the columns stay NaN (samples 0). Grains that join the group
# later are measured: the group's checks are made at its first sample.
# On 1 and 2 ranks (the ranks agree that the group is empty: no rank waits in a
# reduction that the others skip).
for np in (1, 2):
    res = harness.run(harness.lattice_script(extra="compute d empty dissipation every 10\nthermo_style custom step "
                                                    f"c_d[{harness.diss('samples')}] c_d[{harness.diss('phi')}]"),
                      np=np, timeout=120)
    warned = [l for l in res.output.splitlines() if l.startswith("WARNING") and "had no grains in any" in l]
    t = res.runs()[-1] if res.returncode == 0 and res.runs() else {}
    last = [v[-1] for v in t.values()] if t else []
    checks.check(res.returncode == 0 and len(warned) == 1 and last[1:2] == [0.0] and last[2] != last[2],
                 f"empty group, {np} rank(s): runs, one WARNING ({warned[:1]}), samples 0 and phi NaN at the end "
                 f"({last})")
    late = harness.lattice_script(extra=f"group later subtract all all\ncompute d later dissipation every 10\n"
                                        f"thermo_style custom step c_d[{harness.diss('samples')}] "
                                        f"c_d[{harness.diss('phi')}]\nrun 20\ngroup later union later flow\nrun 20")
    res = harness.run(late, np=np, timeout=120)
    runs = res.runs() if res.returncode == 0 else []
    checks.check(len(runs) >= 2 and runs[-1][list(runs[-1])[1]][-1] > 0,
                 f"{np} rank(s): a group that gets its grains after the compute was defined is measured from then "
                 f"on ({res.errors()[:1] or [r[list(r)[1]][-1] for r in runs]})")
checks.done()
