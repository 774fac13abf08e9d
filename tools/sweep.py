#!/usr/bin/python3
"""Shear sweeps: one data set (tools/sweep_config.py) at one preset, each point
a steady-state average of inputs/in.shear's cell, run with mpirun.

  /usr/bin/python3 tools/sweep.py run ds1 --preset reduced --np 1
  /usr/bin/python3 tools/sweep.py run ds1 --preset paper --points 3,4   # some points only
  /usr/bin/python3 tools/sweep.py slurm ds1 --preset paper --np 32 > ds1.sbatch
  /usr/bin/python3 tools/sweep.py table ds1 --preset reduced             # rebuild the CSV
  /usr/bin/python3 tools/sweep.py table ds1 --preset reduced --rebuild   # ... and each row from its segments

Work goes to runs/<dataset>-<preset>/ (--work), the table to
results/<dataset>-<preset>.csv (--csv). How a point runs:
  1. the data set's packing (inputs/sweep_pack.lmp) is made once and shared;
  2. the point shears it at the wall speed of its I in segments of seg_strain,
     each one LIGGGHTS run (inputs/sweep_segment.lmp) from the previous
     segment's restart file; compute dissipation's statistics continue through
     the restart files, and decumulate() recovers one block average per
     segment;
  3. after each segment the steady window is chosen (steady_window) and the
     point stops when the window holds at least min_segments - 1 blocks... see
     `point_done`; its row is the mean of the window's blocks, with standard
     errors from the block-to-block scatter.
Resuming: every finished segment leaves seg_KK.json (written atomically after
LIGGGHTS exits) and seg_KK.restart; a rerun of the same command skips finished
points and continues an unfinished one from its last finished segment, so a
sweep killed even with SIGKILL loses at most the segment in progress. Failed
points are retried the same way; the run exits 1 while any point did not
finish. Restart files are checked (restart_problem) before they are relied on.
"""
import argparse
import csv
import fcntl
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import threading
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)
import sweep_config as cfg  # noqa: E402
import columns  # noqa: E402
from friction_env import ENV, EXE, INPUTS, RESTITUTION  # noqa: E402

# Quantities whose block series decide the steady window (MSER on each).
# mu_wall (wall force ratio) is left out: a few dozen wall contacts make its
# block means 5-10 times noisier than the volume-averaged mu7.
STEADY_KEYS = ("mu7", "phi", "Z")
# ... and, where the momentum rule applies (preset momentum_tol) and the blocks
# have it, the walls' shear stress over the bulk's total shear stress: at high I
# it relaxes to 1 over ~100-200 t_P while mu7, phi and Z no longer drift
# measurably (docs/friction-measures.md); its drift keeps those blocks out.
BALANCE_STEADY_KEY = "shear_balance"


def tmp_name(path):
    """A temporary name next to path, own to this process and thread (parallel
    Slurm tasks and threads write the same table and caches)."""
    return f"{path}.{os.getpid()}.{threading.get_ident()}.tmp"


def write_json(path, obj):
    """Atomic: a reader (or a resumed sweep) sees the old file or the new one."""
    tmp = tmp_name(path)
    with open(tmp, "w") as f:
        json.dump(obj, f, indent=1, sort_keys=True)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


class BadFile(ValueError):
    """A work file that cannot be used; str() names the file and what is wrong."""

    def __init__(self, path, reason):
        super().__init__(f"{path}: {reason}")
        self.path, self.reason = path, reason


class PointSkipped(Exception):
    """A point that cannot be run or tabled now; str() says why and how to fix it."""


def read_json(path):
    """The JSON object in path; BadFile (naming the file) when it is unreadable,
    empty, not JSON or not an object."""
    try:
        with open(path) as f:
            text = f.read()
    except (OSError, UnicodeDecodeError) as e:
        raise BadFile(path, f"cannot be read ({getattr(e, 'strerror', None) or e})") from None
    if not text.strip():
        raise BadFile(path, "is empty")
    try:
        obj = json.loads(text)
    except json.JSONDecodeError as e:
        raise BadFile(path, f"is not valid JSON ({e.msg}, line {e.lineno} column {e.colno})") from None
    if not isinstance(obj, dict):
        raise BadFile(path, f"holds a JSON {type(obj).__name__}, not an object")
    return obj


# keys every segment file must have (point_done, decumulate)
SEGMENT_KEYS = ("samples", "steps", "strain", "wall_time", "mu7", "phi", "Z", "sigma_top_over_P",
                "sigma_bottom_over_P", "mu_wall")


def read_segments(pdir):
    """Finished segments of a point (their printed, cumulative values), in
    order; stops at the first gap. BadFile for a corrupt one."""
    segs = []
    while True:
        j = os.path.join(pdir, f"seg_{len(segs):02d}.json")
        if not os.path.exists(j):
            return segs
        seg = read_json(j)
        missing = [k for k in SEGMENT_KEYS if not isinstance(seg.get(k), (int, float))]
        if missing:
            raise BadFile(j, f"lacks the numbers {', '.join(missing)}")
        segs.append(seg)


def restart_problem(path, natoms=None):
    """None when path is a complete LIGGGHTS restart file (with natoms atoms,
    when given), else what is wrong with it. LIGGGHTS 3.8 writes the atoms
    last, one chunk per rank (an int n, then n doubles tiling into per-atom
    records whose first value is the record's length), and exits 0 even when
    the disk filled up under write_restart: such a file ends inside its atom
    data. The chunks are found backwards from the end of the file."""
    if not os.path.exists(path):
        return "does not exist"
    try:
        raw = np.fromfile(path, dtype=np.uint8)
    except OSError as e:
        return f"cannot be read ({e.strerror})"
    size = raw.size
    if size == 0:
        return "is empty"
    cands = []  # (byte offset, int there, end of a chunk starting there) at the 4 alignments
    for a in range(4):
        k = (size - a) // 4
        if k > 0:
            ints = np.frombuffer(raw[a:a + 4 * k].tobytes(), "<i4").astype(np.int64)
            offs = a + 4 * np.arange(k, dtype=np.int64)
            cands.append((offs, ints, offs + 4 + 8 * ints))

    def records(start, n):  # atom records tiling the n doubles at start, or -1
        buf = np.frombuffer(raw[start:start + 8 * n].tobytes(), "<f8")
        pos = count = 0
        while pos < n:
            m = buf[pos]
            if not (2 <= m <= 1e6 and m == int(m)) or pos + int(m) > n:
                return -1
            pos += int(m)
            count += 1
        return count

    end, atoms, chunks = size, 0, 0
    while natoms is None or atoms < natoms:
        found = None
        for offs, ints, ends in cands:
            for i in np.nonzero((ends == end) & (ints > 0))[0][::-1]:
                c = records(int(offs[i]) + 4, int(ints[i]))
                if c > 0:
                    found = (int(offs[i]), c)
                    break
            if found:
                break
        if not found:
            break
        end, atoms, chunks = found[0], atoms + found[1], chunks + 1
    if chunks == 0:
        return "does not end with complete atom data (truncated, e.g. written on a full disk)"
    if natoms is not None and atoms != natoms:
        return (f"holds {atoms} atoms in its last {chunks} chunk(s), not {natoms} (truncated, e.g. written "
                f"on a full disk)")
    return None


