#!/usr/bin/python3
"""Speed against error (issue 5, item 4): what each numerical knob costs and
what error it brings, against a long paper-size reference.

Reference: data set ds1 at the `paper` preset (10,000 grains, h/d 20,
(k_n/P)^(2/3) = 1e4, dt = t_c/20), points 12, 17, 21 (I ~ 0.03, 0.12, 0.39),
run by `tools/friction sweep` into runs/ds1-paper (results/ds1-paper.csv); it is
reused when it is there and run otherwise.

Knobs, one at a time, everything else as the reference:
  dt          dt = t_c/10 and t_c/40 (dtfrac 0.1, 0.025)
  stiffness   (k_n/P)^(2/3) = 1e3, 1e2 (gamma_n re-chosen so that e(sqrt(P/rho))
              stays 0.5, as the sweeps do)
  grains      N = 3000, 1000 at the same h/d (a narrower cell)
  combined    N = 1000 with dt = t_c/10
  strain      averaging strain: the reference's own blocks, the window cut to
              its first m blocks (no new runs)
  sampling    compute dissipation every 1, 4, 16, 64, 256, 1024 steps on the
              same trajectory (one LIGGGHTS run with six computes, continued
              from the reference's last restart), against every step
  rules       whole DS1 sweeps in the 1,000-grain cell (the committed tables
              results/ds1-fast.csv, -fast-lammps.csv, -quick.csv) at the
              reference's points: the sweep rules' cost (transient and window,
              with warm starts and the time step of preset quick) and error
Each variant point runs with the reference's averaging rule (friction.sweep.rule
judge), so its cost is what a sweep at that setting pays.

    /usr/bin/python3 benchmarks/speed_error.py run      [--jobs 2]   # the runs (resumable)
    /usr/bin/python3 benchmarks/speed_error.py report [--rebuild]    # table + plot (--rebuild: rows from segments)
    /usr/bin/python3 benchmarks/speed_error.py rules                 # + knob "rules" from the sweeps' tables
    /usr/bin/python3 benchmarks/speed_error.py smoke    [--work DIR] # the whole chain on a tiny case

Output: results/speed-error/table.csv, results/speed-error/speed_error.png,
results/speed-error/speed_error.md (pasted into benchmarks/RESULTS.md).
Cost is the work of a point, grain-steps (grains x steps run, transient
included), relative to the reference point's: the runs were made at different
times and machine loads, so wall times are not comparable between them; each
run's measured rate (core-seconds per 10^6 grain-steps, 1 rank) is listed so
that the proxy can be checked. Sampling: time per step relative to the
reference's, from the computes' own time shares in one run.
"""
import argparse
import concurrent.futures
import csv
import math
import os
import shutil
import sys
import threading
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "python"))  # run directly, too, as benchmarks/RESULTS.md says
from friction import FrictionError, sweep, tableio  # noqa: E402
from friction.sweep import config as cfg  # noqa: E402
from friction.sweep.cost import row_cost  # noqa: E402

# quantities compared, with the sweep table's column names
QUANTITIES = [("mu7", "mu (Eq. 7)"), ("mu6_of_means", "mu (Eq. 6)"), ("phi", "phi"), ("Z", "Z"),
              ("mu_n", "mu_n"), ("mu_s", "mu_s")]
SAMPLING_EVERY = [1, 4, 16, 64, 256, 1024]
FLOOR = 0.01  # [%] errors below are drawn at the floor of the log axis

