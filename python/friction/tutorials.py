"""LIGGGHTS' own tutorials (Debian's liggghts package, examples/LIGGGHTS/
Tutorials_public) run unmodified on liggghts-friction with compute dissipation
added at the end: does it run, which walls and laws does it count, and does
the energy balance of the grains close?

    tools/friction tutorials [--cap STEPS] [--window STEPS] [--only a,b] [--out results/tutorials.md]

Each tutorial is copied to runs/tutorials/<name>/ (--work) and run as its author wrote
it, except that every `run N` is cut to at most --cap steps (the tool's
budget; `run N upto` to at most cap times the run's position) and its `print`/`dump` lines stay. Then the tool appends
a measurement window of --window steps to the script:

    compute d all dissipation start <next step> every 1

and evaluates, from LIGGGHTS' own computes (ke, erotate/sphere, the potential
of fix gravity as sum m g.x) and the compute's columns, the energy balance of
the grains over the window:

    E = KE_trans + KE_rot - sum m g.x + last_elastic + last_wg_elastic
    residual = (Delta E + W_contacts - W_walls_in) / W_contacts,
    W_contacts = integral of the contact work (columns.CONTACT_WORK and
                 WALL_CONTACT_WORK: diss + stick_power + roll_spring_power,
                 the same of the walls) dt,
    W_walls_in = integral of columns.WALL_INPUT dt: wg_power_in (moving
                 meshes, shearing walls) + wg_entry_power (LAMMPS region walls
                 entered from outside; 0 on LIGGGHTS).

The integrals are the compute's running means times the samples (every step:
right-endpoint sums). A window in which grains are inserted or deleted has no
balance (said as such). Scripts whose law the compute refuses are listed with
its ERROR. Prints a table (and writes it with --out)."""
import argparse
import os
import re
import shutil
import subprocess
import time

from . import columns as column_list
from .engine import EXE, ROOT, environment, run
from .errors import FrictionError

TUTORIALS = "/usr/share/doc/liggghts/examples/LIGGGHTS/Tutorials_public"
# name: (directory, input file); the granular tutorials that run in Debian's build
CASES = {
    "packing": ("packing", "in.packing"),
    "chute_wear": ("chute_wear", "in.chute_wear"),
    "conveyor": ("conveyor", "in.conveyor"),
    "movingMeshGran": ("movingMeshGran", "in.movingMeshGran"),
    "meshGran": ("meshGran", "in.meshGran"),
    "insert_stream": ("insert_stream", "in.insert_stream"),
    "heatTransfer_1": ("heatTransfer_1", "in.heatGran"),
    "contactModels": ("contactModels", "in.newModels"),
    "cohesion": ("cohesion", "in.cohesion"),
    "hysteresis": ("hysteresis", "in.hysteresis"),
}

# the tutorials whose law the compute refuses, and the model its ERROR must name
REFUSED = {}  # (cohesion sjkr and hooke/hysteresis are counted since issue 26)

WINDOW = """
# ---- appended by `tools/friction tutorials`: the energy balance of the grains over a window
variable tut_pe atom -mass*({gx}*x+{gy}*y+{gz}*z)
compute tut_pe all reduce sum v_tut_pe
compute tut_ke all ke
compute tut_rot all erotate/sphere
compute tut_d all dissipation start $(step+1) every 1 check_forces yes
variable tut_e equal c_tut_ke+c_tut_rot+c_tut_pe+c_tut_d[{last_elastic}]+c_tut_d[{last_wg_elastic}]
variable tut_w equal {work}
variable tut_in equal {wall_input}
variable tut_dt equal dt
thermo_style custom step atoms v_tut_dt c_tut_d[{samples}] v_tut_e v_tut_w v_tut_in c_tut_d[{nc}] c_tut_d[{wg_nc}]
thermo_modify norm no lost ignore format float %.15g
thermo {window}
run 1
run {window}
"""
THERMO_KEYS = ["step", "atoms", "dt", "samples", "E", "W", "P", "nc", "wg_nc"]


def columns():
    """WINDOW's fields: the c_tut_d[n] of the columns it prints, and its
    rates work (the contacts' work) and wall_input (what the walls put in)."""
    keys = ("nc", "wg_nc", "samples", "last_elastic", "last_wg_elastic") + \
        column_list.CONTACT_WORK + column_list.WALL_CONTACT_WORK + column_list.WALL_INPUT
    cols = {k: column_list.diss_index(k) for k in keys}
    rate = lambda keys: "+".join(f"c_tut_d[{cols[k]}]" for k in keys)  # noqa: E731
    return dict(cols, work=rate(column_list.CONTACT_WORK + column_list.WALL_CONTACT_WORK),
                wall_input=rate(column_list.WALL_INPUT))


