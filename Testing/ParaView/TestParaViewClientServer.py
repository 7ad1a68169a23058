"""Client-server: pvserver on 127.0.0.1 (a free port, started and stopped here,
bounded timeouts) and pvpython connected to it, the plugin loaded on both
sides, the server rendering (RemoteRenderThreshold 0): the default scene with
the "Partial Pre-Integration" representation gives the image of the built-in
session within the tolerance below; the stock "Volume" representation is
measured the same way in the same run and its figures printed beside ours.
The same for the scene with Use Separate Opacity Array (colour by RTData,
opacity from a second point array: ppi_paraview.wavelet_scene), whose remote
image must also differ from the default scene's (the setting reached the
server), within what the stock representation gets on that scene in the same
run (its silhouettes differ between the two sessions by tens of levels, the
same for both representations: docs/paraview.md).
Without the plugin on the server the representation does not exist there, so
a broken remote load fails the test (no image, or a black one).
Usage: /usr/bin/python3 TestParaViewClientServer.py TEMPDIR   (environment: see CMakeLists.txt)"""
import os
import re
import socket
import subprocess
import sys
import time

import numpy as np
import ppi_scenes as S
from ppi_check import Checks

MAX_LEVELS = 8      # largest difference of a channel, in 1/255
MEAN_LEVELS = 0.1   # mean absolute difference over all channels and pixels
temp = sys.argv[1]
env = os.environ
script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "ppi_render_scene.py")
checks = Checks()
check = checks.check


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


SCENES = (("default", []), ("Use Separate Opacity Array", ["--separate-opacity"]))


def render(representation, scene, server=None):
    out = os.path.join(temp, "TestParaViewClientServer-%s%s-%s.png" % (
        representation.replace(" ", ""), "-SeparateOpacity" if scene[1] else "",
        "server" if server else "builtin"))
    if os.path.exists(out):
        os.remove(out)
    command = [env["PPI_PVPYTHON"], script] + scene[1] + [env["PPI_PLUGIN"], out, "21", representation]
    if server:
        command.append(server)
    p = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=120)
    ok = p.returncode == 0 and os.path.exists(out) and re.search(r"errors 0", p.stdout)
    check(ok, "%s, %s scene, %s: rendered" % (representation, scene[0],
                                              "pvserver" if server else "built-in session"))
    if not ok:
        print(p.stdout[-3000:])
    return S.png_rgb(out) if ok else None


results, images = {}, {}
for representation, scene in [(r, sc) for sc in SCENES for r in ("Partial Pre-Integration", "Volume")]:
    builtin = render(representation, scene)
    port = free_port()
    server = subprocess.Popen([env["PPI_PVSERVER"], "--server-port=%d" % port, "--hostname=127.0.0.1"],
                              stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        deadline = time.time() + 30
        while time.time() < deadline:  # until it accepts connections
            try:
                socket.create_connection(("127.0.0.1", port), timeout=1).close()
                break
            except OSError:
                time.sleep(0.2)
        remote = render(representation, scene, "127.0.0.1:%d" % port)
    finally:
        server.terminate()
        try:
            server.wait(timeout=20)
        except subprocess.TimeoutExpired:
            server.kill()
    if builtin is not None and remote is not None:
        d = np.abs(builtin - remote)
        results[representation, scene[0]] = (d.max(), d.mean(), (d.max(axis=2) > 2).mean(),
                                              int((remote.max(axis=2) > 0).sum()))
        images[representation, scene[0]] = remote
for name, flags in SCENES:
    ours = results.get(("Partial Pre-Integration", name))
    stock = results.get(("Volume", name))
    check(ours is not None and ours[3] > 10000, "ours over pvserver draws the volume, %s scene (%s pixels)"
          % (name, ours[3] if ours else None))
    if stock:
        print("info: stock Volume, %s scene, pvserver vs built-in: max %d levels, mean %.3f, %.2f%% "
              "of pixels off by > 2" % (name, stock[0], stock[1], 100 * stock[2]))
    # the default scene: a fixed tolerance; the others: the stock representation's figures
    max_levels, mean_levels = MAX_LEVELS, MEAN_LEVELS
    if flags:
        max_levels = max(MAX_LEVELS, stock[0]) if stock else -1
        mean_levels = max(MEAN_LEVELS, stock[1]) if stock else -1
    if ours:
        check(ours[0] <= max_levels and ours[1] <= mean_levels,
              "ours, %s scene, pvserver vs built-in: max %d levels, mean %.3f, %.2f%% of pixels off "
              "by > 2 (tolerance %d, %.3f%s)" % (name, ours[0], ours[1], 100 * ours[2], max_levels,
                                                 mean_levels, ", the stock's" if flags else ""))
for representation in ("Partial Pre-Integration", "Volume"):
    a, b = (images.get((representation, name)) for name, _ in SCENES)
    if a is not None and b is not None:
        check(np.abs(a - b).max() > 40, "%s over pvserver: the separate opacity array changes the "
              "image (by up to %d levels)" % (representation, np.abs(a - b).max()))
sys.exit(checks.finish())
