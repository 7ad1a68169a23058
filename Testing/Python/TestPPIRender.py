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
  TestPPIRender.py exact PPI_RENDER OUTDIR NAME PRESETS.json [ppi-render args...]
      A ParaView preset (--preset NAME, looked up in PRESETS.json, the presets
      ppi-render embeds) or a preset file exported from ParaView (--tf FILE),
      optionally --tf-range, renders as its continuous function: on a random
      Delaunay mesh written to OUTDIR (arrays s in [0.31, 0.97] and s10 =
      10^(3 s)), with the camera of the Python tests (ppi_scenes.Scene.default_view,
      given explicitly), ppi-render's float image is within
      1/1024 at every pixel both cover of the exact reference of the function
      ParaView's ApplyPreset makes of the preset (built here, independently:
      ColorSpace, HSVWrap, UseLogScale for colour and opacity, Points or
      ParaView's default opacity ramp; a preset by name, or a file with
      --tf-range, rescaled from each function's own range onto the data range
      or --tf-range, in log10 with a log scale), made continuous by
      ppi_scenes.continuous_property. The args must give --array and
      --unit-distance.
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
    two_presets = write("twopresets.json", '[{"Name": "a", "RGBPoints": [0, 1, 0, 0, 1, 0, 0, 1]},'
                                           ' {"Name": "b", "RGBPoints": [0, 1, 0, 0, 1, 0, 0, 1]}]')
    categorical = write("categorical.json", '[{"Name": "c", "IndexedColors": [1, 0, 0, 0, 1, 0]}]')
    bad_points = write("badpoints.json", '[{"Name": "d", "RGBPoints": [0, 1, 0, 0, 1, 0, 0]}]')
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
        ([spx, "-o", png, "--tf", two_presets], 1, "must hold one preset (this one holds 2: 'a', 'b')"),
        ([spx, "-o", png, "--tf", categorical], 1, "categorical"),
        ([spx, "-o", png, "--tf", bad_points], 1, "4 numbers a node"),
        ([spx, "-o", png, "--context", "glx"], 1, "DISPLAY is not set"),
        ([spx, "-o", os.path.join(outdir, "no", "such", "dir.png"), "--frames", "0"], 1,
         "cannot write"),
    ]
    # with ParaView's presets built in: a near miss names the presets like it,
    # a categorical one is refused
    rc, listed, _ = run([ppi_render, "--list-presets"])
    if "Cool to Warm" in listed.splitlines():
        cases += [
            ([spx, "-o", png, "--preset", "rainbow"], 1, "like it: 'Rainbow Desaturated'"),
            ([spx, "-o", png, "--preset", "Brewer Qualitative Set1"], 1, "categorical preset"),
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
             "--azimuth", "--elevation", "--zoom", "--mode", "--psi-table", "--list-presets",
             "RGBPoints", "\"color\"",
             "\"opacity\"", "PPI_CONTEXT"]
    missing = [f for f in flags if f not in out]
    checks.check(rc == 0 and not err and not missing,
                 "--help: exit %d, %d lines%s" % (rc, len(out.splitlines()),
                                                  ", missing " + " ".join(missing) if missing else ""))
    return checks.finish()


SPACES = {"RGB": "RGB", "HSV": "HSV", "Lab": "Lab", "Diverging": "Diverging",
          "Lab/CIEDE2000": "LabCIEDE2000", "Step": "Step"}


def arg_of(args, flag):
    return args[args.index(flag) + 1] if flag in args else None


def paraview_property(preset, target, unit):
    """The volume property ParaView's ApplyPreset(preset, rescale) gives a
    fresh lookup table and opacity function (target: the range to rescale
    onto, None: the preset's own values)."""
    import ppi_scenes as S
    log = bool(preset.get("UseLogScale", False))

    def nodes(flat):
        return sorted([flat[i:i + 4] for i in range(0, len(flat), 4)], key=lambda n: n[0])

    def rescale(points):
        if target is None:
            return points
        lo, hi = target
        u = (lambda x: np.log10(x)) if log else (lambda x: x)
        a, b = u(points[0][0]), u(points[-1][0])
        out = []
        for p in points:
            t = (u(p[0]) - a) / (b - a)
            x = u(lo) + t * (u(hi) - u(lo))
            out.append([10.0 ** x if log else x] + list(p[1:]))
        out[0][0], out[-1][0] = lo, hi
        return out

    colour = nodes(preset["RGBPoints"])
    opacity = nodes(preset["Points"]) if "Points" in preset else \
        [[colour[0][0], 0.0, 0.5, 0.0], [colour[-1][0], 1.0, 0.5, 0.0]]
    ctf = S.vtk.vtkColorTransferFunction()
    getattr(ctf, "SetColorSpaceTo" + SPACES.get(preset.get("ColorSpace"), "RGB"))()
    ctf.SetHSVWrap(bool(preset.get("HSVWrap", 0)))
    if log:
        ctf.SetScaleToLog10()
    for x, r, g, b in rescale(colour):
        ctf.AddRGBPoint(x, r, g, b)
    pwf = S.vtk.vtkPiecewiseFunction()
    for x, o, mid, sharp in rescale(opacity):
        pwf.AddPoint(x, o, mid, sharp)
    pwf.SetUseLogScale(log)
    prop = S.vtk.vtkVolumeProperty()
    prop.SetColor(ctf)
    prop.SetScalarOpacity(pwf)
    prop.SetScalarOpacityUnitDistance(unit)
    return prop


