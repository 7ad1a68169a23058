// Proves the baseline comparison can fail: the correct image passes, while the
// same image flipped, VTK's own projected-tetrahedra image of the same scene
// and our Average mode's image all fail at the threshold the image tests use.
#include "ppiTestScenes.h"

#include "vtkImageFlip.h"
#include "vtkOpenGLProjectedTetrahedraMapper.h"
#include "vtkPartialPreIntegrationMapper.h"

namespace
{
vtkSmartPointer<vtkImageData> Render(vtkAbstractVolumeMapper* mapper)
{
  auto window = ppitest::NewRenderWindow();
  window->OffScreenRenderingOn();
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  mapper->SetInputDataObject(ppitest::Wavelet());
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(ppitest::WaveletProperty());
  renderer->AddVolume(volume);
  ppitest::SetupWaveletView(window, renderer);
  window->Render();
  return ppitest::Grab(window);
}
}

int TestBaselineRejectsWrongImages(int argc, char* argv[])
{
  std::string baseline = ppitest::Argument(argc, argv, "-V");
  baseline =
    baseline.substr(0, baseline.find_last_of('/') + 1) + "TestPartialPreIntegrationImage.png";
  const std::string temp = ppitest::Argument(argc, argv, "-T");

  vtkNew<vtkPartialPreIntegrationMapper> ours;
  auto good = Render(ours);
  vtkNew<vtkImageFlip> flip;
  flip->SetInputData(good);
  flip->SetFilteredAxis(1);
  flip->Update();
  vtkNew<vtkOpenGLProjectedTetrahedraMapper> theirs;
  auto other = Render(theirs);
  vtkNew<vtkPartialPreIntegrationMapper> average;
  average->SetIntegrationModeToAverage();
  auto averaged = Render(average);

  struct Item
  {
    const char* Name;
    vtkImageData* Image;
    bool ShouldPass;
  } items[] = {
    { "ours", good, true },
    { "flipped", flip->GetOutput(), false },
    { "vtkOpenGLProjectedTetrahedraMapper", other, false },
    { "average_mode", averaged, false },
  };
  int failures = 0;
  for (const Item& item : items)
  {
    const std::string name = std::string("TestBaselineRejectsWrongImages_") + item.Name;
    const double error = ppitest::CompareImage(item.Image, baseline, temp, name);
    const bool passes = error >= 0 && error <= ppitest::ImageThreshold;
    std::printf("%-36s error %10.4g (threshold %g) -> %s%s\n", item.Name, error,
      ppitest::ImageThreshold, passes ? "passes" : "fails",
      passes == item.ShouldPass ? "" : "   <-- WRONG");
    failures += passes != item.ShouldPass;
  }
  return failures == 0 ? 0 : 1;
}
