"""ppi-render tests, run with DISPLAY (and every other X/Wayland variable) removed.

  TestPPIRender.py image PPI_RENDER OUTDIR NAME CONTEXTS [ppi-render args...]
      Renders once per context (comma-separated, e.g. egl,osmesa,glx; only glx keeps
      DISPLAY), checks the exit
      status, that the PNG has the requested size and looks like a volume (some but
      not all pixels covered, not saturated), and that every context gives the same
      float image (max |difference| <= 1e-5) and PNG (max difference <= 1 level).
  TestPPIRender.py errors PPI_RENDER OUTDIR DATA_DIR
      Bad command lines and unreadable files: exit status 2 (command line) or 1
      (input, context), exactly one stderr line 'ppi-render: error: ...', no image.
  TestPPIRender.py help PPI_RENDER OUTDIR
      --help exits with 0, prints nothing on stderr and names every option, the
      transfer-function file's keys and PPI_CONTEXT.
"""
import os
import subprocess
import sys

import numpy as np
import vtk
from vtkmodules.util.numpy_support import vtk_to_numpy

from ppi_check import Checks

HEADLESS_ENV = {k: v for k, v in os.environ.items()
                if k not in ("DISPLAY", "WAYLAND_DISPLAY", "XAUTHORITY")}


def run(command, keep_display=False):
    env = dict(os.environ) if keep_display else HEADLESS_ENV
    p = subprocess.run(command, env=env, capture_output=True, text=True, timeout=300)
    return p.returncode, p.stdout, p.stderr


def read_png(path):
    reader = vtk.vtkPNGReader()
    if not reader.CanReadFile(path):
        return None
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    w, h, _ = image.GetDimensions()
    return vtk_to_numpy(image.GetPointData().GetScalars()).reshape(h, w, -1)


def size_of(args):
    if "--size" in args:
        s = args[args.index("--size") + 1]
        w, _, h = s.partition("x")
        return int(w), int(h or w)
    return 512, 512


def image_test(ppi_render, outdir, name, contexts, args):
    checks = Checks()
    check = checks.check
    floats, pngs = {}, {}
    for context in contexts.split(","):
        png = os.path.join(outdir, "%s-%s.png" % (name, context))
        npy = os.path.join(outdir, "%s-%s.npy" % (name, context))
        for f in (png, npy):
            if os.path.exists(f):
                os.remove(f)
        # glx (the reference context) keeps the X display; the others run without one
        rc, out, err = run([ppi_render] + args + ["--context", context, "-o", png, "--float", npy],
                           keep_display=context == "glx")
        print("--- %s: exit %d\n%s%s" % (context, rc, out, err), end="")
        if not check(rc == 0, "%s: exit status %d" % (context, rc)):
            continue
        check("context: " in out and "first frame: " in out,
              "%s: context and frame-time lines printed" % context)
        image = read_png(png)
        if not check(image is not None, "%s: PNG written" % context):
            continue
        h, w = image.shape[:2]
        covered = float((image[..., :3].max(axis=2) > 8).mean())
        saturated = float((image[..., :3] == 255).any(axis=2).mean())
        brightest = int(image[..., :3].max())
        print("%s: %dx%d, covered %.3f, saturated %.4f, brightest %d"
              % (context, w, h, covered, saturated, brightest))
        check((w, h) == size_of(args), "%s: image is %dx%d (want %dx%d)" % ((context, w, h) + size_of(args)))
        check(0.05 <= covered <= 0.9, "%s: %.3f of the pixels covered (want 0.05..0.9)" % (context, covered))
        check(not (saturated > 0.02 or brightest < 64),
              "%s: a plausible volume image (saturated %.3f, want <= 0.02; brightest %d, want >= 64)"
              % (context, saturated, brightest))
        pngs[context] = image.astype(int)
        floats[context] = np.load(npy)
    names = sorted(floats)
    for other in names[1:]:
        df = float(np.abs(floats[other] - floats[names[0]]).max())
        dp = int(np.abs(pngs[other] - pngs[names[0]]).max())
        check(not (df > 1e-5 or dp > 1),
              "%s vs %s: float image max |difference| %.3g (want <= 1e-5), PNG max difference %d (want <= 1)"
              % (other, names[0], df, dp))
    return checks.finish()


