"""inputs/shear_checks.lmp: every bad -var value of inputs/in.shear stops the
script before any packing (no `in.shear: N ...` line, which shear_pack.lmp
prints first), with exit status != 0 and one `ERROR: in.shear: variable NAME
= VALUE: ...` line naming the variable and the allowed range. Values that are
not plain numbers (abc, PI, 2*3) cannot be named by a LIGGGHTS 3.8 script:
they must stop at the checks with LIGGGHTS' `Invalid Boolean syntax in if
command`, right after the `shear_checks:` line that lists every value, and
not be evaluated (PI and 2*3 would be, in an equal-style formula). The
settings the project uses (defaults, the sweep presets, the hard cases) must
pass."""
import os
import shutil
import signal
import subprocess
import tempfile
from concurrent.futures import ThreadPoolExecutor

import cells
import harness

from friction.sweep import config as cfg  # noqa: E402  (python/, on sys.path through harness)

SHEAR = "include ${inputs}/in.shear\n"
PARAMS = 'include ${inputs}/shear_params.lmp\nprint "params: kn ${kn} dt ${dt} L ${L} Lz ${Lz}"\n'

# (variable, value, strings the ERROR line must contain besides "variable NAME = VALUE")
BAD = [
    ("I", "-1", ["must be > 0"]), ("I", "0", ["must be > 0"]), ("I", "1e6", ["wall speed", "v*"]),
    ("N", "0", [">= 10"]), ("N", "-5", [">= 10"]), ("N", "5", [">= 10"]),
    ("N", "1e3", ["plain integer"]), ("N", "3000.5", ["plain integer"]), ("N", "60", ["cell would be", ">= 2 d"]),
    ("hd", "0", [">= 1"]), ("hd", "-3", [">= 1"]),
    ("d", "0", ["> 0"]), ("d", "-1e-3", ["> 0"]),
    ("spread", "-0.1", ["[0, 1)"]), ("spread", "1", ["[0, 1)"]),
    ("rho", "0", ["> 0"]), ("P", "0", ["> 0"]), ("P", "-1000", ["> 0"]),
    ("stiff", "0", [">= 10"]), ("stiff", "1", [">= 10"]),
    ("mu_p", "-0.1", [">= 0"]), ("mu_roll", "-0.1", [">= 0"]), ("gstar", "-1", [">= 0"]),
    ("zwidth", "-1", [">= 0"]), ("zwidth", "1", ["cell would be"]),
    ("strain", "0", ["> 0"]), ("strain", "-1", ["> 0"]),
    ("seed", "100", ["prime"]), ("seed", "20000", ["prime", "it is even"]),
    ("seed", "12345", ["prime", "divisor in [3, 33]"]), ("seed", "32452845", ["divisor in [3, 33]"]),
    ("seed", "100140049", ["divisor in [9987, 10017]"]),  # 10007^2: the divisor is the square root
    ("seed", "1e7", ["plain integer"]), ("seed", "3000000019", ["2^31"]),
    ("dtfrac", "0", ["(0, 0.3]"]), ("dtfrac", "0.5", ["(0, 0.3]"]), ("dtfrac", "0.28", ["0.24"]),
    ("tcomp", "0", ["> 0"]), ("trelax", "-1", [">= 0"]),
    ("wthick", "0", ["> 0"]), ("wthick0", "0", ["> 0"]), ("wthick0", "30", ["provisional walls"]),
    ("phi_pack", "0", ["(0, 0.74)"]), ("phi_pack", "0.8", ["(0, 0.74)"]), ("phi_dense", "0.74", ["(0, 0.74)"]),
    ("nthermo", "-1", [">= 0"]), ("nthermo", "1.5", ["plain integer"]),
    ("every", "0", [">= 1"]), ("every", "2.5", ["plain integer"]),
    ("np_pack", "0", [">= 1"]), ("np_dense", "0", [">= 1"]), ("np_pack", "1e4", ["plain integer"]),
]
NOT_NUMBERS = [("I", "abc"), ("P", "PI"), ("strain", "2*3"), ("N", "nan"), ("d", "1mm"), ("gstar", "")]

