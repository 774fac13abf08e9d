"""Pictures of where the energy goes: the dissipation field of the shear cell
and of a LIGGGHTS tutorial, and the distribution of the contacts'
dissipation, drawn with matplotlib from the dumps of compute dissipation/atom
and dissipation/local (docs/compute-dissipation-atom.md, "Pictures").

  tools/friction fields shear --point 6,21 --state results/sweep-state/ds1-fast --out docs/figures
  tools/friction fields tutorial chute_wear --out docs/figures

`shear` continues each point's committed restart file (the sweep's own
inputs: shear_params.lmp, shear_restart.lmp, the point's wall speed and time
step, the preset's variables) for --steps steps with

    compute fld_a flow dissipation/atom wall walls start S every E
    compute fld_l flow dissipation/local wall walls start S every E
    dump    fld_a all custom E atoms.*.dump id type x y z radius v_fld_wall c_fld_a[1..14]
    dump    fld_l all local E contacts.*.dump c_fld_l[1..16]

(S the first multiple of E after the restart's step; the dumps at full
precision), in --work/<state>-pKK/, and draws

  fields-shear.png     per point: (a) the grains with |z - z_mid| < d,
                       coloured by their total dissipation rate (column diss)
                       / Gamma~ at the last sample (log scale; grey: 0),
                       (b) the profile across the gap (y bins) of each
                       mechanism's rate per grain / Gamma~, the mean over
                       the grains of each bin and the dumped samples
  contacts-shear.png   per mechanism (diss, gn, gs): the histogram in log
                       bins of the contacts' rate / Gamma~ of every point,
                       as the fraction of all contacts per bin

Gamma~ = pi d^2 sigma_yy^1.5 / (3 sqrt(rho)) is the compute's global column
gamma_tilde (its mean over this run's samples). The tool also checks that
at every sample the dumped per-grain diss summed over all grains equals the
compute's global diss + wg_diss of that sample (decumulated from the running
means printed at full precision): a relative difference above 1e-9 stops it.

`tutorial NAME` copies the tutorial (tools/friction tutorials' list) to
--work/tutorial-NAME/, cuts its runs to --cap steps (as `tools/friction
tutorials`), appends compute dissipation/atom (group all) and a dump as
above, runs --steps more, and draws fields-NAME.png: the grains in two
projections (x-z and x-y, the nearest on top) coloured by their total
dissipation rate [W] at the last sample (log scale) and the rates' histogram.

--replot draws the PNGs again from the dumps already in --work, without a run.
"""
import argparse
import math
import os
import re
import shutil
import subprocess
import sys
import time

from . import columns
from .engine import EXE, ROOT, environment, launcher_words
from .errors import FrictionError
from .files import BadFile, read_json
from .scene import SCENE

LOCAL_KEYS = ["i", "j"] + columns.RATE_KEYS
# the rate columns drawn, with their labels (the others are 0 in the shear cell without rolling resistance)
MECHANISMS = [("diss", "total (diss)", "k"), ("gn", "normal viscous (gn)", "tab:green"),
              ("gs", "sliding -F_t.v_t (gs)", "tab:purple"), ("gt", "tangential damping (gt)", "tab:orange"),
              ("stick", "sticking-spring work (stick)", "tab:gray"), ("gr", "rolling (gr)", "tab:brown"),
              ("gp", "plastic (gp)", "tab:cyan")]
CLOSURE_TOL = 1e-9
GLOBAL_KEYS = ["samples", "diss", "wg_diss", "gjkr_sum", "wg_gjkr_sum", "gamma_tilde", "sigma_yy", "I", "nc", "Z"]


# ---- the scripts
def sample_lines(every, group, extra_keywords, dump_atoms, dump_local, dump_dir):
    """The lines that add the two computes and their dumps at sample steps
    only: a first sample after the current step, and (a dump writes at a
    run's first step when that step is a multiple of its interval, where the
    values do not exist) one step run first when the current step is one."""
    nr = len(columns.RATE_KEYS)
    atom_cols = " ".join(f"c_fld_a[{k + 1}]" for k in range(nr))
    local_cols = " ".join(f"c_fld_l[{k + 1}]" for k in range(nr + 2))
    lines = [f'if "$(step%{every}) == 0" then "run 1"',
             f"variable fld_start equal (floor(step/{every})+1)*{every}",
             f"compute fld_a {group} dissipation/atom {extra_keywords} start ${{fld_start}} every {every}".replace("  ", " ")]
    if dump_atoms:
        lines += ["variable fld_wall atom " + dump_atoms,
                  f"dump fld_a all custom {every} {dump_dir}/atoms.*.dump id type x y z radius v_fld_wall {atom_cols}",
                  'dump_modify fld_a format "%d %d' + " %.17g" * (5 + nr) + '"']
    if dump_local:
        lines += [f"compute fld_l {group} dissipation/local {extra_keywords} start ${{fld_start}} every {every}".replace("  ", " "),
                  f"dump fld_l all local {every} {dump_dir}/contacts.*.dump {local_cols}",
                  'dump_modify fld_l format "' + " ".join(["%.17g"] * (nr + 2)) + '"']
    keys = columns.diss_vector_keys()
    thermo = " ".join(f"c_fld_a[{keys.index(k) + 1}]" for k in GLOBAL_KEYS)
    lines += [f"thermo_style custom step atoms {thermo}",
              "thermo_modify norm no lost ignore format float %.17g",
              f"thermo {every}"]
    return "\n".join(lines) + "\n"


