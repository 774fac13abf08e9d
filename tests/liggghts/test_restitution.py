"""friction-restitution against LIGGGHTS itself: the same head-on collision of
two grains (same kn, gamma_n, dt, initial gap) run in LIGGGHTS at three impact
speeds; the restitution coefficients must agree within 0.2 % (the issue's
bound; both integrate the same law with the same scheme, so the expected
difference is round-off, and a mismatch of the law or the Verlet order shows
up at O(dt/t_c) ~ 1e-2).

`test_restitution.py bad_input` (CTest test_restitution_bad_input, no
LIGGGHTS run): every misuse of the tool's options stops with one
`ERROR: friction-restitution:` line that names the option as the user typed
it, with exit status 1 and no table on stdout; a time step too coarse for a
velocity is refused or warned about in the time-step guard's terms instead of
printing e > 1."""
import subprocess
import sys

import harness
from friction import engine as friction_env  # python/, on sys.path through harness

TOOL = friction_env.RESTITUTION
KN, RHO, D, GAP = 3.16e7, 2500.0, 1e-3, 2e-6

SCRIPT = """
units si
atom_style sphere
atom_modify map array
boundary f p p
newton off
communicate single vel yes
region box block -0.003 0.003 -0.002 0.002 -0.002 0.002 units box
create_box 1 box
create_atoms 1 single $(-0.5*v_D-0.5*v_GAP) 0 0 units box
create_atoms 1 single $(0.5*v_D+0.5*v_GAP) 0 0 units box
set group all diameter ${D}
set group all density ${RHO}
set atom 1 vx $(0.5*v_V)
set atom 2 vx $(-0.5*v_V)
{law}
pair_coeff * *
timestep ${DT}
neighbor $(0.2*v_D) bin
neigh_modify delay 0
fix integ all nve/sphere
variable gapnow equal x[2]-x[1]-${D}
thermo_style custom step v_gapnow
run ${NSTEPS}
print "collision e $((vx[2]-vx[1])/v_V) gap $(v_gapnow)"
"""


STIFFNESS_LAW = """fix m1 all property/global kn peratomtypepair 1 ${KN}
fix m2 all property/global kt peratomtypepair 1 $(v_KN/2)
fix m3 all property/global gamman peratomtypepair 1 ${GN}
fix m4 all property/global gammat peratomtypepair 1 0.0
fix m5 all property/global coefficientFriction peratomtypepair 1 0.3
pair_style gran model hertz/stiffness tangential history tangential_damping off"""
# hertz and hooke grains as LIGGGHTS' tutorials define them
MATERIAL_LAW = """fix m1 all property/global youngsModulus peratomtype ${Y}
fix m2 all property/global poissonsRatio peratomtype ${NU}
fix m3 all property/global coefficientRestitution peratomtypepair 1 ${COR}
fix m4 all property/global coefficientFriction peratomtypepair 1 0.3
fix m5 all property/global characteristicVelocity scalar ${VC}
pair_style gran model ${LAW} tangential history"""


def tool(*args):
    out = subprocess.run([TOOL, *map(str, args)], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                         text=True, errors="replace")
    if out.returncode != 0:
        raise RuntimeError(out.stdout)
    return out.stdout.splitlines()


# Two 1 mm glass-like grains at the scene's softer stiffness; dt = t_c/20 at 0.632 m/s.
BASE = ["--kn", KN, "--rho", RHO, "--d", D]
OK_DT = ["--dt", 3e-6]

