"""Every dataset of ../shared/data as a ParaView user first sees it: the first
point array (a vector by its Magnitude, as ParaView's Coloring picks it),
ParaView's default colour map (Cool to Warm, Diverging space) over the array's
range, ParaView's default opacity ramp (0 to 1 over the range) and unit
distance (the mean cell edge), three views; ours (the mapper's float read-back)
against the exact reference, and VTK's projected tetrahedra in 8 bits. Prints
one row per dataset, view and array: float max, pixels over 1/1024, 8-bit max
of ours and of VTK PT. The worst case is the figure.
Usage (after . build/env.sh):
  PYTHONPATH=Testing/Python:$PYTHONPATH xvfb-run -a /usr/bin/python3 Benchmarks/bench_paraview_defaults.py [--data DIR]"""
import argparse
import os
import sys

import vtk

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bench as B  # noqa: E402
import ppi_scenes as S  # noqa: E402

VIEWS = [(30, 20, 1.2), (120, -10, 1.3), (250, 60, 1.1)]
SIZE = 256


def vtu(data, name):
    r = vtk.vtkXMLUnstructuredGridReader() if name.endswith(".vtu") else vtk.vtkUnstructuredGridReader()
    r.SetFileName(os.path.join(data, name))
    r.Update()
    return B.tetrahedralize(r.GetOutput())


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--data", default=B.DEFAULT_DATA)
    args = ap.parse_args()
    d = args.data
    sets = [("bluntfin", lambda: B.plot3d(d, "bluntfinxyz.bin", "bluntfinq.bin")),
            ("combustor", lambda: B.plot3d(d, "combxyz.bin", "combq.bin")),
            ("spx", lambda: B.spx(d)), ("disk_out_ref", lambda: B.disk(d)),
            ("can.vtu", lambda: vtu(d, "can.vtu")), ("tetraMesh.vtk", lambda: vtu(d, "tetraMesh.vtk"))]
    print("| dataset | array | view | ours float max | px > 1/1024 | ours 8-bit max | VTK PT 8-bit max |")
    print("|---|---|---|---|---|---|---|")
    worst = 0.0
    for name, load in sets:
        grid = load()
        pd = grid.GetPointData()
        arrays = [pd.GetArrayName(i) for i in range(pd.GetNumberOfArrays())
                  if pd.GetArray(i).GetNumberOfComponents() in (1, 3)]
        # the first scalar array (ParaView colours by the first) and the first vector
        picks = [a for a in arrays if pd.GetArray(a).GetNumberOfComponents() == 1][:1] + \
                [a for a in arrays if pd.GetArray(a).GetNumberOfComponents() == 3][:1]
        for array in picks:
            prop = S.paraview_default_property(grid, array)
            mapper = S.vtkPartialPreIntegrationMapper()
            mapper.SetScalarModeToUsePointFieldData()
            mapper.SelectScalarArray(array)
            sc = S.Scene(grid, prop, mapper, size=(SIZE, SIZE))
            vt = vtk.vtkOpenGLProjectedTetrahedraMapper()
            vt.SetScalarModeToUsePointFieldData()
            vt.SelectScalarArray(array)
            sv = S.Scene(grid, prop, vt, size=(SIZE, SIZE))
            for view in VIEWS:
                sc.default_view(*view)
                sc.window.Render()
                image = sc.float_image()
                exact = S.exact_image(sc, prop, array)
                e = S.float_errors(image, exact, grid, sc.camera)
                rgb, _ = sc.rgb()
                ours8 = S.errors(S.window_rgba(rgb), exact[..., :3])["max"]
                sv.camera.DeepCopy(sc.camera)
                sv.window.Render()
                vrgb, _ = sv.rgb()
                vtk8 = S.errors(S.window_rgba(vrgb), exact[..., :3])["max"]
                worst = max(worst, e["max"])
                print("| %s | %s%s | %s | %.2e | %d | %.4f | %.4f |" % (
                    name, array, " (Magnitude)" if pd.GetArray(array).GetNumberOfComponents() > 1 else "",
                    "/".join(str(v) for v in view), e["max"], e["over"], ours8, vtk8), flush=True)
    print("worst float max: %.3g" % worst)


if __name__ == "__main__":
    main()
