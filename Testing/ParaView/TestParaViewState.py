"""pvpython: a state file (.pvsm) saved with the "Partial Pre-Integration"
representation and non-default settings loads back, in a fresh pvpython, with
the representation, every setting (down to the mapper) and the same image.
Usage: pvpython TestParaViewState.py PLUGIN.so TEMPDIR      (saves, then runs --load)
       pvpython TestParaViewState.py PLUGIN.so TEMPDIR --load"""
import os
import subprocess
import sys

import ppi_paraview as P
from ppi_check import Checks
from ppi_paraview import S

plugin, temp = sys.argv[1:3]
load = "--load" in sys.argv
state = os.path.join(temp, "TestParaViewState.pvsm")
saved_png = os.path.join(temp, "TestParaViewState-saved.png")
loaded_png = os.path.join(temp, "TestParaViewState-loaded.png")
# ScalarOpacityUnitDistance is the stock volume representation's property,
# shared with ours; PPIScalarOpacityUnitDistance shows ours in the "Partial
# Pre-Integration" group of the GUI (an edit there goes back to the stock one).
SETTINGS = {"IntegrationMode": "Average", "PsiTableSize": 64, "ScalarOpacityUnitDistance": 2.5,
            "InteractiveImageSampleDistance": 3.0}
checks = Checks()
check = checks.check
print("TestParaViewState: %s" % ("loading the state" if load else "saving the state"))
P.load_plugin(plugin, globals())
messages = P.Messages()

if not load:
    v, source, display = P.wavelet_scene()
    for name, value in SETTINGS.items():
        setattr(display, name, value)
    P.screenshot(v, saved_png)
    m = P.mapper(display)
    check(m.GetIntegrationMode() == 0 and m.GetPsiTableSize() == 64,
          "settings reached the mapper before saving")
    P.simple.SaveState(state)
    with open(state) as f:
        text = f.read()
    check('name="IntegrationMode"' in text and 'name="PsiTableSize"' in text,
          "the state file records IntegrationMode and PsiTableSize")
    child = subprocess.run([os.environ.get("PPI_PVPYTHON", "pvpython"), os.path.abspath(__file__),
                            plugin, temp, "--load"], stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, text=True, timeout=120)
    print("".join("  load: " + line + "\n" for line in child.stdout.splitlines()), end="")
    check(child.returncode == 0, "loading the state in a fresh pvpython (exit code %d)"
          % child.returncode)
else:
    P.simple.LoadState(state)
    source = P.simple.FindSource("Tetrahedralize1")
    v = P.simple.GetActiveView()
    display = P.simple.GetDisplayProperties(source, v)
    check(display.Representation == P.REPRESENTATION,
          "representation restored: %s" % display.Representation)
    for name, value in SETTINGS.items():
        check(getattr(display, name) == value,
              "%s restored: %r (saved %r)" % (name, getattr(display, name), value))
    check(display.PPIScalarOpacityUnitDistance == 2.5,
          "PPIScalarOpacityUnitDistance (ours, shared) restored")
    unit = P.vtk_representation(display).GetActor().GetProperty().GetScalarOpacityUnitDistance()
    check(unit == 2.5, "the representation's vtkVolumeProperty has unit distance %g" % unit)
    image = P.screenshot(v, loaded_png)
    m = P.mapper(display)
    check(m.GetIntegrationMode() == 0 and m.GetPsiTableSize() == 64 and
          m.GetInteractiveImageSampleDistance() == 3.0,
          "the mapper has the restored settings (%d, %d, %g)" % (m.GetIntegrationMode(),
                                                                m.GetPsiTableSize(),
                                                                m.GetInteractiveImageSampleDistance()))
    error = S.compare_with_baseline(image, saved_png)
    check(error <= S.IMAGE_THRESHOLD, "image after loading vs before saving: error %g" % error)
    default = S.compare_with_baseline(image, os.path.join(
        os.path.dirname(os.path.abspath(__file__)), "..", "..", "Data", "Baseline",
        "TestParaViewImage.png"))
    check(default > S.IMAGE_THRESHOLD,
          "and differs from the default settings' image (error %g)" % default)
errors = messages.take()
check(not errors, "no VTK errors (%d: %s)" % (len(errors), errors[:3]))
P.finish(checks)