# (what, arguments, strings the ERROR line must contain). Each must exit 1 and print no table.
BAD = [
    ("dt 0.48 t_c (e = 1.99 before)", BASE + ["--dt", 3e-5, "--gamman", 0, "--v", 0.632],
     ["keyword '--dt'", "0.4817 t_c at --v 0.632", "stability", "3.114e-06"]),
    ("dt 3 t_c (e = 945 before)", BASE + ["--dt", 3e-4, "--gamman", 0, "--v", 0.632], ["keyword '--dt'", "t_c"]),
    ("dt coarse at one --curve point", BASE + ["--dt", 2.5e-5, "--gamman", 0, "--curve", 0.05, 5, 4],
     ["keyword '--dt'", "--curve velocity"]),
    ("dt coarse at --v-ref", BASE + ["--dt", 3e-5, "--e", 0.5, "--v-ref", 0.632, "--v", 0.05],
     ["keyword '--dt'", "--v-ref 0.632"]),
    ("damping too strong for dt (e = 64 before)", BASE + OK_DT + ["--gamman", 1e12, "--v", 0.632],
     ["created energy", "--gamman 1e+12", "smaller --dt"]),
    ("absurd speed (blamed on --dt before)", BASE + OK_DT + ["--gamman", 0, "--v", 1e6],
     ["keyword '--v'", "--v 1e+06", "overlap"]),
    ("dt far too fine", BASE + ["--dt", 1e-12, "--gamman", 0, "--v", 0.632], ["keyword '--dt'", "too fine"]),
    ("gap too large", BASE + OK_DT + ["--gamman", 0, "--v", 0.632, "--gap", 100], ["keyword '--gap'"]),
    ("negative --e (said 'give exactly one' before)", BASE + OK_DT + ["--e", -0.5, "--v-ref", 0.632],
     ["keyword '--e'", "(0, 1)", "-0.5"]),
    ("--e 0", BASE + OK_DT + ["--e", 0, "--v-ref", 0.632], ["keyword '--e'", "(0, 1)"]),
    ("--e 1.5", BASE + OK_DT + ["--e", 1.5, "--v-ref", 0.632], ["keyword '--e'", "(0, 1)"]),
    ("--e without --v-ref", BASE + OK_DT + ["--e", 0.5], ["keyword '--v-ref'", "missing"]),
    ("--v-ref 0", BASE + OK_DT + ["--e", 0.5, "--v-ref", 0], ["keyword '--v-ref'", "> 0"]),
    ("--v-ref with --gamman", BASE + OK_DT + ["--gamman", 0, "--v-ref", 1, "--v", 1], ["keyword '--v-ref'"]),
    ("--gamman and --e", BASE + OK_DT + ["--gamman", 0, "--e", 0.5, "--v-ref", 1], ["'--gamman' and '--e'"]),
    ("neither --gamman nor --e", BASE + OK_DT + ["--v", 1], ["'--gamman' or '--e'", "missing"]),
    ("--d2 0 (taken as --d before)", BASE + ["--d2", 0] + OK_DT + ["--gamman", 0, "--v", 0.6],
     ["keyword '--d2'", "> 0"]),
    ("--kn -1 (named '--k_n' before)", ["--kn", -1, "--rho", RHO, "--d", D] + OK_DT + ["--gamman", 0, "--v", 0.6],
     ["keyword '--kn'", "> 0"]),
    ("--d -1 (named '--d_i' before)", ["--kn", KN, "--rho", RHO, "--d", -1] + OK_DT + ["--gamman", 0, "--v", 0.6],
     ["keyword '--d'", "> 0"]),
    ("--rho 0", ["--kn", KN, "--rho", 0, "--d", D] + OK_DT + ["--gamman", 0, "--v", 0.6], ["keyword '--rho'"]),
    ("--dt 0", BASE + ["--dt", 0, "--gamman", 0, "--v", 0.6], ["keyword '--dt'", "> 0"]),
    ("--gamman -1 (named '--gamma_n' before)", BASE + OK_DT + ["--gamman", -1, "--v", 0.6],
     ["keyword '--gamman'", ">= 0"]),
    ("--gap -1", BASE + OK_DT + ["--gamman", 0, "--v", 0.6, "--gap", -1], ["keyword '--gap'", ">= 0"]),
    ("--v 0", BASE + OK_DT + ["--gamman", 0, "--v", 0], ["keyword '--v'", "> 0"]),
    ("--v -1", BASE + OK_DT + ["--gamman", 0, "--v", -1], ["keyword '--v'", "> 0"]),
    ("--v nan", BASE + OK_DT + ["--gamman", 0, "--v", "nan"], ["keyword '--v'", "finite number"]),
    ("--v 1e400", BASE + OK_DT + ["--gamman", 0, "--v", "1e400"], ["keyword '--v'", "finite number"]),
    ("--v abc", BASE + OK_DT + ["--gamman", 0, "--v", "abc"], ["keyword '--v'", "'abc'"]),
    ("--v without value", BASE + OK_DT + ["--gamman", 0, "--v"], ["keyword '--v'", "missing value"]),
    ("no velocity (empty table before)", BASE + OK_DT + ["--gamman", 0], ["'--v' or '--curve'"]),
    ("--kn missing", ["--rho", RHO, "--d", D] + OK_DT + ["--gamman", 0, "--v", 1], ["keyword '--kn'", "missing"]),
    ("--dt missing", BASE + ["--gamman", 0, "--v", 1], ["keyword '--dt'", "missing"]),
    ("--kn twice", BASE + ["--kn", 5] + OK_DT + ["--gamman", 0, "--v", 1], ["keyword '--kn'", "twice"]),
    ("--curve VMAX < VMIN", BASE + OK_DT + ["--gamman", 0, "--curve", 1, 0.1, 5], ["keyword '--curve'"]),
    ("--curve N 2.5", BASE + OK_DT + ["--gamman", 0, "--curve", 0.1, 1, 2.5], ["keyword '--curve'"]),
    ("unknown keyword", BASE + OK_DT + ["--gamman", 0, "--v", 1, "--vv", 1], ["unknown keyword '--vv'"]),
    ("unknown law", ["--law", "hooke/hysteresis"] + BASE + OK_DT + ["--gamman", 0, "--v", 1],
     ["keyword '--law'", "hooke/hysteresis", "hertz/stiffness hertz hooke hooke/stiffness"]),
    ("--kn with --law hertz", ["--law", "hertz", "--Y", 5e7, "--nu", 0.3] + BASE + OK_DT + ["--cor", 0.5, "--v", 1],
     ["keyword '--kn'", "--law hertz"]),
    ("--Y missing with --law hertz", ["--law", "hertz", "--nu", 0.3, "--rho", RHO, "--d", D] + OK_DT +
     ["--cor", 0.5, "--v", 1], ["keyword '--Y'", "missing"]),
    ("--vchar missing with --law hooke", ["--law", "hooke", "--Y", 5e7, "--nu", 0.3, "--rho", RHO, "--d", D] + OK_DT +
     ["--cor", 0.5, "--v", 1], ["keyword '--vchar'", "missing"]),
    ("--cor 1.5", ["--law", "hertz", "--Y", 5e7, "--nu", 0.3, "--rho", RHO, "--d", D] + OK_DT + ["--cor", 1.5, "--v", 1],
     ["keyword '--cor'", "(0, 1]"]),
    ("--Y with the default law", BASE + OK_DT + ["--Y", 5e7, "--gamman", 0, "--v", 1],
     ["keyword '--Y'", "--law hertz/stiffness"]),
]


