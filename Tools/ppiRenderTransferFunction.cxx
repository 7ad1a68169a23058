#include "ppiRenderTransferFunction.h"

#include "vtkColorTransferFunction.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtk_jsoncpp.h"

#ifdef PPI_PARAVIEW_PRESETS
#include "ppiParaViewPresets.h" // ParaView's presets, embedded by Tools/CMakeLists.txt
#endif

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>

namespace ppirender
{
namespace
{
struct Preset
{
  const char* Name;
  const char* Help;
  std::vector<TransferFunctionSpec::Node> Color, Opacity;
  const char* ColorSpace;
};

// Normalized presets: x in [0, 1] over the data range.
const std::vector<Preset>& Presets()
{
  static const std::vector<Preset> presets = {
    { "cool-warm", "Moreland's diverging blue-grey-red, opacity 0 -> 0.8 (default)",
      { { 0, { 0.230, 0.299, 0.754 } }, { 0.5, { 0.865, 0.865, 0.865 } },
        { 1, { 0.706, 0.016, 0.150 } } },
      { { 0, { 0.0 } }, { 1, { 0.8 } } }, "diverging" },
    { "viridis", "perceptually uniform purple-green-yellow, opacity 0 -> 0.8",
      { { 0, { 0.267, 0.005, 0.329 } }, { 0.25, { 0.229, 0.322, 0.546 } },
        { 0.5, { 0.128, 0.567, 0.551 } }, { 0.75, { 0.369, 0.789, 0.383 } },
        { 1, { 0.993, 0.906, 0.144 } } },
      { { 0, { 0.0 } }, { 1, { 0.8 } } }, "rgb" },
    { "hot", "black-red-yellow-white, opacity 0 -> 1",
      { { 0, { 0, 0, 0 } }, { 0.4, { 0.9, 0, 0 } }, { 0.8, { 1, 0.9, 0 } }, { 1, { 1, 1, 1 } } },
      { { 0, { 0.0 } }, { 1, { 1.0 } } }, "rgb" },
    { "grayscale", "black to white, opacity 0 -> 1", { { 0, { 0, 0, 0 } }, { 1, { 1, 1, 1 } } },
      { { 0, { 0.0 } }, { 1, { 1.0 } } }, "rgb" },
  };
  return presets;
}

bool ReadNodes(const Json::Value& list, const char* key, int values,
  std::vector<TransferFunctionSpec::Node>& nodes, std::string& error)
{
  if (!list.isArray() || list.empty())
  {
    error = std::string("\"") + key + "\" must be a non-empty array of [x, " +
      (values == 3 ? "r, g, b" : "a") + "] nodes";
    return false;
  }
  for (Json::ArrayIndex i = 0; i < list.size(); ++i)
  {
    const Json::Value& node = list[i];
    if (!node.isArray() || node.size() != static_cast<Json::ArrayIndex>(values + 1))
    {
      error = std::string("\"") + key + "\"[" + std::to_string(i) + "] must be [x, " +
        (values == 3 ? "r, g, b" : "a") + "]";
      return false;
    }
    TransferFunctionSpec::Node n{ 0, { 0, 0, 0 } };
    for (int k = 0; k <= values; ++k)
    {
      if (!node[k].isNumeric() || !std::isfinite(node[k].asDouble()))
      {
        error = std::string("\"") + key + "\"[" + std::to_string(i) + "] has a non-number";
        return false;
      }
      (k == 0 ? n.X : n.V[k - 1]) = node[k].asDouble();
    }
    for (int k = 0; k < values; ++k)
    {
      if (n.V[k] < 0 || n.V[k] > 1)
      {
        error = std::string("\"") + key + "\"[" + std::to_string(i) +
          "]: colour and opacity values must be in [0, 1]";
        return false;
      }
    }
    nodes.push_back(n);
  }
  return true;
}

// The JSON text of a file or string, parsed; jsoncpp's message made one line.
bool ParseJson(std::istream& in, const std::string& what, Json::Value& root, std::string& error)
{
  Json::CharReaderBuilder builder;
  builder["collectComments"] = false;
  std::string parseErrors;
  if (Json::parseFromStream(builder, in, &root, &parseErrors))
  {
    return true;
  }
  // jsoncpp: "* Line 3, Column 5\n  Missing ',' or '}' ..." -> one line
  std::string one;
  std::istringstream lines(parseErrors);
  std::string l;
  while (std::getline(lines, l))
  {
    const size_t b = l.find_first_not_of(" *");
    if (b != std::string::npos)
    {
      one += (one.empty() ? "" : " ") + l.substr(b);
    }
  }
  error = "bad JSON in " + what + ": " + one;
  return false;
}

// ParaView's presets as ppi-render was built with them (an empty list
// without ParaView).
const Json::Value& ParaViewPresets()
{
  static const Json::Value presets = []
  {
    Json::Value root(Json::arrayValue);
#ifdef PPI_PARAVIEW_PRESETS
    std::istringstream in(reinterpret_cast<const char*>(ppiParaViewPresets));
    std::string error;
    if (!ParseJson(in, "the embedded ParaView presets", root, error) || !root.isArray())
    {
      root = Json::Value(Json::arrayValue); // cannot happen: written by paraview-presets.py
    }
#endif
    return root;
  }();
  return presets;
}

std::string Lower(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

bool IsTrue(const Json::Value& v)
{
  return v.isBool() ? v.asBool() : v.isNumeric() && v.asDouble() != 0;
}

bool Colour3(const Json::Value& v, double rgb[3])
{
  if (!v.isArray() || v.size() != 3)
  {
    return false;
  }
  for (Json::ArrayIndex k = 0; k < 3; ++k)
  {
    if (!v[k].isNumeric() || !std::isfinite(v[k].asDouble()))
    {
      return false;
    }
    rgb[k] = v[k].asDouble();
  }
  return true;
}

// [x, a, b, c, x, a, b, c, ...] -> nodes (colour: r g b; opacity: a,
// midpoint, sharpness), each value in [0, 1].
bool ReadFlatNodes(const Json::Value& list, const char* key, bool colour,
  std::vector<TransferFunctionSpec::Node>& nodes, std::string& error)
{
  if (!list.isArray() || list.empty() || list.size() % 4 != 0)
  {
    error = std::string("\"") + key + "\" must be a non-empty list of " +
      (colour ? "x, r, g, b" : "x, opacity, midpoint, sharpness") + " (4 numbers a node)";
    return false;
  }
  for (Json::ArrayIndex i = 0; i < list.size(); i += 4)
  {
    double v[4];
    for (Json::ArrayIndex k = 0; k < 4; ++k)
    {
      if (!list[i + k].isNumeric() || !std::isfinite(list[i + k].asDouble()))
      {
        error = std::string("\"") + key + "\" has a non-number at " + std::to_string(i + k);
        return false;
      }
      v[k] = list[i + k].asDouble();
      if (k > 0 && (v[k] < 0 || v[k] > 1))
      {
        error = std::string("\"") + key + "\": node " + std::to_string(i / 4) + " has " +
          std::to_string(v[k]) + " outside [0, 1]";
        return false;
      }
    }
    TransferFunctionSpec::Node n{ v[0], { v[1], colour ? v[2] : 0, colour ? v[3] : 0 } };
    if (!colour)
    {
      n.Midpoint = v[2];
      n.Sharpness = v[3];
    }
    nodes.push_back(n);
  }
  std::stable_sort(nodes.begin(), nodes.end(),
    [](const TransferFunctionSpec::Node& a, const TransferFunctionSpec::Node& b)
    { return a.X < b.X; });
  return true;
}

// A preset in ParaView's format (one object) -> spec, as ParaView applies it.
bool ReadParaViewPreset(const Json::Value& preset, TransferFunctionSpec& spec, std::string& error)
{
  const std::string name = preset.get("Name", "").isString() ? preset["Name"].asString() : "";
  if (preset.isMember("IndexedColors") || preset.isMember("Annotations"))
  {
    error = "'" + name + "' is a categorical preset (IndexedColors: a colour per annotated " +
      "value), which does not apply to volume rendering";
    return false;
  }
  spec.ParaView = true;
  spec.Normalized = false;
  spec.HSVWrap = false; // ParaView's ApplyPreset: HSVWrap 0 unless the preset has it
  if (!ReadFlatNodes(preset["RGBPoints"], "RGBPoints", true, spec.Color, error))
  {
    return false;
  }
  if (preset.isMember("Points") &&
    !ReadFlatNodes(preset["Points"], "Points", false, spec.Opacity, error))
  {
    return false;
  }
  const Json::Value& space = preset["ColorSpace"];
  static const char* const spaces[][2] = { { "RGB", "rgb" }, { "HSV", "hsv" }, { "Lab", "lab" },
    { "Diverging", "diverging" }, { "Lab/CIEDE2000", "ciede2000" }, { "Step", "step" } };
  spec.ColorSpace = "rgb";
  if (space.isNumeric() && space.asInt() >= 0 && space.asInt() < 6)
  {
    spec.ColorSpace = spaces[space.asInt()][1];
  }
  else if (space.isString())
  {
    bool known = false;
    for (const auto& s : spaces)
    {
      if (space.asString() == s[0])
      {
        spec.ColorSpace = s[1];
        known = true;
      }
    }
    if (!known)
    {
      spec.Warnings.push_back("ColorSpace \"" + space.asString() + "\" of '" + name +
        "' is none of ParaView's (RGB, HSV, Lab, Diverging, Lab/CIEDE2000, Step): RGB, as "
        "ParaView applies it");
    }
  }
  spec.HSVWrap = IsTrue(preset.get("HSVWrap", 0));
  spec.LogScale = IsTrue(preset.get("UseLogScale", false));
  spec.UseAboveRangeColor = IsTrue(preset.get("UseAboveRangeColor", false)) &&
    Colour3(preset["AboveRangeColor"], spec.AboveRangeColor);
  spec.UseBelowRangeColor = IsTrue(preset.get("UseBelowRangeColor", false)) &&
    Colour3(preset["BelowRangeColor"], spec.BelowRangeColor);
  std::string spaceName = "RGB";
  for (const auto& sp : spaces)
  {
    spaceName = spec.ColorSpace == sp[1] ? sp[0] : spaceName;
  }
  std::ostringstream source;
  source << "ParaView preset '" << name << "' (" << spaceName << (spec.HSVWrap ? ", HSVWrap" : "")
         << (spec.LogScale ? ", log scale" : "") << ", " << spec.Color.size() << " colour nodes, "
         << (spec.Opacity.empty() ? std::string("ParaView's default opacity ramp")
                                  : std::to_string(spec.Opacity.size()) + " opacity nodes")
         << ")";
  spec.Source = source.str();
  return true;
}

// Nodes from their own range onto [lo, hi], as ParaView's ApplyPreset with
// rescaling does (in log10 with a log scale). false: a log scale over a range
// that is not positive.
bool RescaleNodes(std::vector<TransferFunctionSpec::Node>& nodes, bool log, double lo, double hi,
  std::string& error)
{
  if (nodes.empty())
  {
    return true;
  }
  if (nodes.size() == 1)
  {
    nodes.push_back(nodes.front());
  }
  double a = nodes.front().X, b = nodes.back().X;
  const bool ownLog = log && a > 0 && b > 0;
  if (log && !(lo > 0 && hi > 0))
  {
    error = "a log-scale transfer function needs a positive range, not [" + std::to_string(lo) +
      ", " + std::to_string(hi) + "] (give --tf-range)";
    return false;
  }
  auto u = [](double x, bool l) { return l ? std::log10(x) : x; };
  const double ua = u(a, ownLog), ub = u(b, ownLog);
  const double ulo = u(lo, log), uhi = u(hi, log);
  for (size_t i = 0; i < nodes.size(); ++i)
  {
    const double t = ub > ua ? (u(nodes[i].X, ownLog) - ua) / (ub - ua)
                             : static_cast<double>(i) / (nodes.size() - 1);
    const double x = ulo + t * (uhi - ulo);
    nodes[i].X = log ? std::pow(10.0, x) : x;
  }
  nodes.front().X = lo; // exactly the range, whatever the rounding
  nodes.back().X = hi;
  return true;
}
}

std::vector<std::string> PresetNames()
{
  std::vector<std::string> names;
  for (const Preset& p : Presets())
  {
    names.push_back(std::string(p.Name) + ": " + p.Help);
  }
  return names;
}

std::vector<std::string> ParaViewPresetNames()
{
  std::vector<std::string> names;
  for (const Json::Value& p : ParaViewPresets())
  {
    names.push_back(
      p.get("Name", "").asString() + (p.isMember("IndexedColors") ? " (categorical)" : ""));
  }
  return names;
}

bool PresetTransferFunction(const std::string& name, TransferFunctionSpec& spec, std::string& error)
{
  std::string known;
  for (const Preset& p : Presets())
  {
    if (name == p.Name)
    {
      spec = TransferFunctionSpec();
      spec.Color = p.Color;
      spec.Opacity = p.Opacity;
      spec.ColorSpace = p.ColorSpace;
      spec.Normalized = true;
      spec.Source = "preset " + name;
      return true;
    }
    known += (known.empty() ? "" : ", ") + std::string(p.Name);
  }
  // ParaView's: the first of that name (as ParaView's ApplyPreset takes it),
  // else the only one of that name ignoring case
  const Json::Value& presets = ParaViewPresets();
  const Json::Value* found = nullptr;
  std::vector<std::string> similar;
  for (const Json::Value& p : presets)
  {
    if (p.get("Name", "").asString() == name)
    {
      found = &p;
      break;
    }
  }
  for (const Json::Value& p : presets)
  {
    const std::string other = p.get("Name", "").asString();
    if (!found && Lower(other) == Lower(name))
    {
      similar.push_back(other);
    }
  }
  if (!found && similar.size() == 1)
  {
    for (const Json::Value& p : presets)
    {
      found = p.get("Name", "").asString() == similar[0] ? &p : found;
    }
  }
  if (found)
  {
    spec = TransferFunctionSpec();
    if (!ReadParaViewPreset(*found, spec, error))
    {
      return false;
    }
    spec.Rescale = true; // presets span the data range (or --tf-range)
    return true;
  }
  if (similar.empty())
  {
    for (const Json::Value& p : presets)
    {
      const std::string other = p.get("Name", "").asString();
      if (similar.size() < 4 && !name.empty() &&
        Lower(other).find(Lower(name)) != std::string::npos)
      {
        similar.push_back(other);
      }
    }
  }
  std::string hint;
  for (const std::string& s : similar)
  {
    hint += (hint.empty() ? "; like it: '" : "', '") + s;
  }
  hint += hint.empty() ? "" : "'";
  error = "unknown preset '" + name + "' (ppi-render's: " + known +
    (presets.empty() ? std::string("; built without ParaView's presets")
                     : "; and ParaView's " + std::to_string(presets.size()) +
          ", --list-presets names them" + hint) +
    ")";
  return false;
}

bool ReadTransferFunction(const std::string& file, TransferFunctionSpec& spec, std::string& error)
{
  std::ifstream in(file);
  if (!in)
  {
    error = "cannot open transfer function " + file;
    return false;
  }
  Json::Value root;
  if (!ParseJson(in, file, root, error))
  {
    return false;
  }
  auto fail = [&](const std::string& why)
  {
    error = "bad transfer function " + file + ": " + why;
    return false;
  };
  // ParaView's format: a list of presets (what the Color Map Editor exports:
  // one), or one preset object
  if (root.isArray() ||
    (root.isObject() && (root.isMember("RGBPoints") || root.isMember("IndexedColors"))))
  {
    if (root.isArray() && root.size() != 1)
    {
      std::string names;
      for (const Json::Value& p : root)
      {
        names += (names.empty() ? "" : ", ") + std::string("'") +
          (p.isObject() ? p.get("Name", "").asString() : "?") + "'";
      }
      return fail("a ParaView preset file must hold one preset (this one holds " +
        std::to_string(root.size()) + (names.empty() ? "" : ": " + names) + ")");
    }
    const Json::Value& preset = root.isArray() ? root[0] : root;
    spec = TransferFunctionSpec();
    std::string why;
    if (!preset.isObject() || !ReadParaViewPreset(preset, spec, why))
    {
      return fail(preset.isObject() ? why : "the preset must be a JSON object");
    }
    spec.Source += ", file " + file;
    return true;
  }
  if (!root.isObject())
  {
    return fail("the file must hold one JSON object (or a list of one ParaView preset)");
  }
  static const char* const known[] = { "color", "opacity", "normalized", "range", "unit_distance",
    "color_space" };
  for (const std::string& key : root.getMemberNames())
  {
    bool ok = false;
    for (const char* k : known)
    {
      ok = ok || key == k;
    }
    if (!ok)
    {
      return fail("unknown key \"" + key +
        "\" (keys: color, opacity, normalized, range, unit_distance, color_space)");
    }
  }
  spec = TransferFunctionSpec();
  spec.Source = "file " + file;
  std::string why;
  if (!ReadNodes(root["color"], "color", 3, spec.Color, why) ||
    !ReadNodes(root["opacity"], "opacity", 1, spec.Opacity, why))
  {
    return fail(why);
  }
  spec.Normalized = false;
  if (root.isMember("normalized"))
  {
    if (!root["normalized"].isBool())
    {
      return fail("\"normalized\" must be true or false");
    }
    spec.Normalized = root["normalized"].asBool();
  }
  if (root.isMember("range"))
  {
    const Json::Value& r = root["range"];
    if (!r.isArray() || r.size() != 2 || !r[0].isNumeric() || !r[1].isNumeric() ||
      !(r[0].asDouble() < r[1].asDouble()))
    {
      return fail("\"range\" must be [lo, hi] with lo < hi");
    }
    if (!spec.Normalized)
    {
      return fail("\"range\" only applies with \"normalized\": true");
    }
    spec.HasRange = true;
    spec.Range[0] = r[0].asDouble();
    spec.Range[1] = r[1].asDouble();
  }
  if (root.isMember("unit_distance"))
  {
    const Json::Value& u = root["unit_distance"];
    if (!u.isNumeric() || !(u.asDouble() > 0) || !std::isfinite(u.asDouble()))
    {
      return fail("\"unit_distance\" must be a number > 0");
    }
    spec.UnitDistance = u.asDouble();
  }
  if (root.isMember("color_space"))
  {
    const std::string cs = root["color_space"].isString() ? root["color_space"].asString() : "";
    if (cs != "rgb" && cs != "lab" && cs != "hsv" && cs != "diverging" && cs != "ciede2000" &&
      cs != "step")
    {
      return fail("\"color_space\" must be rgb, lab, hsv, diverging, ciede2000 or step");
    }
    spec.ColorSpace = cs;
  }
  return true;
}

vtkSmartPointer<vtkVolumeProperty> MakeVolumeProperty(const TransferFunctionSpec& spec,
  const double dataRange[2], const double* tfRange, double unitDistance,
  double fallbackUnitDistance, std::string& summary, std::string& error)
{
  double lo = 0, hi = 1;
  const bool rescale = spec.ParaView ? (tfRange || spec.Rescale) : spec.Normalized;
  if (rescale)
  {
    const double* r = spec.HasRange ? spec.Range : tfRange ? tfRange : dataRange;
    lo = r[0];
    hi = r[1] > r[0] ? r[1] : r[0] + 1; // constant data: any width
  }
  std::vector<TransferFunctionSpec::Node> colour = spec.Color, opacity = spec.Opacity;
  if (spec.ParaView)
  {
    if (opacity.empty())
    {
      // ParaView's default scalar opacity: a ramp from 0 to 1 over the colours' range
      opacity = { { colour.front().X, { 0, 0, 0 } }, { colour.back().X, { 1, 0, 0 } } };
    }
    if (rescale &&
      (!RescaleNodes(colour, spec.LogScale, lo, hi, error) ||
        !RescaleNodes(opacity, spec.LogScale, lo, hi, error)))
    {
      return nullptr;
    }
    if (spec.LogScale && !(colour.front().X > 0))
    {
      error = "a log-scale transfer function needs positive nodes (give --tf-range)";
      return nullptr;
    }
  }
  auto x = [&](double v) { return !spec.ParaView && rescale ? lo + v * (hi - lo) : v; };
  vtkNew<vtkColorTransferFunction> color;
  if (spec.ColorSpace == "lab")
  {
    color->SetColorSpaceToLab();
  }
  else if (spec.ColorSpace == "hsv")
  {
    color->SetColorSpaceToHSV();
  }
  else if (spec.ColorSpace == "diverging")
  {
    color->SetColorSpaceToDiverging();
  }
  else if (spec.ColorSpace == "ciede2000")
  {
    color->SetColorSpaceToLabCIEDE2000();
  }
  else if (spec.ColorSpace == "step")
  {
    color->SetColorSpaceToStep();
  }
  color->SetHSVWrap(spec.HSVWrap);
  if (spec.LogScale)
  {
    color->SetScaleToLog10();
  }
  color->SetUseAboveRangeColor(spec.UseAboveRangeColor);
  color->SetAboveRangeColor(const_cast<double*>(spec.AboveRangeColor));
  color->SetUseBelowRangeColor(spec.UseBelowRangeColor);
  color->SetBelowRangeColor(const_cast<double*>(spec.BelowRangeColor));
  for (const auto& n : colour)
  {
    color->AddRGBPoint(x(n.X), n.V[0], n.V[1], n.V[2], n.Midpoint, n.Sharpness);
  }
  vtkNew<vtkPiecewiseFunction> scalarOpacity;
  for (const auto& n : opacity)
  {
    scalarOpacity->AddPoint(x(n.X), n.V[0], n.Midpoint, n.Sharpness);
  }
  scalarOpacity->SetUseLogScale(spec.LogScale);
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  property->SetColor(color);
  property->SetScalarOpacity(scalarOpacity);
  const double unit = unitDistance > 0 ? unitDistance
    : spec.UnitDistance > 0            ? spec.UnitDistance
                                       : fallbackUnitDistance;
  property->SetScalarOpacityUnitDistance(unit);
  property->ShadeOff();
  property->SetInterpolationTypeToLinear();
  std::ostringstream s;
  s << spec.Source;
  if (rescale)
  {
    s << " over [" << lo << ", " << hi << "]";
  }
  s << ", unit distance " << unit;
  summary = s.str();
  return property;
}
}
