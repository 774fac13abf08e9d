"""Profiles across the gap of a steady sweep point (compute dissipation's
`profile` array): velocity, shear rate, solid fraction, granular temperature,
contact / kinetic / total stresses, dissipation density and the local Eq. 4.

  tools/friction profiles run ds1 17 --preset fast --bins 20 --strain 2
  tools/friction profiles plot results/profiles/ds1-fast-p13.csv ... --out results/profiles/profiles.png

`run` continues point 17's last segment restart (runs/<dataset>-<preset>/point_17,
left by the sweep) for `--strain` more strain with a new compute of 20
bins, and writes results/profiles/<dataset>-<preset>-p17.csv: one row per
bin, the columns of src/core/profile_columns.def, plus the point's I, the
run's vector totals (layer_h, mu_total_of_means, ...) as comment lines.
"""
import argparse
import csv
import os
import tempfile

from . import columns
from .engine import ROOT, run as run_engine
from .errors import FrictionError
from .files import read_json
from .scene import SCENE
from .sweep.runner import Sweep, failure
from .sweep.segments import parse_pairs

VECTOR_KEYS = ["I", "mu7_of_means", "mu6_of_means", "mu_total_of_means", "mu6_total_of_means", "mu7_layer_of_means",
               "layer_h", "phi", "Z", "samples", "gammadot", "gammadot_profile", "diss", "stick_power"]


def last_restart(pdir):
    rs = sorted(f for f in os.listdir(pdir) if f.startswith("seg_") and f.endswith(".restart"))
    if not rs:
        raise FrictionError(f"no segment restart in {pdir} (run the sweep point first)")
    return os.path.join(pdir, rs[-1])


