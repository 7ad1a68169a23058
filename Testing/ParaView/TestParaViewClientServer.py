"""Client-server: pvserver on 127.0.0.1 (a free port, started and stopped here,
bounded timeouts) and pvpython connected to it, the plugin loaded on both
sides, the server rendering (RemoteRenderThreshold 0): the default scene with
the "Partial Pre-Integration" representation gives the image of the built-in
session within the tolerance below; the stock "Volume" representation is
measured the same way in the same run and its figures printed beside ours.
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


def render(representation, server=None):
    out = os.path.join(temp, "TestParaViewClientServer-%s-%s.png" % (
        representation.replace(" ", ""), "server" if server else "builtin"))
    if os.path.exists(out):
        os.remove(out)
    command = [env["PPI_PVPYTHON"], script, env["PPI_PLUGIN"], out, "21", representation]
    if server:
        command.append(server)
    p = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=120)
    ok = p.returncode == 0 and os.path.exists(out) and re.search(r"errors 0", p.stdout)
    check(ok, "%s, %s: rendered" % (representation, "pvserver" if server else "built-in session"))
    if not ok:
        print(p.stdout[-3000:])
    return S.png_rgb(out) if ok else None


results = {}
for representation in ("Partial Pre-Integration", "Volume"):
    builtin = render(representation)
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
        remote = render(representation, "127.0.0.1:%d" % port)
    finally:
        server.terminate()
        try:
            server.wait(timeout=20)
        except subprocess.TimeoutExpired:
            server.kill()
    if builtin is not None and remote is not None:
        d = np.abs(builtin - remote)
        results[representation] = (d.max(), d.mean(), (d.max(axis=2) > 2).mean(),
                                   int((remote.max(axis=2) > 0).sum()))
ours = results.get("Partial Pre-Integration")
check(ours is not None and ours[3] > 10000, "ours over pvserver draws the volume (%s pixels)"
      % (ours[3] if ours else None))
if ours:
    check(ours[0] <= MAX_LEVELS and ours[1] <= MEAN_LEVELS,
          "ours, pvserver vs built-in: max %d levels, mean %.3f, %.2f%% of pixels off by > 2 "
          "(tolerance %d, %.2f)" % (ours[0], ours[1], 100 * ours[2], MAX_LEVELS, MEAN_LEVELS))
stock = results.get("Volume")
if stock:
    print("info: stock Volume, pvserver vs built-in: max %d levels, mean %.3f, %.2f%% of pixels off by > 2"
          % (stock[0], stock[1], 100 * stock[2]))
sys.exit(checks.finish())
