"""Run by `paraview --script` (TestParaViewGUI.py): shows the default scene with
the "Partial Pre-Integration" representation in the GUI's view, writes a
screenshot to $PPI_GUI_OUT and the checks' verdict to $PPI_GUI_OUT.txt. The
plugin must have been loaded by the GUI (--plugins or PV_PLUGIN_PATH).
With PPI_GUI_DOCS=1 the view keeps the GUI's size and colours (README figure)."""
import os
import traceback

out = os.environ["PPI_GUI_OUT"]
docs = os.environ.get("PPI_GUI_DOCS") == "1"
lines = []
try:
    from paraview import servermanager
    import ppi_paraview as P

    pxm = servermanager.vtkSMProxyManager.GetProxyManager().GetActiveSessionProxyManager()
    loaded = pxm.GetProxyDefinitionManager().HasDefinition("representations", P.PROXY)
    lines.append("plugin loaded by the GUI: %s" % loaded)
    if loaded:
        messages = P.Messages()
        v = P.simple.GetActiveViewOrCreate("RenderView")
        if not docs:
            v.ViewSize = list(P.IMAGE_SIZE)
            v.OrientationAxesVisibility = 0
            v.UseColorPaletteForBackground = 0
            v.Background = [0.0, 0.0, 0.0]
        source = P.simple.Tetrahedralize(Input=P.wavelet())
        display = P.show(source, v)
        P.simple.SetActiveSource(source)
        if docs:
            P.simple.Render(v)
            P.simple.SaveScreenshot(out, v)
        else:
            P.screenshot(v, out)
        lines.append("representation: %s" % display.Representation)
        lines.append("mapper cells: %d" % P.mapper(display).GetNumberOfCellsRendered())
        lines.append("errors: %d %s" % (len(messages.errors), messages.errors[:3]))
        messages.close()
except Exception:
    lines.append("exception: " + traceback.format_exc())
with open(out + ".txt", "w") as f:
    f.write("\n".join(lines) + "\n")