STUDIES = {
    "paper": dict(dataset="ds1", reference="paper", points=[12, 17, 21],
                  variants=[("dt", "dt10", dict(dtfrac=0.1), [12, 17, 21]),
                            ("dt", "dt40", dict(dtfrac=0.025), [17, 21]),
                            ("stiffness", "stiff1e3", dict(stiff=1e3), [12, 17, 21]),
                            ("stiffness", "stiff1e2", dict(stiff=1e2), [12, 17, 21]),
                            ("grains", "N3000", dict(N=3000), [12, 17, 21]),
                            ("grains", "N1000", dict(N=1000), [12, 17, 21]),
                            # two cheap knobs together: do their errors add?
                            ("combined", "N1000dt10", dict(N=1000, dtfrac=0.1), [12, 17, 21])],
                  sampling_points=[17, 21], sampling_blocks={17: 2, 21: 4},
                  # knob "rules": whole DS1 sweeps in the 1,000-grain cell, at the
                  # reference's points (`speed_error.py rules`, from the committed tables)
                  rules=[("fast, cold", os.path.join(ROOT, "results", "ds1-fast.csv")),
                         ("fast, cold, LAMMPS", os.path.join(ROOT, "results", "ds1-fast-lammps.csv")),
                         ("quick, warm", os.path.join(ROOT, "results", "ds1-quick.csv")),
                         ("quick, warm at I >= 0.3, else cold", os.path.join(ROOT, "results", "ds1-quick-hybrid.csv"))],
                  work=os.path.join(ROOT, "runs", "speed-error"),
                  ref_work=os.path.join(ROOT, "runs", "ds1-paper"),
                  ref_csv=os.path.join(ROOT, "results", "ds1-paper.csv"),
                  out=os.path.join(ROOT, "results", "speed-error")),
}


def smoke_study(work):
    """The same chain on CI's tiny data set and preset (a few hundred grains)."""
    return dict(dataset="tiny", reference="tiny", points=[2],
                variants=[("dt", "dt10", dict(dtfrac=0.1), [2]), ("grains", "N200", dict(N=200), [2])],
                sampling_points=[2], sampling_blocks={2: 2}, work=os.path.join(work, "runs"),
                ref_work=os.path.join(work, "runs", "reference"), ref_csv=os.path.join(work, "reference.csv"),
                out=os.path.join(work, "out"),
                # the reference's own table as a "rules" sweep: cost 1 and no error, by construction of the
                # comparison (what the smoke checks), the variant rows kept
                rules=[("the reference", os.path.join(work, "reference.csv"))])


TABLE_LOCK = threading.Lock()


class StudySweep(sweep.Sweep):
    """A sweep whose table writes are serialised (two points of one variant
    may run side by side in this process)."""

    def write_table(self):
        with TABLE_LOCK:
            super().write_table()


def register(study, name, overrides):
    """A variant preset: the reference preset with one knob changed."""
    cfg.PRESETS[name] = {**cfg.PRESETS[study["reference"]], **overrides}


def variant_sweep(study, name, quiet=False):
    return StudySweep(study["dataset"], name, 1, os.path.join(study["work"], name),
                      os.path.join(study["out"], "points", name + ".csv"), quiet=quiet)


def reference_sweep(study, quiet=False):
    return StudySweep(study["dataset"], study["reference"], 1, study["ref_work"], study["ref_csv"], quiet=quiet)


def share_packing(study, name, overrides):
    """dt and stiffness variants start from the reference's packing (the
    contact law and time step are set after read_restart; segment 0, the
    transient, is dropped by the steady-window rule). Grain-count variants pack
    their own cell."""
    if "N" in overrides or "hd" in overrides:
        return
    dst = os.path.join(study["work"], name)
    os.makedirs(dst, exist_ok=True)
    if not os.path.exists(os.path.join(dst, "pack.json")):
        shutil.copy2(os.path.join(study["ref_work"], "pack.restart"), os.path.join(dst, "pack.restart"))
        shutil.copy2(os.path.join(study["ref_work"], "pack.json"), os.path.join(dst, "pack.json"))


def point_row(work, k):
    p = os.path.join(work, f"point_{k:02d}", "point.json")
    return sweep.read_json(p) if os.path.exists(p) else None


