"""`tools/friction state`: save keeps what resume needs (jsons, the packing, the
last restart of an unfinished point) and nothing stale; restore fills a new
work directory without overwriting what is there."""
import os
import shutil
import subprocess
import sys
import tempfile

import commands

failed = 0


def check(ok, what):
    global failed
    failed += not ok
    print(("PASS " if ok else "FAIL ") + what)


def put(path, text="x"):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)


def files(d):
    return sorted(os.path.relpath(os.path.join(p, f), d) for p, _, fs in os.walk(d) for f in fs)


def tool(*args):
    return subprocess.run(commands.friction("state", *args), stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          text=True, errors="replace", env=commands.environment())


tmp = tempfile.mkdtemp(prefix="friction-state-")
work, state, fresh = (os.path.join(tmp, n) for n in ("work", "state", "fresh"))
for f in ("pack.json", "restitution.json", "restitution_dtfrac0.075.json", "pack.restart", "log.pack",
          "snapshot/bin/liggghts-friction"):
    put(os.path.join(work, f))
for k in range(3):  # point 0 finished, point 1 in progress
    put(os.path.join(work, "point_00", f"seg_{k:02d}.json"))
put(os.path.join(work, "point_00", "seg_02.restart"))
put(os.path.join(work, "point_00", "point.json"))
put(os.path.join(work, "point_00", "start.json"))
for k in range(2):
    put(os.path.join(work, "point_01", f"seg_{k:02d}.json"))
put(os.path.join(work, "point_01", "seg_01.restart"))
put(os.path.join(work, "point_01", "log.seg_01"))
for k in range(101):  # point 2 finished after 101 segments (high I): seg_100 is its last
    put(os.path.join(work, "point_02", f"seg_{k:02d}.json"))
put(os.path.join(work, "point_02", "seg_100.restart"))
put(os.path.join(work, "point_02", "point.json"))
r = tool("save", "ds1", "--work", work, "--state", state)
expect = ["pack.json", "pack.restart", "point_00/point.json", "point_00/seg_00.json", "point_00/seg_01.json",
          "point_00/seg_02.json", "point_00/seg_02.restart", "point_00/start.json", "point_01/seg_00.json",
          "point_01/seg_01.json", "point_01/seg_01.restart", "restitution.json", "restitution_dtfrac0.075.json"]
saved = files(state)
p2 = [f for f in saved if f.startswith("point_02/")]
check(r.returncode == 0 and [f for f in saved if not f.startswith("point_02/")] == expect,
      f"save: segments, rows and the last restart of each point, finished or not ({saved[:12]})")
check(len(p2) == 103 and "point_02/seg_100.json" in p2 and "point_02/seg_100.restart" in p2,
      f"save: a point's 101 segments, seg_100 and its restart included ({len(p2)} files)")
# point 1 runs one more segment: its old restart leaves the state
os.remove(os.path.join(work, "point_01", "seg_01.restart"))
put(os.path.join(work, "point_01", "seg_02.json"))
put(os.path.join(work, "point_01", "seg_02.restart"))
r = tool("save", "ds1", "--work", work, "--state", state)
check(r.returncode == 0 and "point_01/seg_02.restart" in files(state) and
      "point_01/seg_01.restart" not in files(state), "save again: only the newest restart of the point is kept")
# point 1 deleted from the work directory (to be computed again): it leaves the state
before = files(state)
shutil.rmtree(os.path.join(work, "point_01"))
r = tool("save", "ds1", "--work", work, "--state", state)
check(r.returncode == 0 and not any(f.startswith("point_01") for f in files(state))
      and not os.path.exists(os.path.join(state, "point_01")) and "removed 3" in r.stdout
      and set(files(state)) == {f for f in before if not f.startswith("point_01")},
      f"a point deleted from the work directory leaves the state, the others stay ({r.stdout.strip()})")
empty = os.path.join(tmp, "not-a-sweep")
os.makedirs(empty)
r = tool("save", "ds1", "--work", empty, "--state", state)
check(r.returncode != 0 and "no pack.json" in r.stdout and files(state) == [f for f in before
                                                                           if not f.startswith("point_01")],
      f"a directory without pack.json: nothing saved, nothing removed ({r.stdout.strip()})")
put(os.path.join(fresh, "pack.json"), "mine")
r = tool("restore", "ds1", "--work", fresh, "--state", state)
check(r.returncode == 0 and files(fresh) == files(state) and open(os.path.join(fresh, "pack.json")).read() == "mine",
      "restore: every saved file, nothing overwritten")
r = tool("restore", "ds1", "--work", fresh, "--state", os.path.join(tmp, "nosuch"))
check(r.returncode != 0 and "no saved state" in r.stdout, f"restore without state: {r.stdout.strip()}")
shutil.rmtree(tmp)
print("test_sweep_state:", "FAIL" if failed else "ok")
sys.exit(1 if failed else 0)
