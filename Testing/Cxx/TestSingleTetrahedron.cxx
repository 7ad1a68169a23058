// Numerical GPU test: single tetrahedra rendered into the mapper's float
// buffer, compared pixel by pixel with the exact integral of the CPU
// reference. Partial pre-integration (table and Exact mode, both attenuation
// conventions) must be within 1/1024 on every covered pixel; the Average
// mode's error on the same cases is printed for the record.
//
// Float32 geometry bounds what any GPU path can reach: at a silhouette, where
// D -> 0, the optical depth is off by about tau * L * 2^-23 (L: distance from
// the camera). The tau D ~ 1e4 cases (tau = 1e4 per unit) therefore put the
// camera close (L ~ 1.5 cell sizes); at L ~ 3.3 their silhouettes err by 1e-3.
#include "ppiTestScenes.h"

#include "vtkCamera.h"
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
#include <string>

namespace
{
struct Case
{
  const char* Name;
  double UnitDistance;
  double OpacityAt0, OpacityAt1; // opacity transfer function end values
  double Scalars[4];
  bool Parallel;
  double ViewAngle; // perspective only
  double Dolly;     // > 1 moves the camera closer
};

struct Errors
{
  double Max = 0;     // over pixels both cover
  double EdgeMax = 0; // over pixels only one covers (sub-pixel silhouette ties)
  int Covered = 0, Edge = 0;
  double MaxAlpha = 0;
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
      if (!std::isfinite(g[4 * i + c]))
      {
        d = 1e30;
      }
      d = std::max(d, std::abs(static_cast<double>(g[4 * i + c]) - x[4 * i + c]));
    }
    const bool gc = g[4 * i + 3] > 0, xc = x[4 * i + 3] > 0;
    if (gc && xc)
    {
      ++e.Covered;
      e.Max = std::max(e.Max, d);
      e.MaxAlpha = std::max(e.MaxAlpha, static_cast<double>(x[4 * i + 3]));
    }
    else if (gc || xc)
    {
      ++e.Edge;
      e.EdgeMax = std::max(e.EdgeMax, d);
    }
  }
  return e;
}
}

int TestSingleTetrahedron(int, char*[])
{
  const double corners[4][3] = { { 0, 0, 0 }, { 1, 0.1, 0 }, { 0.2, 1, 0.1 }, { 0.3, 0.3, 1 } };
  // Scalars s: opacity linear in s from OpacityAt0 to OpacityAt1, colour red (s=0) to blue (s=1).
  const Case cases[] = {
    { "tauD->0 perspective", 1e5, 0.2, 1.0, { 0, 1, 0.5, 0.2 }, false, 30, 1.0 },
    { "tauD->0 parallel", 1e5, 0.2, 1.0, { 0, 1, 0.5, 0.2 }, true, 30, 1.0 },
    { "tauD~1 perspective", 0.5, 0.2, 1.0, { 0, 1, 0.5, 0.2 }, false, 30, 1.0 },
    { "tauD~50 perspective", 0.02, 0.2, 1.0, { 0, 1, 0.5, 0.2 }, false, 30, 1.0 },
    { "tauD~50 parallel", 0.02, 0.2, 1.0, { 0, 1, 0.5, 0.2 }, true, 30, 1.0 },
    { "tauD~1e4 perspective", 1e-4, 0.2, 1.0, { 0, 1, 0.5, 0.2 }, false, 60, 2.2 },
    { "tauD~1e4 parallel", 1e-4, 0.2, 1.0, { 0, 1, 0.5, 0.2 }, true, 30, 2.2 },
    { "tau_f>>tau_b", 0.05, 1e-4, 1.0, { 0, 0, 0, 1 }, false, 30, 1.0 },
    { "tau_b>>tau_f", 0.05, 1e-4, 1.0, { 1, 1, 1, 0 }, false, 30, 1.0 },
    { "tau_f>>tau_b parallel", 0.05, 1e-4, 1.0, { 0, 0, 0, 1 }, true, 30, 1.0 },
    { "strong perspective", 0.1, 0.2, 1.0, { 0, 1, 0.5, 0.2 }, false, 110, 2.5 },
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
  vtkNew<vtkFloatArray> gpu, exact;

  std::printf("%-24s %-6s %8s %6s %10s %10s %10s %10s\n", "case", "tau", "covered", "edge",
    "PPI max", "Exact max", "edge max", "Average");
  int runs = 0;
  for (int convention = 0; convention < 2; ++convention)
  {
    mapper->SetAttenuationConvention(convention);
    reference->SetAttenuationConvention(convention);
    for (const Case& c : cases)
    {
      auto grid = ppitest::Tetrahedron(corners, c.Scalars);
      vtkNew<vtkVolumeProperty> property;
      vtkNew<vtkColorTransferFunction> color;
      color->AddRGBPoint(0, 1, 0, 0);
      color->AddRGBPoint(1, 0, 0, 1);
      vtkNew<vtkPiecewiseFunction> opacity;
      opacity->AddPoint(0, c.OpacityAt0);
      opacity->AddPoint(1, c.OpacityAt1);
      property->SetColor(color);
      property->SetScalarOpacity(opacity);
      property->SetScalarOpacityUnitDistance(c.UnitDistance);
      mapper->SetInputData(grid);
      volume->SetProperty(property);
      vtkCamera* camera = renderer->GetActiveCamera();
      camera->SetPosition(0, 0, 1);
      camera->SetFocalPoint(0, 0, 0);
      camera->SetViewUp(0, 1, 0);
      camera->SetParallelProjection(c.Parallel);
      camera->SetViewAngle(c.ViewAngle);
      renderer->ResetCamera();
      camera->Azimuth(35);
      camera->Elevation(25);
      camera->OrthogonalizeViewUp();
      camera->Dolly(c.Dolly);
      renderer->ResetCameraClippingRange();
      reference->Render(grid, property, camera, W, H, exact);

      Errors err[3];
      const int modes[3] = { vtkPartialPreIntegrationMapper::PARTIAL_PRE_INTEGRATION,
        vtkPartialPreIntegrationMapper::EXACT, vtkPartialPreIntegrationMapper::AVERAGE };
      for (int m = 0; m < 3; ++m)
      {
        mapper->SetIntegrationMode(modes[m]);
        window->Render();
        mapper->GetLastImage(window, gpu);
        err[m] = Compare(gpu, exact);
      }
      std::printf("%-24s %-6s %8d %6d %10.3g %10.3g %10.3g %10.3g\n", c.Name,
        convention ? "log" : "linear", err[0].Covered, err[0].Edge, err[0].Max, err[1].Max,
        std::max(err[0].EdgeMax, err[1].EdgeMax), err[2].Max);
      ++runs;
      // Average mode is only the speed baseline, but it must stay sane
      if (!(err[2].Max < 0.35) || err[2].Covered < 500)
      {
        std::printf("  FAILED (average): error %g (must stay below 0.35)\n", err[2].Max);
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
