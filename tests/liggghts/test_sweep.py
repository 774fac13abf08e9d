"""The sweep (tools/friction sweep) end to end on the 3-point `tiny` data set (300 grains, short
segments): the table's schema and contents, kill -9 in the middle of a point
and resume (the table must equal an uninterrupted run's, bit for bit, since
write_restart/read_restart continue exactly on one rank), the Slurm script,
and inputs/sweep_print.lmp against the compute's column list."""
import csv
import os
import re
import shutil
import signal
import subprocess
import sys
import time

import harness

from friction import sweep  # noqa: E402  (python/, on sys.path through harness)

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
SWEEP = [sys.executable, "-m", "friction", "sweep"]
TIMING = ("wall_time", "wall_time_err", "pack_wall_time", "time_share", "time_share_err")  # wall-clock


def table(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    return rows[0], [dict(zip(rows[0], r)) for r in rows[1:]]


def main():
    c = harness.Checks("test_sweep")
    tmp = harness.tmpdir(prefix="sweep-")  # removed at exit (harness)

    # ---- the column list printed by the segment script is the compute's
    text = open(os.path.join(harness.INPUTS, "sweep_print.lmp")).read()
    cols = harness.columns.diss_vector_keys()  # the published order: layout 1, then the appended keys
    found = dict(re.findall(r"(\w+) \$\(c_diss\[(\d+)\]\)", text))
    c.check(all(found.get(n) == str(k + 1) for k, n in enumerate(cols)) and len(found) == len(cols)
            and sorted(cols) == sorted(harness.DISS_MEANS + [m + "_std" for m in harness.DISS_MEANS] +
                                       harness.DISS_EXTRAS),
            f"sweep_print.lmp prints all {len(cols)} compute columns at their indices")

    # ---- A: the whole tiny data set, uninterrupted
    a = os.path.join(tmp, "a")
    t0 = time.time()
    proc = subprocess.run(SWEEP + ["run", "tiny", "--preset", "tiny", "--work", a, "--csv", a + ".csv"],
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, errors="replace")
    print(proc.stdout[-3000:])
    c.check(proc.returncode == 0, f"3-point sweep ran ({time.time() - t0:.0f} s)")
    header, rows = table(a + ".csv")
    c.check(header == sweep.TABLE_COLUMNS, f"CSV header is the documented schema ({len(header)} columns)")
    c.check(len(rows) == 3 and all(r["status"] == "ok" for r in rows), "3 rows, all status ok")
    for r in rows:
        vals = {k: float(r[k]) for k in ("mu7", "mu7_err", "mu_wall", "phi", "Z", "I", "gn_norm", "gs_norm",
                                         "sigma_top_over_P", "strain_window")}
        I_t = float(r["I_target"])
        c.check(all(v == v and abs(v) < 1e300 for v in vals.values()), f"point {r['point']}: finite values")
        c.check(0.3 * I_t < vals["I"] < 3 * I_t and 0.1 < vals["mu7"] < 1.0 and 0.3 < vals["phi"] < 0.65
                and 0 < vals["Z"] < 6, f"point {r['point']}: I {vals['I']:.3g} (target {I_t}), mu7 {vals['mu7']:.3f}, "
                f"phi {vals['phi']:.3f}, Z {vals['Z']:.2f} in the physical range")
        c.check(int(r["n_segments"]) == 3 and int(r["window_start"]) >= 1, f"point {r['point']}: segment 0 dropped")
        # the premise of sweep.decumulate: the compute's statistics continue
        # across the segments' restart files, so segment n prints means over
        # n + 1 segments' samples
        segs = [sweep.read_json(os.path.join(a, f"point_{int(r['point']):02d}", f"seg_{n:02d}.json")) for n in range(3)]
        counts = [s["samples"] for s in segs]
        c.check(counts[0] > 0 and all(abs(counts[n] - (n + 1) * counts[0]) <= n for n in range(3)),
                f"point {r['point']}: printed sample counts {counts} are cumulative (decumulate's premise)")
        blocks = sweep.decumulate(segs)
        c.check(all(abs(blk["samples"] - counts[0]) <= 1 for blk in blocks),
                f"point {r['point']}: decumulated blocks hold one segment's samples each")

    # ---- the figures, the paper comparison and the friction measures from this tiny table, in one command each
    study = os.path.join(ROOT, "studies", "hurley2015")
    figs = os.path.join(tmp, "figs")
    for args, what in ((["-m", "friction", "figures", "--ds1", a + ".csv", "--ds2", a + ".csv", "--out", figs],
                        "figures.py"),
                       ([os.path.join(study, "paper_table.py"), "--ds1", a + ".csv", "--ds2", a + ".csv",
                         "--paper-size", a + ".csv", "--any-table"], "paper_table.py"),
                       ([os.path.join(study, "friction_measures.py"), a + ".csv"], "friction_measures.py"),
                       ([os.path.join(study, "balance_drift.py"), a, "0", "--preset", "tiny"], "balance_drift.py")):
        proc = subprocess.run([sys.executable] + args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                              errors="replace", env=dict(os.environ, MPLBACKEND="Agg"))
        made = what != "figures.py" or all(os.path.exists(os.path.join(figs, f"fig{n}.png"))
                                           for n in ("3b", "4", "5", "6", "7", "8"))
        c.check(proc.returncode == 0 and made and "|" in proc.stdout + "|",
                f"{what} on the tiny table ({proc.stdout.strip().splitlines()[-1][:100] if proc.stdout.strip() else ''})")

    # ---- sweep.restart_problem on LIGGGHTS' own restart files (1 rank here, 2 ranks below) and truncations
    natoms = sweep.pack_atoms(sweep.read_json(os.path.join(a, "pack.json")))
    files = [os.path.join(a, "pack.restart")] + [os.path.join(a, f"point_{k:02d}", "seg_02.restart") for k in range(3)]
    c.check(natoms and all(sweep.restart_problem(f, natoms) is None for f in files),
            f"restart_problem accepts the sweep's {len(files)} restart files ({natoms} atoms)")
    two = harness.run(harness.lattice_script() + "write_restart two.restart\n", np=2)
    two_path = os.path.join(two.workdir, "two.restart")
    c.check(two.returncode == 0 and sweep.restart_problem(two_path, 324) is None
            and sweep.restart_problem(two_path, 323) is not None,
            "restart_problem accepts a 2-rank restart file with its 324 atoms, not with 323")
    missed = []
    for f in files[:2] + [two_path]:
        data = open(f, "rb").read()
        for cut in (len(data) // 3, len(data) // 2, len(data) - 8, len(data) - 1):
            cut_path = os.path.join(tmp, "cut.restart")
            with open(cut_path, "wb") as out:
                out.write(data[:cut])
            if sweep.restart_problem(cut_path, natoms if f != two_path else 324) is None:
                missed.append((os.path.basename(f), cut))
    c.check(not missed, f"restart_problem finds every truncation of them (missed {missed})")

    # ---- B: same sweep, killed with SIGKILL in the middle of point 1, then resumed
    b = os.path.join(tmp, "b")
    os.makedirs(b)
    for f in ("pack.json", "pack.restart", "restitution.json"):  # same packing (deterministic anyway)
        shutil.copy(os.path.join(a, f), os.path.join(b, f))
    p = subprocess.Popen(SWEEP + ["run", "tiny", "--preset", "tiny", "--work", b, "--csv", b + ".csv"],
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, errors="replace",
                         start_new_session=True)
    seg1_log = os.path.join(b, "point_01", "log.seg_01")
    deadline = time.time() + 300
    while not os.path.exists(seg1_log) and time.time() < deadline and p.poll() is None:
        time.sleep(0.02)
    os.killpg(p.pid, signal.SIGKILL)
    p.wait()
    killed_mid = (os.path.exists(os.path.join(b, "point_01", "seg_00.json"))
                  and not os.path.exists(os.path.join(b, "point_01", "point.json")))
    c.check(killed_mid, "killed with SIGKILL while point 1 was unfinished (its segment 0 done)")
    proc = subprocess.run(SWEEP + ["run", "tiny", "--preset", "tiny", "--work", b, "--csv", b + ".csv"],
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, errors="replace")
    c.check(proc.returncode == 0 and "point 1 (I = 0.15): resuming after segment" in proc.stdout,
            "the rerun resumed point 1 from its last finished segment")
    _, rows_b = table(b + ".csv")
    same = len(rows_b) == len(rows) and all(ra[k] == rb[k] for ra, rb in zip(rows, rows_b) for k in header
                                            if k not in TIMING)
    if not same:
        for ra, rb in zip(rows, rows_b):
            print("differs:", [(k, ra[k], rb[k]) for k in header if k not in TIMING and ra[k] != rb[k]][:5])
    c.check(same, "resumed table equals the uninterrupted one in every non-timing column")

    # ---- the Slurm array script
    proc = subprocess.run(SWEEP + ["slurm", "tiny", "--preset", "tiny", "--np", "4", "--work", a],
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, errors="replace")
    script = proc.stdout
    syntax = subprocess.run(["bash", "-n"], input=script, text=True, errors="replace").returncode
    c.check(proc.returncode == 0 and "#SBATCH --array=0-2" in script and "--points $SLURM_ARRAY_TASK_ID" in script
            and "--ntasks=4" in script and syntax == 0, "Slurm script: one array task per point, valid bash")

    # ---- bad input
    proc = subprocess.run(SWEEP + ["run", "nosuch"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                          errors="replace")
    c.check(proc.returncode != 0 and "unknown data set 'nosuch'" in proc.stdout, "unknown data set is refused")
    proc = subprocess.run(SWEEP + ["run", "tiny", "--preset", "tiny", "--points", "7", "--work", a],
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, errors="replace")
    c.check(proc.returncode != 0 and "--points [7] outside 0..2" in proc.stdout, "out-of-range point is refused")
    shutil.rmtree(tmp, ignore_errors=True)
    c.done()


if __name__ == "__main__":
    main()
