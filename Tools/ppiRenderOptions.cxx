// ppi-render's command line: options, help and parser (ppiRenderOptions.h).
#include "ppiRenderOptions.h"

#include "ppiRenderTransferFunction.h"

#include "vtkPartialPreIntegrationHeadlessWindow.h"
#include "vtkPartialPreIntegrationMapper.h"
#include "vtkVersion.h"

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

namespace ppirender
{
const char* const Program = "ppi-render";

namespace
{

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

} // namespace

const std::vector<MapperOption>& MapperOptions()
{
  static const std::vector<MapperOption> options = {
    { "--mode", "partial|exact|average",
      "segment integration: partial pre-integration with the Psi table (default), with Psi "
      "in closed form (exact), or the average (Shirley-Tuchman)",
      [](vtkPartialPreIntegrationMapper* m, const std::string& flag, const std::string& v)
      {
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
      [](vtkPartialPreIntegrationMapper* m, const std::string& flag, const std::string& v)
      {
        if (v != "on" && v != "off")
        {
          throw UsageError{ flag + " must be on or off, not '" + v + "'" };
        }
        m->SetSplitAtTransferFunctionNodes(v == "on");
      } },
    { "--attenuation", "linear|logarithmic",
      "opacity to attenuation: opacity/unit distance (default) or -ln(1-opacity)/unit distance",
      [](vtkPartialPreIntegrationMapper* m, const std::string& flag, const std::string& v)
      {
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
      [](vtkPartialPreIntegrationMapper* m, const std::string& flag, const std::string& v)
      {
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
    { "--per-pixel-overlaps", "on|off",
      "where cells overlap (inverted cells), composite per pixel (default on; topological only)",
      [](vtkPartialPreIntegrationMapper* m, const std::string& flag, const std::string& v)
      {
        if (v != "on" && v != "off")
        {
          throw UsageError{ flag + " must be on or off, not '" + v + "'" };
        }
        m->SetPerPixelOverlaps(v == "on");
      } },
    { "--psi-table", "N", "Psi table size N x N, 2..4096 (default 512)",
      [](vtkPartialPreIntegrationMapper* m, const std::string& flag, const std::string& v)
      { m->SetPsiTableSize(Integer(flag, v, 2, 4096)); } },
    { "--tf-samples", "N", "transfer-function texture samples, 1024..65536 (default 4096)",
      [](vtkPartialPreIntegrationMapper* m, const std::string& flag, const std::string& v)
      { m->SetTransferFunctionSize(Integer(flag, v, 1024, 65536)); } },
  };
  return options;
}

//------------------------------------------------------------------------------
namespace
{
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
          [](Options& o, const std::string& f, const std::string& v)
          {
            const size_t x = v.find('x');
            o.Width = Integer(f, v.substr(0, x), 1, 16384);
            o.Height = x == std::string::npos ? o.Width : Integer(f, v.substr(x + 1), 1, 16384);
          } },
        { "--background", "R,G,B", "background colour in [0, 1] (default 0,0,0)",
          [](Options& o, const std::string& f, const std::string& v)
          { Numbers(f, v, 3, o.Background); } },
        { "--frames", "N",
          "frames timed after the first (default 5; 0: the first only); the median is printed",
          [](Options& o, const std::string& f, const std::string& v)
          { o.Frames = Integer(f, v, 0, 100000); } },
        { "--quiet", nullptr, "print nothing but errors",
          [](Options& o, const std::string&, const std::string&) { o.Quiet = true; } },
      } },
    { "Rendering context",
      {
        { "--context", "auto|egl|osmesa|glx",
          "auto (default): EGL (GPU device first, then Mesa surfaceless), then OSMesa; egl, "
          "osmesa: only that; glx: an X window (needs DISPLAY). Default from $PPI_CONTEXT",
          [](Options& o, const std::string& f, const std::string& v)
          {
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
          [](Options& o, const std::string& f, const std::string& v)
          {
            if (v != "point" && v != "cell")
            {
              throw UsageError{ f + " must be point or cell, not '" + v + "'" };
            }
            o.Input.Association = v;
          } },
        { "--component", "K|magnitude", "component of a multi-component array (default: magnitude)",
          [](Options& o, const std::string&, const std::string& v) { o.Input.Component = v; } },
        { "--plot3d-function", "N",
          "PLOT3D scalar function number (default 100: density; 110 pressure, 120 temperature, "
          "...)",
          [](Options& o, const std::string& f, const std::string& v)
          { o.Input.Plot3DFunction = Integer(f, v, 100, 999); } },
        { "--time-step", "N", "Exodus II time step (default 0)",
          [](Options& o, const std::string& f, const std::string& v)
          { o.Input.TimeStep = Integer(f, v, 0, 1 << 30); } },
      } },
    { "Transfer function",
      {
        { "--tf", "FILE.json",
          "transfer function file: the format below, or a preset exported from ParaView's Color "
          "Map Editor",
          [](Options& o, const std::string&, const std::string& v)
          { o.TransferFunctionFile = v; } },
        { "--preset", "NAME",
          "a named transfer function: ppi-render's (below; default cool-warm) or any of "
          "ParaView's (--list-presets), e.g. \"Cool to Warm\"",
          [](Options& o, const std::string&, const std::string& v) { o.Preset = v; } },
        { "--tf-range", "LO,HI",
          "data range a preset or normalized JSON function spans (default: the array's range); "
          "a ParaView file is rescaled onto it as ParaView's ApplyPreset does",
          [](Options& o, const std::string& f, const std::string& v)
          {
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
          [](Options& o, const std::string& f, const std::string& v)
          {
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
          [](Options& o, const std::string& f, const std::string& v)
          {
            Numbers(f, v, 3, o.Position);
            o.HasPosition = true;
          } },
        { "--focal-point", "X,Y,Z", "focal point (default: the centre of the bounds)",
          [](Options& o, const std::string& f, const std::string& v)
          {
            Numbers(f, v, 3, o.FocalPoint);
            o.HasFocalPoint = true;
          } },
        { "--view-up", "X,Y,Z", "view-up vector (default 0,1,0)",
          [](Options& o, const std::string& f, const std::string& v)
          {
            Numbers(f, v, 3, o.ViewUp);
            o.HasViewUp = true;
          } },
        { "--view-angle", "DEG", "perspective view angle (default 30)",
          [](Options& o, const std::string& f, const std::string& v)
          {
            o.ViewAngle = Number(f, v);
            if (!(o.ViewAngle > 0 && o.ViewAngle < 180))
            {
              throw UsageError{ f + " must be in (0, 180)" };
            }
          } },
        { "--parallel", nullptr, "parallel projection",
          [](Options& o, const std::string&, const std::string&) { o.Parallel = true; } },
        { "--parallel-scale", "S", "half the view height in world units (with --parallel)",
          [](Options& o, const std::string& f, const std::string& v)
          {
            o.ParallelScale = Number(f, v);
            if (!(o.ParallelScale > 0))
            {
              throw UsageError{ f + " must be > 0" };
            }
          } },
        { "--azimuth", "DEG", "then rotate about the view-up vector",
          [](Options& o, const std::string& f, const std::string& v)
          { o.Azimuth = Number(f, v); } },
        { "--elevation", "DEG", "then rotate about the right vector",
          [](Options& o, const std::string& f, const std::string& v)
          { o.Elevation = Number(f, v); } },
        { "--zoom", "F", "then zoom by F (> 1: closer)",
          [](Options& o, const std::string& f, const std::string& v)
          {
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

} // namespace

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
  auto row = [](const char* flag, const char* argument, const char* help)
  {
    const std::string left =
      std::string("  ") + flag + (argument ? std::string(" ") + argument : "");
    std::string out = left.size() >= 30 ? left + "\n" + std::string(30, ' ')
                                        : left + std::string(30 - left.size(), ' ');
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
    auto takeValue = [&](const char* metavar)
    {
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
  std::string ext =
    vtksys::SystemTools::LowerCase(vtksys::SystemTools::GetFilenameLastExtension(o.Output));
  if (ext != ".png")
  {
    throw UsageError{ "-o " + o.Output + ": the image must be a .png" };
  }
  if (!o.FloatOutput.empty())
  {
    ext =
      vtksys::SystemTools::LowerCase(vtksys::SystemTools::GetFilenameLastExtension(o.FloatOutput));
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
}