def pack_atoms(pack):
    """Grain count of a packing (pack.json), or None if it does not say."""
    try:
        return int(pack["walls_bottom"] + pack["walls_top"] + pack["flowing"])
    except (KeyError, TypeError, ValueError):
        return None


def probe_writable(directory, what, fix):
    """SystemExit naming directory when a file cannot be created in it."""
    parent = directory
    while parent and not os.path.exists(parent):
        parent = os.path.dirname(parent)
    if parent and not os.path.isdir(parent):
        raise SystemExit(f"sweep.py: cannot write in {what} {directory}: {parent} is a file, not a directory: {fix}")
    try:
        os.makedirs(directory, exist_ok=True)
        fd, probe = tempfile.mkstemp(prefix=".sweep-probe-", dir=directory)
        os.close(fd)
        os.remove(probe)
    except OSError as e:
        raise SystemExit(f"sweep.py: cannot write in {what} {directory} ({e.strerror or e}): {fix}") from None


def parse_pairs(text, tag):
    out = {}
    for line in text.splitlines():
        if line.startswith(tag):
            parts = line[len(tag):].split()
            for k in range(0, len(parts) - 1, 2):
                try:
                    out[parts[k]] = float(parts[k + 1])
                except ValueError:
                    out[parts[k]] = float("nan")
    return out


