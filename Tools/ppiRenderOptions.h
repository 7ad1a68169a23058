/**
 * @file ppiRenderOptions.h
 * @brief ppi-render's command line: the options, their help and the parser
 * (ppi-render.cxx runs what they ask for).
 */
#ifndef ppiRenderOptions_h
#define ppiRenderOptions_h

#include "ppiRenderInput.h"

#include <functional>
#include <string>
#include <utility>
#include <vector>

class vtkPartialPreIntegrationMapper;

namespace ppirender
{
extern const char* const Program;

// Thrown for a bad command line (exit 2); runtime failures exit 1.
struct UsageError
{
  std::string Message;
};

struct Options
{
  InputOptions Input;
  std::string Output, FloatOutput;
  std::string Context = "auto";
  std::string TransferFunctionFile, Preset;
  bool HasTFRange = false;
  double TFRange[2] = { 0, 1 };
  double UnitDistance = 0;
  int Width = 512, Height = 512;
  double Background[3] = { 0, 0, 0 };
  // camera
  bool HasPosition = false, HasFocalPoint = false, HasViewUp = false;
  double Position[3], FocalPoint[3], ViewUp[3];
  double ViewAngle = 30;
  bool Parallel = false;
  double ParallelScale = 0;
  double Azimuth = 0, Elevation = 0, Zoom = 1;
  int Frames = 5;
  bool Quiet = false;
  bool ListPresets = false;
  std::vector<std::pair<std::string, std::string>> MapperSettings; // flag, value
};

// Mapper options: one row each (ppiRenderOptions.cxx). Adding a mapper setting = adding a row.
struct MapperOption
{
  const char* Flag;
  const char* Argument;
  const char* Help;
  std::function<void(vtkPartialPreIntegrationMapper*, const std::string& flag, const std::string&)>
    Apply;
};

const std::vector<MapperOption>& MapperOptions();
void PrintHelp();
Options Parse(int argc, char* argv[], bool& help);
}

#endif
