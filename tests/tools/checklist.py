"""The PASS/FAIL lines of the tools' script tests and their exit status."""
import sys


class Checklist:
    def __init__(self, name):
        self.name, self.checked, self.failures = name, [], []

    def __call__(self, ok, what):
        """Records one check; prints PASS or FAIL with what it checks."""
        self.checked.append(what)
        print("PASS" if ok else "FAIL", what, flush=True)
        if not ok:
            self.failures.append(what)
        return ok

    def finish(self):
        print(f"{self.name}: {len(self.checked) - len(self.failures)} passed, {len(self.failures)} failed")
        sys.exit(1 if self.failures else 0)
