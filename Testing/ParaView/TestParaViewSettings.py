"""pvpython: the "Partial Pre-Integration" representation's settings reach the
mapper: the defaults (IntegrationMode "Partial Pre-Integration", PsiTableSize
512) on the display and in the mapper; IntegrationMode "Average" reaches the
mapper and gives another image, which the baseline comparison must reject;
PsiTableSize 64 reaches the mapper. Scalar Opacity Unit Distance is one value
whichever group edits it (the stock ScalarOpacityUnitDistance or our
PPIScalarOpacityUnitDistance): both show it, the rendered volume has it, and
"Volume" keeps it after a switch. No VTK error is printed.
Usage: pvpython TestParaViewSettings.py PLUGIN.so BASELINE.png TEMPDIR"""
import os
import sys

import ppi_paraview as P
from ppi_check import Checks
from ppi_paraview import S

plugin, baseline, temp = sys.argv[1:4]
messages = P.Messages()
P.load_plugin(plugin, globals())
checks = Checks()
check = checks.check

v, source, display = P.wavelet_scene()
mapper = P.mapper(display)
check(display.IntegrationMode == "Partial Pre-Integration" and display.PsiTableSize == 512,
      "property defaults IntegrationMode=%s PsiTableSize=%s" % (display.IntegrationMode,
                                                                 display.PsiTableSize))
P.screenshot(v, os.path.join(temp, "TestParaViewSettings.png"))
check(mapper.GetIntegrationMode() == 1 and mapper.GetPsiTableSize() == 512,
      "the mapper got the defaults (%d, %d)" % (mapper.GetIntegrationMode(),
                                               mapper.GetPsiTableSize()))

display.IntegrationMode = "Average"
average = P.screenshot(v, os.path.join(temp, "TestParaViewSettings-average.png"))
check(mapper.GetIntegrationMode() == 0, "IntegrationMode=Average reached the mapper")
average_error = S.compare_with_baseline(average, baseline)
check(average_error > S.IMAGE_THRESHOLD, "Average image rejected (error %g)" % average_error)

display.IntegrationMode = "Partial Pre-Integration"
display.PsiTableSize = 64
P.screenshot(v, os.path.join(temp, "TestParaViewSettings-psi64.png"))
check(mapper.GetPsiTableSize() == 64, "PsiTableSize=64 reached the mapper")

# Scalar Opacity Unit Distance: one value, edited in either group (the stock
# "Volume Rendering" one, ScalarOpacityUnitDistance, or ours,
# PPIScalarOpacityUnitDistance), seen in both and by both representations


def unit_distances():
    ours = mapper_unit()
    return display.ScalarOpacityUnitDistance, display.PPIScalarOpacityUnitDistance, ours


def mapper_unit():
    P.screenshot(v, os.path.join(temp, "TestParaViewSettings-unit.png"))
    return P.vtk_representation(display).GetActor().GetProperty().GetScalarOpacityUnitDistance()


for name, value in (("PPIScalarOpacityUnitDistance", 2.5), ("ScalarOpacityUnitDistance", 0.75),
                    ("PPIScalarOpacityUnitDistance", 1.5)):
    setattr(display, name, value)
    got = unit_distances()
    check(all(abs(x - value) < 1e-12 for x in got),
          "%s = %g: stock, ours and the rendered volume's unit distance %s" % (name, value, got))
display.SetRepresentationType("Volume")
P.screenshot(v, os.path.join(temp, "TestParaViewSettings-volume.png"))
check(abs(display.ScalarOpacityUnitDistance - 1.5) < 1e-12,
      "switched to Volume: its unit distance is the one set in our group (%g)"
      % display.ScalarOpacityUnitDistance)
display.SetRepresentationType(P.REPRESENTATION)

errors = messages.take()
check(not errors, "no VTK errors (%d: %s)" % (len(errors), errors[:3]))
P.finish(checks)