def error_test(ppi_render, outdir, data):
    spx = os.path.join(data, "spx.inp")
    png = os.path.join(outdir, "error.png")

    def write(name, text):
        path = os.path.join(outdir, name)
        with open(path, "w") as f:
            f.write(text)
        return path

    garbage_vtu = write("garbage.vtu", "this is not a VTK file\n")
    garbage_inp = write("garbage.inp", "12 3 abc\n")
    bad_cells = write("badcells.inp", "4 1 0 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n"
                                      "1 1 tet 1 2 3 99\n")
    bad_json = write("bad.json", '{"color": [[0, 1, 0, 0]], "opacity": [[0, 0.5]],')
    bad_tf = write("badtf.json", '{"color": [[0, 1, 0, 0]], "opacity": [[0, 1.5]]}')
    unknown_type = write("data.foo", "1 2 3\n")
    unknown_key = write("unknownkey.json", '{"color": [[0, 1, 0, 0]], "opacity": [[0, 1]], '
                                           '"colour": 1}')
    cases = [
        # (arguments, exit status, a phrase the message must contain)
        ([], 2, "no input file"),
        ([spx], 2, "no output image"),
        ([spx, "-o", os.path.join(outdir, "x.jpg")], 2, "must be a .png"),
        ([spx, "-o", png, "--bogus"], 2, "unknown option --bogus"),
        ([spx, "-o", png, "--size"], 2, "needs a value"),
        ([spx, "-o", png, "--size", "0x10"], 2, "--size"),
        ([spx, "-o", png, "--context", "vulkan"], 2, "--context"),
        ([spx, "-o", png, "--mode", "fastest"], 2, "--mode"),
        ([spx, "-o", png, "--psi-table", "1"], 2, "--psi-table"),
        ([spx, "-o", png, "--view-angle", "abc"], 2, "expects a number"),
        ([spx, "-o", png, "--tf", bad_tf, "--preset", "hot"], 2, "exclude each other"),
        ([spx, spx, spx, "-o", png], 2, "too many input files"),
        ([os.path.join(outdir, "missing.vtu"), "-o", png], 1, "no such file"),
        ([garbage_vtu, "-o", png], 1, "cannot read VTK XML"),
        ([garbage_inp, "-o", png], 1, "not a valid ASCII AVS UCD file"),
        ([bad_cells, "-o", png], 1, "not defined"),
        ([unknown_type, "-o", png], 1, "unknown file type '.foo'"),
        ([os.path.join(data, "bluntfinxyz.bin"), "-o", png], 1, "PLOT3D needs two files"),
        ([os.path.join(data, "bluntfinxyz.bin"), garbage_vtu, "-o", png], 1, "cannot read PLOT3D"),
        ([spx, "-o", png, "--array", "nope"], 1, "no point or cell array 'nope'"),
        ([spx, "-o", png, "--tf", bad_json], 1, "bad JSON"),
        ([spx, "-o", png, "--tf", bad_tf], 1, "must be in [0, 1]"),
        ([spx, "-o", png, "--tf", unknown_key], 1, "unknown key"),
        ([spx, "-o", png, "--tf", os.path.join(outdir, "none.json")], 1, "cannot open"),
        ([spx, "-o", png, "--preset", "nope"], 1, "unknown preset"),
        ([spx, "-o", png, "--context", "glx"], 1, "DISPLAY is not set"),
        ([spx, "-o", os.path.join(outdir, "no", "such", "dir.png"), "--frames", "0"], 1,
         "cannot write"),
    ]
    checks = Checks()
    for args, status, phrase in cases:
        if os.path.exists(png):
            os.remove(png)
        rc, _, err = run([ppi_render] + args)
        lines = err.splitlines()
        ok = (rc == status and len(lines) == 1 and lines[0].startswith("ppi-render: error: ")
              and phrase in lines[0] and not os.path.exists(png))
        checks.check(ok, "exit %d (want %d): %s" % (rc, status, err.strip() or "(no message)"))
    return checks.finish()


def help_test(ppi_render):
    checks = Checks()
    rc, out, err = run([ppi_render, "--help"])
    flags = ["-o", "--float", "--size", "--background", "--frames", "--context", "--array",
             "--association", "--component", "--tf", "--preset", "--tf-range", "--unit-distance",
             "--position", "--focal-point", "--view-up", "--view-angle", "--parallel",
             "--azimuth", "--elevation", "--zoom", "--mode", "--psi-table", "\"color\"",
             "\"opacity\"", "PPI_CONTEXT"]
    missing = [f for f in flags if f not in out]
    checks.check(rc == 0 and not err and not missing,
                 "--help: exit %d, %d lines%s" % (rc, len(out.splitlines()),
                                                  ", missing " + " ".join(missing) if missing else ""))
    return checks.finish()


def main():
    mode, ppi_render, outdir = sys.argv[1], sys.argv[2], sys.argv[3]
    os.makedirs(outdir, exist_ok=True)
    if mode == "image":
        return image_test(ppi_render, outdir, sys.argv[4], sys.argv[5], sys.argv[6:])
    if mode == "errors":
        return error_test(ppi_render, outdir, sys.argv[4])
    if mode == "help":
        return help_test(ppi_render)
    print("unknown mode " + mode)
    return 2


if __name__ == "__main__":
    sys.exit(main())
