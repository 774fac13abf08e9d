"""LAMMPS' own granular examples (Debian's lammps-examples package,
/usr/share/doc/lammps-examples/examples) run on lammps-friction with compute
dissipation added at the end: does it run, which laws and walls does it
count, and does the energy balance of the grains close?

    tools/friction lammps-examples [--cap STEPS] [--window STEPS] [--only a,b] [--out docs/lammps-examples.md]

Each example's directory is copied to runs/lammps-examples/<name>/ (--work)
and its input run as its author wrote it, except that every `run N` is cut to
at most --cap steps (as `tools/friction tutorials` does). Then the tool
appends a measurement window of --window steps: the fix pour insertions still
defined are unfixed (a window needs a fixed set of grains), and

    compute tut_d all dissipation start <next step> every 1 check_forces yes

The balance is that of `tools/friction tutorials` (tutorials.window_balance):

    E = KE_trans + KE_rot - sum m g.x_unwrapped + last_elastic + last_wg_elastic
    residual = (Delta E + W_contacts - W_walls_in) / W_contacts,

with g the last `fix gravity` of the script (styles vector, spherical, chute,
evaluated by LAMMPS from the script's own arguments and variables as fix
gravity does, 2d included) and unwrapped positions (compute property/atom xu
yu zu: the chute runs in a periodic box). Examples whose law or fixes the compute refuses are listed
with its ERROR, which must name them. A script with a variable of `elapsed`
(granular/in.pour.drum turns its drum by it) is measured in its own last run
instead, the measurement set up just before it: an appended run would restart
`elapsed` and jump the drum. When grains leave the box in the
window (granregion.funnel drains), the balance is that of the window's steps
before the first one leaves. Prints a table (and writes it with --out)."""
import argparse
import os
import re
import shutil
import subprocess
import time

from . import columns as column_list
from .engine import DEFAULT_LAUNCHER, LAMMPS_EXE, ROOT, environment, run
from .errors import FrictionError
from .tutorials import THERMO_KEYS, cap_runs, columns, run_cases, window_balance, write_table

EXAMPLES = "/usr/share/doc/lammps-examples/examples"
# name: (directory, input file): the granular inputs of lammps-examples 20220106
CASES = {
    "pour": ("pour", "in.pour"),
    "pour.2d": ("pour", "in.pour.2d"),
    "pour.2d.molecule": ("pour", "in.pour.2d.molecule"),
    "rigid.gravity": ("rigid", "in.rigid.gravity"),
    "granregion.box": ("granregion", "in.granregion.box"),
    "granregion.mixer": ("granregion", "in.granregion.mixer"),
    "granregion.funnel": ("granregion", "in.granregion.funnel"),
    "pour.flatwall": ("granular", "in.pour.flatwall"),
    "pour.drum": ("granular", "in.pour.drum"),
    "multi.granular": ("multi", "in.granular"),
    "multi.powerlaw": ("multi", "in.powerlaw"),
}
# the examples the compute refuses, and what its ERROR must name
REFUSED = {
    "pour.2d.molecule": "(rigid/small): rigid bodies",
    "rigid.gravity": "(rigid/small): rigid bodies",
    # a triclinic box sheared by fix deform under fix nph/sphere (the barostat's work is not a contact's)
    "multi.granular": "does not support triclinic boxes",
    "multi.powerlaw": "does not support triclinic boxes",
}
# counted, with a WARNING that says why the balance cannot close to --check:
# (the WARNING's words, the bound its residual is checked against instead, or None)
CAVEATS = {
    "granregion.mixer": ("moves through its sub-regions", None),  # LAMMPS' own law sees the blades at rest
    # its delete_atoms group is dynamic, `every 10000`, never evaluated: 960 grains stay above the drum and fall in
    # through its lid and cap, each wall contact starting at up to a radius of overlap (wg_entry_power counts
    # their energy); these violent contacts leave a residual first order in dt, at dt, dt/2, dt/4: +8.1e-2,
    # +3.4e-2, +1.8e-2 (+88 % without the channel; -7.9e-3 at dt with those grains deleted)
    "pour.drum": ("formed inside a region wall", 0.1),
}

WINDOW = """
# ---- appended by `tools/friction lammps-examples`: the energy balance of the grains over a window
{unfix}variable tut_gx equal {gx}
variable tut_gy equal {gy}
variable tut_gz equal {gz}
compute tut_xu all property/atom xu yu zu
variable tut_pe atom -mass*(v_tut_gx*c_tut_xu[1]+v_tut_gy*c_tut_xu[2]+v_tut_gz*c_tut_xu[3])
compute tut_pe all reduce sum v_tut_pe
compute tut_ke all ke
compute tut_rot all erotate/sphere
compute tut_d all dissipation start {start} every 1 check_forces yes
variable tut_e equal c_tut_ke+c_tut_rot+c_tut_pe+c_tut_d[{last_elastic}]+c_tut_d[{last_wg_elastic}]
variable tut_w equal {work}
variable tut_in equal {wall_input}
variable tut_dt equal dt
thermo_style custom step atoms v_tut_dt c_tut_d[{samples}] v_tut_e v_tut_w v_tut_in c_tut_d[{nc}] c_tut_d[{wg_nc}]
thermo_modify norm no lost ignore format float %.15g
thermo {thermo_every}
{runs}"""
assert len(THERMO_KEYS) == 9  # the thermo_style above


