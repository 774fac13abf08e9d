"""tools/figures.py on the committed sweep tables (results/*.csv): every
figure and the fits file are written, and the fits file reports the fits
(keeps the plotting working on a fresh machine; the figures' content is
reviewed by eye in docs/results.md)."""
import os
import subprocess
import sys
import tempfile

TOOLS = os.environ.get("FRICTION_TOOLS", os.path.join(os.path.dirname(__file__), "..", "..", "tools"))
RESULTS = os.path.join(os.path.dirname(os.path.abspath(TOOLS)), "results")
out = tempfile.mkdtemp(prefix="friction-figures-")
proc = subprocess.run([sys.executable, os.path.join(TOOLS, "figures.py"), "--ds1", os.path.join(RESULTS, "ds1-reduced.csv"),
                       "--ds2", os.path.join(RESULTS, "ds2-reduced.csv"), "--out", out],
                      stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, errors="replace")
print(proc.stdout[-3000:])
failed = 0
for name in ("fig3b", "fig4", "fig5", "fig6", "fig7", "fig8"):
    path = os.path.join(out, name + ".png")
    ok = os.path.exists(path) and os.path.getsize(path) > 10000
    print(("PASS " if ok else "FAIL ") + f"{name}.png written ({os.path.getsize(path) if os.path.exists(path) else 0} bytes)")
    failed += not ok
fits = open(os.path.join(out, "fits.md")).read() if os.path.exists(os.path.join(out, "fits.md")) else ""
for key in ("(Jop)", "(Eq. 10)", "(Eq. 11)", "crossing Ic", "A I^alpha"):
    ok = key in fits and "failed" not in fits
    print(("PASS " if ok else "FAIL ") + f"fits.md reports {key}")
    failed += not ok
ok = proc.returncode == 0
print(("PASS " if ok else "FAIL ") + "figures.py exit 0")
sys.exit(1 if failed or not ok else 0)
