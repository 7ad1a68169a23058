#include "ppiRenderTransferFunction.h"

#include "vtkColorTransferFunction.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtk_jsoncpp.h"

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
      { { 0, { 0, 0, 0 } }, { 0.4, { 0.9, 0, 0 } }, { 0.8, { 1, 0.9, 0 } },
        { 1, { 1, 1, 1 } } },
      { { 0, { 0.0 } }, { 1, { 1.0 } } }, "rgb" },
    { "grayscale", "black to white, opacity 0 -> 1",
      { { 0, { 0, 0, 0 } }, { 1, { 1, 1, 1 } } }, { { 0, { 0.0 } }, { 1, { 1.0 } } }, "rgb" },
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
  error = "unknown preset '" + name + "' (presets: " + known + ")";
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
  Json::CharReaderBuilder builder;
  builder["collectComments"] = false;
  std::string parseErrors;
  if (!Json::parseFromStream(builder, in, &root, &parseErrors))
  {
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
    error = "bad JSON in " + file + ": " + one;
    return false;
  }
  auto fail = [&](const std::string& why) {
    error = "bad transfer function " + file + ": " + why;
    return false;
  };
  if (!root.isObject())
  {
    return fail("the file must hold one JSON object");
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
    if (cs != "rgb" && cs != "lab" && cs != "hsv" && cs != "diverging")
    {
      return fail("\"color_space\" must be rgb, lab, hsv or diverging");
    }
    spec.ColorSpace = cs;
  }
  return true;
}

vtkSmartPointer<vtkVolumeProperty> MakeVolumeProperty(const TransferFunctionSpec& spec,
  const double dataRange[2], const double* tfRange, double unitDistance,
  double fallbackUnitDistance, std::string& summary)
{
  double lo = 0, hi = 1;
  if (spec.Normalized)
  {
    const double* r = spec.HasRange ? spec.Range : tfRange ? tfRange : dataRange;
    lo = r[0];
    hi = r[1] > r[0] ? r[1] : r[0] + 1; // constant data: any width
  }
  auto x = [&](double v) { return spec.Normalized ? lo + v * (hi - lo) : v; };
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
  for (const auto& n : spec.Color)
  {
    color->AddRGBPoint(x(n.X), n.V[0], n.V[1], n.V[2]);
  }
  vtkNew<vtkPiecewiseFunction> opacity;
  for (const auto& n : spec.Opacity)
  {
    opacity->AddPoint(x(n.X), n.V[0]);
  }
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  const double unit = unitDistance > 0 ? unitDistance
    : spec.UnitDistance > 0            ? spec.UnitDistance
                                       : fallbackUnitDistance;
  property->SetScalarOpacityUnitDistance(unit);
  property->ShadeOff();
  property->SetInterpolationTypeToLinear();
  std::ostringstream s;
  s << spec.Source;
  if (spec.Normalized)
  {
    s << " over [" << lo << ", " << hi << "]";
  }
  s << ", unit distance " << unit;
  summary = s.str();
  return property;
}
}
