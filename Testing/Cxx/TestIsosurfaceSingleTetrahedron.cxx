// Numerical GPU test of one isosurface inside the volume: a single
// tetrahedron whose scalar crosses the iso value, rendered into the mapper's
// float buffer and compared pixel by pixel with the exact reference (the
// segment integrated up to the surface, the surface layer, the rest).
// Partial pre-integration (table and Exact mode, both attenuation conventions)
// must be within 1/1024 on every pixel both cover; pixels only one covers
// (sub-pixel silhouette ties) within 1/64 and fewer than 1 in 20. The cases
// see the surface from both sides (the scalar growing and falling along the
// rays), in perspective and parallel, optically thin and thick, with the
// opacity given and from the scalar opacity function, and from a camera
// inside the cell. Each case also checks that the mapper drew one surface and
// that the surface changes the image (by more than 0.05).
#include "ppiTestScenes.h"

#include "vtkCamera.h"
#include "vtkContourValues.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPartialPreIntegrationMapper.h"
#include "vtkPartialPreIntegrationReference.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace
{
struct Case
{
  const char* Name;
  double UnitDistance;
  double Iso;
  double SurfaceOpacity; // < 0: the scalar opacity function at the iso value
  bool Parallel;
  double Azimuth;
  bool Inside; // camera inside the cell
};

struct Errors
{
  double Max = 0;     // over pixels both cover
  double EdgeMax = 0; // over pixels only one covers
  int Covered = 0, Edge = 0;
};

Errors Compare(vtkFloatArray* gpu, vtkFloatArray* exact)
{
  Errors e;
  const float* g = gpu->GetPointer(0);
  const float* x = exact->GetPointer(0);
  for (vtkIdType i = 0; i < gpu->GetNumberOfTuples(); ++i)
  {
    double d = 0;
    for (int c = 0; c < 4; ++c)
    {
      d = std::isfinite(g[4 * i + c])
        ? std::max(d, std::abs(static_cast<double>(g[4 * i + c]) - x[4 * i + c]))
        : 1e30;
    }
    const bool gc = g[4 * i + 3] > 0, xc = x[4 * i + 3] > 0;
    if (gc && xc)
    {
      ++e.Covered;
      e.Max = std::max(e.Max, d);
    }
    else if (gc || xc)
    {
      ++e.Edge;
      e.EdgeMax = std::max(e.EdgeMax, d);
    }
  }
  return e;
}

double MaxDifference(vtkFloatArray* a, vtkFloatArray* b)
{
  double d = 0;
  for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i)
  {
    d = std::max(d, std::abs(static_cast<double>(a->GetValue(i)) - b->GetValue(i)));
  }
  return d;
}
}

