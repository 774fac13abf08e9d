"""fix pressure/wall: bad input gets a LIGGGHTS ERROR naming the style and the
keyword (or the cause), never a crash or a hang. Each case runs as its own
LIGGGHTS process on a tiny lattice cell (two at a time: harness.run_many)."""
import harness

W = "fix walls all pressure/wall"
OK = f"{W} bottom bot top top pressure 1000 vx 0.01"
CASES = [
    # (name, script arguments, text the ERROR line must contain)
    ("missing pressure", dict(walls_fix=f"{W} bottom bot top top vx 0.01"), "keyword 'pressure': required"),
    ("zero pressure", dict(walls_fix=f"{W} bottom bot top top pressure 0"), "keyword 'pressure': must be > 0"),
    ("negative pressure", dict(walls_fix=f"{W} bottom bot top top pressure -5"), "keyword 'pressure': must be > 0"),
    ("non-numeric pressure", dict(walls_fix=f"{W} bottom bot top top pressure high"), "keyword 'pressure': expected a number"),
    ("unknown keyword", dict(walls_fix=OK + " speed 3"), "keyword 'speed': unknown keyword"),
    ("missing argument", dict(walls_fix=OK + " vx"), "keyword 'vx': missing value"),
    ("missing bottom", dict(walls_fix=f"{W} top top pressure 1000"), "keyword 'bottom': required"),
    ("unknown wall group", dict(walls_fix=f"{W} bottom nosuch top top pressure 1000"), "keyword 'bottom': group 'nosuch' does not exist"),
    ("empty wall group", dict(walls_fix=f"{W} bottom bot top empty pressure 1000"), "keyword 'top': group 'empty' has no atoms"),
    ("same group twice", dict(walls_fix=f"{W} bottom bot top bot pressure 1000"), "keyword 'top': top and bottom walls must be different"),
    ("bad shear mode", dict(walls_fix=OK + " shear sideways"), "keyword 'shear': expected 'both' or 'top'"),
    ("bad mass", dict(walls_fix=OK + " mass 0"), "keyword 'mass': must be > 0"),
    ("bad zeta", dict(walls_fix=OK + " zeta -1"), "keyword 'zeta': must be >= 0"),
    ("wall also integrated", dict(walls_fix=OK, integrate_group="all"), "also time-integrated by fix integ (nve/sphere)"),
    ("non-periodic x", dict(walls_fix=OK, boundary="f f p"), "needs a box periodic in x and z"),
    ("non-periodic z", dict(walls_fix=OK, boundary="p f f"), "needs a box periodic in x and z"),
    ("periodic y", dict(walls_fix=OK, boundary="p p p"), "needs a non-periodic y boundary"),
    ("shrink-wrapped y", dict(walls_fix=OK, boundary="p s p"), "needs a fixed y boundary"),
    ("two wall fixes on the same grains", dict(walls_fix=OK + "\nfix walls2 all pressure/wall bottom bot top top pressure 1000"),
     "also time-integrated by fix walls2 (pressure/wall)"),
    ("unknown pressure variable", dict(walls_fix=f"{W} bottom bot top top pressure v_nosuch"), "keyword 'pressure': variable 'nosuch' does not exist"),
    ("atom-style variable", dict(walls_fix=f"variable pa atom x\n{W} bottom bot top top pressure v_pa"), "keyword 'pressure': variable 'pa' is not equal-style"),
    ("pressure variable turns negative", dict(walls_fix=f"variable pv equal 1000-20*step\n{W} bottom bot top top pressure v_pv"), "keyword 'pressure': variable 'pv' evaluated to"),
]

checks = harness.Checks("test_wall_bad_input")
# The cases, then the same cell with valid arguments (runs to the end) and a
# stock script (no styles of ours, runs unchanged).
results = harness.run_many([dict(script=harness.lattice_script(**kw), timeout=120) for _, kw, _ in CASES] +
                           [dict(script=harness.lattice_script(walls_fix=OK)),
                            dict(script=harness.lattice_script(walls_fix="", integrate_group="all"))])
for (name, kw, expect), res in zip(CASES, results):
    errs = res.errors()
    ok = res.returncode != 0 and any("fix pressure/wall" in e and expect in e for e in errs)
    checks.check(ok, f"{name}: exit {res.returncode}, {errs[:1] or res.output[-300:]}")
res = results[len(CASES)]
checks.check(res.returncode == 0 and len(res.runs()) == 1, f"valid arguments run: exit {res.returncode} {res.errors()}")
res = results[len(CASES) + 1]
checks.check(res.returncode == 0, f"stock script runs unchanged: exit {res.returncode} {res.errors()}")
checks.done()