SHEAR = """# tools/friction fields shear: point {point} of {state} (I = {I:.4g}), {steps} steps from {restart}
include ${{inputs}}/shear_params.lmp
include ${{inputs}}/columns.lmp
variable restart_file index {restart}
variable vwall equal {vwall!r}
include ${{inputs}}/shear_restart.lmp
{sample}run {steps}
"""


# ---- running an engine with progress lines
def run_with_progress(exe, args, cwd, env, steps, label, np_=1, launcher="mpirun -np {np}", out=sys.stdout):
    """Runs `exe args` (standard output and error to cwd/screen.txt) and prints
    a progress line at most every 5 s from its thermo rows (their first word
    is the step; the first row seen is the run's start) -> (exit status, the screen text)."""
    cmd = launcher_words(launcher, np_) + [exe] + [str(a) for a in args]
    screen = os.path.join(cwd, "screen.txt")
    t0 = last = time.time()
    first = None
    with open(screen, "w") as f:
        p = subprocess.Popen(cmd, cwd=cwd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                             stdin=subprocess.DEVNULL, text=True, errors="replace")
        for line in p.stdout:
            f.write(line)
            words = line.split()
            if len(words) > 2 and re.fullmatch(r"\d+", words[0]) and re.fullmatch(r"\d+", words[1]):
                step = int(words[0])
                first = step if first is None else first
                if time.time() - last > 5:
                    last = time.time()
                    done = step - first
                    eta = (time.time() - t0) * (steps - done) / done if done > 0 else float("nan")
                    out.write(f"friction fields: {label}: step {done}/{steps} ({100 * done / max(steps, 1):.0f} %), "
                              f"{time.time() - t0:.0f} s, about {eta:.0f} s to go\n")
                    out.flush()
        rc = p.wait()
    return rc, open(screen, errors="replace").read()


def engine_failure(text, rc):
    from .sweep.runner import failure
    return failure(text, rc)[:400]


def thermo_rows(text):
    """The thermo rows of sample_lines' thermo_style: [{key: value}] by step (the last row of a step kept)."""
    names = ["step", "atoms"] + GLOBAL_KEYS
    rows = {}
    for line in text.splitlines():
        w = line.split()
        if len(w) == len(names) and re.fullmatch(r"\d+", w[0]):
            try:
                rows[int(w[0])] = dict(zip(names, map(float, w)))
            except ValueError:
                continue
    return [rows[s] for s in sorted(rows)]


def per_sample_global(rows):
    """{step: this sample's value of diss + wg_diss - gjkr_sum - wg_gjkr_sum}
    from the running means of rows (n m_n - (n-1) m_(n-1), n = samples)."""
    out, prev = {}, None
    for r in rows:
        n = int(round(r["samples"]))
        total = r["diss"] + r["wg_diss"] - r["gjkr_sum"] - r["wg_gjkr_sum"]
        if n >= 1 and (prev is None or n == prev[0] + 1):
            out[int(r["step"])] = n * total - (prev[0] * prev[1] if prev else 0.0)
        if n >= 1:
            prev = (n, total)
    return out


# ---- reading the dumps
def _dump_blocks(path):
    try:
        with open(path) as f:
            lines = f.read().splitlines()
    except OSError as e:
        raise FrictionError(f"{path}: cannot be read ({e.strerror})") from None
    return lines


def read_dump(path, need=(), kind="atoms"):
    """One dump file (the first snapshot in it): dict(step, box [[lo, hi]] x3,
    cols {name: numpy array}). Atom dumps (kind "atoms", ITEM: ATOMS) name
    the compute's columns c_ID[k] by their keys (columns.RATE_KEYS); local
    dumps (kind "local", ITEM: ENTRIES) by LOCAL_KEYS. FrictionError naming
    the file when it is not such a dump, or lacks a column of `need`."""
    import numpy as np
    lines = _dump_blocks(path)
    item = "ITEM: ATOMS" if kind == "atoms" else "ITEM: ENTRIES"
    try:
        step = int(lines[lines.index("ITEM: TIMESTEP") + 1].split()[0])
        at = next(n for n, line in enumerate(lines) if line.startswith(item))
        count = int(lines[next(n for n, line in enumerate(lines) if line.startswith("ITEM: NUMBER OF")) + 1])
        b = next(n for n, line in enumerate(lines) if line.startswith("ITEM: BOX BOUNDS"))
        box = [[float(v) for v in lines[b + 1 + k].split()[:2]] for k in range(3)]
    except (ValueError, StopIteration, IndexError):
        raise FrictionError(f"{path}: not a LIGGGHTS/LAMMPS dump {kind} file (no '{item}' snapshot)") from None
    names = lines[at].split()[2:]
    keys = columns.RATE_KEYS if kind == "atoms" else LOCAL_KEYS
    named = []
    for n in names:
        m = re.fullmatch(r"c_\w+\[(\d+)\]", n)
        named.append(keys[int(m.group(1)) - 1] if m and int(m.group(1)) <= len(keys) else n)
    missing = [k for k in need if k not in named]
    if missing:
        raise FrictionError(f"{path}: the dump has no column {', '.join(missing)} (its columns: {' '.join(names)}); "
                            f"dump the compute's columns as c_ID[k] ({'dissipation/atom' if kind == 'atoms' else 'dissipation/local'})")
    body = lines[at + 1:at + 1 + count]
    try:
        data = np.array([[float(v) for v in line.split()] for line in body], dtype=float).reshape(len(body), len(names))
    except ValueError:
        raise FrictionError(f"{path}: its rows do not have the {len(names)} columns of its header "
                            "(a truncated file?)") from None
    if len(body) != count:
        raise FrictionError(f"{path}: {len(body)} rows, the header says {count} (a truncated file?)")
    return dict(step=step, box=box, cols={k: data[:, n] for n, k in enumerate(named)})