# ---- the runs
def run(study, jobs):
    ref = reference_sweep(study)
    missing = [k for k in study["points"] if point_row(study["ref_work"], k) is None]
    if missing:  # the reference first: the variants share its packing
        ref.say(f"reference points {missing} not run yet: running them")
        ref.run(missing)
    ref_cost = {k: point_row(study["ref_work"], k)["wall_time"] for k in study["points"]}
    ref_dt = cfg.scene_numbers(study["reference"])["dt"]
    ref_N = cfg.PRESETS[study["reference"]]["N"]
    tasks = []
    for knob, name, overrides, points in study["variants"]:
        register(study, name, overrides)
        share_packing(study, name, overrides)
        scale = cfg.PRESETS[name]["N"] / ref_N * ref_dt / cfg.scene_numbers(name)["dt"]
        for k in points:
            tasks.append(dict(kind="variant", name=name, point=k, estimate=ref_cost[k] * scale))
    for k in study["sampling_points"]:
        est = ref_cost[k] / max(1, point_row(study["ref_work"], k)["n_segments"]) * study["sampling_blocks"][k] * 2.5
        tasks.append(dict(kind="sampling", name="sampling", point=k, estimate=est))
    tasks.sort(key=lambda t: -t["estimate"])  # longest first: the two workers end together
    todo = [t for t in tasks if not task_done(study, t)]
    state = dict(done=0, spent=0.0, estimated_done=0.0, t0=time.time())
    lock = threading.Lock()
    total_est = sum(t["estimate"] for t in todo)

    def one(t):
        t1 = time.time()
        if t["kind"] == "variant":
            variant_sweep(study, t["name"]).run([t["point"]])
        else:
            run_sampling(study, t["point"])
        with lock:
            state["done"] += 1
            state["spent"] += time.time() - t1
            state["estimated_done"] += t["estimate"]
            rate = state["spent"] / state["estimated_done"]
            left = (total_est - state["estimated_done"]) * rate / max(1, jobs)
            print(f"[speed-error {time.strftime('%H:%M:%S')}] {state['done']}/{len(todo)} tasks done "
                  f"({t['name']} point {t['point']}: {time.time() - t1:.0f} s, estimated {t['estimate']:.0f} s); "
                  f"elapsed {sweep.fmt_time(time.time() - state['t0'])}, ETA {sweep.fmt_time(left)}", flush=True)

    print(f"[speed-error] {len(todo)} of {len(tasks)} tasks to run, estimated {sweep.fmt_time(total_est / jobs)} "
          f"on {jobs} workers", flush=True)
    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        for f in [pool.submit(one, t) for t in todo]:
            f.result()


def task_done(study, t):
    if t["kind"] == "variant":
        return point_row(os.path.join(study["work"], t["name"]), t["point"]) is not None
    return os.path.exists(os.path.join(study["work"], "sampling", f"point_{t['point']:02d}", "done.json"))


# ---- sampling interval: six computes on one trajectory
SAMPLING_SCRIPT = """# speed_error.py sampling: the same trajectory sampled at several intervals
include ${inputs}/shear_params.lmp
include ${inputs}/shear_restart.lmp
""" + "".join(f"compute d{e} flow dissipation wall walls start $(step+1) every {e}\n" for e in SAMPLING_EVERY) + """
thermo_style custom step c_d1[1] c_d1[8]
thermo_modify lost error norm no
thermo ${nseg}
run ${nseg}
""" + "".join(f'print "sampling every {e}: mu7 $(c_d{e}[1]) mu6_of_means $(c_d{e}[66]) phi $(c_d{e}[8]) '
              f'Z $(c_d{e}[7]) mu_n $(c_d{e}[4]) mu_s $(c_d{e}[5]) samples $(c_d{e}[63]) '
              f'time_share $(c_d{e}[64])"\n' for e in SAMPLING_EVERY) + """write_restart ${restart_out}
"""


def run_sampling(study, k):
    """Blocks of one reference segment each, continued from the reference
    point's last restart (a steady state): every block prints the six
    computes' averages."""
    # the reference's settings, with a snapshot of today's build (the
    # reference's own snapshot may predate features the script uses)
    with TABLE_LOCK:  # the sampling points share the work directory (its restitution.json)
        ref = StudySweep(study["dataset"], study["reference"], 1, os.path.join(study["work"], "sampling"),
                         os.path.join(study["out"], "points", "sampling.csv"), quiet=True)
        ref.gstar()
    row = point_row(study["ref_work"], k)
    pdir = os.path.join(study["work"], "sampling", f"point_{k:02d}")
    os.makedirs(pdir, exist_ok=True)
    script = os.path.join(pdir, "sampling.lmp")
    with open(script, "w") as f:
        f.write(SAMPLING_SCRIPT)
    last = os.path.join(study["ref_work"], f"point_{k:02d}", f"seg_{row['n_segments'] - 1:02d}.restart")
    blocks = []
    for b in range(study["sampling_blocks"][k]):
        out = os.path.join(pdir, f"block_{b:02d}.json")
        if os.path.exists(out):
            blocks.append(sweep.read_json(out))
            continue
        restart_in = last if b == 0 else os.path.join(pdir, f"block_{b - 1:02d}.restart")
        # the script is not in the sweep's snapshot: pass its absolute path
        rc, text, elapsed = ref.run_engine(script, pdir, dict(
            restart_file=restart_in, vwall=repr(row["vwall"]), nseg=row["steps_per_segment"],
            restart_out=f"block_{b:02d}.restart"), f"log.block_{b:02d}")
        if rc != 0:
            raise SystemExit(f"speed_error.py: sampling run failed (point {k}, block {b}): "
                             + " | ".join(sweep.errors(text)[:2]))
        blk = {e: sweep.parse_pairs(text, f"sampling every {e}:") for e in SAMPLING_EVERY}
        blk = {str(e): v for e, v in blk.items()}
        blk["wall_time"] = elapsed
        sweep.write_json(out, blk)
        blocks.append(blk)
    sweep.write_json(os.path.join(pdir, "done.json"), dict(blocks=len(blocks)))