def gravity(script):
    """The last `fix ID group gravity MAG STYLE ...` of the script as three
    LAMMPS equal-style expressions (the acceleration's components, as
    FixGravity::set_acceleration computes them; its arguments are copied, so
    LAMMPS substitutes the script's variables); zeros without one."""
    found = re.findall(r"^\s*fix\s+\S+\s+\S+\s+gravity\s+(.*?)\s*(?:#.*)?$", script, re.M)
    if not found:
        return ("0", "0", "0")
    words = found[-1].replace("&", " ").split()
    mag, style, args = words[0], words[1], words[2:]
    two_d = re.search(r"^\s*dimension\s+2\b", script, re.M) is not None
    rad = "PI/180*"
    if style in ("chute", "spherical"):
        phi, theta = ("0", f"(180-({args[0]}))") if style == "chute" else (f"({args[0]})", f"({args[1]})")
        if two_d:
            g = (f"sin({rad}{theta})", f"cos({rad}{theta})", "0")
        else:
            g = (f"sin({rad}{theta})*cos({rad}{phi})", f"sin({rad}{theta})*sin({rad}{phi})", f"cos({rad}{theta})")
    elif style == "vector":
        x, y, z = (f"({a})" for a in args[:3])
        norm = f"sqrt({x}*{x}+{y}*{y})" if two_d else f"sqrt({x}*{x}+{y}*{y}+{z}*{z})"
        g = (f"{x}/{norm}", f"{y}/{norm}", "0" if two_d else f"{z}/{norm}")
    else:
        raise FrictionError(f"fix gravity style '{style}' is not one the tool evaluates (vector, spherical, chute)")
    return tuple(f"({mag})*{c}" for c in g)


def active_pours(script):
    """The fix pour IDs still defined at the end of the script."""
    active = []
    for m in re.finditer(r"^\s*(fix\s+(\S+)\s+\S+\s+pour\b|unfix\s+(\S+))", script, re.M):
        if m.group(2):
            active.append(m.group(2))
        elif m.group(3) in active:
            active.remove(m.group(3))
    return active


def scale_timestep(script, factor):
    """Every `timestep` command followed by one that multiplies it by factor
    (LAMMPS evaluates $(dt*factor) after the script's own value and variables)."""
    if factor == 1.0:
        return script
    return re.sub(r"^(\s*timestep\s+.*)$", lambda m: f"{m.group(1)}\ntimestep $(dt*{factor!r})", script, flags=re.M)


