"""studies/hurley2015/compare_presets.py: the relative difference of two tables at their
common points, with the combined error; --at-equal-I interpolates the cheap
table to the reference's measured I (linear in log I), so that a cheap table
on the same law as the reference, sampled at other I, differs by nothing;
missing columns read '-', and a reference outside the cheap range is left out."""
import csv
import math
import os
import tempfile

import commands
from checklist import Checklist

check = Checklist("test_compare_presets")


def law(I):  # mu(I), linear in log I so that interpolation in log I is exact
    return 0.4 + 0.05 * math.log(I / 0.01)


def write(path, points):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["point", "status", "steady", "I", "I_err", "mu7_of_means", "mu7_of_means_err", "wall_time"])
        for k, I, mu in points:
            w.writerow([k, "ok", 1, I, 0.0, mu, 0.001, 100.0])


def run(*args):
    return commands.run(commands.study("compare_presets", *args))


with tempfile.TemporaryDirectory() as tmp:
    cheap, ref = os.path.join(tmp, "cheap.csv"), os.path.join(tmp, "ref.csv")
    # the cheap cell measures a 3 % higher I at the same target (point index), on the same law
    write(cheap, [(k, 1.03 * I, law(1.03 * I)) for k, I in enumerate((0.01, 0.03, 0.1, 0.3))])
    write(ref, [(k, I, law(I)) for k, I in ((1, 0.03), (2, 0.1), (3, 0.3), (9, 0.001))])
    rc, out, err = run(cheap, ref, "--quantities", "mu7_of_means", "phi", "--no-cost")
    lines = [ln for ln in out.splitlines() if ln.startswith("| 1 ")]
    want = law(1.03 * 0.03) / law(0.03) - 1
    check(rc == 0 and lines and f"{want:+.3f} ± " in lines[0] and lines[0].rstrip().endswith("| - |"),
          f"same point index: the difference the I shift makes ({want:+.3f}); a missing column '-' ({lines})")
    rc, out, err = run(cheap, ref, "--quantities", "mu7_of_means", "--no-cost", "--at-equal-I")
    body = [ln for ln in out.splitlines() if ln.startswith("| ") and not ln.startswith("| point")]
    check(rc == 0 and [ln.split(" | ")[0] for ln in body] == ["| 1", "| 2", "| 3"]
          and all(abs(float(ln.split(" | ")[2].split(" ± ")[0])) < 5e-4 for ln in body),
          f"--at-equal-I: no difference on the same law; point 9 (I = 0.001, below the cheap range) left out ({body})")
    check("Not compared" in out and "point 9 (I = 0.001)" in out,
          f"--at-equal-I: the point left out is named after the table ({out.splitlines()[-1]})")
    # --grain-steps and --summary: two tables with segment counts, one difference made 3 se, one 1 se
    def counted(path, rows):
        with open(path, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["point", "status", "steady", "I", "I_err", "mu7", "mu7_err", "wall_time", "grains",
                        "steps_per_segment", "n_segments", "window_start"])
            for k, mu, err, n in rows:
                w.writerow([k, "ok", 1, 0.01 * (k + 1), 0.0, mu, err, 100.0, 1000, 200, n, 1])
    counted(cheap, [(0, 0.4 * (1 + 3 * 0.01 * math.sqrt(2)), 0.004, 4), (1, 0.4 * (1 + 0.01 * math.sqrt(2)), 0.004, 6)])
    counted(ref, [(0, 0.4, 0.004, 8), (1, 0.4, 0.004, 8)])
    rc, out, err = run(cheap, ref, "--quantities", "mu7", "--no-cost", "--grain-steps", "--summary")
    body = [ln for ln in out.splitlines() if ln.startswith("| 0 ") or ln.startswith("| 1 ")]
    check(rc == 0 and len(body) == 2 and body[0].rstrip().endswith("| 0.500 |") and body[1].rstrip().endswith("| 0.750 |"),
          f"--grain-steps: 4/8 and 6/8 segments of the same size ({body})")
    # the difference's error combines both: hypot(0.004, 1.0424 x 0.004) / 0.4 -> 2.9 of them
    z = 3 * 0.01 * math.sqrt(2) / math.hypot(0.01, (1 + 3 * 0.01 * math.sqrt(2)) * 0.01)
    check("1 of 2 differences beyond 2 combined standard errors" in out and f"mu7 at 0 (+{z:.1f})" in out,
          f"--summary: the 3-se difference counted and named, the 1-se one not ({out.splitlines()[-1]})")
    for args, needle in (([cheap, os.path.join(tmp, "nosuch.csv")], "cannot read the table"),
                         ([cheap, os.path.join(commands.ROOT, "tools", "doc_blocks.py")], "not a sweep table")):
        rc, out, err = run(*args)
        check(rc != 0 and "Traceback" not in err and needle in err, f"misuse: {err.strip()[:120]}")
    rc, out, err = commands.run(commands.study("friction_measures", os.path.join(tmp, "x.csv"), "--targets"))
    check(rc != 0 and "Traceback" not in err and "cannot read the table" in err,
          f"friction_measures.py on a missing table: {err.strip()[:120]}")
check.finish()