# ---- the report
def rel(a, b):
    return (a - b) / b if b else math.nan


def rebuild(study):
    """Every row again from its segments (Sweep.rebuild_rows)."""
    reference_sweep(study, quiet=True).rebuild_rows()
    for knob, name, overrides, points in study["variants"]:
        register(study, name, overrides)
        if os.path.isdir(os.path.join(study["work"], name)):
            variant_sweep(study, name, quiet=True).rebuild_rows()


class Comparison:
    """Rows comparing variants with the reference rows `ref_rows` {point: row}:
    relative errors at the reference's I with their statistical errors."""

    def __init__(self, ref_rows):
        self.ref_rows = ref_rows
        self.by_I = sorted(ref_rows, key=lambda k: ref_rows[k]["I"])
        self.rows = []  # knob, setting, I, cost ratio, quantity errors (rel) and error bars

    def log_slope(self, q, k):
        """dq/dln I of the reference at point k: finite difference over its
        neighbouring reference points (one-sided at the ends)."""
        by_I, ref_rows = self.by_I, self.ref_rows
        if len(by_I) < 2:
            return 0.0
        j = by_I.index(k)
        a, b = by_I[max(0, j - 1)], by_I[min(len(by_I) - 1, j + 1)]
        if a == b:
            a, b = (by_I[0], by_I[1]) if j == 0 else (by_I[-2], by_I[-1])
        ra, rb = ref_rows[a], ref_rows[b]
        return (rb[q] - ra[q]) / math.log(rb["I"] / ra["I"])

    def add(self, knob, setting, k, var, cost, rate=math.nan):
        r = self.ref_rows[k]
        out = dict(knob=knob, setting=setting, point=k, I_ref=r["I"], I=var.get("I", r["I"]), cost=cost,
                   rate=rate, steady=var.get("steady", 1))
        out["I_relerr"] = rel(out["I"], r["I"])
        for q, _ in QUANTITIES:
            out[q + "_ref"] = r[q]
            out[q] = var[q]
            out[q + "_relerr_raw"] = rel(var[q], r[q])
            # at the reference's I: a knob that shifts the measured I (softer
            # grains, same wall speed) moves q along q(I) too; that part is
            # taken out with the reference's local slope, leaving the error of
            # the rheology q(I) itself
            shift = self.log_slope(q, k) * math.log(out["I"] / r["I"])
            out[q + "_relerr"] = rel(var[q] - shift, r[q])
            # statistical error of the difference (independent runs)
            e = math.hypot(var.get(q + "_err", 0.0), r.get(q + "_err", 0.0))
            out[q + "_relerr_sigma"] = e / abs(r[q]) if r[q] else math.nan
        self.rows.append(out)


def grain_steps(N, row, nseg=None):
    """A point's grain-steps (transient included) from its row (point.json): N x steps."""
    return N * row["steps_per_segment"] * (row["n_segments"] if nseg is None else nseg)


def rate(row, steps):
    """Measured core-seconds per million grain-steps of a point (its wall time x ranks) that ran `steps`."""
    return row["wall_time"] * float(row.get("np", 1) or 1) / steps * 1e6