# settings in use: defaults, the sweep presets (at their extreme I), the hard cases' cells
GOOD = [dict(), dict(seed=15485863), dict(seed=2147483629)]
for name, p in cfg.PRESETS.items():
    for I in (1e-3, 1.0):
        GOOD.append(dict(N=p["N"], hd=p["hd"], stiff=p["stiff"], dtfrac=p["dtfrac"], I=I))
    if p.get("dtfrac_slow"):  # (quick: its coarser step, at the low-I end where it applies)
        GOOD.append(dict(N=p["N"], hd=p["hd"], stiff=p["stiff"], dtfrac=p["dtfrac_slow"], I=1e-3))
HARD = {k: v for k, v in cells.HARD.items() if k != "nthermo"}
GOOD += [dict(HARD, I=3.0), dict(HARD, I=1e-4, stiff=1e2), dict(HARD, zwidth=3), dict(HARD, wthick=0.6),
         dict(HARD, spread=0.5), dict(HARD, stiff=1e5, I=0.3, tcomp=8), dict(HARD, N=200, stiff=1e2),
         dict(dtfrac=0.1), dict(dtfrac=0.025), dict(gstar=0, mu_p=0), dict(N=600, hd=6, stiff=1e3, strain=0.3)]


def run(script, variables, timeout=60):
    """As harness.run on one rank (without mpirun); a run still going after `timeout` s has passed the checks and is
    packing (a failure here): its whole process group is killed."""
    workdir = tempfile.mkdtemp(prefix="friction-checks-")
    with open(os.path.join(workdir, "in.test"), "w") as f:
        f.write(script)
    # the executable alone (an MPI singleton, one rank): a third of mpirun's start-up time
    args = [os.path.abspath(harness.EXE), "-in", "in.test", "-log", "log.test",
            "-var", "inputs", os.path.abspath(harness.INPUTS)]
    for k, v in variables.items():
        args += ["-var", k, str(v)]
    p = subprocess.Popen(args, cwd=workdir, env=harness._ENV, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                         stdin=subprocess.DEVNULL, text=True, errors="replace", start_new_session=True)
    try:
        out, _ = p.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        os.killpg(p.pid, signal.SIGKILL)
        out, _ = p.communicate()
        out += "\n(timed out: still packing)"
    shutil.rmtree(workdir, ignore_errors=True)
    return harness.Result(p.returncode, out, workdir)


def main():
    c = harness.Checks("test_shear_checks")
    # every case is its own short process; two at a time (PROCESSORS 2), checked in order
    jobs = ([(SHEAR, {var: value}) for var, value, _ in BAD] + [(SHEAR, {var: value}) for var, value in NOT_NUMBERS] +
            [(SHEAR, dict(limitForce="abc"))] + [(PARAMS, v) for v in GOOD])
    with ThreadPoolExecutor(max_workers=int(os.environ.get("FRICTION_JOBS", "2"))) as pool:
        results = iter(list(pool.map(lambda job: run(*job), jobs)))
    for var, value, needles in BAD:
        res = next(results)
        errs = res.errors()
        ok = (res.returncode != 0 and "in.shear: N " not in res.output and len(errs) == 1
              and errs[0].startswith("ERROR: in.shear: variable") and f"{var} = {value}" in errs[0]
              and all(n in errs[0] for n in needles))
        c.check(ok, f"-var {var} {value}: rc {res.returncode}, before packing, {errs[:1]}")
    for var, value in NOT_NUMBERS:
        res = next(results)
        lines = [l for l in res.output.splitlines() if l.startswith(("shear_checks:", "ERROR"))]
        ok = (res.returncode != 0 and "in.shear: N " not in res.output and len(lines) == 2
              and lines[0].startswith("shear_checks:") and f" {var} {value} " in lines[0]
              and lines[1].startswith("ERROR: Invalid Boolean syntax in if command"))
        c.check(ok, f"-var {var} '{value}': rc {res.returncode}, stopped at the checks: {lines[-1:]}")
    res = next(results)
    c.check(res.returncode != 0 and any("limitForce" in e for e in res.errors()) and "Step" not in res.output,
            f"-var limitForce abc: LIGGGHTS' pair style names it before insertion ({res.errors()[:1]})")
    for v in GOOD:
        res = next(results)
        c.check(res.returncode == 0 and "params: kn" in res.output, f"accepted: {v or 'defaults'} ({res.errors()[:1]})")
    c.done()


if __name__ == "__main__":
    main()
