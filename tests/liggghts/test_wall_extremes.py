"""fix pressure/wall and compute dissipation at extreme keyword values and with
engine run options that skip their initialisation (labels wall, input): each
case stops with an ERROR naming the keyword or the cause, before a blow-up or
a silent wrong number (issue 23 items 6, 7, 10). Tiny lattice cells.

- zeta 1e300, mass 1e-300: the piston's dashpot relaxes within half a time
  step; before, the wall blew up and the ERROR blamed the time step.
- vx 1e3: the walls step through grains; before, "grains passed through a
  wall ... the walls are too thin".
- `run N pre no` after the wall fix was replaced, or right after the compute
  was defined: LIGGGHTS sets fixes up without initialising them; before, the
  wall columns read 0 (gap 0, sigma 0) and no sample was taken, silently.
- `run N pre no` with nothing changed still runs (no false alarm).
"""
import harness

W = "fix walls all pressure/wall bottom bot top top pressure 1000"
OK = W + " vx 0.01"
checks = harness.Checks("test_wall_extremes")


def run(walls, extra="", np=1):
    return harness.run(harness.lattice_script(walls_fix=walls, extra=extra), np=np, timeout=120)


for name, walls, extra, style, named in (
        ("zeta 1e300", OK + " zeta 1e300", "", "fix pressure/wall", "keyword 'zeta': the piston's dashpot relaxes"),
        ("mass 1e-300", OK + " mass 1e-300", "", "fix pressure/wall", "keyword 'mass': the piston's dashpot relaxes"),
        ("vx 1e3", W + " vx 1e3", "", "fix pressure/wall", "keyword 'vx': the walls move"),
        ):
    for np in (1, 2):  # (an ERROR of all ranks: the same on 2)
        r = run(walls, extra, np)
        errs = r.errors()
        checks.check(r.returncode != 0 and any(style in e and named in e for e in errs),
                     f"{name}, {np} rank(s): ERROR naming it ({errs[:1] or r.output[-300:]})")
# LIGGGHTS 3.8 neither sets up nor calls what was defined before a `run pre no`: said at the first init
for np in (1, 2):  # the WARNING once, and no rank left waiting
    for name, extra, style in (
            ("a compute defined, then run pre no",
             "run 10\ncompute d flow dissipation wall walls\nrun 10 pre no post no", "compute dissipation"),
            ("the wall fix replaced, then run pre no", f"run 10\nunfix walls\n{OK}\nrun 10 pre no post no",
             "fix pressure/wall"),
            # (the compute's sampler is not called either in that run; it checks at every sample and set-up that
            # its wall fix is the one it initialised with, so it never reads a freed fix)
            ("the wall fix replaced under a compute, then run pre no",
             f"compute d flow dissipation wall walls\nrun 10\nunfix walls\n{OK}\nrun 10 pre no post no",
             "fix pressure/wall")):
        r = run(OK, extra, np=np)
        warned = [l for l in r.output.splitlines()
                  if l.startswith("WARNING") and style in l and "missed 10 steps" in l]
        checks.check(r.returncode == 0 and len(warned) == 1,
                     f"{name}, {np} rank(s): one WARNING naming the missed steps at its first init "
                     f"({warned[:1] or r.errors()[:1]})")
r = run(OK, f"compute d flow dissipation wall walls every 5\nrun 10\nrun 10 pre no post no\n"
            f"thermo_style custom step f_walls[{harness.columns.wall_index('gap')}] c_d[{harness.diss('samples')}]")
t = r.runs()[-1] if r.returncode == 0 and r.runs() else {}
vals = [v[-1] for v in t.values()] if t else []
checks.check(r.returncode == 0 and len(vals) == 3 and vals[1] > 0 and vals[2] > 0,
             f"run pre no with nothing changed: runs, gap and samples > 0 ({r.errors()[:1] or vals})")
checks.done()