def run_tool(args):
    return subprocess.run([TOOL, *map(str, args)], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                          text=True, errors="replace")


def bad_input():
    checks = harness.Checks("test_restitution_bad_input")
    for what, args, needles in BAD:
        out = run_tool(args)
        lines = [l for l in out.stderr.splitlines() if l.startswith("ERROR: friction-restitution: ")]
        ok = (out.returncode == 1 and len(lines) == 1 and all(n in lines[0] for n in needles)
              and out.stdout == "")
        checks.check(ok, f"{what}: rc {out.returncode}, {lines[0] if lines else repr(out.stderr[-300:])}")
    # no internal field names leak (the core's d_i, d_j, k_n, gamma_n)
    leaked = [what for what, args, _ in BAD
              if any(f"'--{f}'" in run_tool(args).stderr for f in ("k_n", "d_i", "d_j", "gamma_n"))]
    checks.check(not leaked, f"no internal field names in the messages ({leaked})")
    # dt coarser than t_c/10 (0.29 t_c at 0.05 m/s) but stable: a WARNING in the guard's terms, e within 0.01 of 1
    out = run_tool(BASE + ["--dt", 3e-5, "--gamman", 0, "--v", 0.05])
    warn = [l for l in out.stderr.splitlines() if l.startswith("WARNING: friction-restitution: ")]
    rows = out.stdout.splitlines()[2:]
    checks.check(out.returncode == 0 and len(warn) == 1 and "coarser than t_c/10" in warn[0] and "t_c/20" in warn[0]
                 and len(rows) == 1 and abs(float(rows[0].split(",")[2]) - 1) < 0.01,
                 f"dt 0.29 t_c: warning '{warn[0] if warn else out.stderr}' and e {rows[0] if rows else None}")
    # the scene's resolution: no warning, e of an elastic collision within 1e-3 of 1
    out = run_tool(BASE + OK_DT + ["--gamman", 0, "--v", 0.632, "--d2", 1.2e-3])
    rows = out.stdout.splitlines()[2:]
    checks.check(out.returncode == 0 and out.stderr == "" and len(rows) == 1 and abs(float(rows[0].split(",")[2]) - 1) < 1e-3,
                 f"dt t_c/20: no warning ({out.stderr!r}), elastic e {rows[0] if rows else None}")
    checks.done()


