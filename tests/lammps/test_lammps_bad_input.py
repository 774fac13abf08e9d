"""compute dissipation and fix pressure/wall on LAMMPS: bad input gets an
ERROR line naming the style and the keyword (or the cause), as on LIGGGHTS
(tests/liggghts/test_dissipation_bad_input.py, test_wall_bad_input.py), and
what is LAMMPS' own: the law must be a classic granular pair style
(gran/hooke, gran/hooke/history, gran/hertz/history, or the one granular
sub-style of hybrid or hybrid/overlay), the force limit is named
limit_damping (not LIGGGHTS' limitForce), tangential_damping and
limit_damping must agree with the pair, rigid bodies are refused naming the
fix, and walls that cannot be counted get a WARNING naming them. Each case is its own LAMMPS
process on a tiny lattice cell (two at a time)."""
import lmp_harness as h

W = "fix walls all pressure/wall"
OK = f"{W} bottom bot top top pressure 1000 vx 0.01"
C = "compute d flow dissipation wall walls"
USE = f"\nthermo_style custom step c_d[{h.diss('mu7')}]"
WALL_CASES = [
    ("missing pressure", dict(walls_fix=f"{W} bottom bot top top vx 0.01"), "keyword 'pressure': required"),
    ("zero pressure", dict(walls_fix=f"{W} bottom bot top top pressure 0"), "keyword 'pressure': must be > 0"),
    ("non-numeric pressure", dict(walls_fix=f"{W} bottom bot top top pressure high"), "keyword 'pressure': expected a number"),
    ("unknown keyword", dict(walls_fix=OK + " speed 3"), "keyword 'speed': unknown keyword"),
    ("unknown wall group", dict(walls_fix=f"{W} bottom nosuch top top pressure 1000"), "keyword 'bottom': group 'nosuch' does not exist"),
    ("empty wall group", dict(walls_fix=f"{W} bottom bot top empty pressure 1000"), "keyword 'top': group 'empty' has no atoms"),
    ("bad shear mode", dict(walls_fix=OK + " shear sideways"), "keyword 'shear': expected 'both' or 'top'"),
    ("wall also integrated", dict(walls_fix=OK, integrate_group="all"), "also time-integrated by fix integ (nve/sphere)"),
    ("non-periodic x", dict(walls_fix=OK, boundary="f f p"), "needs a box periodic in x and z"),
    ("periodic y", dict(walls_fix=OK, boundary="p p p"), "needs a non-periodic y boundary"),
    ("shrink-wrapped y", dict(walls_fix=OK, boundary="p s p"), "needs a fixed y boundary"),
    ("atom-style variable", dict(walls_fix=f"variable pa atom x\n{W} bottom bot top top pressure v_pa"),
     "keyword 'pressure': variable 'pa' is not equal-style"),
]
DISS_CASES = [
    ("unknown keyword", C + " sample 3", "keyword 'sample': unknown keyword"),
    ("missing value", C + " every", "keyword 'every': missing value"),
    ("bad every", C + " every 0", "keyword 'every': must be >= 1"),
    ("negative start", C + " start -5", "keyword 'start': must be >= 0"),
    ("bad on/off", C + " limit_damping maybe", "keyword 'limit_damping': expected 'on' or 'off'"),
    ("LIGGGHTS' keyword limitForce", C + " limitForce on", "keyword 'limitForce': is the option's name on LIGGGHTS"),
    ("tangential_damping against the pair", C + " tangential_damping on", "keyword 'tangential_damping': 'on' but"),
    ("limit_damping against the pair", C + " limit_damping on", "keyword 'limit_damping': 'on' but pair_style "
     "gran/hertz/history has limit_damping off"),
    ("unknown wall fix", "compute d flow dissipation wall nosuch", "keyword 'wall': fix 'nosuch' does not exist"),
    ("wall fix of another style", "compute d flow dissipation wall integ", "keyword 'wall': fix 'integ' is not a fix pressure/wall"),
    ("group with the walls", "compute d all dissipation wall walls", "grains of the walls"),
    ("fix rigid", "fix body bot rigid single\n" + C, "fix body (rigid): rigid bodies change the contact law's"),
]

LAWS = [
    ("a pair style that is not granular", "pair_style soft 1e-3\npair_coeff * * 1.0\n",
     "pair style 'soft' is not supported; needs gran/hooke"),
    ("hybrid with another sub-style", "pair_style hybrid/overlay gran/hooke 1e6 NULL 1e3 NULL 0.3 0 soft 1e-3\n"
     "pair_coeff * * gran/hooke\npair_coeff * * soft 1.0\n",
     "pair style hybrid/overlay with sub-style(s) 'soft': not supported"),
    ("hybrid without a granular sub-style", "pair_style hybrid soft 1e-3\npair_coeff * * soft 1.0\n",
     "pair style hybrid with sub-style(s) 'soft': not supported"),
    ("no pair style", "", "no pair style is defined")]
