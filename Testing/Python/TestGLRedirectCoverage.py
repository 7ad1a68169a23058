"""Every GL function that the given binaries (and the libraries they load) call
directly must be forwarded by libppiGLRedirect, or OSMesa rendering would send
that call to GLVND, which drops it.

Usage: TestGLRedirectCoverage.py libppiGLRedirect.so BINARY...
"""
import ctypes
import re
import subprocess
import sys

from ppi_check import Checks


def loaded_objects(binary):
    out = subprocess.run(["ldd", binary], capture_output=True, text=True, check=True).stdout
    objects = [binary]
    for line in out.splitlines():
        m = re.search(r"=> (/\S+)", line)
        if m:
            objects.append(m.group(1))
    return objects


def direct_gl_calls(path):
    out = subprocess.run(["nm", "-D", "--undefined-only", path], capture_output=True,
                         text=True).stdout
    names = set()
    for line in out.splitlines():
        name = line.split()[-1].split("@")[0]
        if re.match(r"gl[A-Z]", name) and not name.startswith("glX"):  # GLX stays with GLVND
            names.add(name)
    return names


def main():
    redirect = ctypes.CDLL(sys.argv[1])
    redirect.ppiGLRedirectFunctionName.restype = ctypes.c_char_p
    forwarded = {redirect.ppiGLRedirectFunctionName(i).decode()
                 for i in range(redirect.ppiGLRedirectNumberOfFunctions())}
    missing = {}
    called = set()
    objects = sorted({obj for binary in sys.argv[2:] for obj in loaded_objects(binary)})
    for obj in objects:
        names = direct_gl_calls(obj)
        called |= names
        for n in names - forwarded:
            missing.setdefault(n, set()).add(obj)
    checks = Checks()
    checks.check(called, "%d GL functions called directly by %d objects" % (len(called), len(objects)))
    for name, objs in sorted(missing.items()):
        print("NOT FORWARDED: %s (called by %s)" % (name, ", ".join(sorted(objs))))
    checks.check(not missing, "%d of them not forwarded by the redirect (%d forwarded)"
                 % (len(missing), len(forwarded)))
    return checks.finish()


if __name__ == "__main__":
    sys.exit(main())
