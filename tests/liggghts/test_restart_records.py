"""compute dissipation's record in restart files (labels dissipation, restart):

1. A file written before the statistics were stored by key (layout version 3,
   no record tag): results/sweep-state/ds1-fast/point_05/seg_04.restart, the
   state of a committed sweep point. Right after read_restart and `run 0`, the
   restored compute prints the means the code of that time printed at the end
   of that segment (seg_04.json beside it): every compute column in the json,
   to the printing precision (1e-9 relative).
2. A file written now, with its record corrupted on disk: a value count
   beyond any compute's (an ERROR naming the count, before anything is read
   past it) and one changed value (an ERROR naming the checksum). Never a
   crash or a silent wrong number.
3. Keyword values after read_restart: the selected keys, in their order, equal
   the full vector's, and the log has the key map.
"""
import json
import os
import shutil
import struct
import tempfile

import harness

checks = harness.Checks("test_restart_records")
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
POINT = os.path.join(ROOT, "results", "sweep-state", "ds1-fast", "point_05")
KEYS = [k for k in harness.DISS_MEANS if k not in ("gammadot_wall",)] + ["mu7_of_means", "mu6_of_means", "samples"]


def full_index(k):
    return harness.diss(k[:-4], std=True) if k.endswith("_std") else harness.diss(k)


def restored(restart, extra="", keys=KEYS, index=full_index, np=1):
    """read_restart, compute diss, run 0; prints every key of `keys`, c_diss[index(key)]."""
    defs = "\n".join(f"variable r_{k} equal c_diss[{index(k)}]" for k in keys)
    shown = " ".join(f"{k} $(v_r_{k})" for k in keys)
    body = f"""compute diss flow dissipation wall walls start $(step+1) every 100 {extra}
{defs}
run 0
print "restored {shown}"
"""
    work = tempfile.mkdtemp(prefix="friction-test-")
    return harness.run(harness.CONTINUE_HEAD.format(restart=restart, vw=0.0) + body, workdir=work, np=np, timeout=600)


# ---- 1. a version-3 file of a committed sweep point, on 1 and 2 ranks
seg = json.load(open(os.path.join(POINT, "seg_04.json")))
for np in (1, 2):
    r = restored(os.path.join(POINT, "seg_04.restart"), np=np)
    if not checks.check(r.returncode == 0, f"{np} rank(s): version-3 restart (results/sweep-state/ds1-fast/point_05) "
                                           f"read ({r.errors()[:2]})"):
        continue
    got = r.printed("restored")
    bad = []
    for k in KEYS:
        if k not in seg:
            continue
        a, b = got[k], seg[k]
        if not (a == b or abs(a - b) <= 1e-9 * max(abs(a), abs(b))):
            bad.append(f"{k} {a!r} vs {b!r}")
    compared = [k for k in KEYS if k in seg]
    checks.check(not bad and len(compared) > 50, f"{np} rank(s): the restored means equal those printed when it was "
                                                 f"written, {len(compared)} keys ({bad[:3]})")
    checks.check(got["samples"] == seg["samples"] == 13215, f"{np} rank(s): samples {got['samples']:.0f} (13215)")

# ---- 2. a corrupted record
work = tempfile.mkdtemp(prefix="friction-test-")
src = os.path.join(work, "new.restart")
r = harness.run(harness.CONTINUE_HEAD.format(restart=os.path.join(POINT, "seg_04.restart"), vw=0.0) +
                "compute diss flow dissipation wall walls start $(step+1) every 100\nrun 0\nwrite_restart new.restart\n",
                workdir=work, timeout=600)
if checks.check(r.returncode == 0 and os.path.exists(src), f"a restart written now ({r.errors()[:1]})"):
    data = open(src, "rb").read()
    magic = struct.pack("<d", -2.0260122e21)
    at = data.find(magic)
    checks.check(at >= 0 and data.count(magic) == 1, "the record carries its tag once")
    for what, patch, want in (("count beyond any compute's", lambda b: b[:at + 8] + struct.pack("<d", 1e12) + b[at + 16:],
                               "value count"),
                              ("a changed value", lambda b: b[:at + 16 + 80] + struct.pack("<d", 0.123) + b[at + 16 + 88:],
                               "checksum")):
        bad_file = os.path.join(work, "bad.restart")
        open(bad_file, "wb").write(patch(data))
        res = restored(bad_file)
        ok = res.returncode != 0 and any("dissipation/sampler" in e and "corrupt" in e and want in e
                                         for e in res.errors())
        checks.check(ok, f"{what}: an ERROR naming the {want} ({res.errors()[:1]})")
    # ---- 3. keyword values after read_restart
    chosen = ["phi", "mu7_std", "samples"]
    res = restored(src, extra="values phi mu7:std samples", keys=chosen, index=lambda k: chosen.index(k) + 1)
    full = restored(src, keys=chosen)
    if checks.check(res.returncode == 0 and full.returncode == 0, f"values after read_restart ({res.errors()[:1]})"):
        a, b = res.printed("restored"), full.printed("restored")
        checks.check(a == b and a["samples"] == 13215, f"c_diss[1..3] of `values phi mu7:std samples` = the full "
                                                       f"vector's phi, mu7_std, samples ({a} vs {b})")
        def key_map(keys):  # the log's form: "c_diss[n] KEY, ..."
            return ", ".join(f"c_diss[{n + 1}] {k}" for n, k in enumerate(keys))
        checks.check(key_map(chosen) in res.output, "the log has the key map of keyword values")
        checks.check(key_map(harness.columns.diss_vector_keys()[:2]) + "," in full.output, "and of the full layout")
shutil.rmtree(work, ignore_errors=True)
checks.done()
