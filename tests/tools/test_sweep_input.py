"""The sweep's bad input, bad files and failed points, fast: `tools/friction
sweep` runs the 3-point `tiny` data set with a fake LIGGGHTS (fake_liggghts.py
as --launcher, fake_sweep.py), so every case takes a fraction of a second.

Each misuse must end with a one-line `friction sweep: ...` error that names the
option or file and the fix, exit status != 0, no Python traceback, and, for
outputs that cannot be written, before anything is computed (no pack.json).
A corrupt point.json or seg_KK.json costs that point only (the others are
computed and tabled). A failed point is retried by the next run from its last
finished segment; the run exits != 0 while any point did not finish. A
restart file that LIGGGHTS wrote truncated (full disk, exit status 0) is
found before it is relied on: the segment fails, the previous restart is
kept, and the next run completes the point. restart_problem() itself is
checked on synthetic files here and on LIGGGHTS' own files in test_sweep.
Another process holding the work directory's pack.lock is named (its pid)
while the sweep waits, and the sweep gives up after --lock-timeout."""
import csv
import os
import shutil
import stat
import struct
import subprocess
import sys
import tempfile
import time

from friction import sweep
from friction.sweep import config as cfg

import commands
from fake_sweep import FAKE, Env

FAILED = []


def check(ok, what):
    print(("PASS " if ok else "FAIL ") + what, flush=True)
    if not ok:
        FAILED.append(what)
    return ok


def last_line(out):
    lines = [line for line in out.splitlines() if line.strip()]
    return lines[-1] if lines else ""


def clean_error(rc, out, *needles):
    """Exit != 0, no traceback, last line `friction sweep: ...` containing every needle."""
    line = last_line(out)
    return rc != 0 and "Traceback" not in out and line.startswith(PREFIX) and all(n in line for n in needles)


PREFIX = "sweep.py: " if commands.LEGACY else "friction sweep: "


def rows(path):
    if not os.path.exists(path):
        return {}
    with open(path) as f:
        return {int(r["point"]): r for r in csv.DictReader(f)}


def synthetic_restart(chunks):
    """LIGGGHTS 3.8's layout: a header, then per rank an int n and n doubles (records led by their length)."""
    data = b"header" + struct.pack("<5i", 3, 1, -1, 9, -1)
    for natoms, rec in chunks:
        vals = []
        for i in range(natoms):
            vals += [float(rec)] + [1e-3 * i] * (rec - 1)
        data += struct.pack("<i", len(vals)) + struct.pack(f"<{len(vals)}d", *vals)
    return data


