"""The sweep itself: Sweep runs a data set's points at one preset in its
work directory (runs/<dataset>-<preset>/) and writes its table
(results/<dataset>-<preset>.csv). How a point runs:
  1. the data set's packing (inputs/sweep_pack.lmp) is made once and shared;
  2. the point shears it at the wall speed of its I in segments of seg_strain,
     each one LIGGGHTS run (inputs/sweep_segment.lmp) from the previous
     segment's restart file; compute dissipation's statistics continue through
     the restart files, and stats.decumulate() recovers one block average per
     segment;
  3. after each segment the steady window is chosen and the point stops when
     the rule of rule.judge() says so; its row is the mean of the window's
     blocks, with standard errors from the block-to-block scatter.
Resuming: every finished segment leaves seg_KK.json (written atomically after
LIGGGHTS exits) and seg_KK.restart; a rerun of the same command skips finished
points and continues an unfinished one from its last finished segment, so a
sweep killed even with SIGKILL loses at most the segment in progress. Failed
points are retried the same way. Restart files are checked (restart_problem)
before they are relied on. Errors are SweepError (one line naming the file or
option and the fix); a point that cannot be run is reported, not raised.
"""
import math
import os
import shutil
import subprocess
import sys
import tempfile
import time

from .. import tableio
from ..engine import DEFAULT_LAUNCHER, EXE, INPUTS, LAMMPS_EXE, RESTITUTION, ROOT, environment, launcher_words, run
from ..files import BadFile, read_json, write_json
from ..scene import D_VOL, SCENE
from ..tableio import TableError
from . import config as cfg
from .cost import table_cost
from .errors import PointSkipped, SweepError
from .lock import DEFAULT_TIMEOUT, WorkLock
from .restart import pack_atoms, restart_problem
from .rule import judge
from .schema import TABLE_COLUMNS
from .segments import block_from_log, errors, parse_pairs, read_segments


def failure(text, rc):
    """One line saying why an engine run failed: its first ERROR lines, else
    its exit status (with the fix where Open MPI refused to run as root)."""
    if errors(text):
        return " | ".join(errors(text)[:2])
    if "as root" in text and "OMPI_ALLOW_RUN_AS_ROOT" in text:
        return (f"mpirun exited with {rc}: Open MPI does not run as root unless told to (export "
                "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 if you mean to)")
    return f"LIGGGHTS exited with {rc}"


def probe_writable(directory, what, fix):
    """SweepError naming directory when a file cannot be created in it."""
    parent = directory
    while parent and not os.path.exists(parent):
        parent = os.path.dirname(parent)
    if parent and not os.path.isdir(parent):
        raise SweepError(f"cannot write in {what} {directory}: {parent} is a file, not a directory: {fix}")
    try:
        os.makedirs(directory, exist_ok=True)
        fd, probe = tempfile.mkstemp(prefix=".sweep-probe-", dir=directory)
        os.close(fd)
        os.remove(probe)
    except OSError as e:
        raise SweepError(f"cannot write in {what} {directory} ({e.strerror or e}): {fix}") from None


def fmt_time(s):
    s = int(round(s))
    return f"{s // 3600}h{(s % 3600) // 60:02d}m" if s >= 3600 else f"{s // 60}m{s % 60:02d}s"


ENGINES = ("liggghts", "lammps")
# each engine's program and its library (copied into the snapshot), and where its sweep scripts are
ENGINE_FILES = {"liggghts": (EXE, "libfriction_styles.so", ""),
                "lammps": (LAMMPS_EXE, "libfriction_lammps_styles.so", "lammps")}


def check_engine(engine, ds, dataset):
    """The engine's name; SweepError for another, or for a data set whose law the engine's scripts lack."""
    if engine not in ENGINES:
        raise SweepError(f"--engine {engine}: not one of {', '.join(ENGINES)}")
    if engine == "lammps" and ds.get("rolling", "off") != "off":
        raise SweepError(f"--engine lammps: data set {dataset} has rolling resistance ({ds['rolling']}), which "
                         "inputs/lammps/contact_law.lmp (gran/hertz/history) does not have: run it on LIGGGHTS")
    return engine


