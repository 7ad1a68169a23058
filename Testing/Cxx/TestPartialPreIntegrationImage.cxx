// Baseline-image test: the wavelet scene with partial pre-integration, compared
// strictly with Data/Baseline/TestPartialPreIntegrationImage.png.
#include "ppiTestScenes.h"

#include "vtkPartialPreIntegrationMapper.h"

int TestPartialPreIntegrationImage(int argc, char* argv[])
{
  auto window = ppitest::NewRenderWindow();
  window->OffScreenRenderingOn();
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  vtkNew<vtkPartialPreIntegrationMapper> mapper;
  mapper->SetInputData(ppitest::Wavelet());
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(ppitest::WaveletProperty());
  renderer->AddVolume(volume);
  ppitest::SetupWaveletView(window, renderer);
  window->Render();
  return ppitest::RegressionTest(argc, argv, window, "TestPartialPreIntegrationImage");
}
