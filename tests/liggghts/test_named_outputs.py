"""Named outputs (labels dissipation, wall, input): keyword `values` of
compute dissipation and fix pressure/wall, on a tiny sheared lattice cell.

- compute dissipation `values K1 K2:std ...`: c_ID[n] is the n-th key, equal
  (bit for bit) to the full layout's column of that key in the same run.
- fix pressure/wall `values ...`: f_ID[n] likewise.
- A fix pressure/wall with `values` in another order, named by the compute's
  `wall`: the compute reads the fix's columns by key (its shear rate and the
  time-step advice are the same as with the full-layout fix; they were read by
  position, so a reordered fix gave gammadot_wall 135 instead of 180).
- The log names every published index (the key map), for the full layout
  and for `values`. The comparisons on 1 and 2 ranks.
"""
import harness

D = harness.diss
W = harness.columns.wall_index
checks = harness.Checks("test_named_outputs")
WALLS = "fix walls all pressure/wall bottom bot top top pressure 1000 vx 0.01"
# (keyword values: f_walls[1..14] are these keys, in this order)
REORDERED = "fix walls all pressure/wall bottom bot top top pressure 1000 vx 0.01 values gammadot vx gap sigma_top " \
            "pressure sigma_bottom shear vy power work shear_top shear_bottom power_shear power_piston"
KEYS = ["phi", "mu7", "mu7:std", "samples", "gammadot_wall", "Z"]


def run(walls, extra, np=1):
    r = harness.run(harness.lattice_script(walls_fix=walls, extra=extra + "\nthermo_modify format float %.17g"),
                    np=np, timeout=300)
    return r, (r.runs()[-1] if r.returncode == 0 and r.runs() else {})


def full_index(key):
    return D(key[:-4], std=True) if key.endswith(":std") else D(key)


both = (f"compute full flow dissipation wall walls every 5\n"
        f"compute some flow dissipation wall walls every 5 values {' '.join(KEYS)}\n"
        "thermo_style custom step " + " ".join(f"c_full[{full_index(k)}] c_some[{n + 1}]" for n, k in enumerate(KEYS)))
for np in (1, 2):
    r, t = run(WALLS, both, np)
    if checks.check(bool(t), f"{np} rank(s): compute values beside the full layout ({r.errors()[:1]})"):
        cols = list(t)[1:]
        same = all(repr(t[cols[2 * n]]) == repr(t[cols[2 * n + 1]]) for n in range(len(KEYS)))
        checks.check(same, f"{np} rank(s): c_some[n] of `values {' '.join(KEYS)}` = the full layout's columns, at "
                           "every thermo step")
    full_map = ", ".join(f"c_full[{n + 1}] {k}" for n, k in enumerate(harness.columns.diss_vector_keys()[:2]))  # noqa
    checks.check("compute dissipation some: vector of 6 values (keyword values):" in r.output and
                 "c_some[3] mu7_std," in r.output and full_map + "," in r.output, "the log has both key maps")

# fix pressure/wall values, reordered, against the full layout of another run of the same cell (2 ranks)
r_re, t_re = run(REORDERED, "compute d flow dissipation wall walls every 5\nthermo_style custom step "
                 f"f_walls[1] f_walls[2] f_walls[3] c_d[{D('gammadot_wall')}]", np=2)
r_full2, t_full2 = run(WALLS, "compute d flow dissipation wall walls every 5\nthermo_style custom step "
                       f"f_walls[{W('gammadot')}] f_walls[{W('vx')}] f_walls[{W('gap')}] c_d[{D('gammadot_wall')}]",
                       np=2)
if checks.check(bool(t_full2) and bool(t_re), f"fix values runs (2 ranks) ({r_re.errors()[:1]})"):
    a, b = (list(t.values())[1:] for t in (t_full2, t_re))
    checks.check(repr(a[:3]) == repr(b[:3]), "f_walls[1..3] of `values gammadot vx gap ...` = the full layout's "
                                             "gammadot, vx, gap")
    checks.check(repr(a[3]) == repr(b[3]), f"the compute's gammadot_wall is read by key from a reordered wall fix "
                                           f"({a[3][-1]} and {b[3][-1]})")
    advice = [[l for l in x.output.splitlines() if l.startswith("compute dissipation: dt ")] for x in (r_full2, r_re)]
    checks.check(advice[0] and advice[0] == advice[1], f"the same time-step advice ({advice[1][:1]})")
    checks.check("fix pressure/wall walls: vector of 14 values (keyword values):" in r_re.output and
                 "f_walls[1] gammadot, f_walls[2] vx," in r_re.output, "the fix's key map of keyword values")
# a few values: fewer than 14 keys is still the wall fix
r, t = run(WALLS + " values gap", "compute d flow dissipation wall walls every 5\nthermo_style custom step f_walls[1] "
           f"c_d[{D('samples')}]")
checks.check(bool(t) and t[list(t)[1]][-1] > 0, f"a wall fix with `values gap` (one key) is a wall fix for "
                                                f"keyword wall ({r.errors()[:1]})")
for extra, want in (("values nosuch", "keyword 'values': unknown key 'nosuch'"),
                    ("values gap gap", "keyword 'values': key 'gap' is listed twice")):
    r, _ = run(WALLS + " " + extra, "")
    checks.check(r.returncode != 0 and any("fix pressure/wall" in e and want in e for e in r.errors()),
                 f"fix pressure/wall {extra}: ERROR naming it ({r.errors()[:1]})")
checks.done()