def default_name(dataset, preset, engine):
    """The work directory's and the table's name: <dataset>-<preset>, -lammps on LAMMPS."""
    return f"{dataset}-{preset}" + ("-lammps" if engine == "lammps" else "")


# |segregation| beyond which a warm start's state counts as size-segregated
# (docs/sweeps.md, "Size segregation"): the DS1 packings read -0.017 and
# +0.006, cold points after 15 strain -0.02 .. -0.05, the warm chains from
# high I -0.10 .. -0.14 (studies/hurley2015/segregation.py on the committed states)
SEGREGATED = 0.06

class Sweep:
    """One data set at one preset on one engine: its work directory, table and runs."""

    def __init__(self, dataset, preset, np_, work=None, csv_path=None, launcher=DEFAULT_LAUNCHER, quiet=False,
                 lock_timeout=DEFAULT_TIMEOUT, read_only=False, engine="liggghts"):
        """read_only: the work directory is only read (a tool that continues a
        point elsewhere): no snapshot is made (its own is used where it has
        one, else the current build), no cache written; running points or
        writing the table are then not for this object."""
        self.check_names(dataset, preset)
        self.dataset, self.preset, self.np = dataset, preset, np_
        self.ds, self.pr = cfg.DATASETS[dataset], cfg.PRESETS[preset]
        self.engine = check_engine(engine, self.ds, dataset)
        self.num = cfg.scene_numbers(preset)
        self._gstars = {}  # dt / t_c -> gamma* (gstar)
        name = default_name(dataset, preset, engine)
        self.work = os.path.abspath(work or os.path.join(ROOT, "runs", name))
        self.csv = os.path.abspath(csv_path or os.path.join(ROOT, "results", name + ".csv"))
        self.launcher = launcher
        self.quiet = quiet
        self.lock_timeout = lock_timeout  # seconds to wait for pack.lock (WorkLock)
        self.bad_rows = set()  # points whose point.json the table writer skipped (said once)
        self.recheck = False   # run --recheck: finished points judged again by today's rule
        self.min_tP = 0.0      # run --min-tP: no point finishes before this many pressure times in all
        self.judged = set()    # with --recheck / --min-tP: the points this run has judged (or continued) already
        self.warm = None       # run --warm-start: None (off), "" (this work directory) or a directory of points
        self.read_only = read_only
        if read_only:
            done = os.path.exists(os.path.join(self.work, "snapshot", "done"))
            self.use_files(os.path.join(self.work, "snapshot") if done else None)
        else:
            probe_writable(self.work, "the work directory", "choose another with --work")
            self.snapshot()
        self.t0 = time.time()
        self.cost_steps = 0      # grain-steps run by this process (for the ETA)
        self.cost_seconds = 0.0

    @staticmethod
    def check_names(dataset, preset):
        """SweepError unless the data set and the preset are config's."""
        if dataset not in cfg.DATASETS:
            raise SweepError(f"unknown data set '{dataset}' (have {', '.join(cfg.DATASETS)})")
        if preset not in cfg.PRESETS:
            raise SweepError(f"unknown preset '{preset}' (have {', '.join(cfg.PRESETS)})")

    # ---- a frozen copy of what the runs read
    def snapshot(self):
        """Copies inputs/ and the executables into <work>/snapshot on the first
        run and uses that copy from then on (also when resuming): LIGGGHTS
        reads include files line by line while it runs, and a relinked
        libfriction_styles.so crashes running processes, so editing or
        rebuilding the project during a sweep must not reach the sweep.
        Delete <work>/snapshot to take the current files."""
        snap = os.path.join(self.work, "snapshot")
        with self.lock():
            if not os.path.exists(os.path.join(snap, "done")):
                if not os.path.isdir(INPUTS):
                    raise SweepError(f"the input scripts' directory {INPUTS} does not exist (FRICTION_INPUTS)")
                shutil.rmtree(snap, ignore_errors=True)
                shutil.copytree(INPUTS, os.path.join(snap, "inputs"))
                os.makedirs(os.path.join(snap, "bin"))
                exe, lib, _ = ENGINE_FILES[self.engine]
                for f in (exe, RESTITUTION, os.path.join(os.path.dirname(exe), lib)):
                    if os.path.exists(f):
                        shutil.copy2(f, os.path.join(snap, "bin"))
                open(os.path.join(snap, "done"), "w").close()
        self.use_files(snap)

    def use_files(self, snap):
        """Runs from the snapshot snap, or (None) from the current inputs and build."""
        self.snapshot_dir = snap
        if snap is None:
            self.inputs, self.exe, self.restitution, self.env = INPUTS, ENGINE_FILES[self.engine][0], RESTITUTION, \
                environment()
            return
        self.inputs = os.path.join(snap, "inputs")
        self.exe = os.path.join(snap, "bin", os.path.basename(ENGINE_FILES[self.engine][0]))
        self.restitution = os.path.join(snap, "bin", os.path.basename(RESTITUTION))
        # the executable's RUNPATH points at its build directory; LD_LIBRARY_PATH comes first
        self.env = environment(LD_LIBRARY_PATH=os.path.join(snap, "bin") + os.pathsep
                               + os.environ.get("LD_LIBRARY_PATH", ""))

    def lock(self):
        """<work>/pack.lock, held while the snapshot or the packing is made
        (Slurm array tasks share them); waits for another holder, saying who,
        up to lock_timeout seconds (WorkLock)."""
        def say(msg):
            if self.quiet:
                print(f"friction sweep: {msg}", file=sys.stderr, flush=True)
            else:
                self.say(msg)
        return WorkLock(os.path.join(self.work, "pack.lock"), self.lock_timeout, say)

    def check_executable(self, path, env_name, built):
        """SweepError when a program of the snapshot is missing (it was absent when the snapshot was made)."""
        if not os.access(path, os.X_OK) and self.snapshot_dir is None:
            raise SweepError(f"{path} is missing ({env_name}): build it (tools/build.sh)")
        if not os.access(path, os.X_OK):
            raise SweepError(f"{path} is missing: {built} was not there ({env_name}) when this work "
                             f"directory's snapshot was made; build it (tools/build.sh), then delete "
                             f"{os.path.dirname(os.path.dirname(path))} to take the current files")

    def check_packed_by(self):
        """SweepError when the work directory's packing was made on another engine."""
        path = os.path.join(self.work, "pack.json")
        if not os.path.exists(path):
            return
        try:
            packed_by = read_json(path).get("engine", "liggghts")  # (pack.json files before --engine: LIGGGHTS)
        except BadFile:
            return  # pack() says what is wrong with it
        if packed_by != self.engine:
            raise SweepError(f"{path}: this work directory was packed and run on {packed_by}, not "
                             f"{self.engine}: give its --engine, or another --work")

    def check_run(self):
        """Before computing: the launcher and LIGGGHTS can be started and the table can be written."""
        launcher_words(self.launcher, self.np)
        self.check_packed_by()
        exe = ENGINE_FILES[self.engine][0]
        self.check_executable(self.exe, "FRICTION_EXE" if self.engine == "liggghts" else "FRICTION_LAMMPS_EXE", exe)
        self.check_table()

    def check_table(self):
        """Before computing: the table's directory takes files and the table is not read-only."""
        if os.path.isdir(self.csv):
            raise SweepError(f"--csv {self.csv} is a directory: give a file name")
        if os.path.exists(self.csv) and not os.stat(self.csv).st_mode & 0o222:
            raise SweepError(f"--csv {self.csv} is read-only: make it writable (chmod u+w) or choose "
                             "another --csv")
        probe_writable(os.path.dirname(self.csv), "the table's directory", "choose another --csv")

    # ---- running LIGGGHTS
    def say(self, msg):
        if not self.quiet:
            print(f"[{self.dataset}-{self.preset} {time.strftime('%H:%M:%S')}] {msg}", flush=True)

    def variables(self, plan=None):
        """The engine's -var values: the preset's, at point `plan`'s time step when given."""
        p = self.pr
        dtfrac = plan["dtfrac"] if plan else p["dtfrac"]
        v = dict(N=p["N"], hd=p["hd"], stiff=p["stiff"], dtfrac=dtfrac, mu_p=self.ds["mu_p"],
                 gstar=self.gstar(dtfrac))
        if "rolling" in self.ds:  # (the data sets without rolling resistance run the scripts' defaults: off)
            v.update(rolling=self.ds["rolling"], mu_roll=self.ds["mu_roll"])
        return v

    def gstar(self, dtfrac=None):
        """gamma* of the data set at this preset and dt / t_c = dtfrac (the preset's by default):
        e(v_ref) = e_ref (friction-restitution), cached in the work directory per time step."""
        dtfrac = dtfrac or self.pr["dtfrac"]
        if dtfrac not in self._gstars:
            self._gstars[dtfrac] = self._gstar_at(dtfrac)
        return self._gstars[dtfrac]

    def _gstar_at(self, dtfrac):
        own = dtfrac == self.pr["dtfrac"]
        cache = os.path.join(self.work, "restitution.json" if own else f"restitution_dtfrac{dtfrac:g}.json")
        n = cfg.scene_numbers(self.preset, dtfrac)
        want = dict(e_ref=self.ds["e_ref"], v_ref=n["vref"], kn=n["kn"], dt=n["dt"])
        if os.path.exists(cache):
            try:
                got = read_json(cache)
                gstar = float(got["gstar"])
            except (BadFile, KeyError, TypeError, ValueError) as e:
                self.say(f"{cache} is unusable ({e}): computing gamma* again")
            else:
                bad = [f"{k} {got.get(k)} (this sweep: {v:.10g})" for k, v in want.items()
                       if not (isinstance(got.get(k), (int, float)) and abs(got[k] - v) <= 1e-9 * abs(v))]
                if bad:
                    raise SweepError(f"{cache} was made for another data set or preset ("
                                     f"{', '.join(bad)}): this work directory is not {self.dataset} at "
                                     f"{self.preset}; use its own --work")
                return gstar
        d, rho = SCENE["d"], SCENE["rho"]
        self.check_executable(self.restitution, "FRICTION_RESTITUTION", RESTITUTION)
        out = subprocess.run([self.restitution, "--kn", repr(n["kn"]), "--rho", repr(rho), "--d", repr(d), "--dt",
                              repr(n["dt"]), "--e", repr(self.ds["e_ref"]), "--v-ref", repr(n["vref"])],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, errors="replace")
        if out.returncode != 0:
            raise SweepError(f"{self.restitution} failed: {out.stderr.strip() or out.stdout}")
        for line in out.stderr.splitlines():  # warnings (time-step guard): shown, not parsed
            self.say(line)
        first = out.stdout.split()
        gstar = float(first[3])
        if not self.read_only:
            write_json(cache, dict(gstar=gstar, gamman=float(first[1]), e_ref=self.ds["e_ref"],
                                   v_ref=n["vref"], kn=n["kn"], dt=n["dt"]))
        return gstar

    def run_engine(self, script, cwd, extra_vars, log, plan=None):
        """One run of the engine's `script` (its twin in the snapshot's
        inputs, inputs/lammps/ on LAMMPS, or an absolute path) in cwd, with the preset's variables and extra_vars,
        writing `log` and its screen `log`.screen there -> (exit status, the
        text of both, seconds)."""
        # (not `-screen none`: LIGGGHTS 3.8's fix insert/pack then dereferences a null screen)
        where = os.path.join(self.inputs, ENGINE_FILES[self.engine][2])  # the engine's twin of the script
        args = ["-in", os.path.join(where, script), "-log", log, "-var", "inputs", self.inputs]
        for k, v in {**self.variables(plan), **extra_vars}.items():
            args += ["-var", k, str(v)]
        t = time.time()
        rc, _ = run(self.exe, args, self.np, self.launcher, cwd=cwd, env=self.env,
                    screen=os.path.join(cwd, log + ".screen"))
        elapsed = time.time() - t
        text = ""
        for name in (log, log + ".screen"):  # the log has the run; the screen has MPI's messages
            if os.path.exists(os.path.join(cwd, name)):
                text += open(os.path.join(cwd, name), errors="replace").read()
        return rc, text, elapsed

    # ---- packing (once per data set and preset; shared by all points)
    def pack(self):
        path = os.path.join(self.work, "pack.json")
        with self.lock():  # Slurm array tasks share one packing
            restart = os.path.join(self.work, "pack.restart")
            if os.path.exists(path):
                try:
                    info = read_json(path)
                    if not isinstance(info.get("gap"), (int, float)):
                        raise BadFile(path, "has no number 'gap'")
                except BadFile as e:
                    raise SweepError(f"{e}: delete it and pack.restart to pack again (and the "
                                     "point_KK/ directories made from that packing)") from None
                self.check_packed_by()
                problem = restart_problem(restart, pack_atoms(info), self.engine)
                if problem:
                    raise SweepError(f"{restart} {problem}: delete it and pack.json to pack again "
                                     "(and the point_KK/ directories made from that packing)")
                return info
            self.say(f"packing {self.pr['N']} grains (stiffness {self.pr['stiff']:g}, gamma* {self.gstar():.4g})")
            rc, text, elapsed = self.run_engine("sweep_pack.lmp", self.work, dict(restart_out="pack.restart"),
                                              "log.pack")
            if rc != 0:
                raise SweepError(f"the packing failed (log {os.path.join(self.work, 'log.pack')}): "
                                 + failure(text, rc))
            info = parse_pairs(text, "sweep pack:")
            if "gap" not in info:
                raise SweepError(f"the packing exited 0 but printed no 'sweep pack:' line (see "
                                 f"{os.path.join(self.work, 'log.pack')})")
            problem = restart_problem(restart, pack_atoms(info), self.engine)
            if problem:  # pack.json is not written: the next run packs again
                if os.path.exists(restart):
                    os.remove(restart)
                raise SweepError(f"the packing exited 0 but {restart} {problem}; it was removed: "
                                 "free disk space and rerun")
            info.update(wall_time=elapsed, restart="pack.restart", engine=self.engine)
            write_json(path, info)
            self.say(f"packed in {elapsed:.0f} s: gap {info['gap']:.4g} m, {info['flowing']:.0f} flowing grains")
            return info

    # ---- one point
    def point_plan(self, k, pack):
        """Wall speed, steps per segment and sampling interval of point k."""
        I = self.ds["I"][k]
        d, dvol = SCENE["d"], D_VOL
        vw = I * self.num["vref"] * pack["gap"] / (2 * dvol)
        # a segment is seg_strain of strain, and at least min_seg_time t_P long (at
        # high I the dilation takes a few t_P, more than a few strain units)
        t_seg = max(self.pr["seg_strain"] * pack["gap"] / (2 * vw), self.pr["min_seg_time"] * self.num["tP"])
        dtfrac = cfg.point_dtfrac(self.preset, vw)  # the preset's, or (quick) coarser where the walls are slow
        dt = cfg.scene_numbers(self.preset, dtfrac)["dt"]
        nseg = int(math.ceil(t_seg / dt))
        every = max(1, min(100, nseg // self.pr["samples_per_segment"]))
        return dict(I=I, vwall=vw, nseg=nseg, every=every, d=d, dtfrac=dtfrac, dt=dt)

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
                if status == "ok":
                    self.check_dt(pdir, plan, [("its row", row.get("dt", self.num["dt"]))])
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
        self.check_dt(pdir, plan, [(f"its segment {j}", sg.get("dt", self.num["dt"])) for j, sg in enumerate(segs)])
        if kept is not None and len(segs) < int(kept.get("n_segments", 0) or 0):
            raise PointSkipped(f"its row counts {kept['n_segments']} segments but {pdir} holds {len(segs)}: the "
                               "others are lost, so it cannot be judged again or continued; its row is kept")

        def failed(n, msg):
            row = dict(point=k, I_target=plan["I"], status="failed: " + msg, n_segments=n, dtfrac=plan["dtfrac"],
                       dt=plan["dt"])
            # a finished point that failed while being continued keeps its row (its segments stay: the
            # same command continues it)
            write_json(done_path, kept if kept is not None else row)
            self.say(f"point {k} FAILED in segment {n}: {msg}")
            return row

        if segs:
            last = os.path.join(pdir, f"seg_{len(segs) - 1:02d}.restart")
            problem = restart_problem(last, natoms, self.engine)
            try:
                finished, row = self.point_done(segs)
            except (KeyError, TypeError, ValueError, ZeroDivisionError) as e:
                raise PointSkipped(f"{pdir}: its seg_KK.json files do not fit together ({type(e).__name__}: "
                                   f"{e}): delete {pdir} to compute the point again") from None
            if finished:  # killed after its last segment, before point.json
                row.update(point=k, I_target=plan["I"], status="ok", vwall=plan["vwall"], every=plan["every"],
                           steps_per_segment=plan["nseg"], start_point=segs[0].get("start_point", -1),
                           dtfrac=plan["dtfrac"], dt=plan["dt"], gstar=self.gstar(plan["dtfrac"]))
                write_json(done_path, row)
                return row
            if problem and kept is not None:
                raise PointSkipped(f"{last} {problem}, so it cannot be continued (a state saved before finished "
                                   "points kept their last restart); its row is kept")
            if problem:
                raise PointSkipped(f"{last} {problem}; no earlier restart file is kept: delete {pdir} to compute "
                                   "the point again")
            self.say(f"point {k} (I = {plan['I']:.4g}): resuming after segment {len(segs) - 1}")
        start = None  # segment 0's start: the packing, or (--warm-start) a neighbour's last state
        if not segs:
            start = self.point_start(k, pdir, plan, natoms)
            if isinstance(start, dict) and start.get("failed"):
                return failed(0, start["failed"])
        while True:
            n = len(segs)
            restart_in = os.path.join(pdir, f"seg_{n - 1:02d}.restart") if n else \
                (start["restart"] if start else os.path.join(self.work, "pack.restart"))
            out = f"seg_{n:02d}.restart"
            rc, text, elapsed = self.run_engine("sweep_segment.lmp", pdir, dict(
                restart_file=restart_in, vwall=repr(plan["vwall"]), nseg=plan["nseg"], every=plan["every"],
                restart_out=out, nthermo=max(1, plan["nseg"] // 5)), f"log.seg_{n:02d}", plan)
            if rc != 0:
                return failed(n, failure(text, rc))
            try:
                seg = block_from_log(text)
            except (KeyError, ValueError, ZeroDivisionError) as e:
                return failed(n, f"LIGGGHTS exited 0 but log.seg_{n:02d} lacks the sweep's printed values "
                                 f"({type(e).__name__} {e})")
            if abs(seg.get("dt", plan["dt"]) - plan["dt"]) > 1e-9 * plan["dt"]:  # the engine's own printed dt
                return failed(n, f"the engine ran segment {n} at dt {seg['dt']:.6g}, not the point's {plan['dt']:.6g} "
                                 f"(dt / t_c {plan['dtfrac']:g}): its inputs do not set the sweep's dtfrac")
            problem = restart_problem(os.path.join(pdir, out), natoms, self.engine)
            if problem:  # e.g. a full disk: LIGGGHTS still exits 0
                if os.path.exists(os.path.join(pdir, out)):
                    os.remove(os.path.join(pdir, out))
                    problem += "; it was removed"
                return failed(n, f"LIGGGHTS exited 0 but {out} {problem}: free disk space and rerun (the point "
                                 f"resumes before segment {n})")
            seg.update(wall_time=elapsed, steps=plan["nseg"])  # (its dt is the engine's, printed by sweep_print.lmp)
            if n == 0 and start:  # a warm start: rule.judge may keep segment 0 in the window
                seg.update(start="warm", start_point=start["point"])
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
                           steps_per_segment=plan["nseg"], start_point=segs[0].get("start_point", -1),
                           dtfrac=plan["dtfrac"], dt=plan["dt"], gstar=self.gstar(plan["dtfrac"]))
                write_json(done_path, row)
                return row

    def check_dt(self, pdir, plan, dts):
        """PointSkipped when one of dts [(what, dt)] is not the point's time step
        (plan["dt"]): the point ran at another preset (e.g. `fast` and `quick`
        share a packing and a preset time step). A segment's dt is the one the
        engine printed; rows written before they held dt ran at the preset's."""
        for what, dt in dts:
            if abs(dt - plan["dt"]) > 1e-9 * plan["dt"]:
                raise PointSkipped(f"{what} ran at dt {dt:.6g}, not at this preset's {plan['dt']:.6g} for the point "
                                   f"(dt / t_c {plan['dtfrac']:g}): {pdir} belongs to another preset; use that "
                                   "preset or another --work")

    def point_start(self, k, pdir, plan, natoms):
        """--warm-start: segment 0 of point k from the last state of point k+1
        (the next higher I) of the warm-start directory, when that point is
        finished and its last restart file is complete: that state written
        again without its statistics (sweep_warm.lmp) as pdir/start.restart,
        recorded in pdir/start.json. None (the packing) without --warm-start or
        without such a neighbour (said); {"failed": why} if the rewrite failed."""
        if self.warm is None:
            return None
        src = os.path.join(self.warm or self.work, f"point_{k + 1:02d}")
        why = None
        try:
            row = read_json(os.path.join(src, "point.json"))
            n = int(row.get("n_segments", 0) or 0)
            if row.get("status") != "ok" or n < 1:
                why = f"point {k + 1} is not finished"
        except (BadFile, OSError, TypeError, ValueError) as e:
            why = f"point {k + 1} has no finished row ({e})" if os.path.isdir(src) else f"no {src}"
        if why is None:
            last = os.path.join(src, f"seg_{n - 1:02d}.restart")
            problem = restart_problem(last, natoms, self.engine)
            if problem:
                why = f"{last} {problem}"
        if why:
            self.say(f"point {k}: starts from the packing ({why}; --warm-start takes point {k + 1}'s last state)")
            write_json(os.path.join(pdir, "start.json"), dict(point=-1, reason=why))
            return None
        rc, text, elapsed = self.run_engine("sweep_warm.lmp", pdir, dict(
            restart_file=last, vwall=repr(plan["vwall"]), restart_out="start.restart"), "log.start", plan)
        problem = restart_problem(os.path.join(pdir, "start.restart"), natoms, self.engine) if rc == 0 else None
        if rc != 0 or problem:
            return {"failed": f"the warm start from {last} failed: " + (failure(text, rc) if rc else problem)}
        self.cost_seconds += elapsed
        # the size segregation the start inherits (segments of older builds do not say)
        try:
            seg_end = read_json(os.path.join(src, f"seg_{n - 1:02d}.json")).get("segregation_end")
        except (BadFile, OSError):
            seg_end = None
        write_json(os.path.join(pdir, "start.json"), dict(point=k + 1, restart=last, segregation=seg_end))
        self.say(f"point {k}: starts from point {k + 1}'s last state ({last})")
        if isinstance(seg_end, (int, float)) and abs(seg_end) > SEGREGATED:
            self.say(f"WARNING: point {k} starts from a size-segregated state (point {k + 1}'s segregation "
                     f"{seg_end:+.3f} at its end, beyond +-{SEGREGATED}): its rows inherit it; below I ~ 0.3 it "
                     f"remixes far slower than a window (docs/sweeps.md, 'Size segregation'): start such points "
                     f"from the packing")
        return dict(point=k + 1, restart=os.path.join(pdir, "start.restart"))

    def point_done(self, segs):
        """(finished, row) after len(segs) segments: the steady rule (rule.judge)."""
        return judge(segs, self.pr, self.num, self.min_tP)

    # ---- the whole data set
    def run(self, points=None):
        """Runs (or resumes) the points; returns [(point, why)] of those that
        did not finish (failed or skipped). Each is said when it happens.
        SweepError naming the file when one cannot be written (full disk)."""
        try:
            return self._run(points)
        except OSError as e:
            where = e.filename or self.work
            raise SweepError(f"cannot write {where} ({e.strerror or e}): free disk space (or fix the "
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
                seg_tP = plans[j]["nseg"] * plans[j]["dt"] / self.num["tP"]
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
        try:
            c = table_cost(self.csv)
            self.say(f"cost: {c['total']:.4g} grain-steps over {c['points']} finished points ({c['transient']:.4g} "
                     f"in transients, {c['window']:.4g} in windows; `tools/friction sweep cost` compares tables)")
        except TableError as e:
            self.say(f"cost: not computed ({e})")
        return unfinished

    def rebuild_rows(self):
        """Recomputes the row of every finished point from its segments with
        the current rules (point_done): for tables made before decumulate()
        existed, whose rows averaged cumulative means. The steady flag is
        recomputed too; points are not extended. Returns [(point, why)] of
        the points skipped for corrupt files (each is said)."""
        skipped = []
        pack = self.table_pack()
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
                segs = self.row_segments(k, old, segs)
                if pack.get("gap"):
                    self.check_dt(pdir, self.point_plan(k, pack), [(f"its segment {j}", sg.get("dt", self.num["dt"]))
                                                                   for j, sg in enumerate(segs)])
                _, row = self.point_done(segs)
            except (BadFile, PointSkipped, KeyError, TypeError, ValueError, ZeroDivisionError) as e:
                why = f"{e}" if isinstance(e, (BadFile, PointSkipped)) else f"{pdir}: {type(e).__name__} {e}"
                self.say(f"point {k} SKIPPED (row not rebuilt): {why}; `tools/friction sweep run` with the same "
                         "arguments makes it again, or delete the file")
                skipped.append((k, why))
                continue
            row.update({key: old[key] for key in ("point", "I_target", "status", "vwall", "every",
                                                  "steps_per_segment", "dtfrac", "dt", "gstar") if key in old})
            row["start_point"] = segs[0].get("start_point", -1)
            write_json(path, row)
            self.say(f"point {k}: row rebuilt from {len(segs)} segments (steady {row['steady']}, "
                     f"window from {row['window_start']}): mu7 {old['mu7']:.4f} -> {row['mu7']:.4f}, "
                     f"Z {old['Z']:.4f} -> {row['Z']:.4f}")
        return skipped

    def row_segments(self, k, row, segs):
        """The segments a finished point's row was made from: its first
        n_segments. More in its directory (a continuation by --min-tP or
        --recheck that has not finished, or files another tool put there)
        are left out, and said; fewer: PointSkipped."""
        n = int(row.get("n_segments", len(segs)) or 0)
        if len(segs) < n:
            raise PointSkipped(f"its row counts {n} segments but point_{k:02d} holds {len(segs)}: the others are lost")
        if len(segs) > n:
            self.say(f"point {k}: seg_{n:02d}.json .. seg_{len(segs) - 1:02d}.json are beyond the {n} segments its "
                     "row was made from (a continuation not finished, or not the sweep's files): left out of the "
                     "rebuilt row")
        return segs[:n]

    def table_pack(self):
        """pack.json of the work directory ({} when missing or corrupt: then rows are not checked for their dt)."""
        try:
            return read_json(os.path.join(self.work, "pack.json")) if os.path.exists(
                os.path.join(self.work, "pack.json")) else {}
        except BadFile:
            return {}

    def write_table(self):
        """Writes the CSV from every point.json; a corrupt one, or one that ran
        at another preset's time step, is skipped (said once) and the others
        are written. Returns [(point, why)] of the skipped."""
        pack = self.table_pack()
        rows, skipped = [], []
        for k in range(len(self.ds["I"])):
            p = os.path.join(self.work, f"point_{k:02d}", "point.json")
            if os.path.exists(p):
                try:
                    row = read_json(p)
                    if pack.get("gap") and row.get("status") == "ok":  # a row of another preset's time step stays out
                        self.check_dt(os.path.dirname(p), self.point_plan(k, pack),
                                      [("its row", row.get("dt", self.num["dt"]))])
                    rows.append(row)
                except (BadFile, PointSkipped) as e:
                    skipped.append((k, str(e)))
                    if k not in self.bad_rows:
                        self.bad_rows.add(k)
                        fix = "" if isinstance(e, PointSkipped) else (
                            "; `tools/friction sweep run` with the same arguments makes it again from its segments")
                        print(f"friction sweep: table: point {k} left out: {e}{fix}", file=sys.stderr, flush=True)
        settings = dict(dataset=self.dataset, preset=self.preset, grains=self.pr["N"], hd=self.pr["hd"],
                        stiffness=self.pr["stiff"], dtfrac=self.pr["dtfrac"], dt=self.num["dt"],
                        gstar=self.gstar(), e_ref=self.ds["e_ref"], mu_p=self.ds["mu_p"], np=self.np,
                        rolling=self.ds.get("rolling", "off"), mu_roll=self.ds.get("mu_roll", 0.0),
                        seg_strain=self.pr["seg_strain"], pack_wall_time=pack.get("wall_time", float("nan")),
                        engine=self.engine)
        try:
            tableio.write(self.csv, TABLE_COLUMNS, [{**settings, **row} for row in rows])
        except OSError as e:
            raise SweepError(f"cannot write the table {self.csv} ({e.strerror or e}): make room or choose another "
                             "--csv, then `tools/friction table` with the same arguments") from None
        return skipped