def test_restart_problem(tmp):
    path = os.path.join(tmp, "r.restart")
    for chunks, natoms in (([(10, 20)], 10), ([(7, 21), (5, 23)], 12), ([(0, 20), (9, 20)], 9)):
        data = synthetic_restart(chunks)
        with open(path, "wb") as f:
            f.write(data)
        check(sweep.restart_problem(path, natoms) is None and sweep.restart_problem(path) is None,
              f"restart_problem: a complete file with chunks {chunks} passes")
        check(sweep.restart_problem(path, natoms + 1) is not None, f"restart_problem: {natoms + 1} atoms expected: found")
        cuts = sorted(set(range(1, len(data), max(1, len(data) // 97))) | {len(data) - 1, len(data) - 8})
        missed = []
        for cut in cuts:
            with open(path, "wb") as f:
                f.write(data[:cut])
            if sweep.restart_problem(path, natoms) is None:
                missed.append(cut)
        check(not missed, f"restart_problem: every one of {len(cuts)} truncations of {len(data)} bytes is found "
                          f"(missed at {missed[:5]})")
    open(path, "wb").close()
    check(sweep.restart_problem(path, 10) == "is empty", "restart_problem: empty file")
    check(sweep.restart_problem(os.path.join(tmp, "nosuch.restart"), 10) == "does not exist",
          "restart_problem: missing file")


HOLD = """import fcntl, os, sys, time
fd = os.open(sys.argv[1], os.O_RDWR | os.O_CREAT)
fcntl.flock(fd, fcntl.LOCK_EX)
if len(sys.argv) > 2:
    os.write(fd, sys.argv[2].encode())
print("held", flush=True)
time.sleep(120)
"""


def test_lock(e):
    """Another process holds <work>/pack.lock (another sweep packing, or one stuck): the sweep says who
    (the pid, from what the holder wrote or from /proc/locks) while it waits, and gives up after
    --lock-timeout with one line naming the holder."""
    w = e.work("locked")
    for label, words in (("a holder that writes nothing (an older sweep)", []),
                         ("a holder that says who it is", ["pid 4242 on somehost since 2026-12-22 10:00:00"])):
        holder = subprocess.Popen([commands.PY, "-c", HOLD, os.path.join(w, "pack.lock"), *words],
                                  stdout=subprocess.PIPE, text=True, errors="replace")
        holder.stdout.readline()
        who = words[0][:8] if words else f"pid {holder.pid}"
        try:
            # without a timeout: it must say, at once, that it waits and for whom
            t0 = time.time()
            p = subprocess.Popen(commands.friction("sweep", "run", "tiny", "--preset", "tiny", "--work", w, "--csv",
                                                   w + ".csv", "--launcher", f"{commands.PY} {FAKE}"),
                                 stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, errors="replace",
                                 env=e.env, start_new_session=True)
            time.sleep(5)
            p.kill()
            out = p.communicate()[0]
            check(p.returncode is not None and "waiting for" in out and who in out and "pack.lock" in out,
                  f"{label}: while another process holds pack.lock the sweep says it waits, and for {who} "
                  f"({last_line(out)[:160]!r} after {time.time() - t0:.0f} s)")
            rc, out = e.sweep("run", w, "--lock-timeout", "1")
            check(clean_error(rc, out, "pack.lock", "still held by", who, "--lock-timeout")
                  and not os.path.exists(os.path.join(w, "pack.json")),
                  f"{label}: --lock-timeout 1: gives up with one line naming the holder: {last_line(out)[:200]}")
        finally:
            holder.kill()
            holder.wait()
    rc, out = e.sweep("run", w)
    check(rc == 0 and len(rows(w + ".csv")) == 3, f"the lock released: the sweep runs (rc {rc})")
    for bad in ("-1", "nan"):
        rc, out = e.sweep("run", w, "--lock-timeout", bad)
        check(clean_error(rc, out, f"--lock-timeout {bad}", "seconds >= 0"), f"--lock-timeout {bad}: {last_line(out)}")


def main():
    tmp = tempfile.mkdtemp(prefix="friction-sweep-input-")
    e = Env(tmp)
    test_restart_problem(tmp)

    # ---- a clean run with the fake LIGGGHTS (baseline)
    w = e.work("clean")
    rc, out = e.sweep("run", w)
    r = rows(w + ".csv")
    if not check(rc == 0 and len(r) == 3 and all(x["status"] == "ok" for x in r.values()),
                 f"fake sweep: 3 points ok, exit 0 (rc {rc})"):
        print(out[-3000:])

    # ---- --min-tP: finished points reopened and continued to at least T pressure times
    num = cfg.scene_numbers("tiny")  # (the fake engine prints its own dt into the table's rows)
    tP, dt = num["tP"], num["dt"]
    before = {k: int(x["n_segments"]) * int(x["steps_per_segment"]) * dt / tP for k, x in r.items()}
    target = 2.5 * max(before.values()) if before else 1.0
    w_clean = w
    rc, out = e.sweep("run", w_clean, "--min-tP", f"{target:.6g}")
    r2 = rows(w_clean + ".csv")
    after = {k: int(x["n_segments"]) * int(x["steps_per_segment"]) * dt / tP for k, x in r2.items()}
    check(rc == 0 and len(after) == 3 and all(after[k] >= target > before[k] for k in after)
          and all(int(r2[k]["n_segments"]) > int(r[k]["n_segments"]) for k in r2),
          f"--min-tP {target:.3g}: every point continued from {max(before.values(), default=0):.3g} t_P at most to "
          f"{min(after.values(), default=0):.3g} at least (segments {[r[k]['n_segments'] for k in sorted(r)]} -> "
          f"{[r2[k]['n_segments'] for k in sorted(r2)]}; rc {rc})")
    # a finished point that cannot be continued keeps its row: its last restart missing (a state saved
    # before finished points kept it), its segments fewer than its row counts (lost), an extension that fails
    w = e.work("keep")
    e.sweep("run", w)
    r0 = rows(w + ".csv")
    nseg = {k: int(x["n_segments"]) for k, x in r0.items()}
    os.remove(os.path.join(w, "point_00", f"seg_{nseg[0] - 1:02d}.restart"))
    os.remove(os.path.join(w, "point_01", f"seg_{nseg[1] - 1:02d}.json"))
    rc, out = e.sweep("run", w, "--min-tP", f"{target:.6g}", rules=[dict(script="segment", point=2, mode="error",
                                                                        times=99)])
    r = rows(w + ".csv")
    check(rc != 0 and "Traceback" not in out and sorted(r) == [0, 1, 2]
          and all(r[k] == r0[k] for k in r) and all(os.path.exists(os.path.join(w, f"point_{k:02d}", "point.json"))
                                                    for k in range(3)),
          f"--min-tP on points that cannot be continued: every row kept as it was (rc {rc})")
    check("point 0 SKIPPED" in out and "cannot be continued" in out and "its row is kept" in out,
          "... the missing restart is named, and that the row is kept")
    check(f"its row counts {nseg[1]} segments but" in out, "... the lost segments are named")
    check("point 2 FAILED" in out, "... the failed extension is said")

    rc, out = e.sweep("run", e.work("progress"))
    rc, out = e.sweep("run", os.path.join(tmp, "progress"), "--min-tP", f"{target:.6g}")
    check(rc == 0 and "| 0/3 points done" in out and "| 3/3 points done" not in out.split("point 0 done")[0],
          "--min-tP: the progress lines count a point being continued as not done")
    check("| 1/3 points done" in out.split("point 1 done")[0].split("point 0 done")[-1],
          "--min-tP: ... and as done once its new row is written")

    for bad in ("-1", "nan"):
        rc, out = e.sweep("run", w_clean, "--min-tP", bad)
        check(clean_error(rc, out, f"--min-tP {bad}", "pressure times >= 0"), f"--min-tP {bad}: {last_line(out)}")

    # ---- arguments
    w = os.path.join(tmp, "points")
    rc, out = e.sweep("run", w, "--points", "0,a")
    check(clean_error(rc, out, "--points '0,a'", "integers in 0..2") and not os.path.exists(w),
          f"--points 0,a: one-line error before anything is made: {last_line(out)}")
    rc, out = e.sweep("run", w, "--points", "7")
    check(clean_error(rc, out, "--points [7] outside 0..2"), f"--points 7: {last_line(out)}")
    w = e.work("launcher")
    rc, out = e.sweep("run", w, launcher="nosuch-mpirun -np {np}")
    check(clean_error(rc, out, "--launcher", "'nosuch-mpirun' is not a program on PATH")
          and not os.path.exists(os.path.join(w, "pack.json")), f"missing launcher: {last_line(out)}")
    rc, out = e.sweep("run", w, launcher="mpirun -np {n}")
    check(clean_error(rc, out, "--launcher", "{np}"), f"launcher with an unknown placeholder: {last_line(out)}")
    w = e.work("noexe")
    rc, out = e.sweep("run", w, env=dict(e.env, FRICTION_EXE=os.path.join(tmp, "nosuch", "liggghts-friction")))
    check(clean_error(rc, out, "liggghts-friction is missing", "FRICTION_EXE", "tools/build.sh"),
          f"missing LIGGGHTS executable: {last_line(out)}")

    # ---- outputs that cannot be written: refused before computing
    afile = os.path.join(tmp, "afile")
    open(afile, "w").close()
    w = e.work("csvdir")
    rc, out = e.sweep("run", w, csv_path=os.path.join(afile, "t.csv"))
    check(clean_error(rc, out, "cannot write in the table's directory", f"{afile} is a file", "--csv")
          and not os.path.exists(os.path.join(w, "pack.json")), f"--csv under a file: {last_line(out)}")
    rc, out = e.sweep("run", w, csv_path=tmp)
    check(clean_error(rc, out, f"--csv {tmp} is a directory"), f"--csv a directory: {last_line(out)}")
    ro = os.path.join(tmp, "readonly.csv")
    open(ro, "w").close()
    os.chmod(ro, stat.S_IRUSR | stat.S_IRGRP)
    rc, out = e.sweep("run", w, csv_path=ro)
    check(clean_error(rc, out, ro, "read-only") and not os.path.exists(os.path.join(w, "pack.json")),
          f"read-only --csv: {last_line(out)}")
    rc, out = e.sweep("run", os.path.join(afile, "work"))
    check(clean_error(rc, out, "cannot write in the work directory", "--work"), f"--work under a file: {last_line(out)}")
    w = e.work("otherset", e_ref=0.9)
    rc, out = e.sweep("run", w)
    check(clean_error(rc, out, "restitution.json", "another data set", "--work"),
          f"work directory of another data set: {last_line(out)}")

    # ---- corrupt files
    w = e.work("emptypack")
    open(os.path.join(w, "pack.json"), "w").close()
    rc, out = e.sweep("run", w)
    check(clean_error(rc, out, "pack.json: is empty", "delete it"), f"empty pack.json: {last_line(out)}")

    w = e.work("corruptrow")
    e.sweep("run", w)
    with open(os.path.join(w, "point_01", "point.json"), "w") as f:
        f.write('{"point": 1, "status": "ok", "mu7": 0.4')  # cut short
    rc, out = e.sweep("table", w)
    r = rows(w + ".csv")
    check(clean_error(rc, out, "point_01/point.json", "not valid JSON") and sorted(r) == [0, 2],
          f"table with a corrupt point.json: the other rows written ({sorted(r)}), {last_line(out)}")
    rc, out = e.sweep("run", w, rules=[dict(script="segment", mode="error", times=99)])
    r = rows(w + ".csv")
    check(rc == 0 and "Traceback" not in out and "made again from its segments" in out
          and sorted(r) == [0, 1, 2] and r[1]["status"] == "ok",
          f"run with a corrupt point.json: its row made again from the segments, no LIGGGHTS run (rc {rc})")

    for content, needle in (("{", "not valid JSON"), ("", "is empty"), ("{}", "lacks the numbers")):
        w = e.work("corruptseg" + str(len(content)))
        rc, out = e.sweep("run", w, rules=[dict(script="segment", point=1, seg=2, mode="error")])
        with open(os.path.join(w, "point_01", "seg_01.json"), "w") as f:
            f.write(content)
        rc, out = e.sweep("run", w)
        r = rows(w + ".csv")
        check(clean_error(rc, out, "1 of 3 points did not finish", "point_01/seg_01.json", needle, "delete")
              and r[0]["status"] == "ok" and r[2]["status"] == "ok",
              f"seg_01.json '{content}': point 1 skipped, points 0 and 2 tabled: {last_line(out)[:200]}")

    # ---- failed points are retried
    w = e.work("retry")
    rc, out = e.sweep("run", w, rules=[dict(script="segment", point=1, seg=1, mode="error")])
    r = rows(w + ".csv")
    check(clean_error(rc, out, "1 of 3 points did not finish", "point 1: failed", "Rerun the same command")
          and r[1]["status"].startswith("failed") and r[0]["status"] == "ok" and r[2]["status"] == "ok",
          f"a failed point: exit != 0, others done: {last_line(out)[:200]}")
    rc, out = e.sweep("run", w)
    r = rows(w + ".csv")
    check(rc == 0 and "point 1: retrying it" in out and "resuming after segment 0" in out
          and all(x["status"] == "ok" for x in r.values()) and r[1]["n_segments"] == "3",
          f"the next run retries it from its last finished segment (rc {rc})")

    # ---- a truncated restart file with exit status 0 (full disk)
    w = e.work("truncated")
    rc, out = e.sweep("run", w, rules=[dict(script="segment", point=0, seg=1, mode="truncate")])
    p0 = os.path.join(w, "point_00")
    check(clean_error(rc, out, "point 0: failed", "seg_01.restart", "complete atom data")
          and not os.path.exists(os.path.join(p0, "seg_01.json")) and os.path.exists(os.path.join(p0, "seg_00.restart"))
          and not os.path.exists(os.path.join(p0, "seg_01.restart")),
          f"truncated seg_01.restart: segment failed, seg_00.restart kept: {last_line(out)[:200]}")
    rc, out = e.sweep("run", w)
    r = rows(w + ".csv")
    check(rc == 0 and all(x["status"] == "ok" for x in r.values()), f"the next run completes the point (rc {rc})")
    # an engine that ran at another dt than the point's (its inputs ignore dtfrac): the segment fails, named
    w = e.work("wrongdt")
    rc, out = e.sweep("run", w, rules=[dict(script="segment", point=1, seg=1, mode="wrongdt")])
    check(clean_error(rc, out, "point 1: failed", "ran segment 1 at dt", "do not set the sweep's dtfrac")
          and not os.path.exists(os.path.join(w, "point_01", "seg_01.json")),
          f"an engine at another dt: segment failed, not kept: {last_line(out)[:200]}")
    for mode, needle in (("silent", "lacks the sweep's printed values"), ("norestart", "seg_00.restart does not exist")):
        w = e.work(mode)
        rc, out = e.sweep("run", w, rules=[dict(script="segment", point=2, seg=0, mode=mode)])
        check(clean_error(rc, out, "point 2: failed", needle), f"exit 0 but {mode}: {last_line(out)[:200]}")
    w = e.work("truncpack")
    rc, out = e.sweep("run", w, rules=[dict(script="pack", mode="truncate")])
    check(clean_error(rc, out, "pack.restart", "complete atom data", "rerun")
          and not os.path.exists(os.path.join(w, "pack.json")) and not os.path.exists(os.path.join(w, "pack.restart")),
          f"truncated pack.restart: refused, removed: {last_line(out)[:200]}")
    rc, out = e.sweep("run", w)
    check(rc == 0 and len(rows(w + ".csv")) == 3, f"the next run packs again and completes (rc {rc})")

    test_lock(e)

    # ---- a work file that cannot be written mid-run (here a file where the point's directory goes)
    w = e.work("unwritable")
    open(os.path.join(w, "point_01"), "w").close()
    rc, out = e.sweep("run", w)
    check(clean_error(rc, out, "cannot write", "point_01", "rerun the same command"),
          f"a work file that cannot be written: {last_line(out)[:200]}")

    shutil.rmtree(tmp, ignore_errors=True)
    print(f"test_sweep_input: {len(FAILED)} failed")
    sys.exit(1 if FAILED else 0)


if __name__ == "__main__":
    main()
