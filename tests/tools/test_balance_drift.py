"""studies/hurley2015/balance_drift.py: a momentum residual that relaxes, r(t) = 10 % e^(-t/20 t_P),
reads span by span as the mean of r over each span (to round-off: the walls'
normal stress equals the bulk's, so r_momentum = r_shear), the spans tile
the run, and a constant residual reads the same in every span."""
import math
import os
import tempfile

import balance_drift as bd

import commands
from checklist import Checklist

check = Checklist("test_balance_drift")


def blocks(residual, n=100, block_tP=2.0):
    out = []
    for i in range(n):
        t = (i + 0.5) * block_tP
        syx, syy = 400.0, 1000.0
        out.append(dict(wall_work=1.0, contact_work=1.0, d_kinetic=0.0, d_elastic=0.0, wall_sigma=syy,
                        wall_shear=syx * (1 + residual(t)), sigma_yx_total=syx, sigma_yy_total=syy, diss=1.0,
                        stick_power=0.0, gdot_v=1.0 / (0.4 * syy), sigma_yx=syx, sigma_yy=syy))
    return out


def relax(t):
    return 0.10 * math.exp(-t / 20.0)


got = bd.spans(blocks(relax), 2.0, 40.0, 5)
check(len(got) == 5 and got[0][:2] == (0.0, 40.0) and got[-1][:2] == (160.0, 200.0),
      f"spans of 40 t_P tile 200 t_P ({[s[:2] for s in got]})")
worst = 0.0
for t0, t1, b in got:
    want = sum(relax((i + 0.5) * 2.0) for i in range(int(t0 / 2), int(t1 / 2))) / ((t1 - t0) / 2)
    worst = max(worst, abs(b["r_shear"] - want), abs(b["r_momentum"] - want))
check(worst < 1e-12, f"each span: the mean residual over it (largest deviation {worst:.1e})")
check(got[0][2]["r_momentum"] > 5 * got[2][2]["r_momentum"] > 0, "a relaxing residual falls from span to span")
const = bd.spans(blocks(lambda t: 0.02), 2.0, 40.0, 5)
check(all(abs(b["r_momentum"] - 0.02) < 1e-12 and abs(b["r_normal"]) < 1e-12 for _, _, b in const),
      "a constant residual of 2 %: the same in every span, r_normal 0")
check(len(bd.spans(blocks(relax, n=21), 2.0, 40.0, 5)) == 1, "a last span of 1 block is left out, not shown alone")
# misuse: one line naming the option or the directory, no traceback

with tempfile.TemporaryDirectory() as tmp:
    work = os.path.join(tmp, "ds1-fast")
    os.makedirs(os.path.join(work, "point_03"))
    for args, needle in (([work, "3"], "has 0 segments"), ([tmp, "3"], "give --preset"),
                         ([work, "3", "--preset", "bogus"], "--preset bogus: not one of"),
                         ([work, "3", "--span", "0"], "--span 0: give a positive"),
                         ([work, "3", "--span", "nan"], "--span nan: give a positive")):
        rc, out, err = commands.run(commands.study("balance_drift", *args))
        check(rc != 0 and "Traceback" not in err and needle in err, f"misuse {args[1:]}: {err.strip()}")
check.finish()