int TestIsosurfaceSingleTetrahedron(int, char*[])
{
  const double corners[4][3] = { { 0, 0, 0 }, { 1, 0.1, 0 }, { 0.2, 1, 0.1 }, { 0.3, 0.3, 1 } };
  const double scalars[4] = { 0, 1, 0.5, 0.2 };
  const Case cases[] = {
    { "front, perspective", 0.5, 0.4, 0.5, false, 35, false },
    { "back, perspective", 0.5, 0.4, 0.5, false, 215, false },
    { "front, parallel", 0.5, 0.4, 0.5, true, 35, false },
    { "back, parallel", 0.5, 0.4, 0.5, true, 215, false },
    { "thin volume, opaque surface", 1e5, 0.6, 1.0, false, 35, false },
    { "thick volume (tauD~50)", 0.02, 0.3, 0.5, false, 215, false },
    { "scalar opacity at the value", 0.5, 0.7, -1.0, false, 120, false },
    { "camera inside the cell", 0.5, 0.55, 0.5, false, 0, true },
  };
  const int W = 128, H = 128;
  const double tolerance = 1.0 / 1024.0, edgeTolerance = 1.0 / 64.0;
  int failures = 0;
  auto window = ppitest::NewRenderWindow();
  window->SetSize(W, H);
  window->SetMultiSamples(0);
  window->OffScreenRenderingOn();
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0, 0, 0);
  window->AddRenderer(renderer);
  vtkNew<vtkPartialPreIntegrationMapper> mapper;
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  renderer->AddVolume(volume);
  vtkNew<vtkPartialPreIntegrationReference> reference;
  reference->IsosurfacesInVolumeOn();
  vtkNew<vtkFloatArray> gpu, exact, plain;
  auto grid = ppitest::Tetrahedron(corners, scalars);
  mapper->SetInputData(grid);

  std::printf("%-30s %-6s %8s %6s %10s %10s %10s %10s\n", "case", "tau", "covered", "edge",
    "PPI max", "Exact max", "edge max", "surface");
  int runs = 0;
  for (int convention = 0; convention < 2; ++convention)
  {
    mapper->SetAttenuationConvention(convention);
    reference->SetAttenuationConvention(convention);
    for (const Case& c : cases)
    {
      vtkNew<vtkVolumeProperty> property;
      vtkNew<vtkColorTransferFunction> color;
      color->AddRGBPoint(0, 1, 0.2, 0);
      color->AddRGBPoint(1, 0, 0.3, 1);
      vtkNew<vtkPiecewiseFunction> opacity;
      opacity->AddPoint(0, 0.2);
      opacity->AddPoint(1, 0.9);
      property->SetColor(color);
      property->SetScalarOpacity(opacity);
      property->SetScalarOpacityUnitDistance(c.UnitDistance);
      property->GetIsoSurfaceValues()->SetValue(0, c.Iso);
      mapper->SetIsosurfaceOpacity(c.SurfaceOpacity);
      reference->SetIsosurfaceOpacity(c.SurfaceOpacity);
      volume->SetProperty(property);
      vtkCamera* camera = renderer->GetActiveCamera();
      camera->SetParallelProjection(c.Parallel);
      if (c.Inside)
      {
        camera->SetViewAngle(110);
        camera->SetPosition(0.35, 0.33, 0.25); // inside the cell
        camera->SetFocalPoint(0.9, 0.2, 0.05);
        camera->SetViewUp(0, 0, 1);
        camera->SetClippingRange(0.01, 10);
      }
      else
      {
        camera->SetViewAngle(30);
        camera->SetPosition(0, 0, 1);
        camera->SetFocalPoint(0, 0, 0);
        camera->SetViewUp(0, 1, 0);
        renderer->ResetCamera();
        camera->Azimuth(c.Azimuth);
        camera->Elevation(25);
        camera->OrthogonalizeViewUp();
        renderer->ResetCameraClippingRange();
      }
      reference->Render(grid, property, camera, W, H, exact);

      Errors err[2];
      const int modes[2] = { vtkPartialPreIntegrationMapper::PARTIAL_PRE_INTEGRATION,
        vtkPartialPreIntegrationMapper::EXACT };
      bool drawn = true;
      for (int m = 0; m < 2; ++m)
      {
        mapper->SetIntegrationMode(modes[m]);
        mapper->IsosurfacesInVolumeOn();
        window->Render();
        drawn = drawn && mapper->GetLastRenderIsosurfaces() == 1;
        mapper->GetLastImage(window, gpu);
        err[m] = Compare(gpu, exact);
      }
      // the same without the surface: it must matter
      mapper->IsosurfacesInVolumeOff();
      window->Render();
      mapper->GetLastImage(window, plain);
      const double effect = MaxDifference(plain, gpu);
      std::printf("%-30s %-6s %8d %6d %10.3g %10.3g %10.3g %10.3g\n", c.Name,
        convention ? "log" : "linear", err[0].Covered, err[0].Edge, err[0].Max, err[1].Max,
        std::max(err[0].EdgeMax, err[1].EdgeMax), effect);
      ++runs;
      if (!drawn || !(effect > 0.05))
      {
        std::printf("  FAILED: the mapper must draw one surface (%s) that changes the image "
                    "by more than 0.05 (%g)\n",
          drawn ? "it did" : "it did not", effect);
        ++failures;
      }
      for (int m = 0; m < 2; ++m)
      {
        const bool ok = err[m].Covered > 500 && err[m].Max <= tolerance &&
          err[m].EdgeMax <= edgeTolerance && err[m].Edge * 20 < err[m].Covered;
        if (!ok)
        {
          std::printf("  FAILED (%s): need > 500 covered pixels, error <= %g, silhouette-tie "
                      "error <= %g\n",
            m == 0 ? "table" : "exact", tolerance, edgeTolerance);
          ++failures;
        }
      }
    }
  }
  std::printf("%d failures in %d cases x 2 modes\n", failures, runs);
  return failures == 0 ? 0 : 1;
}
