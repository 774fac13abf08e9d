"""valgrind memcheck on a small run of both styles (1 rank, no mpirun): a
lattice cell with fix pressure/wall and compute dissipation sampled every 5
steps, a restart written and read back. Passes when no memcheck error or leak
record has a frame in this package's code (LIGGGHTS and Open MPI have their
own leaks and uninitialised reads, not ours to fix)."""
import os
import re
import shutil
import subprocess

import harness

OURS = re.compile(r"FixPressureWall|ComputeDissipation|FixDissipationSampler|register_styles|friction::")


D = harness.diss


def main():
    c = harness.Checks("test_valgrind")
    if not shutil.which("valgrind"):
        c.check(False, "valgrind is installed (tools/install-deps.sh installs it)")
        c.done()
    work = harness.tmpdir(prefix="valgrind-")
    first = harness.lattice_script(
        walls_fix="fix walls all pressure/wall bottom bot top top pressure 1000 vx 0.01",
        extra="compute diss flow dissipation wall walls every 5 tangential_damping off\n"
              f"thermo_style custom step {harness.wall('sigma_top')} {harness.wall('gap')} c_diss[{D('mu7')}] c_diss[{D('Z')}] "
              f"c_diss[{D('samples')}]")
    first += "write_restart vg.restart\n"
    second = """
units si
atom_style sphere
atom_modify map array
newton off
communicate single vel yes
read_restart vg.restart
neighbor 0.0002 bin
neigh_modify delay 0
""" + harness.LATTICE_CONTACT_LAW + """fix integ flow nve/sphere
fix walls all pressure/wall bottom bot top top pressure 1000 vx 0.01
compute diss flow dissipation wall walls every 5 tangential_damping off
thermo_style custom step %s c_diss[%d] c_diss[%d]
run 50
""" % (harness.wall("sigma_top"), D("mu7"), D("samples"))
    for name, text in (("in.first", first), ("in.second", second)):
        with open(os.path.join(work, name), "w") as f:
            f.write(text)
        log = os.path.join(work, f"vg.{name}.log")
        proc = subprocess.run(["valgrind", "--tool=memcheck", "--leak-check=full", "--num-callers=40",
                               f"--log-file={log}", os.path.abspath(harness.EXE), "-in", name, "-log",
                               f"log.{name}"], cwd=work, env=harness._ENV, stdout=subprocess.PIPE,
                              stderr=subprocess.STDOUT, text=True, errors="replace", timeout=1200)
        text = open(log, errors="replace").read()
        records = re.split(r"\n==\d+== \n", text)
        ours = [r for r in records if OURS.search(r)]
        summary = re.search(r"ERROR SUMMARY: (\d+) errors", text)
        c.check(proc.returncode == 0, f"{name}: ran under valgrind (exit {proc.returncode})")
        c.check(not ours, f"{name}: {len(ours)} memcheck records in our code "
                          f"(all records: {summary.group(1) if summary else '?'}, LIGGGHTS/MPI)")
        for r in ours[:3]:
            print(r[:2000])
    c.done()


if __name__ == "__main__":
    main()