def dump_files(directory, prefix):
    """The files prefix.STEP.dump in directory, by step; FrictionError if none."""
    if not os.path.isdir(directory):
        raise FrictionError(f"{directory}: no such directory (run without --replot first)")
    found = []
    for name in os.listdir(directory):
        m = re.fullmatch(re.escape(prefix) + r"\.(\d+)\.dump", name)
        if m:
            found.append((int(m.group(1)), os.path.join(directory, name)))
    if not found:
        raise FrictionError(f"{directory}: no {prefix}.*.dump files (run without --replot first)")
    return [p for _, p in sorted(found)]


# ---- the numbers drawn
def profile(frames, nbins, keys, coord="y", centre=True):
    """The mean per grain of each key in nbins equal bins of `coord` across
    all frames' grains (each frame's coordinate measured from the mean of its
    grains when centre): (edges, {key: mean per bin (NaN: empty)}, counts per bin).
    The mean of a bin is over every grain-sample in it (the sum over the frames
    of the grains' values / the number of grain-samples). Bins are [lo, hi),
    the last one closed."""
    import numpy as np
    ys = [f["cols"][coord] - (f["cols"][coord].mean() if centre else 0.0) for f in frames]
    lo, hi = min(y.min() for y in ys), max(y.max() for y in ys)
    edges = np.linspace(lo, hi, nbins + 1)
    counts = np.zeros(nbins)
    sums = {k: np.zeros(nbins) for k in keys}
    for f, y in zip(frames, ys):
        idx = np.clip(np.searchsorted(edges, y, side="right") - 1, 0, nbins - 1)
        counts += np.bincount(idx, minlength=nbins)
        for k in keys:
            sums[k] += np.bincount(idx, weights=f["cols"][k], minlength=nbins)
    with np.errstate(invalid="ignore", divide="ignore"):
        means = {k: np.where(counts > 0, sums[k] / np.maximum(counts, 1), np.nan) for k in keys}
    return edges, means, counts


def log_histogram(values, scale, edges):
    """Values / scale in the log bins `edges` (increasing, > 0): dict(fraction
    per bin = count / all values, counts, n (all values), zero (values == 0),
    negative (< 0), below / above (positive, outside the edges))."""
    import numpy as np
    if not scale > 0:
        raise FrictionError(f"the normalisation Gamma~ is {scale!r}, not a positive number (a sample without "
                            "contact stress?)")
    v = np.asarray(values, dtype=float) / scale
    pos = v[v > 0]
    counts, _ = np.histogram(pos, bins=edges)
    n = v.size
    return dict(fraction=counts / n if n else counts * 0.0, counts=counts, n=n, zero=int((v == 0).sum()),
                negative=int((v < 0).sum()), below=int((pos < edges[0]).sum()), above=int((pos > edges[-1]).sum()))


def closure(frames, per_sample, key="diss"):
    """[(step, sum over the dumped grains of key, the global value)] of the
    frames whose step has a per-sample global value; FrictionError when a
    frame has none (its sample is not in the log)."""
    out = []
    for f in frames:
        if f["step"] not in per_sample:
            raise FrictionError(f"the dump of step {f['step']} has no sample of the compute's global diss in the log")
        out.append((f["step"], float(f["cols"][key].sum()), per_sample[f["step"]]))
    return out


def check_closure(pairs, what):
    worst = max((abs(s - g) / max(abs(g), 1e-300) for _, s, g in pairs), default=float("nan"))
    if not worst <= CLOSURE_TOL:
        step, s, g = max(pairs, key=lambda p: abs(p[1] - p[2]) / max(abs(p[2]), 1e-300))
        raise FrictionError(f"{what}: at step {step} the grains' diss sums to {s:.12g}, the compute's global diss "
                            f"is {g:.12g} (relative {worst:.2e} > {CLOSURE_TOL:g}): the dump is not the compute's")
    return worst


