"""Pass/fail checks shared by the Python tests and the ParaView tests (imports
neither VTK nor ParaView, so pvpython, pvbatch and /usr/bin/python3 all use it).

    checks = Checks()
    check = checks.check
    check(error <= 1 / 255.0, "max error %.2g" % error)
    ...
    sys.exit(checks.finish())

check() prints one line per check, "ok   WHAT" or "FAIL WHAT", and returns
`ok`. finish() repeats the failed checks, prints exactly one closing line
"N passed, M failed" with the counts of the checks made, and returns the exit
code: 0 if every check passed, 1 if one failed or if no check was made (a test
that checks nothing must not pass).
"""


class Checks:
    """Counts named checks; finish() prints the closing line and gives the exit code."""

    def __init__(self):
        self.passed = 0
        self.failures = []

    def check(self, ok, what):
        ok = bool(ok)
        print(("ok   " if ok else "FAIL ") + what, flush=True)
        if ok:
            self.passed += 1
        else:
            self.failures.append(what)
        return ok

    def finish(self):
        for what in self.failures:
            print("FAILED: " + what)
        made = self.passed + len(self.failures)
        if made == 0:
            print("FAILED: no check was made")
        print("%d passed, %d failed" % (self.passed, len(self.failures)), flush=True)
        return 1 if self.failures or made == 0 else 0