# walls the compute cannot count (or counts with a caveat): a WARNING naming the fix, once, and the run goes on
WALLS = [
    ("wall/gran/region granular jkr", "region fl plane 0 -1 0 0 1 0 units box\nfix floor flow wall/gran/region "
     "granular jkr 1e8 0.3 0.3 1e-3 tangential linear_nohistory 1.0 0.3 region fl",
     "jkr on a region wall: LAMMPS 20210929's FixWallGranRegion clears history slot 0"),
    ("zcylinder shear x", "fix floor flow wall/gran hertz/history 1e6 NULL 1e3 NULL 0.3 0 zcylinder 0.02 shear x 0.1",
     "a zcylinder with 'shear x' or 'shear y'"),
    ("newton off with rolling (pair_style granular)",
     "pair_style granular\npair_coeff * * hertz/material 1e8 0.3 0.3 tangential mindlin NULL 1.0 0.3 rolling sds "
     "1e3 10 0.1\nfix floor flow wall/gran hertz/history 1e6 NULL 1e3 NULL 0.3 0 yplane -1.0 NULL",
     "with rolling or twisting and newton off: LAMMPS 20210929 stores a pair's history twice"),
    ("region of moving sub-regions", "variable th equal step*1e-3\nregion r1 block -1 1 -1 1 -1 1 units box "
     "rotate v_th 0 0 0 0 1 0\nregion r2 block -2 2 -2 2 -2 2 units box\nregion both intersect 2 r1 r2\n"
     "fix floor flow wall/gran/region hertz/history 1e6 NULL 1e3 NULL 0.3 0 region both",
     "moves through its sub-regions, and LAMMPS 20210929 gives its contacts the wall velocity 0")]
VALID = (C + " every 10" + USE, C + " tangential_damping off limit_damping off profile 3" + USE)
# every case is its own process; two at a time (harness.run_many), checked in order
scripts = ([h.lattice_script(**kw) for _, kw, _ in WALL_CASES] +
           [h.lattice_script(walls_fix=OK, extra=extra + USE) for _, extra, _ in DISS_CASES] +
           [h.lattice_script(walls_fix=OK, law=law, extra=C + USE) for _, law, _ in LAWS] +
           [h.lattice_script(walls_fix="", boundary="f f f", extra=wall + "\ncompute d flow dissipation" + USE + "\nrun 10")
            for _, wall, _ in WALLS] +
           [h.lattice_script(walls_fix=OK, extra=extra) for extra in VALID] +
           [h.lattice_script(walls_fix="", integrate_group="all")])
results = iter(h.run_many([dict(script=sc, timeout=120) for sc in scripts]))

checks = h.Checks("test_lammps_bad_input")
for name, kw, expect in WALL_CASES:
    r = next(results)
    ok = r.returncode != 0 and any("fix pressure/wall" in e and expect in e for e in r.errors())
    checks.check(ok, f"fix pressure/wall, {name}: exit {r.returncode}, {r.errors()[:1] or r.output[-300:]}")
for name, extra, expect in DISS_CASES:
    r = next(results)
    ok = r.returncode != 0 and any("compute dissipation" in e and expect in e for e in r.errors())
    checks.check(ok, f"compute dissipation, {name}: exit {r.returncode}, {r.errors()[:1] or r.output[-300:]}")

# the law: other granular pair styles and no pair style
for name, law, expect in LAWS:
    r = next(results)
    ok = r.returncode != 0 and any("compute dissipation" in e and expect in e for e in r.errors())
    checks.check(ok, f"compute dissipation, {name}: exit {r.returncode}, {r.errors()[:1] or r.output[-300:]}")

for name, _, expect in WALLS:
    r = next(results)
    warned = [line for line in r.output.splitlines()
              if "WARNING" in line and "compute dissipation" in line and expect in line]
    checks.check(r.returncode == 0 and len(warned) == 1 and ("fix floor" in warned[0] or "newton" in name),
                 f"{name}: exit {r.returncode}, {len(warned)} WARNING(s) naming the cause: {warned[:1] or r.errors()[:1]}")

# valid arguments run, with the pair's damping named or not, and a stock script runs unchanged
for extra in VALID:
    r = next(results)
    checks.check(r.returncode == 0 and len(r.runs()) == 1, f"valid: '{extra.splitlines()[0]}': exit {r.returncode} {r.errors()[:1]}")
r = next(results)
checks.check(r.returncode == 0, f"stock script runs unchanged: exit {r.returncode} {r.errors()[:1]}")
checks.done()