def gravity(script):
    """fix ID group gravity G vector x y z (the tutorials' form) -> g vector."""
    m = re.search(r"^\s*fix\s+\S+\s+\S+\s+gravity\s+(\S+)\s+vector\s+(\S+)\s+(\S+)\s+(\S+)", script, re.M)
    if not m:
        return (0.0, 0.0, 0.0)
    g, x, y, z = (float(v) for v in m.groups())
    norm = (x * x + y * y + z * z) ** 0.5
    return (g * x / norm, g * y / norm, g * z / norm)


def window_balance(log, row, before_losses=False):
    """The window's energy balance from a log written by WINDOW's thermo lines
    (the tutorials' and tools/friction lammps-examples'): fills row with nc,
    wg_nc, work, power_in, dE, result and residual (None when there is no
    balance); False if the log has no window rows (row["result"] says so).
    before_losses: when the grains' number changes in the window, the balance
    up to the last thermo row before the change (the compute's columns are
    running means: each row gives the integrals up to its step), said so."""
    tail = log[log.rfind("thermo_style custom step atoms v_tut_dt"):]
    rows = [dict(zip(THERMO_KEYS, map(float, r))) for r in (line.split() for line in tail.splitlines())
            if len(r) == len(THERMO_KEYS) and re.fullmatch(r"\d+", r[0])]
    first = [r for r in rows if r["samples"] == 1]  # the end of `run 1`: the first sample
    if not first or rows[-1]["samples"] < 2:
        row["result"] = "no window rows in the log"
        return False
    start, end = first[0], rows[-1]
    n1, n2 = int(start["atoms"]), int(end["atoms"])
    prefix = ""
    if before_losses and n1 != n2:
        cut = next((k for k, r in enumerate(rows) if r["step"] > start["step"] and int(r["atoms"]) != n1), len(rows))
        same = [r for r in rows[:cut] if r["step"] >= start["step"]]
        if len(same) >= 2 and same[-1]["samples"] >= 2:
            end, n2 = same[-1], n1
            prefix = (f"over the first {end['samples']:.0f} steps, before grains left or entered "
                      f"({n1} -> {int(rows[cut]['atoms'])} at step {rows[cut]['step']:.0f}): ")
    samples = end["samples"]
    w = (end["W"] * samples - start["W"]) * end["dt"]  # samples 2 .. N: the window's steps
    p_in = (end["P"] * samples - start["P"]) * end["dt"]
    de = end["E"] - start["E"]
    row.update(nc=f"{end['nc']:.3g}", wg_nc=f"{end['wg_nc']:.3g}", work=f"{w:.3g}", power_in=f"{p_in:.3g}",
               dE=f"{de:.3g}", atoms_constant=n1 == n2, _dE=de, _W=w, _P=p_in)
    if n1 != n2:
        row["result"] = f"grains inserted or lost in the window ({n1} -> {n2}): no balance"
    elif w <= 0:
        row["result"] = "no contact work in the window: no balance"
    else:
        row["result"] = f"{prefix}residual {(de + w - p_in) / w:+.2e}"
    row["residual"] = (de + w - p_in) / w if n1 == n2 and w > 0 else None
    return True


def cap_runs(script, cap):
    """Every `run N` to at most cap steps; `run N upto` (an absolute step) to at
    most cap times its position among the run commands, so the targets still grow."""
    count = [0]

    def repl(m):
        n = int(float(m.group(2)))
        count[0] += 1
        limit = cap * count[0] if "upto" in m.group(3) else cap
        return f"{m.group(1)}{min(n, limit)}{m.group(3)}"
    return re.sub(r"^(\s*run\s+)(\d+)(.*)$", repl, script, flags=re.M)


def run_case(name, cap, window, exe, env, timeout, work_root):
    d, inp = CASES[name]
    src = os.path.join(TUTORIALS, d)
    work = os.path.join(work_root, name)
    shutil.rmtree(work, ignore_errors=True)
    shutil.copytree(src, work)
    script = open(os.path.join(src, inp)).read()
    cols = columns()
    gx, gy, gz = gravity(script)
    text = cap_runs(script, cap) + WINDOW.format(gx=gx, gy=gy, gz=gz, window=window, **cols)
    with open(os.path.join(work, "in.tutorial"), "w") as f:
        f.write(text)
    t0 = time.time()
    try:
        rc, out = run(exe, ["-in", "in.tutorial", "-log", "log.tutorial"], launcher="", cwd=work, env=env,
                      timeout=timeout)
    except subprocess.TimeoutExpired:
        return dict(name=name, result=f"timeout after {timeout} s")
    elapsed = time.time() - t0
    law = re.search(r"^\s*pair_style\s+(.*?)\s*(#.*)?$", script, re.M)
    walls = sorted(set(re.findall(r"wall/gran\s.*?\b(primitive|mesh)\b", script)))
    row = dict(name=name, law=law.group(1) if law else "?", walls=", ".join(walls) or "-", time=f"{elapsed:.0f} s")
    errors = [line for line in out.splitlines() if line.startswith("ERROR")]
    warns = sorted({line[:160] for line in out.splitlines() if "WARNING: compute dissipation" in line})
    if rc != 0 or errors:
        row["result"] = "stops: " + (errors[0][:200] if errors else f"exit {rc}")
        return row
    log = open(os.path.join(work, "log.tutorial"), errors="replace").read()
    if not window_balance(log, row):
        return row
    n_same = row["atoms_constant"]
    de, w, p_in = row["_dE"], row["_W"], row["_P"]
    if "insert/stream" in script and n_same and abs(de + w - p_in) > 0.01 * w:
        row["result"] += (" (fix insert/stream moves the grains of its insertion volume at the insertion velocity, "
                          "not by the forces: the grains' balance does not hold while it inserts)")
        row["kinematic"] = True
    for text in warns:
        row["result"] += "; " + ("WARNING: no layer keyword (V = the box: phi, Z, mu are not the scene's)"
                                 if "fills a solid fraction of only" in text else text)
    return row


