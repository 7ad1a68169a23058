// Scenes shared by the C++ tests: small, generated, no download.
#ifndef ppiTestScenes_h
#define ppiTestScenes_h

#include "vtkColorTransferFunction.h"
#include "vtkDataSetTriangleFilter.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkRTAnalyticSource.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolumeProperty.h"

namespace ppitest
{
// One tetrahedron with the given corners and point scalars.
inline vtkSmartPointer<vtkUnstructuredGrid> Tetrahedron(const double p[4][3], const double s[4])
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkFloatArray> scalars;
  scalars->SetName("s");
  for (int k = 0; k < 4; ++k)
  {
    points->InsertNextPoint(p[k]);
    scalars->InsertNextValue(static_cast<float>(s[k]));
  }
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->SetPoints(points);
  const vtkIdType ids[4] = { 0, 1, 2, 3 };
  grid->InsertNextCell(VTK_TETRA, 4, ids);
  grid->GetPointData()->SetScalars(scalars);
  return grid;
}

// The default scene: VTK's wavelet on an n^3 grid, tetrahedralized
// (6 (n-1)^3 tetrahedra), scalars in about [37, 277].
inline vtkSmartPointer<vtkUnstructuredGrid> Wavelet(int n = 21)
{
  vtkNew<vtkRTAnalyticSource> source;
  const int h = n / 2;
  source->SetWholeExtent(-h, n - 1 - h, -h, n - 1 - h, -h, n - 1 - h);
  vtkNew<vtkDataSetTriangleFilter> tetra;
  tetra->SetInputConnection(source->GetOutputPort());
  tetra->Update();
  return vtkSmartPointer<vtkUnstructuredGrid>(tetra->GetOutput());
}

// A transfer function for the wavelet: blue-white-red, opacity rising with the value.
inline vtkSmartPointer<vtkVolumeProperty> WaveletProperty(double unitDistance = 1.0)
{
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(37, 0.10, 0.20, 0.90);
  color->AddRGBPoint(130, 0.20, 0.90, 0.90);
  color->AddRGBPoint(180, 1.00, 1.00, 0.30);
  color->AddRGBPoint(277, 1.00, 0.10, 0.05);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(37, 0.0);
  opacity->AddPoint(100, 0.0);
  opacity->AddPoint(140, 0.15);
  opacity->AddPoint(160, 0.02);
  opacity->AddPoint(220, 0.4);
  opacity->AddPoint(277, 1.0);
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(unitDistance);
  property->ShadeOff();
  property->SetInterpolationTypeToLinear();
  return property;
}
}

#endif

#include "vtkCamera.h"
#include "vtkPartialPreIntegrationHeadlessWindow.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"

#include <cstdio>
#include <cstdlib>

namespace ppitest
{
// The window a render test draws into: VTK's default (GLX) window, or with
// PPI_CONTEXT=egl|osmesa|auto a headless one. Ends the test (exit 1) when the
// context cannot be made: a context variant must not pass by skipping.
inline vtkSmartPointer<vtkRenderWindow> NewRenderWindow()
{
  const char* context = std::getenv("PPI_CONTEXT");
  vtkSmartPointer<vtkRenderWindow> window;
  window.TakeReference(
    vtkPartialPreIntegrationHeadlessWindow::NewRenderWindow(context && *context ? context : "glx"));
  if (!window)
  {
    std::printf(
      "no render window: %s\n", vtkPartialPreIntegrationHeadlessWindow::GetLastErrorMessage());
    std::exit(1);
  }
  if (auto* headless = vtkPartialPreIntegrationHeadlessWindow::SafeDownCast(window))
  {
    std::printf("context: %s\n", headless->GetContextDescription());
  }
  return window;
}

// The baseline view of the wavelet: 300 x 300, black, no multisampling.
constexpr int ImageSize = 300;
// Largest vtkImageDifference error (per-pixel threshold 0, no shift, no
// averaging) a baseline comparison accepts. VTK's defaults (per-pixel
// threshold 105, shifts, averaging) pass a flipped image and another mapper's.
constexpr double ImageThreshold = 1.0;

inline void SetupWaveletView(vtkRenderWindow* window, vtkRenderer* renderer)
{
  window->SetSize(ImageSize, ImageSize);
  window->SetMultiSamples(0);
  renderer->SetBackground(0, 0, 0);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0, 0, 1);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 1, 0);
  renderer->ResetCamera();
  camera->Azimuth(30);
  camera->Elevation(20);
  camera->OrthogonalizeViewUp();
  camera->Dolly(1.3);
  renderer->ResetCameraClippingRange();
}
}

#include "vtkImageData.h"
#include "vtkImageDifference.h"
#include "vtkPNGReader.h"
#include "vtkPNGWriter.h"
#include "vtkWindowToImageFilter.h"

#include <cstdio>
#include <string>

namespace ppitest
{
// The value following flag in argv, or "".
inline std::string Argument(int argc, char* argv[], const char* flag)
{
  for (int i = 0; i + 1 < argc; ++i)
  {
    if (std::string(argv[i]) == flag)
    {
      return argv[i + 1];
    }
  }
  return "";
}

inline vtkSmartPointer<vtkImageData> Grab(vtkRenderWindow* window)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(grab->GetOutput());
  return image;
}

// Strict comparison of image with the PNG baseline; writes image (and the
// difference) as <name>.png into tempDir. Returns the error, or -1 when the
// baseline is missing or of another size.
inline double CompareImage(vtkImageData* image, const std::string& baseline,
  const std::string& tempDir, const std::string& name)
{
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(image);
  writer->SetFileName((tempDir + "/" + name + ".png").c_str());
  writer->Write();
  vtkNew<vtkPNGReader> reader;
  if (!reader->CanReadFile(baseline.c_str()))
  {
    std::printf("%s: no baseline %s (test image written to %s)\n", name.c_str(), baseline.c_str(),
      tempDir.c_str());
    return -1;
  }
  reader->SetFileName(baseline.c_str());
  reader->Update();
  int da[3], db[3];
  image->GetDimensions(da);
  reader->GetOutput()->GetDimensions(db);
  if (da[0] != db[0] || da[1] != db[1])
  {
    std::printf("%s: size %dx%d differs from the baseline's %dx%d\n", name.c_str(), da[0], da[1],
      db[0], db[1]);
    return -1;
  }
  vtkNew<vtkImageDifference> difference;
  difference->SetInputData(image);
  difference->SetImageData(reader->GetOutput());
  difference->SetThreshold(0);
  difference->AllowShiftOff();
  difference->AveragingOff();
  difference->Update();
  writer->SetInputData(difference->GetOutput());
  writer->SetFileName((tempDir + "/" + name + ".diff.png").c_str());
  writer->Write();
  return difference->GetThresholdedError();
}

// Baseline test of a rendered window: -V baseline.png, -T temp dir.
inline int RegressionTest(int argc, char* argv[], vtkRenderWindow* window, const std::string& name)
{
  const double error =
    CompareImage(Grab(window), Argument(argc, argv, "-V"), Argument(argc, argv, "-T"), name);
  std::printf("%s: image error %g (threshold %g)\n", name.c_str(), error, ImageThreshold);
  return error >= 0 && error <= ImageThreshold ? 0 : 1;
}
}