def report(study):
    ref_rows = {k: point_row(study["ref_work"], k) for k in study["points"]}
    cmp = Comparison(ref_rows)
    add, rows = cmp.add, cmp.rows

    ref_N = cfg.PRESETS[study["reference"]]["N"]

    for k, r in ref_rows.items():
        add("reference", "paper", k, r, 1.0, rate(r, grain_steps(ref_N, r)))
        for q, _ in QUANTITIES:  # the reference's own error bar is its row's
            rows[-1][q + "_relerr_sigma"] = r[q + "_err"] / abs(r[q])
    for knob, name, overrides, points in study["variants"]:
        register(study, name, overrides)
        for k in points:
            v = point_row(os.path.join(study["work"], name), k)
            if v is None or v.get("status") != "ok":
                continue
            N = cfg.PRESETS[name]["N"]
            add(knob, name, k, v, grain_steps(N, v) / grain_steps(ref_N, ref_rows[k]), rate(v, grain_steps(N, v)))
    # averaging strain: the reference's window cut to its first m blocks
    for k, r in ref_rows.items():
        segs = sweep.decumulate(sweep.read_segments(os.path.join(study["ref_work"], f"point_{k:02d}")))
        start = r["window_start"]
        win = segs[start:]
        n = len(win)
        full = sweep.average(win)
        # a mean over m of the n blocks differs from the n-block mean by
        # sd sqrt(1/m - 1/n) from noise alone (sd: the block scatter)
        sd = {q: float(np.std([b[q] for b in win], ddof=1)) for q, _ in QUANTITIES}
        for m in sorted({1, 2, max(1, n // 4), max(1, n // 2)}):
            if m >= n:
                continue
            part = sweep.average(win[:m]) if m > 1 else dict(win[0])
            cost = (start + m) / r["n_segments"]
            var = dict(part, steady=1)
            for q, _ in QUANTITIES:
                var[q + "_err"] = sd[q] * math.sqrt(1.0 / m - 1.0 / n)
            add("strain", f"{sum(s['strain'] for s in win[:m]):.2f} of {full['strain'] * n:.2f}", k, var, cost)
            rows[-1]["I_relerr"] = rel(part["I"], full["I"])
            for q, _ in QUANTITIES:  # compared with the full window itself: drop the reference's error
                rows[-1][q + "_relerr"] = rows[-1][q + "_relerr_raw"] = rel(part[q], full[q])
                rows[-1][q + "_relerr_sigma"] = var[q + "_err"] / abs(full[q])
    # sampling interval: against every step on the same trajectory
    for k in study["sampling_points"]:
        pdir = os.path.join(study["work"], "sampling", f"point_{k:02d}")
        files = sorted(f for f in os.listdir(pdir) if f.startswith("block_") and f.endswith(".json")) \
            if os.path.isdir(pdir) else []
        blocks = [sweep.read_json(os.path.join(pdir, f)) for f in files]
        if not blocks:
            continue
        # time per step relative to the dynamics alone, 1 + s_e / (1 - sum of
        # the six computes' shares); the reference's from its own time share
        dyn = 1.0 - sum(np.mean([b[str(e)]["time_share"] for b in blocks]) for e in SAMPLING_EVERY)
        ts_ref = ref_rows[k]["time_share"]
        ref_rel = 1.0 / (1.0 - ts_ref)
        for e in SAMPLING_EVERY[1:]:
            var = dict(I=ref_rows[k]["I"], steady=1)
            out_err = {}
            for q, _ in QUANTITIES:
                d = [rel(b[str(e)][q], b["1"][q]) for b in blocks]
                var[q] = ref_rows[k][q] * (1 + float(np.mean(d)))
                out_err[q] = (float(np.sqrt(np.mean(np.square(d)))),
                              float(np.std(d, ddof=1) / math.sqrt(len(d))) if len(d) > 1 else math.nan)
            share = np.mean([b[str(e)]["time_share"] for b in blocks])
            add("sampling", f"every {e}", k, var, (1.0 + share / dyn) / ref_rel)
            for q, _ in QUANTITIES:  # RMS relative deviation from every step, and its error
                rows[-1][q + "_relerr"] = rows[-1][q + "_relerr_raw"] = out_err[q][0]
                rows[-1][q + "_relerr_sigma"] = out_err[q][1]
    write_outputs(study, rows)
    return rows


def table_rows(path):
    """{point: row} of a sweep table's finished rows (friction.tableio)."""
    return {int(r["point"]): r for r in tableio.load(path).rows()}


def read_rows(path):
    """The rows of a table.csv this script wrote (knob and setting text, the rest numbers)."""
    with open(path, newline="") as f:
        return [{k: (v if k in ("knob", "setting") else float(v) if v.strip() else math.nan) for k, v in r.items()}
                for r in csv.DictReader(f)]


def rules(study):
    """Knob "rules": the reference's points as whole sweeps with the sweep rules
    of study["rules"] ran them, against the reference table, added to the
    committed table.csv (its other rows are kept as they are). Needs only
    committed files: the reference's table and the sweeps' tables."""
    ref_rows = table_rows(study["ref_csv"])
    missing = [k for k in study["points"] if k not in ref_rows]
    if missing:
        raise SystemExit(f"speed_error.py rules: {study['ref_csv']} lacks the reference points {missing}")
    cmp = Comparison({k: ref_rows[k] for k in study["points"]})
    table = os.path.join(study["out"], "table.csv")
    kept = [r for r in read_rows(table) if r["knob"] != "rules"] if os.path.exists(table) else []
    for setting, path in study["rules"]:
        if not os.path.exists(path):
            print(f"speed_error.py rules: {path} is not there: {setting} left out", file=sys.stderr)
            continue
        rows = table_rows(path)
        for k in study["points"]:
            if k in rows:
                v, steps = rows[k], row_cost(rows[k], path)[2]  # (the sweep's own cost: friction.sweep.cost)
                cmp.add("rules", setting, k, v, steps / row_cost(ref_rows[k], study["ref_csv"])[2], rate(v, steps))
    write_outputs(study, kept + cmp.rows)
    return kept + cmp.rows


def write_outputs(study, rows):
    os.makedirs(study["out"], exist_ok=True)
    cols = ["knob", "setting", "point", "I_ref", "I", "I_relerr", "cost", "rate", "steady"] + [
        c for q, _ in QUANTITIES for c in (q + "_ref", q, q + "_relerr_raw", q + "_relerr", q + "_relerr_sigma")]
    with open(os.path.join(study["out"], "table.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(cols)
        for r in rows:
            w.writerow([sweep.fmt_cell(r[c]) for c in cols])
    md = ["| knob | setting | I | cost | rate | I shift | " + " | ".join(label for _, label in QUANTITIES) + " |",
          "|---|---|---|---|---|---|" + "---|" * len(QUANTITIES)]
    for r in rows:
        cells = [f"{100 * r[q + '_relerr']:+.1f} ± {100 * r[q + '_relerr_sigma']:.1f}" for q, _ in QUANTITIES]
        rt = "" if math.isnan(r["rate"]) else f"{r['rate']:.3g}"
        md.append(f"| {r['knob']} | {r['setting']} | {r['I_ref']:.3g} | {r['cost']:.3g} | {rt} | "
                  f"{100 * r['I_relerr']:+.1f} | " + " | ".join(cells)
                  + (" |" if r["steady"] else " | (not steady)"))
    with open(os.path.join(study["out"], "speed_error.md"), "w") as f:
        f.write("Relative error in % (variant - reference) / reference at the reference's I, ± its statistical\n"
                "error (1 sigma); I shift: the variant's measured I against the reference's, in % (the\n"
                "errors take out the part q(I) moves with it, from the reference's local log-slope);\n"
                "cost: grain-steps relative to the reference point (sampling: time per step relative to the\n"
                "reference's); rate: measured core-seconds per 10^6 grain-steps of that run (1 rank);\n"
                "strain: the reference's window cut short, compared with its full window;\n"
                "sampling: RMS deviation from sampling every step on the same trajectory.\n\n")
        f.write("\n".join(md) + "\n")
    plot(study, rows)


def plot(study, rows):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    knobs = [k for k in ("dt", "stiffness", "grains", "combined", "strain", "sampling", "rules")
             if any(r["knob"] == k for r in rows)]
    colors = dict(dt="C0", stiffness="C1", grains="C2", combined="C5", strain="C3", sampling="C4", rules="C6")
    points = sorted({r["point"] for r in rows})
    markers = dict(zip(points, "osD^v"))
    fig, axes = plt.subplots(2, 3, figsize=(13, 8), sharex=True)
    for ax, (q, label) in zip(axes.flat, QUANTITIES):
        for knob in knobs:
            labelled = False
            for p in points:
                rs = sorted((r for r in rows if r["knob"] == knob and r["point"] == p), key=lambda r: r["cost"])
                if not rs:
                    continue
                x = [r["cost"] for r in rs]
                y = [max(FLOOR, 100 * abs(r[q + "_relerr"])) for r in rs]
                e = [100 * r[q + "_relerr_sigma"] for r in rs]
                lo = [min(ei, 0.9 * yi) for ei, yi in zip(e, y)]  # log axis: clip at the floor
                ax.errorbar(x, y, yerr=[lo, e], color=colors[knob], marker=markers[p], ms=5, lw=1, capsize=2,
                            label=None if labelled else knob)
                labelled = True
                if knob not in ("strain", "sampling"):
                    for r, yi in zip(rs, y):
                        ax.annotate(r["setting"], (r["cost"], yi), fontsize=6, xytext=(3, 3),
                                    textcoords="offset points")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_ylim(bottom=FLOOR * 0.8)
        ax.set_title(label)
        ax.set_ylabel("|relative error| [%], 1-sigma bars")
        ax.grid(alpha=0.3)
    for ax in axes[-1]:
        ax.set_xlabel("cost / reference cost (grain-steps)")
    handles, labels = axes.flat[0].get_legend_handles_labels()
    handles += [plt.Line2D([], [], color="k", marker=markers[p], ls="") for p in points]
    refs = {r["point"]: r["I_ref"] for r in rows if r["knob"] == "reference"}
    labels += [f"I = {refs.get(p, float('nan')):.3g}" for p in points]
    fig.legend(handles, labels, loc="upper center", ncol=len(handles), fontsize=8)
    fig.tight_layout(rect=(0, 0, 1, 0.95))
    fig.savefig(os.path.join(study["out"], "speed_error.png"), dpi=110)
    plt.close(fig)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("command", choices=["run", "report", "rules", "smoke"])
    ap.add_argument("--jobs", type=int, default=2, help="LIGGGHTS runs side by side (1 rank each)")
    ap.add_argument("--work", default=None, help="smoke: work directory (default: a temporary one)")
    ap.add_argument("--rebuild", action="store_true", help="report: recompute every row from its segments first")
    args = ap.parse_args(argv)
    if args.jobs < 1:
        raise SystemExit("speed_error.py: --jobs must be >= 1")
    if args.command == "smoke":
        import tempfile
        work = args.work or tempfile.mkdtemp(prefix="friction-speed-error-")
        try:
            study = smoke_study(work)
            run(study, args.jobs)
            rows = report(study)
            knobs = {r["knob"] for r in rows}
            want = {"reference", "dt", "grains", "strain", "sampling"}
            if not want <= knobs or not os.path.exists(os.path.join(study["out"], "speed_error.png")):
                raise SystemExit(f"speed_error.py smoke: missing knobs {want - knobs} or plot")
            after = rules(study)
            own = [r for r in after if r["knob"] == "rules"]
            if len(after) != len(rows) + 1 or len(own) != 1 or abs(own[0]["cost"] - 1) > 1e-9 or any(
                    abs(own[0][q + "_relerr"]) > 1e-12 for q, _ in QUANTITIES):
                raise SystemExit(f"speed_error.py smoke: rules: the reference against itself is not cost 1, error 0 "
                                 f"with the other {len(rows)} rows kept: {own} ({len(after)} rows)")
            print(open(os.path.join(study["out"], "speed_error.md")).read())
        finally:
            if not args.work:  # a temporary one
                shutil.rmtree(work, ignore_errors=True)
        return
    study = STUDIES["paper"]
    if args.command == "rules":
        rules(study)
        print(open(os.path.join(study["out"], "speed_error.md")).read())
        return
    if args.command == "run":
        run(study, args.jobs)
    if args.rebuild:
        rebuild(study)
    report(study)
    print(open(os.path.join(study["out"], "speed_error.md")).read())


if __name__ == "__main__":
    try:
        main()
    except FrictionError as e:  # the sweep's and the tables' errors: one line
        raise SystemExit(f"speed_error.py: {e}") from None
