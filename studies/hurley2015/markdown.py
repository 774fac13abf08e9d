"""What the study's scripts share: their markdown goes to standard output and,
with --md FILE, to that file too."""
import sys


def emit(text, md=None, header=""):
    """Prints text; writes header + text to md when given. Returns 0 (the exit status)."""
    sys.stdout.write(text)
    if md:
        with open(md, "w") as f:
            f.write(header + text)
    return 0