def run_case(name, cap, window, exe, env, timeout, work_root, dt_scale=1.0, np=1):
    d, inp = CASES[name]
    src = os.path.join(EXAMPLES, d)
    work = os.path.join(work_root, name)
    shutil.rmtree(work, ignore_errors=True)
    shutil.copytree(src, work)
    script = open(os.path.join(src, inp)).read()
    cols = columns()
    gx, gy, gz = gravity(script)
    unfix = "".join(f"unfix {i}\n" for i in active_pours(script))
    capped = scale_timestep(cap_runs(script, cap), dt_scale)
    every = max(1, window // 200)
    fields = dict(gx=gx, gy=gy, gz=gz, thermo_every=every, **cols)
    if re.search(r"\belapsed\b", script):
        # a variable of `elapsed` (steps since the run began) restarts with every
        # run: runs appended here would jump it (a rotating region's angle: a
        # spike of its wall velocity). The window is then the script's last run:
        # the measurement is set up before it, starting at a thermo step.
        lines = capped.splitlines(keepends=True)
        last = max(k for k, line in enumerate(lines) if re.match(r"^\s*run\s", line))
        setup = WINDOW.format(unfix="", start=f"$((floor(step/{every})+1)*{every})", runs="", **fields)
        text = "".join(lines[:last]) + setup + "".join(lines[last:])
    else:
        text = capped + WINDOW.format(unfix=unfix, start="$(step+1)", runs=f"run 1\nrun {window}\n", **fields)
    with open(os.path.join(work, "in.example"), "w") as f:
        f.write(text)
    t0 = time.time()
    try:
        rc, out = run(exe, ["-in", "in.example", "-log", "log.example"], np=np, launcher="" if np == 1 else DEFAULT_LAUNCHER,
                      cwd=work, env=env, timeout=timeout)
    except subprocess.TimeoutExpired:
        return dict(name=name, result=f"timeout after {timeout} s")
    elapsed = time.time() - t0
    joined = script.replace("&\n", " ")
    law = re.findall(r"^\s*pair_style\s+(.*?)\s*(?:#.*)?$", joined, re.M)
    walls = sorted(set(re.findall(r"^\s*fix\s+\S+\s+\S+\s+(wall/gran(?:/region)?)\s+(\S+)", joined, re.M)))
    words = law[-1].split() if law else ["?"]
    row = dict(name=name, law=" ".join(words[:2]) if words[0].startswith("hybrid") else words[0],
               walls=", ".join(f"{w} {s}" for w, s in walls) or "-", time=f"{elapsed:.0f} s")
    errors = [line for line in out.splitlines() if line.startswith("ERROR")]
    warns = sorted({line[:400] for line in out.splitlines() if "WARNING: compute dissipation" in line})
    if rc != 0 or errors:
        row["result"] = "stops: " + (errors[0][:200] if errors else f"exit {rc}")
        return row
    log = open(os.path.join(work, "log.example"), errors="replace").read()
    if not window_balance(log, row, before_losses=True):
        return row
    for w in sorted({short_warning(w) for w in warns}):
        row["result"] += "; " + w
    return row


def short_warning(line):
    """A compute dissipation WARNING line as the table shows it."""
    text = line.split("WARNING: compute dissipation: ", 1)[-1]
    if "fills a solid fraction of only" in text:
        return "WARNING: no layer keyword (V = the box: phi, Z, mu are not the scene's)"
    m = re.match(r"check_forces: not checked: (fix \S+ \(\S+\))", text)
    if m:
        return f"WARNING: check_forces not checked ({m.group(1)} adds forces before the sample)"
    m = re.match(r"in this run (\d+) grain-wall contacts .*formed with the grain's centre outside", text)
    if m:
        return (f"WARNING: {m.group(1)} wall contacts formed inside a region wall (grains entered it from outside; "
                "their energy in wg_entry_power)")
    if text.startswith("the timestep"):
        return "WARNING: " + text.split(":")[0]
    return "WARNING: " + text


def add_parser(sub):
    ap = sub.add_parser("lammps-examples", help="LAMMPS' own granular examples with compute dissipation added",
                        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--cap", type=int, default=20000, help="steps at most per run command of the example")
    ap.add_argument("--window", type=int, default=2000, help="steps of the measurement window")
    ap.add_argument("--only", default=None, help="comma-separated example names (default: all)")
    ap.add_argument("--timeout", type=int, default=1800, help="seconds per example")
    ap.add_argument("--out", default=None, help="write the table (markdown) here")
    ap.add_argument("--dt-scale", type=float, default=1.0,
                    help="multiply every timestep of the examples by this (the residual's order in dt)")
    ap.add_argument("--np", type=int, default=1, help="MPI ranks per example (the launcher of engine.py)")
    ap.add_argument("--work", default=os.path.join(ROOT, "runs", "lammps-examples"), help="where the copies run")
    ap.add_argument("--check", type=float, default=None, metavar="TOL",
                    help="exit 1 unless every counted example's balance closes within TOL (relative) or carries its "
                         "known WARNING, and every refused one stops with an ERROR naming what it refuses")


def main(a, out):
    if not os.path.isdir(EXAMPLES):
        raise FrictionError(f"{EXAMPLES} is missing (Debian's package lammps-examples installs it)")
    env, exe = environment(), LAMMPS_EXE
    names = a.only.split(",") if a.only else list(CASES)
    rows = run_cases(names, CASES, "example",
                     lambda n: run_case(n, a.cap, a.window, exe, env, a.timeout, a.work, a.dt_scale, a.np))
    scale = (f" --dt-scale {a.dt_scale}" if a.dt_scale != 1 else "") + (f" --np {a.np}" if a.np != 1 else "")
    write_table(rows, f"LAMMPS' granular examples on lammps-friction with compute dissipation (`tools/friction "
                f"lammps-examples --cap {a.cap} --window {a.window}{scale}`): mean contacts nc (pair) and wg_nc (fix "
                "wall/gran) over the window, the window's contact work W, the walls' input W_in (wg_power_in + wg_entry_power), Delta E (the example's "
                "energy unit), residual (Delta E + W - W_in) / W.", a.out)
    if a.check is None:
        return 0
    bad = []
    for r in rows:
        refused, caveat = REFUSED.get(r["name"]), CAVEATS.get(r["name"])
        if refused:
            if not (r["result"].startswith("stops: ERROR: compute dissipation") and refused in r["result"]):
                bad.append(f"{r['name']}: expected the ERROR naming {refused}")
        elif caveat:
            words, bound = caveat
            if words not in r["result"]:
                bad.append(f"{r['name']}: expected the WARNING '{words}' ({r['result'][:120]})")
            elif bound is not None and (r.get("residual") is None or abs(r["residual"]) > bound):
                bad.append(f"{r['name']}: residual {r.get('residual')} beyond its bound {bound}")
        elif r.get("residual") is None:
            bad.append(f"{r['name']}: no balance ({r['result'][:120]})")
        elif abs(r["residual"]) > a.check:
            bad.append(f"{r['name']}: |residual| {abs(r['residual']):.2e} > {a.check}")
    for b in bad:
        print("FAIL", b)
    print(f"friction lammps-examples --check {a.check}: {len(rows) - len(bad)} passed, {len(bad)} failed")
    return 1 if bad else 0