# ---- the shear cell
def state_point(state, point):
    """(the restart file, point.json, pack.json) of point K of a sweep state
    directory; FrictionError (one line) for a missing directory or point."""
    if not os.path.isdir(state):
        raise FrictionError(f"--state {state}: no such directory (a sweep state: results/sweep-state/<dataset>-<preset>)")
    pack = os.path.join(state, "pack.json")
    if not os.path.exists(pack):
        raise FrictionError(f"--state {state}: no pack.json (not a sweep state directory)")
    pdir = os.path.join(state, f"point_{point:02d}")
    with_restart = sorted(int(d[6:]) for d in os.listdir(state) if re.fullmatch(r"point_\d+", d) and any(
        f.endswith(".restart") for f in os.listdir(os.path.join(state, d))))
    if not os.path.isdir(pdir):
        raise FrictionError(f"--point {point}: {state} has no point_{point:02d} (points with a restart file: "
                            f"{', '.join(map(str, with_restart)) or 'none'})")
    rs = sorted(f for f in os.listdir(pdir) if re.fullmatch(r"seg_\d+\.restart", f))
    if not rs:
        raise FrictionError(f"--point {point}: {pdir} holds no seg_KK.restart (points with a restart file: "
                            f"{', '.join(map(str, with_restart)) or 'none'})")
    try:
        return os.path.join(pdir, rs[-1]), read_json(os.path.join(pdir, "point.json")), read_json(pack)
    except BadFile as e:
        raise FrictionError(str(e)) from None


def dataset_of(state, dataset, preset):
    base = os.path.basename(os.path.normpath(state))
    m = re.fullmatch(r"(ds\d+)-(\w+)", base)
    dataset = dataset or (m.group(1) if m else None)
    preset = preset or (m.group(2) if m else None)
    if not dataset or not preset:
        raise FrictionError(f"--state {state}: its name is not <dataset>-<preset>: give --dataset and --preset")
    return dataset, preset


def run_shear_point(a, point, work, out):
    from .sweep.errors import SweepError
    from .sweep.runner import Sweep
    dataset, preset = dataset_of(a.state, a.dataset, a.preset)
    restart, row, pack = state_point(a.state, point)
    try:
        sw = Sweep(dataset, preset, a.np, work=os.path.abspath(a.state), quiet=True, read_only=True)
        if point >= len(sw.ds["I"]):
            raise FrictionError(f"--point {point}: {dataset} has points 0..{len(sw.ds['I']) - 1}")
        plan = sw.point_plan(point, pack)
        variables = sw.variables(plan)
    except SweepError as e:
        raise FrictionError(str(e)) from None
    if abs(plan["vwall"] - row.get("vwall", plan["vwall"])) > 1e-9 * plan["vwall"]:
        raise FrictionError(f"--point {point}: its point.json ran at wall speed {row.get('vwall')}, this "
                            f"{dataset}-{preset} at {plan['vwall']}: the state is not this data set and preset")
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    sample = sample_lines(a.every, "flow", "wall walls", "gmask(bot)+gmask(top)", True, ".")
    script = SHEAR.format(point=point, state=a.state, I=row.get("I", plan["I"]), steps=a.steps,
                          restart=os.path.abspath(restart), vwall=plan["vwall"], sample=sample)
    with open(os.path.join(work, "in.fields"), "w") as f:
        f.write(script)
    args = ["-in", "in.fields", "-log", "log.fields", "-var", "inputs", sw.inputs]
    for k, v in variables.items():
        args += ["-var", k, str(v)]
    out.write(f"friction fields: point {point} (I = {row.get('I', plan['I']):.4g}): {a.steps} steps, a sample "
              f"every {a.every}, in {os.path.relpath(work, ROOT)}\n")
    out.flush()
    rc, text = run_with_progress(sw.exe, args, work, sw.env, a.steps, f"point {point}", a.np, sw.launcher, out)
    if rc != 0:
        raise FrictionError(f"the engine failed on point {point} ({os.path.join(work, 'screen.txt')}): "
                            + engine_failure(text, rc))
    with open(os.path.join(work, "point.txt"), "w") as f:
        f.write(f"point {point} I {row.get('I', plan['I'])!r} state {a.state}\n")


def load_shear(work):
    """The dumps and the log of one point's run: dict(point, I, frames,
    contacts, rows, gamma_tilde, closure_worst)."""
    info = open(os.path.join(work, "point.txt")).read().split() if os.path.exists(os.path.join(work, "point.txt")) \
        else []
    meta = dict(zip(info[0::2], info[1::2]))
    need = ["x", "y", "z", "radius", "v_fld_wall"] + [k for k, _, _ in MECHANISMS]
    frames = [read_dump(p, need) for p in dump_files(work, "atoms")]
    contacts = [read_dump(p, ["i", "j", "diss", "gn", "gs"], kind="local") for p in dump_files(work, "contacts")]
    log = os.path.join(work, "log.fields")
    rows = thermo_rows(open(log, errors="replace").read()) if os.path.exists(log) else []
    if not rows:
        raise FrictionError(f"{log}: no thermo rows of the compute (the run did not finish?)")
    worst = check_closure(closure(frames, per_sample_global(rows)), work)
    gt = rows[-1]["gamma_tilde"]
    return dict(point=int(meta.get("point", -1)), I=float(meta.get("I", rows[-1]["I"])), I_run=rows[-1]["I"],
                frames=frames, contacts=contacts, rows=rows, gamma_tilde=gt, closure_worst=worst)


def _circles(ax, x, y, r, values, norm, cmap, edge=None):
    import numpy as np
    from matplotlib.collections import EllipseCollection
    offsets = np.column_stack([x, y])
    ec = EllipseCollection(2 * r, 2 * r, np.zeros_like(r), units="xy", offsets=offsets,
                           transOffset=ax.transData, cmap=cmap, norm=norm)
    ec.set_array(np.ma.masked_invalid(values))
    if edge is not None:
        ec.set_edgecolor(edge)
        ec.set_linewidth(0.4)
    ax.add_collection(ec)
    return ec