TABLE_KEYS = ["name", "law", "walls", "nc", "wg_nc", "work", "power_in", "dE", "result", "time"]


def run_cases(names, known, what, run_one):
    """run_one(name) -> its table row, for each of `names` (each among
    `known`, else a FrictionError naming the `what`), with progress lines."""
    for n in names:
        if n not in known:
            raise FrictionError(f"--only: no {what} '{n}' (known: {', '.join(known)})")
    rows = []
    for k, n in enumerate(names):
        print(f"[{k + 1}/{len(names)}] {n} ...", flush=True)
        r = run_one(n)
        print("   ", {key: v for key, v in r.items() if not key.startswith("_")}, flush=True)
        rows.append(r)
    return rows


def write_table(rows, title, path):
    """The rows as a markdown table under `title`, printed and written to `path` (if any)."""
    lines = [title, "", "| " + " | ".join(TABLE_KEYS) + " |", "|" + "---|" * len(TABLE_KEYS)]
    for r in rows:
        lines.append("| " + " | ".join(str(r.get(k, "")).replace("|", "/") for k in TABLE_KEYS) + " |")
    text = "\n".join(lines) + "\n"
    print(text)
    if path:
        with open(path, "w") as f:
            f.write(text)


def add_parser(sub):
    ap = sub.add_parser("tutorials", help="LIGGGHTS' own tutorials with compute dissipation added",
                        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--cap", type=int, default=20000, help="steps at most per run command of the tutorial")
    ap.add_argument("--window", type=int, default=2000, help="steps of the measurement window")
    ap.add_argument("--only", default=None, help="comma-separated tutorial names (default: all)")
    ap.add_argument("--timeout", type=int, default=1800, help="seconds per tutorial")
    ap.add_argument("--out", default=None, help="write the table (markdown) here")
    ap.add_argument("--work", default=os.path.join(ROOT, "runs", "tutorials"), help="where the copies run")
    ap.add_argument("--check", type=float, default=None, metavar="TOL",
                    help="exit 1 unless every balance closes within TOL (relative), the supported laws run and the "
                         "refused ones (none of these) stop with an ERROR naming the law")


def main(a, out):
    if not os.path.isdir(TUTORIALS):
        raise FrictionError(f"{TUTORIALS} is missing (Debian's package liggghts installs it)")
    env, exe = environment(), EXE
    names = a.only.split(",") if a.only else list(CASES)
    rows = run_cases(names, CASES, "tutorial",
                     lambda n: run_case(n, a.cap, a.window, exe, env, a.timeout, a.work))
    write_table(rows, f"Tutorials on liggghts-friction with compute dissipation (`tools/friction tutorials --cap "
                f"{a.cap} --window {a.window}`): mean contacts nc (pair) and wg_nc (fix wall/gran) over the window, "
                "the window's contact work W [J], wall power input [J], Delta E [J], residual (Delta E + W - W_in) / W.",
                a.out)
    if a.check is None:
        return 0
    bad = []
    for r in rows:
        refused = REFUSED.get(r["name"])
        if refused:
            if not (r["result"].startswith("stops: ERROR: compute dissipation") and refused in r["result"]):
                bad.append(f"{r['name']}: expected the ERROR naming {refused}")
        elif r.get("residual") is None and not r.get("kinematic"):
            bad.append(f"{r['name']}: no balance ({r['result'][:120]})")
        elif r.get("residual") is not None and not r.get("kinematic") and abs(r["residual"]) > a.check:
            bad.append(f"{r['name']}: |residual| {abs(r['residual']):.2e} > {a.check}")
    for b in bad:
        print("FAIL", b)
    print(f"friction tutorials --check {a.check}: {len(rows) - len(bad)} passed, {len(bad)} failed")
    return 1 if bad else 0
