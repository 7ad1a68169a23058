"""make package builds a Debian package of the plugin that works on its own:
cpack -G DEB in the build tree, then the package's control data (name,
Depends on paraview at the version it was built against) and contents (the
plugin and its two VTK modules in <libdir>/paraview-5.11/plugins/
PartialPreIntegration/, RUNPATH $ORIGIN, no build path in any of them); then
the package is unpacked with dpkg-deb -x into a temporary root (never onto the
machine) and pvpython, with no build-tree environment at all (no
LD_LIBRARY_PATH, PYTHONPATH or PV_PLUGIN_PATH), loads the plugin from there and
renders the default scene like the baseline, with the libraries of the
unpacked root.
Usage: python3 TestDebianPackage.py BUILD_DIR TEMP_DIR PVPYTHON BASELINE.png"""
import glob
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Python"))
from ppi_check import Checks  # noqa: E402

build, temp, pvpython, baseline = sys.argv[1:5]
checks = Checks()
check = checks.check
out = os.path.join(temp, "package")
shutil.rmtree(out, ignore_errors=True)
os.makedirs(out)
r = subprocess.run(["cpack", "-G", "DEB", "-B", out], cwd=build, capture_output=True, text=True, timeout=300)
debs = glob.glob(os.path.join(out, "*.deb"))
check(r.returncode == 0 and len(debs) == 1, "cpack made one .deb (%s)" % (debs or r.stderr[-300:]))
if not debs:
    sys.exit(checks.finish())
deb = debs[0]
info = subprocess.run(["dpkg-deb", "-f", deb, "Package", "Depends"], capture_output=True, text=True).stdout
check("Package: paraview-partialpreintegration" in info, "package name paraview-partialpreintegration")
depends = [d.strip() for d in info.split("Depends:", 1)[-1].split(",")]
check(any(d.startswith("paraview (>= 5.11") for d in depends) and any(d.startswith("paraview (<<") for d in depends),
      "Depends on paraview at the version it was built against: %s" % depends)
root = os.path.join(temp, "package-root")
shutil.rmtree(root, ignore_errors=True)
subprocess.run(["dpkg-deb", "-x", deb, root], check=True)
plugins = glob.glob(os.path.join(root, "usr/lib/*/paraview-5.11/plugins/PartialPreIntegration/PartialPreIntegration.so"))
check(len(plugins) == 1, "the plugin where Debian's ParaView keeps its plugins: %s" % plugins)
if not plugins:
    sys.exit(checks.finish())
plugin_dir = os.path.dirname(plugins[0])
files = sorted(os.listdir(plugin_dir))
check(any(f.startswith("libvtkPartialPreIntegration.so") for f in files) and
      any(f.startswith("libvtkPartialPreIntegrationParaView.so") for f in files),
      "its two VTK modules beside it: %s" % files)
for f in files:
    dyn = subprocess.run(["readelf", "-d", os.path.join(plugin_dir, f)], capture_output=True, text=True).stdout
    check("[$ORIGIN]" in dyn and os.path.abspath(build) not in dyn, "%s: RUNPATH $ORIGIN, no build path" % f)

# pvpython with nothing of the build tree: only the unpacked root
script = os.path.join(temp, "package_render.py")
here = os.path.dirname(os.path.abspath(__file__))
with open(script, "w") as f:
    f.write('''import sys
sys.path[:0] = [%r, %r]
from paraview.simple import *
import ppi_paraview as P
from ppi_paraview import S
P.load_plugin(%r, globals())
v, source, display = P.wavelet_scene()
image = P.screenshot(v, %r)
error = S.compare_with_baseline(image, %r)
maps = open("/proc/self/maps").read()
libs = sorted(set(l.split()[-1] for l in maps.splitlines() if "PartialPreIntegration" in l))
print("ERROR", error)
print("LIBS", ";".join(libs))
''' % (os.path.join(here, "..", "Python"), here, plugins[0], os.path.join(temp, "TestDebianPackage.png"), baseline))
env = {k: os.environ[k] for k in ("PATH", "HOME", "DISPLAY", "XAUTHORITY") if k in os.environ}
r = subprocess.run([pvpython, script], env=env, capture_output=True, text=True, timeout=120)
lines = dict(l.split(" ", 1) for l in r.stdout.splitlines() if l.startswith(("ERROR ", "LIBS ")))
check(r.returncode == 0 and "ERROR" in lines, "pvpython rendered with the unpacked plugin (%s)" % r.stderr[-400:])
libs = lines.get("LIBS", "").split(";")
check(libs and all(l.startswith(os.path.abspath(root)) for l in libs if l),
      "every PartialPreIntegration library it loaded is the unpacked root's: %s" % libs)
error = float(lines.get("ERROR", "inf"))
check(error <= 1.0, "the image equals the baseline (strict error %g)" % error)
sys.exit(checks.finish())