def run(args):
    """`profiles run`: the profile of one point, written to a CSV (see the module's text)."""
    sw = Sweep(args.dataset, args.preset, 1, quiet=True)
    pdir = os.path.join(sw.work, f"point_{args.point:02d}")
    point = read_json(os.path.join(pdir, "point.json"))
    pack = read_json(os.path.join(sw.work, "pack.json"))
    plan = sw.point_plan(args.point, pack)
    nseg = int(plan["nseg"] * args.strain / sw.pr["seg_strain"])
    every = max(1, min(100, nseg // 2000))
    nb = args.bins
    ncol = len(columns.PROFILE_KEYS)
    prof_cols = " ".join(f"c_prof[{k + 1}]" for k in range(ncol))
    vec = " ".join(f"{k} $(c_prof[{columns.diss_index(k)}])" for k in VECTOR_KEYS)
    script = f"""
include ${{inputs}}/shear_params.lmp
include ${{inputs}}/columns.lmp
variable restart_file index {last_restart(pdir)}
variable vwall equal {plan['vwall']!r}
include ${{inputs}}/shear_restart.lmp
compute prof flow dissipation wall walls start $(step+1) every {every} profile {nb}
fix out all ave/time 1 1 {nseg} {prof_cols} mode vector file profile.txt
thermo_style custom step f_walls[${{col_wall_sigma_top}}] c_prof[${{col_mu7_of_means}}] c_prof[${{col_phi}}]
thermo {max(1, nseg // 5)}
run {nseg}
print "profile vector: {vec}"
"""
    with tempfile.TemporaryDirectory(prefix="friction-profile-") as tmp:
        with open(os.path.join(tmp, "in.profile"), "w") as f:
            f.write(script)
        cmd = ["-in", "in.profile", "-log", "log.profile", "-var", "inputs", sw.inputs]
        for k, v in sw.variables(plan).items():  # (the point's own time step: preset quick)
            cmd += ["-var", k, str(v)]
        print(f"friction profiles: point {args.point} (I = {plan['I']:.4g}): {nseg} steps, {nb} bins", flush=True)
        rc, text = run_engine(sw.exe, cmd, args.np, sw.launcher, cwd=tmp, env=sw.env)
        if rc != 0:
            raise FrictionError(f"LIGGGHTS failed on point {args.point}: {failure(text, rc)}")
        rows = [line.split() for line in open(os.path.join(tmp, "profile.txt")) if line.strip() and line[0] != "#"]
        rows = [row[1:] for row in rows if len(row) == ncol + 1][-nb:]
        vector = parse_pairs(text, "profile vector:")
    out = args.out or os.path.join(ROOT, "results", "profiles", f"{args.dataset}-{args.preset}-p{args.point:02d}.csv")
    os.makedirs(os.path.dirname(out), exist_ok=True)
    with open(out, "w", newline="") as f:
        f.write(f"# tools/friction profiles run {args.dataset} {args.point} --preset {args.preset} --bins {nb} "
                f"--strain {args.strain}; I_target {plan['I']:.6g}; sweep row mu7 {point.get('mu7', float('nan')):.6g}\n")
        f.write("# vector: " + " ".join(f"{k} {vector.get(k, float('nan')):.10g}" for k in VECTOR_KEYS) + "\n")
        w = csv.writer(f)
        w.writerow(columns.PROFILE_KEYS)
        w.writerows(rows)
    print(f"friction profiles: wrote {os.path.relpath(out, ROOT)}")


def read(path):
    """(the vector line's {key: value}, {column: [values]}) of a profile CSV."""
    meta = {}
    with open(path) as f:
        lines = f.readlines()
    for line in lines:
        if line.startswith("# vector:"):
            parts = line.split()[2:]
            meta = {parts[k]: float(parts[k + 1]) for k in range(0, len(parts) - 1, 2)}
    body = [line for line in lines if not line.startswith("#")]
    rows = list(csv.DictReader(body))
    data = {k: [float(r[k]) for r in rows] for k in rows[0]}
    return meta, data


def plot(args):
    """`profiles plot`: the profiles of the CSV files, one row of panels each."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    sets = [(p, *read(p)) for p in args.files]
    panels = [("vx", "v_x [m/s]"), ("gammadot", "local shear rate [1/s]"), ("phi", "phi"),
              ("temperature", "T [m^2/s^2]"), ("stress", "stress / P"), ("diss", "work density / (P gammadot)"),
              ("mu", "friction")]
    fig, axes = plt.subplots(len(sets), len(panels), figsize=(3.0 * len(panels), 2.6 * len(sets)), squeeze=False)
    P = SCENE["P"]
    for row, (path, meta, d) in enumerate(sets):
        y = d["y_over_h"]
        gd = meta.get("gammadot", 1.0)
        for col, (key, label) in enumerate(panels):
            ax = axes[row][col]
            if key == "stress":
                ax.plot(y, [v / P for v in d["sigma_yy_contact"]], "b-", label="sigma_yy contact")
                ax.plot(y, [v / P for v in d["sigma_yy_total"]], "b--", label="sigma_yy total")
                ax.plot(y, [v / P for v in d["sigma_yx_contact"]], "r-", label="shear contact")
                ax.plot(y, [v / P for v in d["sigma_yx_total"]], "r--", label="shear total")
                ax.plot(y, [v / P for v in d["sigma_yy_kin"]], "b:", label="sigma_yy kinetic")
                ax.plot(y, [v / P for v in d["sigma_yx_kin"]], "r:", label="shear kinetic")
            elif key == "diss":
                for k, style in (("diss_n", "g-"), ("diss_s", "m-"), ("stick", "k:"), ("work", "k-")):
                    ax.plot(y, [v / (P * gd) for v in d[k]], style, label=k)
            elif key == "mu":
                ax.plot(y, d["mu_total"], "r-", label="mu total stress")
                ax.plot(y, d["mu6_local"], "k--", label="local Eq. 4")
                ax.axhline(meta.get("mu_total_of_means", float("nan")), color="gray", lw=0.8, label="bulk (slab)")
                ax.set_ylim(0, 1.2)
            else:
                ax.plot(y, d[key], "k.-")
            if row == 0:
                ax.set_title(label, fontsize=9)
            if col == 0:
                ax.set_ylabel(f"I = {meta.get('I', float('nan')):.3g}\n{os.path.basename(path)}", fontsize=8)
            if row == len(sets) - 1:
                ax.set_xlabel("y / h")
            if key in ("stress", "diss", "mu") and row == 0:
                ax.legend(fontsize=6)
            ax.tick_params(labelsize=7)
    fig.suptitle("Profiles across the gap (compute dissipation profile; bins h/N, bin 1 at the bottom wall)", fontsize=10)
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    fig.savefig(args.out, dpi=110)
    print(f"friction profiles: wrote {args.out}")


def add_parser(sub):
    ap = sub.add_parser("profiles", help="profiles across the gap of a sweep point", description=__doc__,
                        formatter_class=argparse.RawDescriptionHelpFormatter)
    what = ap.add_subparsers(dest="profiles_command", required=True)
    r = what.add_parser("run")
    r.add_argument("dataset")
    r.add_argument("point", type=int)
    r.add_argument("--preset", default="fast")
    r.add_argument("--bins", type=int, default=20)
    r.add_argument("--strain", type=float, default=2.0)
    r.add_argument("--np", type=int, default=1)
    r.add_argument("--out", default=None)
    p = what.add_parser("plot")
    p.add_argument("files", nargs="+")
    p.add_argument("--out", default=os.path.join(ROOT, "results", "profiles", "profiles.png"))


def main(args, out):
    run(args) if args.profiles_command == "run" else plot(args)
    return 0