class Sweep:
    def __init__(self, dataset, preset, np_, work=None, csv_path=None, launcher="mpirun -np {np}", quiet=False):
        if dataset not in cfg.DATASETS:
            raise SystemExit(f"sweep.py: unknown data set '{dataset}' (have {', '.join(cfg.DATASETS)})")
        if preset not in cfg.PRESETS:
            raise SystemExit(f"sweep.py: unknown preset '{preset}' (have {', '.join(cfg.PRESETS)})")
        self.dataset, self.preset, self.np = dataset, preset, np_
        self.ds, self.pr = cfg.DATASETS[dataset], cfg.PRESETS[preset]
        self.num = cfg.scene_numbers(preset)
        self.work = os.path.abspath(work or os.path.join(ROOT, "runs", f"{dataset}-{preset}"))
        self.csv = os.path.abspath(csv_path or os.path.join(ROOT, "results", f"{dataset}-{preset}.csv"))
        self.launcher = launcher
        self.quiet = quiet
        self.bad_rows = set()  # points whose point.json the table writer skipped (said once)
        self.recheck = False   # run --recheck: finished points judged again by today's rule
        self.min_tP = 0.0      # run --min-tP: no point finishes before this many pressure times in all
        self.judged = set()    # with --recheck / --min-tP: the points this run has judged (or continued) already
        probe_writable(self.work, "the work directory", "choose another with --work")
        self.snapshot()
        self.t0 = time.time()
        self.cost_steps = 0      # grain-steps run by this process (for the ETA)
        self.cost_seconds = 0.0

    # ---- a frozen copy of what the runs read
    def snapshot(self):
        """Copies inputs/ and the executables into <work>/snapshot on the first
        run and uses that copy from then on (also when resuming): LIGGGHTS
        reads include files line by line while it runs, and a relinked
        libfriction_styles.so crashes running processes, so editing or
        rebuilding the project during a sweep must not reach the sweep.
        Delete <work>/snapshot to take the current files."""
        snap = os.path.join(self.work, "snapshot")
        with open(os.path.join(self.work, "pack.lock"), "w") as lock:
            fcntl.flock(lock, fcntl.LOCK_EX)
            if not os.path.exists(os.path.join(snap, "done")):
                if not os.path.isdir(INPUTS):
                    raise SystemExit(f"sweep.py: the input scripts' directory {INPUTS} does not exist "
                                     "(FRICTION_INPUTS)")
                shutil.rmtree(snap, ignore_errors=True)
                shutil.copytree(INPUTS, os.path.join(snap, "inputs"))
                os.makedirs(os.path.join(snap, "bin"))
                for f in (EXE, RESTITUTION, os.path.join(os.path.dirname(EXE), "libfriction_styles.so")):
                    if os.path.exists(f):
                        shutil.copy2(f, os.path.join(snap, "bin"))
                open(os.path.join(snap, "done"), "w").close()
        self.inputs = os.path.join(snap, "inputs")
        self.exe = os.path.join(snap, "bin", os.path.basename(EXE))
        self.restitution = os.path.join(snap, "bin", os.path.basename(RESTITUTION))
        # the executable's RUNPATH points at its build directory; LD_LIBRARY_PATH comes first
        self.env = dict(ENV, LD_LIBRARY_PATH=os.path.join(snap, "bin") + os.pathsep + ENV.get("LD_LIBRARY_PATH", ""))

    def check_executable(self, path, env_name, built):
        """SystemExit when a program of the snapshot is missing (it was absent when the snapshot was made)."""
        if not os.access(path, os.X_OK):
            raise SystemExit(f"sweep.py: {path} is missing: {built} was not there ({env_name}) when this work "
                             f"directory's snapshot was made; build it (tools/build.sh), then delete "
                             f"{os.path.dirname(os.path.dirname(path))} to take the current files")

    def check_run(self):
        """Before computing: the launcher and LIGGGHTS can be started and the table can be written."""
        try:
            words = self.launcher.format(np=self.np).split()
        except (KeyError, IndexError, ValueError) as e:
            raise SystemExit(f"sweep.py: --launcher '{self.launcher}': only {{np}} may stand in braces ({e})") from None
        if words and shutil.which(words[0]) is None:
            raise SystemExit(f"sweep.py: --launcher '{self.launcher}': '{words[0]}' is not a program on PATH")
        self.check_executable(self.exe, "FRICTION_EXE", EXE)
        self.check_table()

    def check_table(self):
        """Before computing: the table's directory takes files and the table is not read-only."""
        if os.path.isdir(self.csv):
            raise SystemExit(f"sweep.py: --csv {self.csv} is a directory: give a file name")
        if os.path.exists(self.csv) and not os.stat(self.csv).st_mode & 0o222:
            raise SystemExit(f"sweep.py: --csv {self.csv} is read-only: make it writable (chmod u+w) or choose "
                             "another --csv")
        probe_writable(os.path.dirname(self.csv), "the table's directory", "choose another --csv")

    # ---- running LIGGGHTS
    def say(self, msg):
        if not self.quiet:
            print(f"[{self.dataset}-{self.preset} {time.strftime('%H:%M:%S')}] {msg}", flush=True)

    def variables(self):
        p = self.pr
        return dict(N=p["N"], hd=p["hd"], stiff=p["stiff"], dtfrac=p["dtfrac"], mu_p=self.ds["mu_p"],
                    gstar=self.gstar())

    def gstar(self):
        """gamma* of the data set at this preset: e(v_ref) = e_ref (friction-restitution)."""
        if not hasattr(self, "_gstar"):
            cache = os.path.join(self.work, "restitution.json")
            n = self.num
            want = dict(e_ref=self.ds["e_ref"], v_ref=n["vref"], kn=n["kn"], dt=n["dt"])
            if os.path.exists(cache):
                try:
                    got = read_json(cache)
                    self._gstar = float(got["gstar"])
                except (BadFile, KeyError, TypeError, ValueError) as e:
                    self.say(f"{cache} is unusable ({e}): computing gamma* again")
                else:
                    bad = [f"{k} {got.get(k)} (this sweep: {v:.10g})" for k, v in want.items()
                           if not (isinstance(got.get(k), (int, float)) and abs(got[k] - v) <= 1e-9 * abs(v))]
                    if bad:
                        raise SystemExit(f"sweep.py: {cache} was made for another data set or preset ("
                                         f"{', '.join(bad)}): this work directory is not {self.dataset} at "
                                         f"{self.preset}; use its own --work")
            if not hasattr(self, "_gstar"):
                d, rho = cfg.SCENE["d"], cfg.SCENE["rho"]
                self.check_executable(self.restitution, "FRICTION_RESTITUTION", RESTITUTION)
                out = subprocess.run([self.restitution, "--kn", repr(n["kn"]), "--rho", repr(rho), "--d", repr(d), "--dt",
                                      repr(n["dt"]), "--e", repr(self.ds["e_ref"]), "--v-ref", repr(n["vref"])],
                                     stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, errors="replace")
                if out.returncode != 0:
                    raise SystemExit(f"sweep.py: {self.restitution} failed: {out.stderr.strip() or out.stdout}")
                for line in out.stderr.splitlines():  # warnings (time-step guard): shown, not parsed
                    self.say(line)
                first = out.stdout.split()
                self._gstar = float(first[3])
                write_json(cache, dict(gstar=self._gstar, gamman=float(first[1]), e_ref=self.ds["e_ref"],
                                       v_ref=n["vref"], kn=n["kn"], dt=n["dt"]))
        return self._gstar

    def liggghts(self, script, cwd, extra_vars, log):
        # (not `-screen none`: LIGGGHTS 3.8's fix insert/pack then dereferences a null screen)
        args = self.launcher.format(np=self.np).split() + [self.exe, "-in", os.path.join(self.inputs, script),
                                                          "-log", log, "-var", "inputs", self.inputs]
        for k, v in {**self.variables(), **extra_vars}.items():
            args += ["-var", k, str(v)]
        t = time.time()
        with open(os.path.join(cwd, log + ".screen"), "w") as screen:
            proc = subprocess.run(args, cwd=cwd, env=self.env, stdout=screen, stderr=subprocess.STDOUT,
                                  stdin=subprocess.DEVNULL)
        elapsed = time.time() - t
        text = ""
        for name in (log, log + ".screen"):  # the log has the run; the screen has MPI's messages
            if os.path.exists(os.path.join(cwd, name)):
                text += open(os.path.join(cwd, name), errors="replace").read()
        return proc.returncode, text, elapsed

    # ---- packing (once per data set and preset; shared by all points)
    def pack(self):
        path = os.path.join(self.work, "pack.json")
        with open(os.path.join(self.work, "pack.lock"), "w") as lock:
            fcntl.flock(lock, fcntl.LOCK_EX)  # Slurm array tasks share one packing
            restart = os.path.join(self.work, "pack.restart")
            if os.path.exists(path):
                try:
                    info = read_json(path)
                    if not isinstance(info.get("gap"), (int, float)):
                        raise BadFile(path, "has no number 'gap'")
                except BadFile as e:
                    raise SystemExit(f"sweep.py: {e}: delete it and pack.restart to pack again (and the "
                                     "point_KK/ directories made from that packing)") from None
                problem = restart_problem(restart, pack_atoms(info))
                if problem:
                    raise SystemExit(f"sweep.py: {restart} {problem}: delete it and pack.json to pack again "
                                     "(and the point_KK/ directories made from that packing)")
                return info
            self.say(f"packing {self.pr['N']} grains (stiffness {self.pr['stiff']:g}, gamma* {self.gstar():.4g})")
            rc, text, elapsed = self.liggghts("sweep_pack.lmp", self.work, dict(restart_out="pack.restart"),
                                              "log.pack")
            if rc != 0:
                raise SystemExit("sweep.py: the packing failed:\n" + "\n".join(errors(text) or text.splitlines()[-20:]))
            info = parse_pairs(text, "sweep pack:")
            if "gap" not in info:
                raise SystemExit(f"sweep.py: the packing exited 0 but printed no 'sweep pack:' line (see "
                                 f"{os.path.join(self.work, 'log.pack')})")
            problem = restart_problem(restart, pack_atoms(info))
            if problem:  # pack.json is not written: the next run packs again
                if os.path.exists(restart):
                    os.remove(restart)
                raise SystemExit(f"sweep.py: the packing exited 0 but {restart} {problem}; it was removed: "
                                 "free disk space and rerun")
            info.update(wall_time=elapsed, restart="pack.restart")
            write_json(path, info)
            self.say(f"packed in {elapsed:.0f} s: gap {info['gap']:.4g} m, {info['flowing']:.0f} flowing grains")
            return info

    # ---- one point
    def point_plan(self, k, pack):
        """Wall speed, steps per segment and sampling interval of point k."""
        I = self.ds["I"][k]
        d, dvol = cfg.SCENE["d"], cfg.SCENE["d"] * ((0.8 ** 3 + 1.2 ** 3) / 2) ** (1 / 3)
        vw = I * self.num["vref"] * pack["gap"] / (2 * dvol)
        # a segment is seg_strain of strain, and at least min_seg_time t_P long (at
        # high I the dilation takes a few t_P, more than a few strain units)
        t_seg = max(self.pr["seg_strain"] * pack["gap"] / (2 * vw), self.pr["min_seg_time"] * self.num["tP"])
        nseg = int(math.ceil(t_seg / self.num["dt"]))
        every = max(1, min(100, nseg // self.pr["samples_per_segment"]))
        return dict(I=I, vwall=vw, nseg=nseg, every=every, d=d)

    def run_point(self, k, pack, progress):
        """Runs point k to its end (or resumes it) and returns its row. A point
        that failed before is retried from its last finished segment. Each
        segment's restart file is checked before its seg_KK.json is written
        and the previous restart deleted, so a truncated one (full disk)
        fails the segment and the next run repeats it. PointSkipped when the
        point's files are corrupt beyond that (the message says what to delete)."""
        pdir = os.path.join(self.work, f"point_{k:02d}")
        os.makedirs(pdir, exist_ok=True)
        done_path = os.path.join(pdir, "point.json")
        plan = self.point_plan(k, pack)
        kept = None  # --recheck / --min-tP: the finished row, kept until a new one replaces it
        if os.path.exists(done_path):
            try:
                row = read_json(done_path)
            except BadFile as e:
                self.say(f"point {k}: {e}: made again from its segments")
                os.remove(done_path)
            else:
                status = str(row.get("status", ""))
                if status == "ok" and not self.recheck:
                    return row
                if status == "ok":  # --recheck: judged again by today's rule from its segments, extended if needed
                    kept = row
                    status = ""
                if status:
                    self.say(f"point {k}: retrying it (before: {status})")
                    os.remove(done_path)
        try:
            segs = read_segments(pdir)
        except BadFile as e:
            raise PointSkipped(f"{e}: delete {pdir} to compute the point again") from None
        natoms = pack_atoms(pack)
        if kept is not None and len(segs) < int(kept.get("n_segments", 0) or 0):
            raise PointSkipped(f"its row counts {kept['n_segments']} segments but {pdir} holds {len(segs)}: the "
                               "others are lost, so it cannot be judged again or continued; its row is kept")

        def failed(n, msg):
            row = dict(point=k, I_target=plan["I"], status="failed: " + msg, n_segments=n)
            # a finished point that failed while being continued keeps its row (its segments stay: the
            # same command continues it)
            write_json(done_path, kept if kept is not None else row)
            self.say(f"point {k} FAILED in segment {n}: {msg}")
            return row

        if segs:
            last = os.path.join(pdir, f"seg_{len(segs) - 1:02d}.restart")
            problem = restart_problem(last, natoms)
            try:
                finished, row = self.point_done(segs)
            except (KeyError, TypeError, ValueError, ZeroDivisionError) as e:
                raise PointSkipped(f"{pdir}: its seg_KK.json files do not fit together ({type(e).__name__}: "
                                   f"{e}): delete {pdir} to compute the point again") from None
            if finished:  # killed after its last segment, before point.json
                row.update(point=k, I_target=plan["I"], status="ok", vwall=plan["vwall"], every=plan["every"],
                           steps_per_segment=plan["nseg"])
                write_json(done_path, row)
                return row
            if problem and kept is not None:
                raise PointSkipped(f"{last} {problem}, so it cannot be continued (a state saved before finished "
                                   "points kept their last restart); its row is kept")
            if problem:
                raise PointSkipped(f"{last} {problem}; no earlier restart file is kept: delete {pdir} to compute "
                                   "the point again")
            self.say(f"point {k} (I = {plan['I']:.4g}): resuming after segment {len(segs) - 1}")
        while True:
            n = len(segs)
            restart_in = os.path.join(pdir, f"seg_{n - 1:02d}.restart") if n else os.path.join(self.work, "pack.restart")
            out = f"seg_{n:02d}.restart"
            rc, text, elapsed = self.liggghts("sweep_segment.lmp", pdir, dict(
                restart_file=restart_in, vwall=repr(plan["vwall"]), nseg=plan["nseg"], every=plan["every"],
                restart_out=out, nthermo=max(1, plan["nseg"] // 5)), f"log.seg_{n:02d}")
            if rc != 0:
                return failed(n, " | ".join(errors(text)[:2]) or f"LIGGGHTS exited with {rc}")
            try:
                seg = block_from_log(text)
            except (KeyError, ValueError, ZeroDivisionError) as e:
                return failed(n, f"LIGGGHTS exited 0 but log.seg_{n:02d} lacks the sweep's printed values "
                                 f"({type(e).__name__} {e})")
            problem = restart_problem(os.path.join(pdir, out), natoms)
            if problem:  # e.g. a full disk: LIGGGHTS still exits 0
                if os.path.exists(os.path.join(pdir, out)):
                    os.remove(os.path.join(pdir, out))
                    problem += "; it was removed"
                return failed(n, f"LIGGGHTS exited 0 but {out} {problem}: free disk space and rerun (the point "
                                 f"resumes before segment {n})")
            seg.update(wall_time=elapsed, steps=plan["nseg"])
            write_json(os.path.join(pdir, f"seg_{n:02d}.json"), seg)
            if n >= 1:  # the previous restart is no longer needed
                old = os.path.join(pdir, f"seg_{n - 1:02d}.restart")
                if os.path.exists(old):
                    os.remove(old)
            segs.append(seg)
            self.cost_steps += plan["nseg"]
            self.cost_seconds += elapsed
            finished, row = self.point_done(segs)
            progress(k, len(segs), row)
            if finished:
                row.update(point=k, I_target=plan["I"], status="ok", vwall=plan["vwall"], every=plan["every"],
                           steps_per_segment=plan["nseg"])
                write_json(done_path, row)
                return row

    def point_done(self, segs):
        """(finished, row) after len(segs) segments.

        Finished when (a) at least min_segments ran, the steady window is
        accepted (steady_window), it spans at least min_window_tP pressure
        times, both walls carry the set pressure in it (momentum balance:
        |<sigma>/P - 1| <= max(3 err, wall_tol) at top and bottom) and the
        relative standard error of mu7 is <= rel_err; or (b) max_segments ran
        and the total time is >= max_tP pressure times (steady = 0 unless (a)'s
        tests pass). The time bounds matter at high I, where the grain gas
        sloshes between the walls with a period of tens of t_P. With --min-tP T
        neither ends a point before it ran T pressure times in all."""
        pr = self.pr
        n = len(segs)
        blocks = decumulate(segs)
        keys = STEADY_KEYS
        if pr.get("momentum_tol") is not None and blocks and all(BALANCE_STEADY_KEY in b for b in blocks[1:]):
            keys = STEADY_KEYS + (BALANCE_STEADY_KEY,)
        start, accepted = steady_window(blocks, keys, pr["min_blocks"], pr["rel_err"])
        row = average(blocks[start:])
        tP = self.num["tP"]
        block_tP = segs[-1]["steps"] * self.num["dt"] / tP if segs else 1.0
        row.update(window_balances(blocks[start:], math.ceil(pr.get("balance_block_tP", 0) / block_tP)))
        window_tP = sum(s["steps"] for s in segs[start:]) * self.num["dt"] / tP
        total_tP = sum(s["steps"] for s in segs) * self.num["dt"] / tP
        walls_ok = all(abs(row[k] - 1.0) <= max(3 * row[k + "_err"], pr["wall_tol"])
                       for k in ("sigma_top_over_P", "sigma_bottom_over_P"))
        rel = row["mu7_err"] / abs(row["mu7"]) if row["mu7"] else math.inf
        # momentum balance in x: the walls' shear stress against the bulk's total
        # (within momentum_tol or 2 standard errors); tables without it: not tested
        tol = pr.get("momentum_tol")
        shear_ok = tol is None or "r_shear" not in row or not math.isfinite(row["r_shear"]) or \
            abs(row["r_shear"]) <= max(tol, 2 * row["r_shear_err"])
        steady = accepted and walls_ok and shear_ok and window_tP >= pr["min_window_tP"]
        row.update(steady=int(steady), window_start=start, n_segments=n, window_tP=window_tP,
                   strain_window=sum(s["strain"] for s in segs[start:]),
                   strain_total=sum(s["strain"] for s in segs), wall_time=sum(s["wall_time"] for s in segs))
        finished = ((n >= pr["min_segments"] and steady and rel <= pr["rel_err"])
                    or (n >= pr["max_segments"] and total_tP >= pr["max_tP"])) and total_tP >= self.min_tP
        return finished, row

    # ---- the whole data set
    def run(self, points=None):
        """Runs (or resumes) the points; returns [(point, why)] of those that
        did not finish (failed or skipped). Each is said when it happens.
        SystemExit naming the file when one cannot be written (full disk)."""
        try:
            return self._run(points)
        except OSError as e:
            where = e.filename or self.work
            raise SystemExit(f"sweep.py: cannot write {where} ({e.strerror or e}): free disk space (or fix the "
                             "permissions) and rerun the same command; finished segments are kept") from None

    def _run(self, points):
        pack = self.pack()
        todo = list(points if points is not None else range(len(self.ds["I"])))
        plans = {k: self.point_plan(k, pack) for k in todo}

        def progress(k, nseg, row):
            left_min = left_max = 0
            def is_done(j):  # a finished point that --recheck / --min-tP has not judged yet is not done
                return (not self.recheck or j in self.judged) and \
                    os.path.exists(os.path.join(self.work, f"point_{j:02d}", "point.json"))

            for j in todo:
                if is_done(j):
                    continue
                try:
                    done = nseg if j == k else len(read_segments(os.path.join(self.work, f"point_{j:02d}")))
                except BadFile:
                    done = 0
                seg_tP = plans[j]["nseg"] * self.num["dt"] / self.num["tP"]
                lo = max(self.pr["min_segments"], 1 + math.ceil(self.pr["min_window_tP"] / seg_tP))
                hi = max(self.pr["max_segments"], math.ceil(self.pr["max_tP"] / seg_tP))
                left_min += max(0, lo - done) * plans[j]["nseg"]
                left_max += max(0, hi - done) * plans[j]["nseg"]
            rate = self.cost_seconds / max(1, self.cost_steps)
            eta = f"ETA {fmt_time(left_min * rate)} .. {fmt_time(left_max * rate)}" if self.cost_steps else ""
            self.say(f"point {k} I={plans[k]['I']:.3g} segment {nseg - 1}: mu_wall {row['mu_wall']:.4f} "
                     f"+- {row['mu_wall_err']:.4f} mu7 {row['mu7']:.4f} phi {row['phi']:.4f} "
                     f"steady {row['steady']} window {row['window_start']}..{nseg - 1} | "
                     f"{sum(is_done(j) for j in todo)}"
                     f"/{len(todo)} points done, elapsed {fmt_time(time.time() - self.t0)}, {eta}")

        unfinished = []
        for k in todo:
            try:
                row = self.run_point(k, pack, progress)
            except PointSkipped as e:
                self.say(f"point {k} SKIPPED: {e}")
                unfinished.append((k, f"skipped: {e}"))
                continue
            finally:
                self.judged.add(k)
            self.write_table()
            if row.get("status") == "ok":
                self.say(f"point {k} done: I {row['I']:.4g} mu_wall {row['mu_wall']:.4f} mu7 {row['mu7']:.4f} "
                         f"mu6 {row['mu6_of_means']:.4f} phi {row['phi']:.4f} Z {row['Z']:.3f} "
                         f"({row['n_segments']} segments, {fmt_time(row['wall_time'])})")
            else:
                unfinished.append((k, row.get("status", "failed")))
        self.write_table()
        self.say(f"table: {self.csv}")
        return unfinished

    def rebuild_rows(self):
        """Recomputes the row of every finished point from its segments with
        the current rules (point_done): for tables made before decumulate()
        existed, whose rows averaged cumulative means. The steady flag is
        recomputed too; points are not extended. Returns [(point, why)] of
        the points skipped for corrupt files (each is said)."""
        skipped = []
        for k in range(len(self.ds["I"])):
            pdir = os.path.join(self.work, f"point_{k:02d}")
            path = os.path.join(pdir, "point.json")
            if not os.path.exists(path):
                continue
            try:
                old = read_json(path)
                segs = read_segments(pdir) if old.get("status") == "ok" else []
                if not segs:
                    continue
                _, row = self.point_done(segs)
            except (BadFile, KeyError, TypeError, ValueError, ZeroDivisionError) as e:
                why = f"{e}" if isinstance(e, BadFile) else f"{pdir}: {type(e).__name__} {e}"
                self.say(f"point {k} SKIPPED (row not rebuilt): {why}; `sweep.py run` with the same arguments "
                         "makes it again, or delete the file")
                skipped.append((k, why))
                continue
            row.update({key: old[key] for key in ("point", "I_target", "status", "vwall", "every",
                                                  "steps_per_segment") if key in old})
            write_json(path, row)
            self.say(f"point {k}: row rebuilt from {len(segs)} segments (steady {row['steady']}, "
                     f"window from {row['window_start']}): mu7 {old['mu7']:.4f} -> {row['mu7']:.4f}, "
                     f"Z {old['Z']:.4f} -> {row['Z']:.4f}")

    def write_table(self):
        """Writes the CSV from every point.json; a corrupt one is skipped (said
        once) and the others are written. Returns [(point, why)] of the skipped."""
        try:
            pack = read_json(os.path.join(self.work, "pack.json")) if os.path.exists(
                os.path.join(self.work, "pack.json")) else {}
        except BadFile:
            pack = {}
        rows, skipped = [], []
        for k in range(len(self.ds["I"])):
            p = os.path.join(self.work, f"point_{k:02d}", "point.json")
            if os.path.exists(p):
                try:
                    rows.append(read_json(p))
                except BadFile as e:
                    skipped.append((k, str(e)))
                    if k not in self.bad_rows:
                        self.bad_rows.add(k)
                        print(f"sweep.py: table: point {k} left out: {e}; `sweep.py run` with the same "
                              "arguments makes it again from its segments", file=sys.stderr, flush=True)
        settings = dict(dataset=self.dataset, preset=self.preset, grains=self.pr["N"], hd=self.pr["hd"],
                        stiffness=self.pr["stiff"], dtfrac=self.pr["dtfrac"], dt=self.num["dt"],
                        gstar=self.gstar(), e_ref=self.ds["e_ref"], mu_p=self.ds["mu_p"], np=self.np,
                        seg_strain=self.pr["seg_strain"], pack_wall_time=pack.get("wall_time", float("nan")))
        tmp = tmp_name(self.csv)
        try:
            os.makedirs(os.path.dirname(self.csv), exist_ok=True)
            with open(tmp, "w", newline="") as f:
                w = csv.writer(f)
                w.writerow(TABLE_COLUMNS)
                for row in rows:
                    full = {**settings, **row}
                    w.writerow([fmt_cell(full.get(c, "")) for c in TABLE_COLUMNS])
            os.replace(tmp, self.csv)
        except OSError as e:
            if os.path.exists(tmp):
                os.remove(tmp)
            raise SystemExit(f"sweep.py: cannot write the table {self.csv} ({e.strerror or e}): make room or "
                             "choose another --csv, then `sweep.py table` with the same arguments") from None
        return skipped


# ---- blocks, steady window, averages

def errors(text):
    return [l for l in text.splitlines() if l.startswith("ERROR")]


def block_from_log(text):
    """One segment's block: the compute's columns and the wall averages."""
    diss = parse_pairs(text, "sweep diss:")
    walls = parse_pairs(text, "sweep walls:")
    b = dict(diss)
    P = cfg.SCENE["P"]
    b.update(sigma_top_over_P=walls["sigma_top"] / P, sigma_bottom_over_P=walls["sigma_bottom"] / P,
             mu_wall=walls["shear"] / walls["sigma_top"], gap=walls["gap"], gammadot_wall_fix=walls["gammadot_wall"],
             wall_power=walls["power"], dt=walls["dt"])
    if "shear_top" in walls:  # the walls one by one, and the piston's part of the power
        b.update(mu_wall_top=walls["shear_top"] / walls["sigma_top"],
                 mu_wall_bottom=walls["shear_bottom"] / walls["sigma_bottom"] if walls["sigma_bottom"] else float("nan"),
                 wall_power_shear=walls["power_shear"], wall_power_piston=walls["power_piston"],
                 piston_vy_rms=math.sqrt(max(0.0, walls["vy2"])),
                 gap_std=math.sqrt(max(0.0, walls["gap2"] - walls["gap"] ** 2)))
    # strain of the segment from the walls' speed difference and the mean gap
    vw = abs(walls["vx"])
    b["strain"] = 2 * vw * walls["steps"] * walls["dt"] / walls["gap"] if walls["gap"] > 0 else float("nan")
    return b


def drift_ok(y, rel_tol):
    """True when the block series y shows no drift: the change across it from
    a least-squares line, |slope| len(y), is below both the noise bound (twice
    its standard error) or the practical bound rel_tol |mean| (whichever is
    larger), so a trend that is real but negligible does not block a point."""
    y = np.asarray(y, float)
    nb = len(y)
    i = np.arange(nb, dtype=float)
    slope, icpt = np.polyfit(i, y, 1)
    change = abs(slope) * nb
    bound = rel_tol * abs(float(np.mean(y)))
    if nb > 2:
        res = y - (icpt + slope * i)
        se_slope = math.sqrt(float(np.sum(res ** 2)) / (nb - 2) / float(np.sum((i - i.mean()) ** 2)))
        bound = max(bound, 2.0 * se_slope * nb)
    return change <= bound


def steady_window(blocks, keys, min_left=4, rel_tol=0.02):
    """(start, accepted): the steady window is blocks[start:].

    Rule (stated in docs/sweeps.md): segment 0 starts from rest and is always
    dropped. The window starts at the earliest block s >= 1 such that the
    blocks s..n-1 (at least min_left of them) show no drift (drift_ok) in any
    of `keys`; if there is none, the point is not steady yet (the window is the
    last half, reported with steady = 0).
    """
    n = len(blocks)
    for s in range(1, n - min_left + 1):
        if all(drift_ok([b[k] for b in blocks[s:]], rel_tol) for k in keys):
            return s, True
    return max(1, n // 2) if n > 1 else 0, False


def decumulate(segs):
    """The blocks of a point from its segments' printed values.

    compute dissipation keeps its running statistics in restart files (a
    compute with the same ID continues them, docs/compute-dissipation.md), and every segment
    continues from the previous segment's restart with the compute `diss`:
    the values segment n prints are means over the samples of segments
    0..n, not of segment n alone. (`samples` counts them; test_sweep checks
    that it grows by one segment's samples each time.) Each block is
    recovered exactly from two consecutive cumulative values and their sample
    counts: sample means and sums of squares are additive; the ratios of
    means (mu7_of_means, mu6_of_means) are formed again from the block's own
    means, with |gammadot| V per sample recovered from the cumulative
    mu6_of_means. corr_lhs, corr_rhs stay cumulative (their per-sample
    partners are not printed). Keys the sweep adds per segment (wall
    columns, steps, strain, wall_time) are per segment already.
    Each block also gets the balances of balances()."""
    blocks = []
    prev = None
    for s in segs:
        b = dict(s)
        n = float(s["samples"])
        n0 = float(prev["samples"]) if prev is not None else 0.0
        nb = n - n0
        if prev is not None and nb > 0:
            def split(mean_key, std_key=None):
                mean = (n * s[mean_key] - n0 * prev[mean_key]) / nb
                b[mean_key] = mean
                if std_key:  # sums of squares: (count - 1) sd^2 + count mean^2
                    ss = ((n - 1) * s[std_key] ** 2 + n * s[mean_key] ** 2
                          - (n0 - 1) * prev[std_key] ** 2 - n0 * prev[mean_key] ** 2)
                    b[std_key] = math.sqrt(max(0.0, (ss - nb * mean ** 2) / (nb - 1))) if nb > 1 else 0.0

            for m in COMPUTE_MEANS:
                if m in s and m in prev:  # segments of an older build lack the newer columns
                    split(m, m + "_std")
            split("detached_fraction")

            def gdot_v(x):  # mean |gammadot| V per sample, from mu6_of_means = work / (sigma_yy gdot_v)
                den = x["mu6_of_means"] * x["sigma_yy"]
                return (x["diss"] + x["stick_power"]) / den if den else 0.0

            gv = (n * gdot_v(s) - n0 * gdot_v(prev)) / nb
            work = b["diss"] + b["stick_power"]
            b["mu6_of_means"] = work / (b["sigma_yy"] * gv) if b["sigma_yy"] * gv > 0 else 0.0
            b["mu7_of_means"] = b["sigma_yx"] / b["sigma_yy"] if b["sigma_yy"] > 0 else 0.0
            if "sigma_yy_total" in b:
                syy = b["sigma_yy_total"]
                b["mu6_total_of_means"] = work / (syy * gv) if syy * gv > 0 else 0.0
                b["mu_total_of_means"] = b["sigma_yx_total"] / syy if syy > 0 else 0.0
                b["mu7_layer_of_means"] = b["sigma_yx_layer"] / b["sigma_yy_layer"] if b["sigma_yy_layer"] > 0 else 0.0
            b["samples"] = nb
        blocks.append(b)
        prev = s
    balances(blocks)
    return blocks


# The balances of a point (docs/sweeps.md, docs/friction-measures.md), over
# the steady window's blocks, as ratios of window means (a block's ratio is
# noisy where its denominator is: the walls' normal stress of a sloshing grain
# gas), each with a jackknife standard error over the blocks:
#   energy    r_energy = (W - D - dKE - dU) / W: wall work W = wall power x
#             duration (fix pressure/wall, every step) against the sampled contact
#             work D = (diss + stick_power) x duration and the change of the
#             group's kinetic and elastic energy from the last sample before the
#             window to its last sample
#   momentum  r_momentum = mu_wall_of_means / mu_total_window - 1: the walls'
#             traction ratio (mean shear over the mean normal stress of both
#             walls) against the bulk (slab) total-stress ratio of means; and its
#             two parts r_shear (wall shear against the total shear stress) and
#             r_normal (walls' normal stress against the total sigma_yy)
#   Eq. 6     r_eq6 = mu6_total_window / mu_total_window - 1: the energy
#             balance's friction with the total sigma_yy against the total-stress mu
BALANCES = ["r_energy", "r_momentum", "r_shear", "r_normal", "r_eq6", "mu_wall_of_means", "mu_total_window",
            "mu6_total_window", "mu7_window"]
BALANCE_INPUTS = ("sigma_yy_total", "sigma_yx_total", "mu6_total_of_means", "wall_power", "diss", "stick_power",
                  "last_kinetic", "last_elastic", "steps", "dt", "sigma_top_over_P", "sigma_bottom_over_P",
                  "mu_wall", "sigma_yy", "sigma_yx")


def balances(blocks):
    """Per block, the additive pieces of the window balances (tables of older
    versions lack their inputs: then nothing)."""
    prev = None
    P = cfg.SCENE["P"]
    for b in blocks:
        if any(k not in b for k in BALANCE_INPUTS):
            return
        duration = b["steps"] * b["dt"]
        b["wall_work"] = b["wall_power"] * duration
        b["contact_work"] = (b["diss"] + b["stick_power"]) * duration
        nan = float("nan")
        b["d_kinetic"] = b["last_kinetic"] - prev["last_kinetic"] if prev is not None else nan
        b["d_elastic"] = b["last_elastic"] - prev["last_elastic"] if prev is not None else nan
        b["wall_sigma"] = 0.5 * (b["sigma_top_over_P"] + b["sigma_bottom_over_P"]) * P  # both walls' mean
        b["wall_shear"] = b["mu_wall"] * b["sigma_top_over_P"] * P  # the fix's mean shear stress
        b[BALANCE_STEADY_KEY] = b["wall_shear"] / b["sigma_yx_total"] if b["sigma_yx_total"] else nan
        syy = b["sigma_yy_total"]
        b["gdot_v"] = (b["diss"] + b["stick_power"]) / (b["mu6_total_of_means"] * syy) \
            if b["mu6_total_of_means"] * syy else nan
        prev = b


def _window_values(m):
    """The window balances from (block-averaged) means m."""
    nan = float("nan")
    div = (lambda a, c: a / c if c else nan)
    w = m["wall_work"]
    mu_wall = div(m["wall_shear"], m["wall_sigma"])
    mu_tot = div(m["sigma_yx_total"], m["sigma_yy_total"])
    mu6 = div(m["diss"] + m["stick_power"], m["sigma_yy_total"] * m["gdot_v"])
    return dict(r_energy=div(w - m["contact_work"] - m["d_kinetic"] - m["d_elastic"], w),
                r_momentum=div(mu_wall, mu_tot) - 1, r_shear=div(m["wall_shear"], m["sigma_yx_total"]) - 1,
                r_normal=div(m["wall_sigma"], m["sigma_yy_total"]) - 1, r_eq6=div(mu6, mu_tot) - 1,
                mu_wall_of_means=mu_wall, mu_total_window=mu_tot, mu6_total_window=mu6,
                mu7_window=div(m["sigma_yx"], m["sigma_yy"]))


def window_balances(blocks, min_block=1):
    """BALANCES over the blocks (equal durations: a plain mean is the time mean), each
    with a jackknife standard error `_err` over super-blocks of `min_block`
    consecutive blocks (at high I the walls' stresses stay correlated over
    ~10 t_P, longer than a block: smaller super-blocks would understate the
    error); {} without inputs."""
    keys = ("wall_work", "contact_work", "d_kinetic", "d_elastic", "wall_shear", "wall_sigma", "sigma_yx_total",
            "sigma_yy_total", "diss", "stick_power", "gdot_v", "sigma_yx", "sigma_yy")
    if not blocks or any(k not in b for b in blocks for k in keys):
        return {}
    g = max(1, int(min_block))
    if len(blocks) // g >= 3:  # super-blocks (a few trailing blocks left out of the error only)
        sup = [{k: float(np.mean([b[k] for b in blocks[i * g:(i + 1) * g]])) for k in keys}
               for i in range(len(blocks) // g)]
        errs = window_balances(sup) if g > 1 else None
    else:
        errs = None
    arr = {k: np.array([b[k] for b in blocks], float) for k in keys}
    full = _window_values({k: float(np.mean(v)) for k, v in arr.items()})
    n = len(blocks)
    out = dict(full)
    for k in BALANCES:
        out[k + "_err"] = float("nan")
    if n > 2:
        loo = [_window_values({k: float((v.sum() - v[i]) / (n - 1)) for k, v in arr.items()}) for i in range(n)]
        for k in BALANCES:
            th = np.array([x[k] for x in loo])
            out[k + "_err"] = float(math.sqrt((n - 1) / n * np.sum((th - th.mean()) ** 2)))
    if errs:
        out.update({k + "_err": errs[k + "_err"] for k in BALANCES})
    out["balance_blocks"] = len(blocks) // g if errs or g == 1 else len(blocks)
    out.update({k: float(np.sum(arr[k])) for k in ("wall_work", "contact_work", "d_kinetic", "d_elastic")})
    return out


def average(blocks):
    """Mean of equal-strain blocks; *_err = standard error from their scatter
    (blocks of 0.25-0.5 strain are longer than the correlation time of the
    sheared cell, a few hundredths of a strain); *_std = RMS of the compute's
    in-time standard deviations."""
    keys = [k for k in blocks[0] if isinstance(blocks[0][k], (int, float))]
    row = {}
    nb = len(blocks)
    for k in keys:
        vals = np.array([b.get(k, np.nan) for b in blocks], float)
        if k.endswith("_std"):
            row[k] = float(np.sqrt(np.mean(vals ** 2)))
            continue
        row[k] = float(np.mean(vals))
        if k not in ("wall_time", "steps", "strain"):
            row[k + "_err"] = float(np.std(vals, ddof=1) / math.sqrt(nb)) if nb > 1 else float("nan")
    return row


def fmt_time(s):
    s = int(round(s))
    return f"{s // 3600}h{(s % 3600) // 60:02d}m" if s >= 3600 else f"{s // 60}m{s % 60:02d}s"


def fmt_cell(v):
    return f"{v:.10g}" if isinstance(v, float) else v


# ---- the table's schema (tests/liggghts/test_sweep.py checks it)
COMPUTE_MEANS = columns.DISS_MEANS  # the compute's columns (src/core/dissipation_columns.def)
COMPUTE_EXTRAS = [k for k in columns.DISS_EXTRAS if k not in ("last_kinetic", "last_elastic")]
WALL = ["mu_wall", "sigma_top_over_P", "sigma_bottom_over_P", "gap", "wall_power", "gammadot_wall_fix",
        "mu_wall_top", "mu_wall_bottom", "wall_power_shear", "wall_power_piston", "piston_vy_rms", "gap_std"]
BALANCE_COLUMNS = [c for m in BALANCES for c in (m, m + "_err")] + ["wall_work", "contact_work", "d_kinetic",
                                                                     "d_elastic"]
TABLE_COLUMNS = (["dataset", "preset", "point", "I_target", "status", "steady"]
                 + [c for m in COMPUTE_MEANS for c in (m, m + "_err", m + "_std")]
                 + [c for m in COMPUTE_EXTRAS for c in (m, m + "_err")]
                 + [c for m in WALL for c in (m, m + "_err")]
                 + BALANCE_COLUMNS
                 + ["grains", "hd", "stiffness", "dtfrac", "dt", "gstar", "e_ref", "mu_p", "np", "vwall", "every",
                    "steps_per_segment", "seg_strain", "n_segments", "window_start", "window_tP", "strain_window",
                    "strain_total",
                    "wall_time", "pack_wall_time"])


def slurm_script(args):
    sw = Sweep(args.dataset, args.preset, args.np, args.work, args.csv, quiet=True)
    n = len(sw.ds["I"])
    me = os.path.abspath(__file__)
    return f"""#!/bin/bash
# Slurm array job: {args.dataset} at preset {args.preset}, one array task per point
# (the same runs as `sweep.py run`; tasks share the packing through a file lock).
#SBATCH --job-name=friction-{args.dataset}-{args.preset}
#SBATCH --array=0-{n - 1}
#SBATCH --ntasks={args.np}
#SBATCH --time={args.time}
#SBATCH --output={sw.work}/slurm-%A_%a.out
set -euo pipefail
cd {ROOT}
/usr/bin/python3 {me} run {args.dataset} --preset {args.preset} --np {args.np} --work {sw.work} \\
    --csv {sw.csv} --points $SLURM_ARRAY_TASK_ID --launcher "srun -n {{np}}"
"""


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("command", choices=["run", "slurm", "table"])
    ap.add_argument("dataset")
    ap.add_argument("--preset", default="reduced")
    ap.add_argument("--np", type=int, default=1, help="MPI ranks per LIGGGHTS run")
    ap.add_argument("--points", default=None, help="comma-separated point indices (default: all)")
    ap.add_argument("--work", default=None, help="work directory (default runs/<dataset>-<preset>)")
    ap.add_argument("--csv", default=None, help="table (default results/<dataset>-<preset>.csv)")
    ap.add_argument("--launcher", default="mpirun -np {np}", help="MPI launcher; {np} is replaced")
    ap.add_argument("--time", default="24:00:00", help="Slurm time limit per array task")
    ap.add_argument("--rebuild", action="store_true",
                    help="table: recompute every finished point's row from its segments first")
    ap.add_argument("--recheck", action="store_true",
                    help="run: judge finished points again by today's steady rule and extend those it does not "
                         "accept from their last segment")
    ap.add_argument("--min-tP", type=float, default=0.0, metavar="T",
                    help="run: no point finishes before it has run T pressure times t_P in all; finished shorter "
                         "ones are reopened and continued from their last segment (a longer average, e.g. at "
                         "high I where the grain gas sloshes); their rows then come from the longer window")
    args = ap.parse_args(argv)
    if args.np < 1:
        raise SystemExit("sweep.py: --np must be >= 1")
    if not math.isfinite(args.min_tP) or args.min_tP < 0:
        raise SystemExit(f"sweep.py: --min-tP {args.min_tP:g}: give a number of pressure times >= 0")
    points = None
    if args.points is not None and args.dataset in cfg.DATASETS:
        points = parse_points(args.points, len(cfg.DATASETS[args.dataset]["I"]))
    if args.command == "slurm":
        sys.stdout.write(slurm_script(args))
        return
    sw = Sweep(args.dataset, args.preset, args.np, args.work, args.csv, args.launcher)
    if args.command == "table":
        sw.check_table()
        skipped = (sw.rebuild_rows() or []) if args.rebuild else []
        skipped += [s for s in sw.write_table() if s[0] not in dict(skipped)]
        if skipped:
            raise SystemExit(f"sweep.py: table {sw.csv} written without {len(skipped)} point(s): "
                             + "; ".join(f"point {k}: {why}" for k, why in skipped))
        return
    sw.check_run()
    sw.recheck = args.recheck or args.min_tP > 0
    sw.min_tP = args.min_tP
    unfinished = sw.run(points)
    if unfinished:
        raise SystemExit(f"sweep.py: {len(unfinished)} of {len(points) if points else len(sw.ds['I'])} points "
                         "did not finish (" + "; ".join(f"point {k}: {why}" for k, why in unfinished)
                         + "). Rerun the same command to retry the failed ones: each resumes from its last finished "
                         "segment" + ("; a skipped one needs the file named above repaired or deleted first"
                                      if any(why.startswith("skipped") for _, why in unfinished) else ""))


def parse_points(text, n):
    """--points: comma-separated indices in 0..n-1, in order, without repeats; SystemExit otherwise."""
    try:
        points = [int(p) for p in text.split(",")]
    except ValueError:
        raise SystemExit(f"sweep.py: --points '{text}': expected comma-separated point indices, "
                         f"integers in 0..{n - 1} (e.g. --points 3,4)") from None
    bad = [p for p in points if not 0 <= p < n]
    if bad:
        raise SystemExit(f"sweep.py: --points {bad} outside 0..{n - 1}")
    return list(dict.fromkeys(points))


def entry():
    try:
        main()
    except KeyboardInterrupt:
        raise SystemExit("sweep.py: interrupted; rerun the same command to resume (finished segments are kept)")


if __name__ == "__main__":
    entry()