def exact_test(ppi_render, outdir, name, presets_file, args):
    import json
    import ppi_scenes as S
    checks = Checks()
    check = checks.check
    grid = S.random_mesh()
    s = vtk_to_numpy(grid.GetPointData().GetScalars()).astype(np.float64)
    s10 = vtk.vtkDoubleArray()
    s10.SetName("s10")
    for v in 10.0 ** (3.0 * s):
        s10.InsertNextValue(float(v))
    grid.GetPointData().AddArray(s10)
    mesh = os.path.join(outdir, name + "-mesh.vtu")
    writer = vtk.vtkXMLUnstructuredGridWriter()
    writer.SetFileName(mesh)
    writer.SetInputData(grid)
    writer.Write()
    png, npy = (os.path.join(outdir, name + ext) for ext in (".png", ".npy"))
    size = 96
    # ppi_scenes.Scene.default_view's camera, as ppi-render's options
    renderer = vtk.vtkRenderer()
    camera = renderer.GetActiveCamera()
    camera.SetPosition(0, 0, 1)
    camera.SetFocalPoint(0, 0, 0)
    camera.SetViewUp(0, 1, 0)
    renderer.ResetCamera(grid.GetBounds())
    camera.Azimuth(30)
    camera.Elevation(20)
    camera.OrthogonalizeViewUp()
    camera.Dolly(1.3)
    renderer.ResetCameraClippingRange(grid.GetBounds())
    camera_args = ["--view-angle", repr(camera.GetViewAngle())]
    for flag, value in (("--position", camera.GetPosition()),
                        ("--focal-point", camera.GetFocalPoint()),
                        ("--view-up", camera.GetViewUp())):
        camera_args += [flag, ",".join(repr(c) for c in value)]
    rc, out, err = run([ppi_render, mesh, "-o", png, "--float", npy, "--size", str(size),
                        "--frames", "0"] + camera_args + args)
    print("--- exit %d\n%s%s" % (rc, out, err), end="")
    if not check(rc == 0 and os.path.exists(npy), "ppi-render: exit status %d, float image" % rc):
        return checks.finish()
    ours = np.load(npy)[::-1]  # row 0 at the top -> at the bottom, as the reference's
    array = arg_of(args, "--array")
    lo, hi = grid.GetPointData().GetArray(array).GetRange()
    tf_range = arg_of(args, "--tf-range")
    if arg_of(args, "--preset"):
        with open(presets_file) as f:
            preset = next(p for p in json.load(f) if p.get("Name") == arg_of(args, "--preset"))
        target = tuple(float(t) for t in tf_range.split(",")) if tf_range else (lo, hi)
    else:
        with open(arg_of(args, "--tf")) as f:
            preset = json.load(f)[0]
        target = tuple(float(t) for t in tf_range.split(",")) if tf_range else None
    check("ParaView preset '%s'" % preset["Name"] in out,
          "ppi-render read ParaView's preset %r" % preset["Name"])
    unit = float(arg_of(args, "--unit-distance"))
    prop = paraview_property(preset, target, unit)
    truth, stats = S.continuous_property(prop, (lo, hi))
    ref = S.vtkPartialPreIntegrationReference()
    ref.SetArrayName(array)
    image = vtk.vtkFloatArray()
    check(ref.Render(grid, truth, camera, size, size, image), "the reference rendered")
    exact = vtk_to_numpy(image).reshape(size, size, 4)
    both = (ours[..., 3] > 0) & (exact[..., 3] > 0)
    error = float(np.abs(ours - exact)[both].max()) if both.any() else 1.0
    bound = stats["bound"](3 ** 0.5, unit)
    check(both.sum() > 2000 and bound <= 1e-5,
          "the volume is drawn (%d pixels); the truth (%d nodes) is within %.1e of the continuous "
          "integral" % (both.sum(), stats["nodes"], bound))
    check(error <= 1 / 1024.0, "max error %.2e (%.2f/1024) <= 1/1024 against the continuous "
          "function of %s" % (error, error * 1024, preset["Name"]))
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
    if mode == "exact":
        return exact_test(ppi_render, outdir, sys.argv[4], sys.argv[5], sys.argv[6:])
    print("unknown mode " + mode)
    return 2


if __name__ == "__main__":
    sys.exit(main())
