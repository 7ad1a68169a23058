// ppi-render: renders a tetrahedral (or tetrahedralized) data set with
// vtkPartialPreIntegrationMapper into a PNG, headless by default (EGL, then
// OSMesa; no X server needed), and prints the frame times. `ppi-render --help`.
#include "ppiRenderInput.h"
#include "ppiRenderLog.h"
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
const char* const Program = "ppi-render";

// Thrown for a bad command line (exit 2); runtime failures exit 1.
struct UsageError
{
  std::string Message;
};

struct Options
{
  ppirender::InputOptions Input;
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

double Number(const std::string& flag, const std::string& v)
{
  char* end = nullptr;
  const double d = std::strtod(v.c_str(), &end);
  if (v.empty() || *end != '\0' || !std::isfinite(d))
  {
    throw UsageError{ flag + " expects a number, not '" + v + "'" };
  }
  return d;
}

int Integer(const std::string& flag, const std::string& v, int lo, int hi)
{
  char* end = nullptr;
  const long i = std::strtol(v.c_str(), &end, 10);
  if (v.empty() || *end != '\0' || i < lo || i > hi)
  {
    throw UsageError{ flag + " expects an integer in [" + std::to_string(lo) + ", " +
      std::to_string(hi) + "], not '" + v + "'" };
  }
  return static_cast<int>(i);
}

// "x,y,z" or "x y z" (one argument) -> n numbers
void Numbers(const std::string& flag, const std::string& v, int n, double* out)
{
  std::string s = v;
  std::replace(s.begin(), s.end(), ',', ' ');
  std::istringstream in(s);
  std::string w;
  int k = 0;
  while (in >> w)
  {
    if (k == n)
    {
      k = n + 1;
      break;
    }
    out[k++] = Number(flag, w);
  }
  if (k != n)
  {
    throw UsageError{ flag + " expects " + std::to_string(n) + " comma-separated numbers, not '" +
      v + "'" };
  }
}

//------------------------------------------------------------------------------
// Mapper options: one row each. Adding a mapper setting = adding a row here.
struct MapperOption
{
  const char* Flag;
  const char* Argument;
  const char* Help;
  std::function<void(vtkPartialPreIntegrationMapper*, const std::string& flag, const std::string&)>
    Apply;
};

const std::vector<MapperOption>& MapperOptions()
{
  static const std::vector<MapperOption> options = {
    { "--mode", "partial|exact|average",
      "segment integration: partial pre-integration with the Psi table (default), with Psi "
      "in closed form (exact), or the average (Shirley-Tuchman)",
      [](vtkPartialPreIntegrationMapper* m, const std::string& flag, const std::string& v) {
        if (v == "partial")
        {
          m->SetIntegrationModeToPartialPreIntegration();
        }
        else if (v == "exact")
        {
          m->SetIntegrationModeToExact();
        }
        else if (v == "average")
        {
          m->SetIntegrationModeToAverage();
        }
        else
        {
          throw UsageError{ flag + " must be partial, exact or average, not '" + v + "'" };
        }
      } },
    { "--split", "on|off", "split segments at transfer-function nodes (default on)",
      [](vtkPartialPreIntegrationMapper* m, const std::string& flag, const std::string& v) {
        if (v != "on" && v != "off")
        {
          throw UsageError{ flag + " must be on or off, not '" + v + "'" };
        }
        m->SetSplitAtTransferFunctionNodes(v == "on");
      } },
    { "--attenuation", "linear|logarithmic",
      "opacity to attenuation: opacity/unit distance (default) or -ln(1-opacity)/unit distance",
      [](vtkPartialPreIntegrationMapper* m, const std::string& flag, const std::string& v) {
        if (v == "linear")
        {
          m->SetAttenuationConventionToLinear();
        }
        else if (v == "logarithmic")
        {
          m->SetAttenuationConventionToLogarithmic();
        }
        else
        {
          throw UsageError{ flag + " must be linear or logarithmic, not '" + v + "'" };
        }
      } },
    { "--order", "topological|power|centroid", "visibility order (default topological)",
      [](vtkPartialPreIntegrationMapper* m, const std::string& flag, const std::string& v) {
        if (v == "topological")
        {
          m->SetDepthSortModeToTopological();
        }
        else if (v == "power")
        {
          m->SetDepthSortModeToPowerDistance();
        }
        else if (v == "centroid")
        {
          m->SetDepthSortModeToCentroid();
        }
        else
        {
          throw UsageError{ flag + " must be topological, power or centroid, not '" + v + "'" };
        }
      } },
    { "--psi-table", "N", "Psi table size N x N, 2..4096 (default 512)",
      [](vtkPartialPreIntegrationMapper* m, const std::string& flag, const std::string& v) {
        m->SetPsiTableSize(Integer(flag, v, 2, 4096));
      } },
    { "--tf-samples", "N", "transfer-function texture samples, 1024..65536 (default 4096)",
      [](vtkPartialPreIntegrationMapper* m, const std::string& flag, const std::string& v) {
        m->SetTransferFunctionSize(Integer(flag, v, 1024, 65536));
      } },
  };
  return options;
}

//------------------------------------------------------------------------------
struct Option
{
  const char* Flag;
  const char* Argument; // nullptr: a switch
  const char* Help;
  std::function<void(Options&, const std::string& flag, const std::string& value)> Set;
};

const std::vector<std::pair<const char*, std::vector<Option>>>& OptionGroups()
{
  static const std::vector<std::pair<const char*, std::vector<Option>>> groups = {
    { "Output",
      {
        { "-o", "OUT.png", "the image to write (required)",
          [](Options& o, const std::string&, const std::string& v) { o.Output = v; } },
        { "--float", "OUT.npy|OUT.raw",
          "also write the volume's float image: premultiplied RGBA32F before compositing over "
          "the background, row 0 at the top; .npy (NumPy, shape H x W x 4) or .raw (little-endian "
          "float32) with a .json header beside it",
          [](Options& o, const std::string&, const std::string& v) { o.FloatOutput = v; } },
        { "--size", "WxH", "image size, e.g. 800x600 or 512 (default 512x512)",
          [](Options& o, const std::string& f, const std::string& v) {
            const size_t x = v.find('x');
            o.Width = Integer(f, v.substr(0, x), 1, 16384);
            o.Height = x == std::string::npos ? o.Width : Integer(f, v.substr(x + 1), 1, 16384);
          } },
        { "--background", "R,G,B", "background colour in [0, 1] (default 0,0,0)",
          [](Options& o, const std::string& f, const std::string& v) {
            Numbers(f, v, 3, o.Background);
          } },
        { "--frames", "N",
          "frames timed after the first (default 5; 0: the first only); the median is printed",
          [](Options& o, const std::string& f, const std::string& v) {
            o.Frames = Integer(f, v, 0, 100000);
          } },
        { "--quiet", nullptr, "print nothing but errors",
          [](Options& o, const std::string&, const std::string&) { o.Quiet = true; } },
      } },
    { "Rendering context",
      {
        { "--context", "auto|egl|osmesa|glx",
          "auto (default): EGL (GPU device first, then Mesa surfaceless), then OSMesa; egl, "
          "osmesa: only that; glx: an X window (needs DISPLAY). Default from $PPI_CONTEXT",
          [](Options& o, const std::string& f, const std::string& v) {
            if (v != "auto" && v != "egl" && v != "osmesa" && v != "glx")
            {
              throw UsageError{ f + " must be auto, egl, osmesa or glx, not '" + v + "'" };
            }
            o.Context = v;
          } },
      } },
    { "Data",
      {
        { "--array", "NAME",
          "the scalar array (default: the active point scalars, else the first point array, "
          "else the cell scalars)",
          [](Options& o, const std::string&, const std::string& v) { o.Input.Array = v; } },
        { "--association", "point|cell", "where to look for --array (default: point, then cell)",
          [](Options& o, const std::string& f, const std::string& v) {
            if (v != "point" && v != "cell")
            {
              throw UsageError{ f + " must be point or cell, not '" + v + "'" };
            }
            o.Input.Association = v;
          } },
        { "--component", "K|magnitude",
          "component of a multi-component array (default: magnitude)",
          [](Options& o, const std::string&, const std::string& v) { o.Input.Component = v; } },
        { "--plot3d-function", "N",
          "PLOT3D scalar function number (default 100: density; 110 pressure, 120 temperature, "
          "...)",
          [](Options& o, const std::string& f, const std::string& v) {
            o.Input.Plot3DFunction = Integer(f, v, 100, 999);
          } },
        { "--time-step", "N", "Exodus II time step (default 0)",
          [](Options& o, const std::string& f, const std::string& v) {
            o.Input.TimeStep = Integer(f, v, 0, 1 << 30);
          } },
      } },
    { "Transfer function",
      {
        { "--tf", "FILE.json",
          "transfer function file: the format below, or a preset exported from ParaView's Color "
          "Map Editor",
          [](Options& o, const std::string&, const std::string& v) {
            o.TransferFunctionFile = v;
          } },
        { "--preset", "NAME",
          "a named transfer function: ppi-render's (below; default cool-warm) or any of "
          "ParaView's (--list-presets), e.g. \"Cool to Warm\"",
          [](Options& o, const std::string&, const std::string& v) { o.Preset = v; } },
        { "--tf-range", "LO,HI",
          "data range a preset or normalized JSON function spans (default: the array's range); "
          "a ParaView file is rescaled onto it as ParaView's ApplyPreset does",
          [](Options& o, const std::string& f, const std::string& v) {
            Numbers(f, v, 2, o.TFRange);
            if (!(o.TFRange[0] < o.TFRange[1]))
            {
              throw UsageError{ f + " needs LO < HI" };
            }
            o.HasTFRange = true;
          } },
        { "--unit-distance", "D",
          "ScalarOpacityUnitDistance: tau = opacity / D (default: the JSON's, else the bounds' "
          "diagonal / 20)",
          [](Options& o, const std::string& f, const std::string& v) {
            o.UnitDistance = Number(f, v);
            if (!(o.UnitDistance > 0))
            {
              throw UsageError{ f + " must be > 0" };
            }
          } },
      } },
    { "Camera (default: the whole data set framed, looking down -z, y up)",
      {
        { "--position", "X,Y,Z", "camera position",
          [](Options& o, const std::string& f, const std::string& v) {
            Numbers(f, v, 3, o.Position);
            o.HasPosition = true;
          } },
        { "--focal-point", "X,Y,Z", "focal point (default: the centre of the bounds)",
          [](Options& o, const std::string& f, const std::string& v) {
            Numbers(f, v, 3, o.FocalPoint);
            o.HasFocalPoint = true;
          } },
        { "--view-up", "X,Y,Z", "view-up vector (default 0,1,0)",
          [](Options& o, const std::string& f, const std::string& v) {
            Numbers(f, v, 3, o.ViewUp);
            o.HasViewUp = true;
          } },
        { "--view-angle", "DEG", "perspective view angle (default 30)",
          [](Options& o, const std::string& f, const std::string& v) {
            o.ViewAngle = Number(f, v);
            if (!(o.ViewAngle > 0 && o.ViewAngle < 180))
            {
              throw UsageError{ f + " must be in (0, 180)" };
            }
          } },
        { "--parallel", nullptr, "parallel projection",
          [](Options& o, const std::string&, const std::string&) { o.Parallel = true; } },
        { "--parallel-scale", "S", "half the view height in world units (with --parallel)",
          [](Options& o, const std::string& f, const std::string& v) {
            o.ParallelScale = Number(f, v);
            if (!(o.ParallelScale > 0))
            {
              throw UsageError{ f + " must be > 0" };
            }
          } },
        { "--azimuth", "DEG", "then rotate about the view-up vector",
          [](Options& o, const std::string& f, const std::string& v) {
            o.Azimuth = Number(f, v);
          } },
        { "--elevation", "DEG", "then rotate about the right vector",
          [](Options& o, const std::string& f, const std::string& v) {
            o.Elevation = Number(f, v);
          } },
        { "--zoom", "F", "then zoom by F (> 1: closer)",
          [](Options& o, const std::string& f, const std::string& v) {
            o.Zoom = Number(f, v);
            if (!(o.Zoom > 0))
            {
              throw UsageError{ f + " must be > 0" };
            }
          } },
      } },
  };
  return groups;
}

void PrintHelp()
{
  std::printf(
    "usage: %s [options] FILE [SECOND_FILE] -o OUT.png\n\n"
    "Volume-renders an unstructured grid with vtkPartialPreIntegrationMapper (partial\n"
    "pre-integration, Moreland & Angel 2004) into a PNG, without an X server by default,\n"
    "and prints the first frame's time and the median of the next frames.\n\n"
    "FILE: .vtu and the other VTK XML data sets (.vt?), legacy .vtk, Exodus II (.ex2 .exo .e),\n"
    "AVS UCD (.inp, ASCII or binary), or a PLOT3D pair: FILE the xyz grid, SECOND_FILE the q\n"
    "solution (format auto-detected). Cells other than tetrahedra are split into tetrahedra\n"
    "(vtkDataSetTriangleFilter).\n",
    Program);
  // "  --flag ARG" in 30 columns, the help wrapped at 96.
  auto row = [](const char* flag, const char* argument, const char* help) {
    const std::string left =
      std::string("  ") + flag + (argument ? std::string(" ") + argument : "");
    std::string out = left.size() >= 30 ? left + "\n" + std::string(30, ' ') : left +
        std::string(30 - left.size(), ' ');
    std::istringstream words(help);
    std::string word;
    size_t column = 30;
    bool first = true;
    while (words >> word)
    {
      if (!first && column + 1 + word.size() > 96)
      {
        out += "\n" + std::string(30, ' ');
        column = 30;
        first = true;
      }
      out += (first ? "" : " ") + word;
      column += (first ? 0 : 1) + word.size();
      first = false;
    }
    std::printf("%s\n", out.c_str());
  };
  for (const auto& group : OptionGroups())
  {
    std::printf("\n%s:\n", group.first);
    for (const Option& o : group.second)
    {
      row(o.Flag, o.Argument, o.Help);
    }
  }
  std::printf("\nMapper:\n");
  for (const MapperOption& o : MapperOptions())
  {
    row(o.Flag, o.Argument, o.Help);
  }
  std::printf("\n");
  row("-h, --help", nullptr, "this text");
  row("--list-presets", nullptr, "the preset names, ppi-render's and ParaView's, one a line");
  std::printf("\nPresets (normalized: they span the array's range, or --tf-range):\n");
  for (const std::string& p : ppirender::PresetNames())
  {
    std::printf("  %s\n", p.c_str());
  }
  const size_t paraview = ppirender::ParaViewPresetNames().size();
  if (paraview)
  {
    std::printf("  and ParaView's %zu presets (--list-presets; categorical ones do not apply),\n"
                "  rescaled as ParaView's ApplyPreset does, with ParaView's default opacity\n"
                "  (a ramp from 0 to 1) where the preset has none\n",
      paraview);
  }
  std::printf(
    "\nTransfer-function JSON (--tf): one object; \"color\" and \"opacity\" are required:\n"
    "  {\n"
    "    \"color\":   [[x, r, g, b], ...],  colour nodes, r g b in [0, 1]\n"
    "    \"opacity\": [[x, a], ...],        scalar opacity nodes, a in [0, 1]\n"
    "    \"normalized\": false,             true: x in [0, 1] spans \"range\" (or --tf-range,\n"
    "                                      or the data range); false: x are data values\n"
    "    \"range\": [lo, hi],               only with \"normalized\": true\n"
    "    \"unit_distance\": 0.61,           as --unit-distance (the option wins)\n"
    "    \"color_space\": \"rgb\"             rgb | lab | hsv | diverging | ciede2000 | step\n"
    "  }\n"
    "or ParaView's preset format (a list of one object, as its Color Map Editor exports):\n"
    "  \"RGBPoints\" [x, r, g, b, ...], \"ColorSpace\" (RGB, HSV, Lab, Diverging, Lab/CIEDE2000,\n"
    "  Step), \"HSVWrap\", \"UseLogScale\", \"Points\" [x, opacity, midpoint, sharpness, ...],\n"
    "  above/below-range colours; its values are used as they are (--tf-range rescales them)\n"
    "\nOutput: lines 'context: ...', 'input: ...', 'transfer function: ...', 'first frame: T ms'\n"
    "(upload, shader compilation and the Psi table included), 'median of N frames: T ms\n"
    "(min, max)', 'wrote OUT.png'. Each frame is timed to glFinish.\n"
    "\nEnvironment: PPI_CONTEXT (default for --context), PPI_EGL_DEVICE (EGL device index),\n"
    "PPI_EGL_PLATFORM=device|surfaceless (restrict EGL), PPI_OSMESA_LIBRARY (libOSMesa path),\n"
    "LP_NUM_THREADS (llvmpipe threads).\n"
    "\nExit status: 0 success, 1 error (unreadable input, no context, write failure),\n"
    "2 bad command line. Errors are one line on stderr, starting with '%s: error:'.\n",
    Program);
}

Options Parse(int argc, char* argv[], bool& help)
{
  Options o;
  if (const char* env = std::getenv("PPI_CONTEXT"))
  {
    if (*env)
    {
      o.Context = env;
    }
  }
  std::vector<std::string> positional;
  help = false;
  for (int i = 1; i < argc; ++i)
  {
    std::string arg = argv[i], value;
    const bool isOption = arg.size() > 1 && arg[0] == '-' &&
      !(std::isdigit(static_cast<unsigned char>(arg[1])) || arg[1] == '.');
    if (!isOption)
    {
      positional.push_back(arg);
      continue;
    }
    if (arg == "-h" || arg == "--help" || arg == "--list-presets")
    {
      help = true;
      o.ListPresets = arg == "--list-presets";
      return o;
    }
    const size_t eq = arg.find('=');
    bool hasInlineValue = false;
    if (arg.compare(0, 2, "--") == 0 && eq != std::string::npos)
    {
      value = arg.substr(eq + 1);
      arg = arg.substr(0, eq);
      hasInlineValue = true;
    }
    auto takeValue = [&](const char* metavar) {
      if (hasInlineValue)
      {
        return;
      }
      if (i + 1 >= argc)
      {
        throw UsageError{ arg + " needs a value (" + metavar + ")" };
      }
      value = argv[++i];
    };
    bool found = false;
    for (const auto& group : OptionGroups())
    {
      for (const Option& option : group.second)
      {
        if (arg == option.Flag)
        {
          if (option.Argument)
          {
            takeValue(option.Argument);
          }
          else if (hasInlineValue)
          {
            throw UsageError{ arg + " takes no value" };
          }
          option.Set(o, arg, value);
          found = true;
        }
      }
    }
    for (const MapperOption& option : MapperOptions())
    {
      if (arg == option.Flag)
      {
        takeValue(option.Argument);
        o.MapperSettings.emplace_back(arg, value);
        found = true;
      }
    }
    if (!found)
    {
      throw UsageError{ "unknown option " + arg + " (see --help)" };
    }
  }
  if (positional.empty())
  {
    throw UsageError{ "no input file (usage: ppi-render [options] FILE [SECOND_FILE] -o OUT.png)" };
  }
  if (positional.size() > 2)
  {
    throw UsageError{ "too many input files: " + positional[2] +
      " (one file, or a PLOT3D xyz + q pair)" };
  }
  o.Input.File = positional[0];
  o.Input.SecondFile = positional.size() > 1 ? positional[1] : "";
  if (o.Output.empty())
  {
    throw UsageError{ "no output image (-o OUT.png)" };
  }
  std::string ext = vtksys::SystemTools::LowerCase(
    vtksys::SystemTools::GetFilenameLastExtension(o.Output));
  if (ext != ".png")
  {
    throw UsageError{ "-o " + o.Output + ": the image must be a .png" };
  }
  if (!o.FloatOutput.empty())
  {
    ext = vtksys::SystemTools::LowerCase(
      vtksys::SystemTools::GetFilenameLastExtension(o.FloatOutput));
    if (ext != ".npy" && ext != ".raw")
    {
      throw UsageError{ "--float " + o.FloatOutput + ": must end in .npy or .raw" };
    }
  }
  if (!o.TransferFunctionFile.empty() && !o.Preset.empty())
  {
    throw UsageError{ "--tf and --preset exclude each other" };
  }
  if (o.HasFocalPoint && !o.HasPosition)
  {
    throw UsageError{ "--focal-point needs --position" };
  }
  // Mapper values are checked now, on a scratch mapper, so that a bad value
  // is a usage error before any file is read.
  vtkNew<vtkPartialPreIntegrationMapper> scratch;
  for (const auto& setting : o.MapperSettings)
  {
    for (const MapperOption& option : MapperOptions())
    {
      if (setting.first == option.Flag)
      {
        option.Apply(scratch, setting.first, setting.second);
      }
    }
  }
  return o;
}

// The float image, rows flipped to top-first.
bool WriteFloatImage(const std::string& path, vtkFloatArray* rgba, int w, int h, std::string& error)
{
  std::vector<float> rows(static_cast<size_t>(w) * h * 4);
  for (int y = 0; y < h; ++y)
  {
    std::memcpy(&rows[static_cast<size_t>(h - 1 - y) * w * 4],
      rgba->GetPointer(static_cast<vtkIdType>(y) * w * 4), sizeof(float) * 4 * w);
  }
  const bool npy = vtksys::SystemTools::LowerCase(
                     vtksys::SystemTools::GetFilenameLastExtension(path)) == ".npy";
  std::ofstream out(path, std::ios::binary);
  if (!out)
  {
    error = "cannot write " + path;
    return false;
  }
  if (npy)
  {
    std::string header = "{'descr': '<f4', 'fortran_order': False, 'shape': (" +
      std::to_string(h) + ", " + std::to_string(w) + ", 4), }";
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

double Milliseconds(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b)
{
  return std::chrono::duration<double, std::milli>(b - a).count();
}

int Run(const Options& o)
{
  ppirender::OutputWindow* log = ppirender::OutputWindow::Install();
  auto say = [&](const char* format, auto... args) {
    if (!o.Quiet)
    {
      std::printf(format, args...);
      std::fflush(stdout);
    }
  };
  auto fail = [&](const std::string& message) {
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
  vtkSmartPointer<vtkVolumeProperty> property = ppirender::MakeVolumeProperty(spec, input.Range,
    o.HasTFRange ? o.TFRange : nullptr, o.UnitDistance, diagonal > 0 ? diagonal / 20 : 1,
    tfSummary, error);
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
    input.Tetrahedralized
      ? (" from " + std::to_string(input.InputCells) + " cells").c_str()
      : "",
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
