"""fix pressure/wall servo: the time-averaged normal stress that the grains
exert on the servo wall equals the target P within 1 % in steady shear (its
block standard error at most 0.5 %, half of that), and
the wall settles after a 2x step in P without growing oscillation.

The wall stress is measured by LIGGGHTS itself (`compute reduce sum fy` over
the top wall grains, averaged every step by `fix ave/time`), not by the fix.

    test_wall_servo.py steady I      (I = 0.01 or 0.3)
    test_wall_servo.py step
"""
import sys

import cells
import harness

# Small cell: 600 grains, flowing layer ~6 d~ (cell ~10 d~ high), the paper's stiffness 1e4
# (shared packing, cells.SERVO).
CELL = cells.SERVO

MEASURE = """
compute fyt top reduce sum fy
variable sig_lig equal c_fyt/(lx*lz)
variable ratio equal f_walls[${col_wall_sigma_top}]/v_sig_lig
"""


def steady(I, checks):
    stiff, settle, window = (1e4, 1.0, 2.0) if I < 0.1 else (1e4, 5.0, 40.0)
    script = f"""
include ${{inputs}}/shear_params.lmp
include ${{inputs}}/shear_pack.lmp
include ${{inputs}}/shear_start.lmp
{MEASURE}
thermo_style custom step v_strain_now f_walls[${{col_wall_sigma_top}}] f_walls[${{col_wall_gap}}] v_sig_lig v_ratio
thermo_modify lost error norm no
thermo 5000
run ${{nshear}}
variable nwin equal ceil({window}/{settle}*${{nshear}}/10)*10
variable nblk equal ${{nwin}}/10
print "window nblk ${{nblk}}"
fix avg all ave/time 1 ${{nblk}} ${{nblk}} v_sig_lig f_walls[${{col_wall_sigma_top}}] f_walls[${{col_wall_gap}}] f_walls[${{col_wall_pressure}}]
thermo_style custom step v_strain_now f_walls[${{col_wall_sigma_top}}] v_sig_lig v_ratio f_avg[1] f_avg[2] f_avg[3] f_avg[4]
thermo_modify lost error norm no
thermo ${{nblk}}
run ${{nwin}}
"""
    res = harness.run(script, np=2, variables=dict(CELL, I=I, stiff=stiff, strain=settle), timeout=1500)
    if not checks.check(res.returncode == 0, f"I={I}: run completed ({res.errors()[:1]})"):
        return
    tabs = res.runs()
    shear = res.runs("step v_strain_now sigma_top v_sig_lig v_ratio f_avg[1] f_avg[2] f_avg[3] f_avg[4]".split())[-1]
    # fix ave/time writes a mean of the nblk steps before each multiple of nblk
    # (absolute step numbers); the first multiple in the run has no complete block.
    nblk = res.printed("window")["nblk"]
    rows = [(st, a, b) for st, a, b in zip(shear["step"], shear["f_avg[1]"], shear["f_avg[2]"])
            if st % nblk == 0 and a != 0.0]
    blocks = [a for _, a, _ in rows]
    fix_blocks = [b for _, _, b in rows]
    P = shear["f_avg[4]"][-1]
    mean, err = harness.block_mean_error(blocks, nblocks=len(blocks))
    print(f"I={I}: <sigma_yy>/P = {mean / P:.5f} +- {err / P:.5f} (block std error), "
          f"window {window} strain after {settle}, blocks {['%.4f' % (b / P) for b in blocks]}")
    checks.check(abs(mean / P - 1.0) < 0.01, f"I={I}: |<sigma_yy>/P - 1| = {abs(mean / P - 1):.4f} < 0.01")
    checks.check(err / P <= 0.005, f"I={I}: its block standard error {err / P:.5f} <= 0.005 (half the tolerance)")
    rel = max(abs(a - b) / abs(b) for a, b in zip(fix_blocks, blocks))
    checks.check(rel < 1e-9, f"I={I}: fix column [1] equals LIGGGHTS' own wall force sum / area (max rel diff {rel:.2e})")
    ratios = [row[-1] for row in zip(*tabs[-2].values())] + shear["v_ratio"]
    checks.check(all(abs(r - 1) < 1e-9 for r in ratios), f"I={I}: same at every thermo line ({len(ratios)} lines)")


