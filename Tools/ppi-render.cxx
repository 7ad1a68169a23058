// ppi-render: renders a tetrahedral (or tetrahedralized) data set with
// vtkPartialPreIntegrationMapper into a PNG, headless by default (EGL, then
// OSMesa; no X server needed), and prints the frame times. `ppi-render --help`.
#include "ppiRenderInput.h"
#include "ppiRenderLog.h"
#include "ppiRenderOptions.h"
#include "ppiRenderTransferFunction.h"

#include "vtkCamera.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPartialPreIntegrationHeadlessWindow.h"
#include "vtkPartialPreIntegrationMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkVersion.h"
#include "vtkVolume.h"
#include "vtkWindowToImageFilter.h"

#include <vtksys/SystemTools.hxx>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

namespace
{
using namespace ppirender;

// The float image, rows flipped to top-first.
bool WriteFloatImage(const std::string& path, vtkFloatArray* rgba, int w, int h, std::string& error)
{
  std::vector<float> rows(static_cast<size_t>(w) * h * 4);
  for (int y = 0; y < h; ++y)
  {
    std::memcpy(&rows[static_cast<size_t>(h - 1 - y) * w * 4],
      rgba->GetPointer(static_cast<vtkIdType>(y) * w * 4), sizeof(float) * 4 * w);
  }
  const bool npy =
    vtksys::SystemTools::LowerCase(vtksys::SystemTools::GetFilenameLastExtension(path)) == ".npy";
  std::ofstream out(path, std::ios::binary);
  if (!out)
  {
    error = "cannot write " + path;
    return false;
  }
  if (npy)
  {
    std::string header = "{'descr': '<f4', 'fortran_order': False, 'shape': (" + std::to_string(h) +
      ", " + std::to_string(w) + ", 4), }";
    const size_t total = 10 + header.size() + 1;
    header.append((64 - total % 64) % 64, ' ');
    header += '\n';
    const unsigned short length = static_cast<unsigned short>(header.size());
    out.write("\x93NUMPY\x01\x00", 8);
    const char le[2] = { static_cast<char>(length & 0xff), static_cast<char>(length >> 8) };
    out.write(le, 2);
    out << header;
  }
  out.write(reinterpret_cast<const char*>(rows.data()),
    static_cast<std::streamsize>(rows.size() * sizeof(float)));
  if (!out)
  {
    error = "cannot write " + path;
    return false;
  }
  if (!npy)
  {
    const std::string json = path + ".json";
    std::ofstream meta(json);
    meta << "{\n  \"width\": " << w << ",\n  \"height\": " << h
         << ",\n  \"channels\": 4,\n  \"dtype\": \"float32\",\n  \"byte_order\": \"little\",\n"
         << "  \"row_order\": \"top-to-bottom\",\n  \"premultiplied_alpha\": true,\n"
         << "  \"content\": \"volume only, before compositing over the background\"\n}\n";
    if (!meta)
    {
      error = "cannot write " + json;
      return false;
    }
  }
  return true;
}

double Milliseconds(
  std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b)
{
  return std::chrono::duration<double, std::milli>(b - a).count();
}

int Run(const Options& o)
{
  ppirender::OutputWindow* log = ppirender::OutputWindow::Install();
  auto say = [&](const char* format, auto... args)
  {
    if (!o.Quiet)
    {
      std::printf(format, args...);
      std::fflush(stdout);
    }
  };
  auto fail = [&](const std::string& message)
  {
    std::fprintf(stderr, "%s: error: %s\n", Program, message.c_str());
    return 1;
  };

  // Output folders, input and transfer function first: a mistake there
  // should not cost a context and a render.
  for (const std::string& path : { o.Output, o.FloatOutput })
  {
    if (path.empty())
    {
      continue;
    }
    std::string dir = vtksys::SystemTools::GetFilenamePath(path);
    dir = dir.empty() ? "." : dir;
    if (!vtksys::SystemTools::FileIsDirectory(dir) || access(dir.c_str(), W_OK) != 0)
    {
      return fail("cannot write " + path + ": " + dir + " is not a writable folder");
    }
  }
  ppirender::Input input;
  std::string error;
  if (!ppirender::ReadInput(o.Input, input, error))
  {
    return fail(error);
  }
  ppirender::TransferFunctionSpec spec;
  if (!o.TransferFunctionFile.empty()
      ? !ppirender::ReadTransferFunction(o.TransferFunctionFile, spec, error)
      : !ppirender::PresetTransferFunction(o.Preset.empty() ? "cool-warm" : o.Preset, spec, error))
  {
    return fail(error);
  }
  double bounds[6];
  input.Grid->GetBounds(bounds);
  const double diagonal = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
    (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
    (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  std::string tfSummary;
  vtkSmartPointer<vtkVolumeProperty> property =
    ppirender::MakeVolumeProperty(spec, input.Range, o.HasTFRange ? o.TFRange : nullptr,
      o.UnitDistance, diagonal > 0 ? diagonal / 20 : 1, tfSummary, error);
  if (!property)
  {
    return fail(error);
  }
  for (const std::string& w : spec.Warnings)
  {
    if (!o.Quiet)
    {
      std::fprintf(stderr, "%s: warning: %s\n", Program, w.c_str());
    }
  }

  vtkSmartPointer<vtkRenderWindow> window;
  window.TakeReference(vtkPartialPreIntegrationHeadlessWindow::NewRenderWindow(o.Context.c_str()));
  if (!window)
  {
    return fail(std::string("no OpenGL context: ") +
      vtkPartialPreIntegrationHeadlessWindow::GetLastErrorMessage());
  }
  window->SetSize(o.Width, o.Height);
  window->SetMultiSamples(0);
  window->OffScreenRenderingOn();
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(o.Background);
  window->AddRenderer(renderer);
  vtkNew<vtkPartialPreIntegrationMapper> mapper;
  for (const auto& setting : o.MapperSettings)
  {
    for (const MapperOption& option : MapperOptions())
    {
      if (setting.first == option.Flag)
      {
        option.Apply(mapper, setting.first, setting.second);
      }
    }
  }
  mapper->SetInputData(input.Grid);
  if (input.CellData)
  {
    mapper->SetScalarModeToUseCellData();
  }
  else
  {
    mapper->SetScalarModeToUsePointData();
  }
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  renderer->AddVolume(volume);

  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetViewAngle(o.ViewAngle);
  camera->SetParallelProjection(o.Parallel);
  if (o.HasPosition)
  {
    const double center[3] = { (bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2,
      (bounds[4] + bounds[5]) / 2 };
    camera->SetPosition(o.Position);
    camera->SetFocalPoint(o.HasFocalPoint ? o.FocalPoint : center);
    if (o.HasViewUp)
    {
      camera->SetViewUp(o.ViewUp);
    }
    camera->OrthogonalizeViewUp();
    if (o.Parallel)
    {
      camera->SetParallelScale(o.ParallelScale > 0 ? o.ParallelScale : diagonal / 2);
    }
  }
  else
  {
    if (o.HasViewUp)
    {
      camera->SetViewUp(o.ViewUp);
    }
    renderer->ResetCamera(bounds);
    if (o.Parallel && o.ParallelScale > 0)
    {
      camera->SetParallelScale(o.ParallelScale);
    }
  }
  camera->Azimuth(o.Azimuth);
  camera->Elevation(o.Elevation);
  camera->OrthogonalizeViewUp();
  camera->Zoom(o.Zoom);
  renderer->ResetCameraClippingRange(bounds);

  if (auto* headless = vtkPartialPreIntegrationHeadlessWindow::SafeDownCast(window))
  {
    say("context: %s\n", headless->GetContextDescription());
    if (*headless->GetSkippedContexts())
    {
      say("context skipped: %s\n", headless->GetSkippedContexts());
    }
  }
  else
  {
    say("context: %s (%s)\n", window->GetClassName(), o.Context.c_str());
  }
  say("input: %s%s%s (%s): %lld points, %lld tetrahedra%s, array %s (%s) [%g, %g]\n",
    o.Input.File.c_str(), o.Input.SecondFile.empty() ? "" : " + ", o.Input.SecondFile.c_str(),
    input.Format.c_str(), static_cast<long long>(input.Grid->GetNumberOfPoints()),
    static_cast<long long>(input.Grid->GetNumberOfCells()),
    input.Tetrahedralized ? (" from " + std::to_string(input.InputCells) + " cells").c_str() : "",
    input.ArrayName.c_str(), input.CellData ? "cell" : "point", input.Range[0], input.Range[1]);
  say("transfer function: %s\n", tfSummary.c_str());

  using Clock = std::chrono::steady_clock;
  auto t0 = Clock::now();
  window->Render();
  window->WaitForCompletion();
  const double first = Milliseconds(t0, Clock::now());
  std::string renderError = log->TakeErrors();
  if (!renderError.empty())
  {
    return fail("rendering failed: " + renderError);
  }
  if (mapper->GetNumberOfCellsRendered() == 0)
  {
    return fail("the mapper drew no cells (all degenerate, or the mapper rejected the input)");
  }
  say("first frame: %.1f ms (%lld cells drawn, %dx%d)\n", first,
    static_cast<long long>(mapper->GetNumberOfCellsRendered()), o.Width, o.Height);
  if (mapper->GetLastRenderOverlappingCells() > 0)
  {
    const long long listed = static_cast<long long>(mapper->GetLastRenderListFragments());
    say("overlapping cells: %lld, %s (%lld fragments listed)\n",
      static_cast<long long>(mapper->GetLastRenderOverlappingCells()),
      listed > 0 ? "their pixels composited per pixel" : "in the order alone (no OpenGL 4.3)", listed);
  }
  if (o.Frames > 0)
  {
    std::vector<double> times;
    for (int i = 0; i < o.Frames; ++i)
    {
      t0 = Clock::now();
      window->Render();
      window->WaitForCompletion();
      times.push_back(Milliseconds(t0, Clock::now()));
    }
    std::vector<double> sorted = times;
    std::sort(sorted.begin(), sorted.end());
    const size_t n = sorted.size();
    const double median = n % 2 ? sorted[n / 2] : (sorted[n / 2 - 1] + sorted[n / 2]) / 2;
    say("median of %d frames: %.1f ms (min %.1f, max %.1f)\n", o.Frames, median, sorted.front(),
      sorted.back());
  }

  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(grab->GetOutputPort());
  writer->SetFileName(o.Output.c_str());
  writer->Write();
  std::string writeError = log->TakeErrors();
  writeError = writeError.substr(0, writeError.find("; ")); // the first says why
  if (writer->GetErrorCode() || !writeError.empty())
  {
    return fail("cannot write " + o.Output + (writeError.empty() ? "" : ": " + writeError));
  }
  say("wrote %s (%dx%d)\n", o.Output.c_str(), o.Width, o.Height);
  if (!o.FloatOutput.empty())
  {
    vtkNew<vtkFloatArray> rgba;
    if (!mapper->GetLastImage(window, rgba))
    {
      return fail("the mapper has no float image to write");
    }
    const int* size = mapper->GetLastImageSize();
    if (!WriteFloatImage(o.FloatOutput, rgba, size[0], size[1], error))
    {
      return fail(error);
    }
    say("wrote %s (%dx%d RGBA float32)\n", o.FloatOutput.c_str(), size[0], size[1]);
  }
  for (const std::string& w : log->TakeWarnings())
  {
    if (!o.Quiet)
    {
      std::fprintf(stderr, "%s: warning: %s\n", Program, w.c_str());
    }
  }
  return 0;
}
}

int main(int argc, char* argv[])
{
  ppirender::OutputWindow::Install();
  Options options;
  try
  {
    bool help = false;
    options = Parse(argc, argv, help);
    if (help)
    {
      if (options.ListPresets)
      {
        for (const std::string& p : ppirender::PresetNames())
        {
          std::printf("%s\n", p.substr(0, p.find(':')).c_str());
        }
        for (const std::string& p : ppirender::ParaViewPresetNames())
        {
          std::printf("%s\n", p.c_str());
        }
        return 0;
      }
      PrintHelp();
      return 0;
    }
  }
  catch (const UsageError& e)
  {
    std::fprintf(stderr, "%s: error: %s\n", Program, e.Message.c_str());
    return 2;
  }
  try
  {
    return Run(options);
  }
  catch (const UsageError& e)
  {
    std::fprintf(stderr, "%s: error: %s\n", Program, e.Message.c_str());
    return 2;
  }
  catch (const std::exception& e)
  {
    std::fprintf(stderr, "%s: error: %s\n", Program, e.what());
    return 1;
  }
}