def main():
    if sys.argv[1:] == ["bad_input"]:
        bad_input()
    checks = harness.Checks("test_restitution")
    dt = 3e-6  # t_c / 20 at 0.6 m/s: the scene's resolution
    gn = float(tool("--kn", KN, "--rho", RHO, "--d", D, "--dt", dt, "--e", 0.5, "--v-ref", 0.632)[0].split()[1])
    for v in (0.05, 0.632, 3.0):
        rows = tool("--kn", KN, "--rho", RHO, "--d", D, "--dt", dt, "--gamman", gn, "--v", v, "--gap", GAP)
        e_tool = float(rows[2].split(",")[2])
        tc = float(rows[2].split(",")[3])
        nsteps = int((GAP / v + 3 * tc) / dt) + 10
        res = harness.run(SCRIPT.replace("{law}", STIFFNESS_LAW),
                          variables=dict(KN=KN, RHO=RHO, D=D, GAP=GAP, V=v, GN=gn, DT=dt, NSTEPS=nsteps))
        got = res.printed("collision")
        ok = res.returncode == 0 and got.get("gap", -1) > 0
        e_lig = got.get("e", float("nan"))
        if v == 0.632:  # the inverse: the damping found for e = 0.5 gives 0.5 in LIGGGHTS
            checks.check(ok and abs(e_lig / 0.5 - 1) < 2e-3, f"inverse: LIGGGHTS e {e_lig:.6f} for target 0.5")
        checks.check(ok and abs(e_lig / e_tool - 1) < 2e-3,
                     f"v {v} m/s: e LIGGGHTS {e_lig:.6f} tool {e_tool:.6f} rel diff {e_lig / e_tool - 1:.2e} (< 2e-3)")
    # --law hertz and hooke (youngsModulus, poissonsRatio, coefficientRestitution, hooke's
    # characteristicVelocity): the tool's e against LIGGGHTS', and the inverse (--e)
    dt = 1e-6  # ~ t_c/60 for these 5e7 Pa grains
    for law in ("hertz", "hooke"):
        mat = ["--law", law, "--Y", 5e7, "--nu", 0.3, "--rho", RHO, "--d", D, "--dt", dt] + \
              (["--vchar", 0.5] if law == "hooke" else [])
        cor = float(tool(*mat, "--e", 0.6, "--v-ref", 0.632)[0].split()[1])
        for v, c in ((0.2, 0.5), (0.632, cor)):
            rows = tool(*mat, "--cor", c, "--v", v, "--gap", GAP)
            e_tool, tc = float(rows[2].split(",")[2]), float(rows[2].split(",")[3])
            nsteps = int((GAP / v + 3 * tc) / dt) + 10
            res = harness.run(SCRIPT.replace("{law}", MATERIAL_LAW),
                              variables=dict(Y=5e7, NU=0.3, COR=c, VC=0.5, LAW=law, RHO=RHO, D=D, GAP=GAP, V=v,
                                             DT=dt, NSTEPS=nsteps))
            got = res.printed("collision")
            e_lig = got.get("e", float("nan"))
            ok = res.returncode == 0 and got.get("gap", -1) > 0
            checks.check(ok and abs(e_lig / e_tool - 1) < 2e-3,
                         f"--law {law} --cor {c:.6f} v {v}: e LIGGGHTS {e_lig:.6f} tool {e_tool:.6f} "
                         f"rel diff {e_lig / e_tool - 1:.2e} (< 2e-3) {res.errors()[:1]}")
            if v == 0.632:
                checks.check(ok and abs(e_lig / 0.6 - 1) < 2e-3,
                             f"--law {law} inverse: --e 0.6 gives coefficientRestitution {cor:.6f}, LIGGGHTS e "
                             f"{e_lig:.6f}")
    checks.done()


if __name__ == "__main__":
    main()