def step(checks):
    # Static packing (no shear) at P, then the target jumps to 2P. The gap
    # must settle to its new value without growing oscillation.
    script = """
include ${inputs}/shear_params.lmp
include ${inputs}/shear_pack.lmp
variable P2 equal 2*${P}
variable s0 equal step
variable ptarget equal ${P}*(1+(step>${s0}))
variable tnow equal (step-${s0})*${dt}/${tP}
unfix walls
fix walls all pressure/wall bottom bot top top pressure v_ptarget vx 0.0
thermo_style custom step v_tnow f_walls[${col_wall_sigma_top}] f_walls[${col_wall_pressure}] f_walls[${col_wall_gap}] f_walls[${col_wall_vy}]
thermo_modify lost error norm no
thermo 50
run $(ceil(60*v_tP/v_dt))
"""
    res = harness.run(script, np=2, variables=dict(CELL, stiff=1e4), timeout=1500)
    if not checks.check(res.returncode == 0, f"pressure step: run completed ({res.errors()[:1]})"):
        return
    t = res.runs("step v_tnow sigma_top pressure gap vy".split())[-1]
    time, gap, sig, target = t["v_tnow"], t["gap"], t["sigma_top"], t["pressure"]
    P = target[0]
    final = [g for tt, g in zip(time, gap) if tt > 40]
    g_end = sum(final) / len(final)
    g0 = gap[0]
    dg = g_end - g0
    checks.check(dg < 0, f"pressure step: the gap shrinks ({g0:.6e} -> {g_end:.6e})")
    dev = [abs(g - g_end) for g in gap]
    # settle time: last time the gap is more than 5 % of the change away from its final value
    settle = max((tt for tt, dv in zip(time, dev) if dv > 0.05 * abs(dg)), default=0.0)
    print(f"pressure step P -> 2P: gap change {dg:.3e} m, settles within 5 % in {settle:.2f} t_P")
    checks.check(settle < 30, f"pressure step: settles within 5 % of the gap change in {settle:.2f} t_P < 30 t_P")
    overshoot = max(g0 + dg - g for g in gap) / abs(dg) if dg < 0 else 0.0
    print(f"pressure step: overshoot beyond the final gap {overshoot:.3f} of the change")
    # no growing oscillation: the largest deviation in successive 1 t_P windows
    # (first 10 t_P, where any ringing would be) does not grow
    amps = []
    for w in range(0, 10):
        seg = [dv for tt, dv in zip(time, dev) if w <= tt < w + 1]
        amps.append(max(seg))
    print("max |gap - final| per 1 t_P window / |change|:", ["%.3f" % (a / abs(dg)) for a in amps])
    checks.check(all(amps[k + 1] <= amps[k] * 1.05 + 0.01 * abs(dg) for k in range(len(amps) - 1)),
                 "pressure step: oscillation amplitude does not grow from window to window")
    late = [s for tt, s in zip(time, sig) if tt > 40]
    m = sum(late) / len(late)
    print(f"pressure step: <sigma_yy> over 40-60 t_P = {m / (2 * P):.4f} x 2P (thermo samples every 50 steps)")
    checks.check(abs(m / (2 * P) - 1) < 0.01, "pressure step: the new pressure is held within 1 %")


if __name__ == "__main__":
    checks = harness.Checks("test_wall_servo " + " ".join(sys.argv[1:]))
    if sys.argv[1] == "steady":
        steady(float(sys.argv[2]), checks)
    else:
        step(checks)
    checks.done()
