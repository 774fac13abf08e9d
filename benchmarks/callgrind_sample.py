#!/usr/bin/python3
"""Instructions of one compute dissipation sample, counted by callgrind (a
count, not a time: the same on a loaded machine), side by side for two
builds on the same restart, next to LIGGGHTS' own pair pass.

    benchmarks/callgrind_sample.py [--grains N] [--samples S] [--other EXE ...]

Prepares a sheared packing (inputs/in.shear stages, `--grains` grains), then
runs `--samples` steps sampled at every step under
`valgrind --tool=callgrind --collect-atstart=no` with collection toggled on
inside ComputeDissipation::sample_forces and ::finish_sample (the sample) or
PairGran::compute (the pair pass), once per executable:
the build's liggghts-friction and each `--other` (e.g. an older build kept
with its libfriction_styles.so beside it). Prints instructions per sample,
per pair pass, and their ratio.
"""
import argparse
import glob
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "tests", "liggghts"))
import harness  # noqa: E402

BODY = """
compute diss flow dissipation wall walls every 1 start $(step+1)
thermo {steps}
run {steps}
"""


def instructions(out_dir):
    """Total Ir of the callgrind output files in out_dir (all ranks, all parts)."""
    total = 0
    for path in glob.glob(os.path.join(out_dir, "callgrind.out.*")):
        for line in open(path, errors="replace"):
            if line.startswith("totals:") or line.startswith("summary:"):
                total += int(line.split()[1])
                break
    return total


def count(exe, base, pv, cell, toggles, steps):
    work = os.path.join(os.path.dirname(base), "cg-" + os.path.basename(os.path.dirname(exe)) + "-" +
                        toggles[0].split("::")[-1].strip("()"))
    os.makedirs(work, exist_ok=True)
    for f in glob.glob(os.path.join(work, "callgrind.out.*")):
        os.remove(f)
    script = harness.CONTINUE_HEAD.format(restart=base, vw=repr(pv["Vw"])) + BODY.format(steps=steps)
    with open(os.path.join(work, "in.cg"), "w") as f:
        f.write(script)
    args = ["valgrind", "--tool=callgrind", "--collect-atstart=no"]
    args += [f"--toggle-collect={t}" for t in toggles]
    args += [f"--callgrind-out-file={work}/callgrind.out.%p", exe, "-in", "in.cg", "-log", "log.cg",
             "-var", "inputs", os.path.abspath(harness.INPUTS)]
    for k, v in cell.items():
        args += ["-var", k, str(v)]
    env = dict(harness._ENV, LD_LIBRARY_PATH=os.path.dirname(exe))
    r = subprocess.run(args, cwd=work, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                       errors="replace")
    if r.returncode != 0:
        raise SystemExit(f"callgrind_sample.py: {exe} failed:\n{r.stdout[-3000:]}")
    return instructions(work)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--grains", type=int, default=3000)
    ap.add_argument("--hd", type=float, default=20)
    ap.add_argument("--samples", type=int, default=200)
    ap.add_argument("--other", action="append", default=[], help="another liggghts-friction to count")
    a = ap.parse_args()
    cell = dict(N=a.grains, hd=a.hd, I=0.1, strain=0.5, nthermo=100000)
    prep, pv, base = harness.prepare(cell, np=1, timeout=3600)
    if prep.returncode != 0:
        raise SystemExit("callgrind_sample.py: prepare failed: " + " ".join(prep.errors()[:2]))
    sample = ["LAMMPS_NS::ComputeDissipation::sample_forces()", "LAMMPS_NS::ComputeDissipation::finish_sample()"]
    pair = ["LAMMPS_NS::PairGran::compute(int, int)"]
    exes = [os.path.abspath(harness.EXE)] + [os.path.abspath(e) for e in a.other]
    print(f"{a.grains} grains, {a.samples} steps sampled at every step (instructions per step)")
    print("| executable | sample | pair pass | sample / pair pass |")
    print("|---|---|---|---|")
    for exe in exes:
        s = count(exe, base, pv, cell, sample, a.samples) / a.samples
        p = count(exe, base, pv, cell, pair, a.samples) / a.samples
        print(f"| {exe} | {s / 1e6:.2f} M | {p / 1e6:.2f} M | {s / p:.3f} |", flush=True)


if __name__ == "__main__":
    main()
