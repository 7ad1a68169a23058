"""GUI smoke test: `paraview --script=ppi_gui_script.py --exit` loads the plugin
(1: from PV_PLUGIN_PATH, 2: --plugin-search-paths + --plugins=PartialPreIntegration),
shows the default scene with the "Partial Pre-Integration" representation and
writes a screenshot, which must match the pvpython baseline strictly.
Runs on the caller's X display (ctest under xvfb-run).

Usage: /usr/bin/python3 TestParaViewGUI.py BASELINE.png TEMPDIR
       /usr/bin/python3 TestParaViewGUI.py --window-shot OUT.png [WIDTHxHEIGHT]
The second form keeps the GUI open after the script, grabs the whole X screen
(the README's figure) and closes the GUI."""
import ctypes
import ctypes.util
import os
import subprocess
import sys
import time

import numpy as np
import ppi_scenes as S
from ppi_check import Checks

here = os.path.dirname(os.path.abspath(__file__))
plugin = os.environ["PPI_PLUGIN"]
plugin_dir = os.path.dirname(plugin)


def start_gui(out, plugin_args, env_extra, exit_after=True, geometry=None):
    env = dict(os.environ, PPI_GUI_OUT=out, **env_extra)
    command = [os.environ["PPI_PARAVIEW"], "--dr"] + plugin_args + [
        "--script=" + os.path.join(here, "ppi_gui_script.py")]
    if exit_after:
        command.append("--exit")
    if geometry:
        command += ["-qwindowgeometry", geometry + "+0+0"]
    for f in (out, out + ".txt"):
        if os.path.exists(f):
            os.remove(f)
    return subprocess.Popen(command, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            text=True)


def verdict(out):
    if not os.path.exists(out + ".txt"):
        return None
    with open(out + ".txt") as f:
        return f.read()


def grab_screen(path, width, height):
    """The X root window as PNG (libX11 through ctypes; no screenshot tool needed)."""
    x = ctypes.cdll.LoadLibrary(ctypes.util.find_library("X11"))
    x.XOpenDisplay.restype = ctypes.c_void_p
    x.XOpenDisplay.argtypes = [ctypes.c_char_p]
    x.XDefaultRootWindow.restype = ctypes.c_ulong
    x.XDefaultRootWindow.argtypes = [ctypes.c_void_p]

    class XImage(ctypes.Structure):
        _fields_ = [(n, ctypes.c_int) for n in ("width", "height", "xoffset", "format")] + [
            ("data", ctypes.c_void_p)] + [(n, ctypes.c_int) for n in (
                "byte_order", "bitmap_unit", "bitmap_bit_order", "bitmap_pad", "depth",
                "bytes_per_line", "bits_per_pixel")]
    x.XGetImage.restype = ctypes.POINTER(XImage)
    x.XGetImage.argtypes = [ctypes.c_void_p, ctypes.c_ulong, ctypes.c_int, ctypes.c_int,
                            ctypes.c_uint, ctypes.c_uint, ctypes.c_ulong, ctypes.c_int]
    display = x.XOpenDisplay(None)
    image = x.XGetImage(display, x.XDefaultRootWindow(display), 0, 0, width, height,
                        0xFFFFFFFF, 2).contents  # ZPixmap, 32-bit BGRX
    data = ctypes.string_at(image.data, image.bytes_per_line * height)
    bgrx = np.frombuffer(data, np.uint8).reshape(height, image.bytes_per_line // 4, 4)
    S.write_png(bgrx[::-1, :width, 2::-1], path)


if sys.argv[1] == "--window-shot":
    out = sys.argv[2]
    width, height = (int(v) for v in (sys.argv[3] if len(sys.argv) > 3 else "1280x800").split("x"))
    shot = out + ".view.png"
    gui = start_gui(shot, [], {"PV_PLUGIN_PATH": plugin_dir, "PPI_GUI_DOCS": "1"},
                    exit_after=False, geometry="%dx%d" % (width, height))
    for _ in range(120):
        if verdict(shot) is not None:
            break
        time.sleep(0.5)
    time.sleep(3)  # let the panels repaint
    grab_screen(out, width, height)
    gui.terminate()
    gui.wait(timeout=30)
    print(verdict(shot))
    sys.exit(0)

baseline, temp = sys.argv[1:3]
checks = Checks()
modes = [("PV_PLUGIN_PATH", [], {"PV_PLUGIN_PATH": plugin_dir}),
         ("--plugins", ["--plugin-search-paths=" + plugin_dir, "--plugins=PartialPreIntegration"],
          {"PV_PLUGIN_PATH": ""})]
for name, args, env in modes:
    out = os.path.join(temp, "TestParaViewGUI-%s.png" % name.strip("-"))
    gui = start_gui(out, args, env)
    try:
        log, _ = gui.communicate(timeout=90)
    except subprocess.TimeoutExpired:
        gui.kill()
        log, _ = gui.communicate()
    text = verdict(out) or "(no verdict: the script did not run)\n"
    print("--- %s: paraview exited with %d\n%s" % (name, gui.returncode, text), end="")
    ok = checks.check(gui.returncode == 0 and "plugin loaded by the GUI: True" in text
                      and "representation: 'Partial Pre-Integration'" in text
                      and "mapper cells: 40000" in text and "errors: 0 " in text,
                      "%s: paraview exited with 0, the plugin loaded, the representation drew "
                      "40000 cells, no errors" % name)
    if ok:
        reader = S.vtk.vtkPNGReader()
        reader.SetFileName(out)
        reader.Update()
        error = S.compare_with_baseline(reader.GetOutput(), baseline)
        ok = checks.check(error <= S.IMAGE_THRESHOLD,
                          "%s: image error %g against %s" % (name, error, baseline))
    if not ok:
        print(log[-3000:])
sys.exit(checks.finish())