def _cmap():
    import matplotlib
    cmap = matplotlib.colormaps["inferno"].copy()
    cmap.set_bad("0.85")     # 0 (no contact): no colour on a log scale
    cmap.set_under("0.6")
    return cmap


def plot_shear(points, path):
    """fields-shear.png: per point (a) the slice, (b) the profile across the gap."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
    from matplotlib.colors import LogNorm
    d = SCENE["d"]
    fig, axes = plt.subplots(1, 2 * len(points), figsize=(5.2 * len(points), 7.0),
                             gridspec_kw=dict(width_ratios=[1.0, 1.6] * len(points)))
    summary = []
    for n, p in enumerate(points):
        ax, axp = axes[2 * n], axes[2 * n + 1]
        f = p["frames"][-1]
        c = f["cols"]
        gt = p["gamma_tilde"]
        zmid = 0.5 * (f["box"][2][0] + f["box"][2][1])
        ymid = c["y"].mean()
        sel = np.abs(c["z"] - zmid) < d
        order = np.argsort(-np.abs(c["z"][sel] - zmid))  # the nearest to the plane on top
        v = c["diss"][sel][order] / gt
        pos = v[v > 0]
        norm = LogNorm(vmin=max(np.percentile(pos, 2), 1e-12), vmax=pos.max()) if pos.size else None
        vals = np.where(v > 0, v, np.nan)
        wall = c["v_fld_wall"][sel][order] > 0
        ec = _circles(ax, (c["x"][sel][order] - f["box"][0][0]) / d, (c["y"][sel][order] - ymid) / d,
                      c["radius"][sel][order] / d, vals, norm, _cmap(),
                      edge=np.where(wall[:, None], [[0.2, 0.5, 1.0, 1.0]], [[0, 0, 0, 0.25]]))
        ax.set_xlim(0, (f["box"][0][1] - f["box"][0][0]) / d)
        ylo, yhi = (c["y"].min() - ymid) / d - 0.7, (c["y"].max() - ymid) / d + 0.7
        ax.set_ylim(ylo, yhi)
        ax.set_aspect("equal")
        ax.set_xlabel("x / d")
        if n == 0:
            ax.set_ylabel("(y - y_mid) / d")
        ax.set_title(f"I = {p['I']:.3g}: |z - z_mid| < d, step {f['step']}\n"
                     "grain diss / Gamma~ (blue rim: wall grain)", fontsize=8)
        cb = fig.colorbar(ec, ax=ax, fraction=0.08, pad=0.02)
        cb.ax.tick_params(labelsize=7)
        edges, means, counts = profile(p["frames"], max(8, int(round((edges_span(p["frames"])) / d))),
                                       [k for k, _, _ in MECHANISMS])
        yc = 0.5 * (edges[1:] + edges[:-1]) / d
        for k, label, colour in MECHANISMS:
            m = means[k] / gt
            if np.nanmax(np.abs(m)) == 0:
                continue
            axp.plot(m, yc, "-" if k != "stick" else ":", color=colour, label=label, lw=1.6 if k == "diss" else 1.1)
        walls = [f2["cols"] for f2 in p["frames"]]
        bot = np.mean([(w["y"][(w["v_fld_wall"] > 0) & (w["y"] < w["y"].mean())].max() - w["y"].mean()) / d for w in walls])
        top = np.mean([(w["y"][(w["v_fld_wall"] > 0) & (w["y"] > w["y"].mean())].min() - w["y"].mean()) / d for w in walls])
        inner = (yc > bot + 1) & (yc < top - 1)  # the bins of the flowing layer, a grain away from the walls
        axp.axhspan(ylo, bot, color="0.9", zorder=0)
        axp.axhspan(top, yhi, color="0.9", zorder=0)
        axp.set_ylim(ylo, yhi)
        axp.axvline(0, color="0.5", lw=0.5)
        axp.set_xlabel("rate per grain / Gamma~ (bin mean)")
        axp.set_title(f"I = {p['I']:.3g}: profile, {len(p['frames'])} samples, bins of ~d\n"
                      f"Gamma~ = {gt:.3g} W (grey: wall grains' band)", fontsize=8)
        axp.legend(fontsize=6, loc="center right")
        flowing = [np.nansum(means[k][inner] * counts[inner]) for k in ("diss", "gn", "gs")]
        axp.text(0.97, 0.03, f"flowing layer: gn {100 * flowing[1] / flowing[0]:.0f} %, gs {100 * flowing[2] / flowing[0]:.0f} %"
                 " of diss", transform=axp.transAxes, ha="right", va="bottom", fontsize=7)
        axp.tick_params(labelsize=7)
        ax.tick_params(labelsize=7)
        summary.append(dict(point=p["point"], I=p["I"], gamma_tilde=gt, samples=len(p["frames"]),
                            grains_zero=float(np.mean([np.mean(fr["cols"]["diss"] == 0) for fr in p["frames"]])),
                            **{f"{k}_mid": float(np.nanmean(means[k][inner]) / gt) for k, _, _ in MECHANISMS},
                            edge_over_mid=float(np.nanmax(means["diss"][inner]) / np.nanmin(means["diss"][inner]))))
    fig.suptitle("Shear cell: where the energy is dissipated (compute dissipation/atom; tools/friction fields shear)",
                 fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return summary


def edges_span(frames):
    return max(f["cols"]["y"].max() - f["cols"]["y"].mean() for f in frames) - \
        min(f["cols"]["y"].min() - f["cols"]["y"].mean() for f in frames)


def contact_histograms(points, keys=("diss", "gn", "gs"), decades=(-10, 2), per_decade=8):
    """{point: {key: log_histogram of all dumped contacts' key / Gamma~}} and the edges."""
    import numpy as np
    edges = np.logspace(decades[0], decades[1], (decades[1] - decades[0]) * per_decade + 1)
    out = {}
    for p in points:
        out[p["point"]] = {k: log_histogram(np.concatenate([c["cols"][k] for c in p["contacts"]]), p["gamma_tilde"],
                                            edges) for k in keys}
    return edges, out


def plot_contacts(points, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
    keys = [("diss", "total (diss)"), ("gn", "normal viscous (gn)"), ("gs", "sliding (gs)")]
    edges, hists = contact_histograms(points, [k for k, _ in keys])
    fig, axes = plt.subplots(1, len(keys), figsize=(4.2 * len(keys), 3.6), sharey=True)
    colours = ["tab:blue", "tab:red", "tab:green", "tab:purple"]
    summary = {}
    for ax, (k, label) in zip(axes, keys):
        for n, p in enumerate(points):
            h = hists[p["point"]][k]
            ax.stairs(h["fraction"], edges, color=colours[n % 4], lw=1.3,
                      label=f"I = {p['I']:.3g}: {h['n']} contacts, = 0: {100 * h['zero'] / h['n']:.0f} %, "
                            f"< 0: {100 * h['negative'] / h['n']:.1f} %")
            pos = np.concatenate([c["cols"][k] for c in p["contacts"]]) / p["gamma_tilde"]
            pos = pos[pos > 0]
            med = float(np.median(pos)) if pos.size else float("nan")
            # the share of the total carried by the top 10 % of the contacts
            srt = np.sort(pos)[::-1]
            top10 = float(srt[:max(1, srt.size // 10)].sum() / srt.sum()) if srt.size else float("nan")
            summary.setdefault(p["point"], {})[k] = dict(median=med, zero=h["zero"] / h["n"], n=h["n"],
                                                         top10_share=top10, negative=h["negative"] / h["n"])
            ax.axvline(med, color=colours[n % 4], lw=0.6, ls="--")
        ax.set_xscale("log")
        ax.set_xlabel(f"contact {k} / Gamma~")
        ax.set_title(label, fontsize=9)
        ax.legend(fontsize=6, loc="upper left")
        ax.tick_params(labelsize=7)
    axes[0].set_ylabel("fraction of all contacts per bin (8 bins/decade)")
    fig.suptitle("Contacts' dissipation rates (compute dissipation/local, all dumped samples; dashed: median of "
                 "the non-zero ones)", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return summary


def shear_main(a, out):
    words = [v for v in re.split(r"[,\s]+", a.point.strip()) if v]
    if not words or not all(re.fullmatch(r"\d+", v) for v in words):
        raise FrictionError(f"--point {a.point}: give one or more point numbers, e.g. --point 6,21")
    points = [int(v) for v in words]
    if not points:
        raise FrictionError("--point: give one or more point numbers, e.g. --point 6,21")
    state_name = os.path.basename(os.path.normpath(a.state))
    works = {k: os.path.join(a.work, f"{state_name}-p{k:02d}") for k in points}
    if not a.replot:
        for k in points:  # every point checked before any run
            state_point(a.state, k)
        for k in points:
            run_shear_point(a, k, works[k], out)
    loaded = [load_shear(works[k]) for k in points]
    os.makedirs(a.out, exist_ok=True)
    p1 = os.path.join(a.out, "fields-shear.png")
    p2 = os.path.join(a.out, "contacts-shear.png")
    s1 = plot_shear(loaded, p1)
    s2 = plot_contacts(loaded, p2)
    for p, s in zip(loaded, s1):
        out.write(f"friction fields: point {p['point']} (I = {p['I']:.4g}, run's I {p['I_run']:.4g}): {s['samples']} "
                  f"samples, Gamma~ {p['gamma_tilde']:.4g} W, dumped diss = global diss to {p['closure_worst']:.1e}; "
                  f"grains with diss = 0: {100 * s['grains_zero']:.1f} %; mid-layer rate per grain / Gamma~: "
                  + ", ".join(f"{k} {s[k + '_mid']:.3g}" for k, _, _ in MECHANISMS if s[k + '_mid'] == s[k + '_mid'])
                  + f"; max/min bin of the flowing layer's diss {s['edge_over_mid']:.3g}\n")
        for k, v in s2[p["point"]].items():
            out.write(f"friction fields: point {p['point']} contacts {k}: {v['n']} rows, = 0 {100 * v['zero']:.1f} %, "
                      f"< 0 {100 * v['negative']:.2f} %, median (> 0) {v['median']:.3g} Gamma~, top 10 % of the "
                      f"contacts carry {100 * v['top10_share']:.0f} %\n")
    out.write(f"friction fields: wrote {p1} ({os.path.getsize(p1) // 1024} kB), {p2} ({os.path.getsize(p2) // 1024} kB)\n")
    return 0


# ---- a tutorial
def tutorial_main(a, out):
    from . import tutorials
    if a.name not in tutorials.CASES:
        raise FrictionError(f"tutorial '{a.name}': not one compute dissipation runs with (tools/friction tutorials' "
                            f"list: {', '.join(tutorials.CASES)})")
    if a.name in tutorials.REFUSED:
        raise FrictionError(f"tutorial '{a.name}': its law {tutorials.REFUSED[a.name]} is refused by compute dissipation")
    if not os.path.isdir(tutorials.TUTORIALS):
        raise FrictionError(f"{tutorials.TUTORIALS} is missing (Debian's package liggghts installs it)")
    work = os.path.join(a.work, f"tutorial-{a.name}")
    if not a.replot:
        d, inp = tutorials.CASES[a.name]
        shutil.rmtree(work, ignore_errors=True)
        shutil.copytree(os.path.join(tutorials.TUTORIALS, d), work)
        script = open(os.path.join(work, inp)).read()
        capped = tutorials.cap_runs(script, a.cap)
        total = sum(int(m) for m in re.findall(r"^\s*run\s+(\d+)", capped, re.M))  # (upto runs: an upper bound)
        text = (capped + f"\n# ---- appended by tools/friction fields tutorial {a.name}\n"
                + sample_lines(a.every, "all", "", "0*x", False, "fields") + f"run {a.steps}\n")
        os.makedirs(os.path.join(work, "fields"), exist_ok=True)
        with open(os.path.join(work, "in.fields"), "w") as f:
            f.write(text)
        out.write(f"friction fields: tutorial {a.name}: its runs cut to {a.cap} steps, then {a.steps} steps with a "
                  f"sample every {a.every}, in {os.path.relpath(work, ROOT)}\n")
        out.flush()
        rc, screen = run_with_progress(EXE, ["-in", "in.fields", "-log", "log.fields"], work, environment(),
                                       total + a.steps, a.name, launcher="", out=out)
        if rc != 0:
            raise FrictionError(f"the engine failed on tutorial {a.name} ({os.path.join(work, 'screen.txt')}): "
                                + engine_failure(screen, rc))
    frames = [read_dump(p, ["x", "y", "z", "radius", "diss", "gn", "gs", "gt"]) for p in
              dump_files(os.path.join(work, "fields"), "atoms")]
    rows = thermo_rows(open(os.path.join(work, "log.fields"), errors="replace").read())
    worst = check_closure(closure(frames, per_sample_global(rows)), work)
    os.makedirs(a.out, exist_ok=True)
    path = os.path.join(a.out, f"fields-{a.name}.png")
    s = plot_tutorial(frames, a.name, path)
    out.write(f"friction fields: tutorial {a.name}: {len(frames)} samples, last step {frames[-1]['step']}: "
              f"{s['grains']} grains, {100 * s['zero']:.0f} % with diss = 0; the grains' total {s['total']:.3g} W, "
              f"the top 10 % of the grains carry {100 * s['top10']:.0f} %, the largest one {100 * s['max_share']:.0f} %; "
              "by mechanism "
              + ", ".join(f"{k} {100 * v:.0f} %" for k, v in s["shares"].items())
              + "; the diss-weighted centre of the grains (" + ", ".join(f"{k} {v:.3g}" for k, v in s["where"].items())
              + f") m, the {s['zoom_grains']} grains within +-{s['half']:.3g} m of it in x and z carry "
              f"{100 * s['zoom_share']:.0f} %, the top 10 % of the grains lie in " + ", ".join(f"{k} {lo:.3g}..{hi:.3g}" for k, (lo, hi) in s["top_box"].items())
              + f" m; dumped diss = global diss to {worst:.1e}\n")
    out.write(f"friction fields: wrote {path} ({os.path.getsize(path) // 1024} kB)\n")
    return 0


def plot_tutorial(frames, name, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.patches
    import matplotlib.pyplot as plt
    import numpy as np
    from matplotlib.colors import LogNorm
    f = frames[-1]
    c = f["cols"]
    v = c["diss"]
    pos = v[v > 0]
    # six decades below the largest: the smaller rates in the darkest colour (clip)
    norm = LogNorm(vmin=max(np.percentile(pos, 2), pos.max() * 1e-6), vmax=pos.max(), clip=True) if pos.size else None
    vals = np.where(v > 0, v, np.nan)
    fig, axes = plt.subplots(1, 3, figsize=(14, 4.8), gridspec_kw=dict(width_ratios=[1.5, 1.5, 1]))
    wsum = max(v.sum(), 1e-300)
    centre = {k: float(np.sum(c[k] * v) / wsum) for k in ("x", "y", "z")}
    half = 15 * c["radius"].max()
    views = (("x", "z", "y", None, "seen along y (the nearest grains on top)"),
             ("x", "z", "y", half, f"zoom: +-{half:.3g} m about the diss-weighted centre"))
    for ax, (h, vert, depth, zoom, title) in zip(axes[:2], views):
        order = np.argsort(-c[depth])  # the viewer's side (low y) last, on top
        ec = _circles(ax, c[h][order], c[vert][order], c["radius"][order], vals[order], norm, _cmap(),
                      edge=[[0, 0, 0, 0.2]])
        if zoom is None:
            pad = c["radius"].max()
            ax.set_xlim(c[h].min() - pad, c[h].max() + pad)
            ax.set_ylim(c[vert].min() - pad, c[vert].max() + pad)
            ax.add_patch(matplotlib.patches.Rectangle((centre[h] - half, centre[vert] - half), 2 * half, 2 * half,
                                                      fill=False, ec="tab:blue", lw=0.8))
        else:
            ax.set_xlim(centre[h] - zoom, centre[h] + zoom)
            ax.set_ylim(centre[vert] - zoom, centre[vert] + zoom)
        ax.set_aspect("equal")
        ax.set_xlabel(f"{h} [m]")
        ax.set_ylabel(f"{vert} [m]")
        ax.set_title(title, fontsize=8)
        ax.tick_params(labelsize=7)
    fig.colorbar(ec, ax=axes[1], fraction=0.05, pad=0.02, label="grain diss [W] (grey: 0; darkest: <= the lower end)")
    ax = axes[2]
    lo = math.floor(math.log10(pos.min())) if pos.size else -12
    hi = math.ceil(math.log10(pos.max())) if pos.size else 0
    edges = np.logspace(lo, hi, 4 * (hi - lo) + 1)
    shares = {}
    total = float(v.sum())
    for k, label, colour in MECHANISMS[:4]:
        allv = np.concatenate([fr["cols"][k] for fr in frames])
        h = log_histogram(allv, 1.0, edges)
        ax.stairs(h["fraction"], edges, color=colour, label=f"{label}: = 0 for {100 * h['zero'] / h['n']:.0f} %")
        shares[k] = float(np.sum([fr["cols"][k].sum() for fr in frames]) /
                          max(np.sum([fr["cols"]["diss"].sum() for fr in frames]), 1e-300))
    ax.set_xscale("log")
    ax.set_xlabel("rate per grain [W]")
    ax.set_ylabel("fraction of the grain-samples per bin")
    ax.set_title(f"all {len(frames)} samples", fontsize=8)
    ax.legend(fontsize=6)
    ax.tick_params(labelsize=7)
    fig.suptitle(f"LIGGGHTS tutorial {name}: the grains' total dissipation rate at step {f['step']} "
                 "(compute dissipation/atom; tools/friction fields tutorial)", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=80)
    plt.close(fig)
    srt = np.sort(pos)[::-1]
    shares.pop("diss", None)
    top = v >= (srt[max(0, v.size // 10 - 1)] if srt.size else np.inf)
    near = np.max(np.abs(np.column_stack([c["x"] - centre["x"], c["z"] - centre["z"]])), axis=1) <= half
    return dict(grains=v.size, zero=float(np.mean(v == 0)), total=total, shares=shares, where=centre,
                zoom_share=float(v[near].sum() / wsum), max_share=float(v.max() / wsum) if v.size else float("nan"), zoom_grains=int(near.sum()), half=half,
                top_box={k: (float(c[k][top].min()), float(c[k][top].max())) for k in ("x", "y", "z")} if top.any() else {},
                top10=float(srt[:max(1, v.size // 10)].sum() / srt.sum()) if srt.size else float("nan"))


# ---- the command line
def add_parser(sub):
    ap = sub.add_parser("fields", help="pictures of the dissipation field (dissipation/atom, dissipation/local)",
                        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    what = ap.add_subparsers(dest="fields_command", required=True)
    s = what.add_parser("shear", help="the shear cell at sweep points of a state directory")
    s.add_argument("--point", required=True, help="point numbers, comma-separated (e.g. 6,21)")
    s.add_argument("--state", default=os.path.join(ROOT, "results", "sweep-state", "ds1-fast"),
                   help="a sweep state directory (results/sweep-state/<dataset>-<preset>)")
    s.add_argument("--dataset", default=None, help="default: from the state directory's name")
    s.add_argument("--preset", default=None, help="default: from the state directory's name")
    s.add_argument("--steps", type=int, default=20000)
    s.add_argument("--every", type=int, default=500)
    s.add_argument("--np", type=int, default=1)
    s.add_argument("--out", required=True, help="directory of the PNGs")
    s.add_argument("--work", default=os.path.join(ROOT, "runs", "fields"), help="where the runs and dumps go")
    s.add_argument("--replot", action="store_true", help="draw again from the dumps in --work, no run")
    t = what.add_parser("tutorial", help="a LIGGGHTS tutorial (tools/friction tutorials' list)")
    t.add_argument("name")
    t.add_argument("--cap", type=int, default=20000, help="steps at most per run command of the tutorial")
    t.add_argument("--steps", type=int, default=2000, help="steps run after it, with the dumps")
    t.add_argument("--every", type=int, default=500)
    t.add_argument("--out", required=True)
    t.add_argument("--work", default=os.path.join(ROOT, "runs", "fields"))
    t.add_argument("--replot", action="store_true")


def main(a, out):
    for name in ("steps", "every"):
        if getattr(a, name) < 1:
            raise FrictionError(f"--{name} {getattr(a, name)}: must be at least 1")
    if a.every < 2 or a.steps < a.every:
        raise FrictionError(f"--every {a.every} --steps {a.steps}: need 2 <= every <= steps (at least one sample)")
    if a.fields_command == "shear":
        return shear_main(a, out)
    return tutorial_main(a, out)
