#include "ppiVTKTransferFunction.h"

#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <vector>

namespace ppi
{
bool SelectScalars(
  vtkVolumeProperty* property, vtkDataArray* array, ScalarSelection& selection, std::string& error)
{
  selection = ScalarSelection();
  const int n = array->GetNumberOfComponents();
  vtkColorTransferFunction* ctf =
    property && property->GetColorChannels(0) == 3 ? property->GetRGBTransferFunction(0) : nullptr;
  const std::string name = array->GetName() ? array->GetName() : "";
  if (n > 1 && property && !property->GetIndependentComponents())
  {
    // VTK maps 2 dependent components to colour (0) and opacity (1), 4 to RGBA
    if (n != 2 && n != 4)
    {
      error = "dependent components (vtkVolumeProperty IndependentComponents off; in ParaView "
              "Map Scalars off or Multi Components Mapping) need 2 components (colour, opacity) "
              "or 4 (RGBA): the array " +
        name + " has " + std::to_string(n) +
        ". Turn IndependentComponents on (in ParaView: Map Scalars on, Multi Components "
        "Mapping off) to render its magnitude or one component";
      return false;
    }
    if (n == 4 && array->GetDataType() != VTK_UNSIGNED_CHAR && array->GetDataType() != VTK_FLOAT)
    {
      error = "direct RGBA (4 dependent components) must be an unsigned char (0..255) or a float "
              "(0..1) array: the array " +
        name + " is " + array->GetDataTypeAsString();
      return false;
    }
    selection.Dependent = n;
    return true;
  }
  if (n == 1 || !ctf)
  {
    return true;
  }
  switch (ctf->GetVectorMode())
  {
    case vtkScalarsToColors::MAGNITUDE:
      selection.Magnitude = true;
      return true;
    case vtkScalarsToColors::COMPONENT:
      selection.Component = ctf->GetVectorComponent();
      if (selection.Component < 0 || selection.Component >= n)
      {
        error = "component " + std::to_string(selection.Component) +
          " (the colour function's VectorComponent) is not in the array " + name + " of " +
          std::to_string(n) + " components";
        return false;
      }
      return true;
    default:
      error = "the colour function's VectorMode RGBCOLORS (direct colours) is not supported "
              "for volumes; use MAGNITUDE or COMPONENT";
      return false;
  }
}

void ScalarValues(vtkDataArray* array, const ScalarSelection& selection,
  const std::vector<vtkIdType>* ids, std::vector<double>& values)
{
  const size_t count = ids ? ids->size() : static_cast<size_t>(array->GetNumberOfTuples());
  const int n = array->GetNumberOfComponents();
  values.resize(count);
  for (size_t k = 0; k < count; ++k)
  {
    const vtkIdType i = ids ? (*ids)[k] : static_cast<vtkIdType>(k);
    if (selection.Magnitude)
    {
      double sum = 0.0;
      for (int c = 0; c < n; ++c)
      {
        const double v = array->GetComponent(i, c);
        sum += v * v;
      }
      values[k] = std::sqrt(sum);
    }
    else
    {
      values[k] = array->GetComponent(i, selection.Component);
    }
  }
}

void RGBTauValues(vtkDataArray* array, double unitDistance, Attenuation convention,
  std::vector<double>& values, const std::vector<vtkIdType>* ids)
{
  const size_t count = ids ? ids->size() : static_cast<size_t>(array->GetNumberOfTuples());
  const double scale = array->GetDataType() == VTK_UNSIGNED_CHAR ? 1.0 / 255.0 : 1.0;
  values.resize(4 * count);
  for (size_t i = 0; i < count; ++i)
  {
    for (int c = 0; c < 4; ++c)
    {
      const double v = scale * array->GetComponent(ids ? (*ids)[i] : static_cast<vtkIdType>(i), c);
      const double clamped = std::isnan(v) ? v : std::min(1.0, std::max(0.0, v));
      values[4 * i + c] = c < 3 || std::isnan(clamped)
        ? clamped
        : std::min(TauFromOpacity(clamped, unitDistance, convention), MaximumTau);
    }
  }
}

namespace
{
using Sample = std::array<double, 4>; // r, g, b, opacity

// The property's own colour and opacity at x.
struct PropertyFunction
{
  vtkColorTransferFunction* Color = nullptr; // or
  vtkPiecewiseFunction* Gray = nullptr;
  vtkPiecewiseFunction* Opacity = nullptr;
  bool LogScale = false; // bisect in log10(x)
  // Lab/CIEDE2000: VTK finds the shortest path between two node colours on
  // every GetTable call (about 0.1 s), GetColor included, so between nodes
  // the colour comes from one table of TableSamples + 1 entries per interval
  // (GetTable over the interval), linear between entries in the colour
  // function's parameter
  static constexpr int TableSamples = 1 << 14;
  bool Tabulated = false;
  bool ColourLog = false;
  std::vector<double> ColourNodes;
  mutable std::map<size_t, std::vector<double>> Tables;

  void SetColor(vtkColorTransferFunction* color)
  {
    this->Color = color;
    this->Tabulated = color && color->GetColorSpace() == VTK_CTF_LAB_CIEDE2000;
    this->ColourLog = color && color->GetScale() == VTK_CTF_LOG10 && color->GetRange()[0] > 0;
    double node[6];
    for (int i = 0; this->Tabulated && i < color->GetSize(); ++i)
    {
      color->GetNodeValue(i, node);
      this->ColourNodes.push_back(node[0]);
    }
  }

  // The colour function's own parameter, in which VTK's GetTable spaces its
  // entries: log10(x) on a log scale.
  double ColourParameter(double x) const { return this->ColourLog ? std::log10(x) : x; }

  bool TableColour(double x, double rgb[3]) const
  {
    const std::vector<double>& nodes = this->ColourNodes;
    if (nodes.size() < 2 || !(x > nodes.front() && x < nodes.back()) ||
      std::binary_search(nodes.begin(), nodes.end(), x))
    {
      return false;
    }
    const size_t j = std::upper_bound(nodes.begin(), nodes.end(), x) - nodes.begin();
    const double a = nodes[j - 1], b = nodes[j];
    std::vector<double>& table = this->Tables[j];
    if (table.empty())
    {
      table.resize(3 * (TableSamples + 1));
      this->Color->GetTable(a, b, TableSamples + 1, table.data());
    }
    const double t = (this->ColourParameter(x) - this->ColourParameter(a)) /
      (this->ColourParameter(b) - this->ColourParameter(a)) * TableSamples;
    const int k = std::min(std::max(static_cast<int>(t), 0), TableSamples - 1);
    const double w = t - k;
    for (int c = 0; c < 3; ++c)
    {
      rgb[c] = (1 - w) * table[3 * k + c] + w * table[3 * (k + 1) + c];
    }
    return true;
  }

  // Calls visit(x) at each table entry strictly inside (a, b) (a and b within
  // one interval between colour nodes); false where there is no table. The
  // tabulated colour is linear between entries, so a line that is within
  // tolerance at a, b and all of these is within it on [a, b].
  template <typename Visit>
  bool ForEachTableEntry(double a, double b, Visit visit) const
  {
    const std::vector<double>& nodes = this->ColourNodes;
    if (!this->Tabulated || nodes.size() < 2 || !(a >= nodes.front() && b <= nodes.back()))
    {
      return false;
    }
    const size_t j = std::upper_bound(nodes.begin(), nodes.end(), a) - nodes.begin();
    if (j >= nodes.size() || b > nodes[j])
    {
      return false;
    }
    const double ua = this->ColourParameter(nodes[j - 1]), ub = this->ColourParameter(nodes[j]);
    const double step = (ub - ua) / TableSamples;
    const int first =
      std::max(1, static_cast<int>(std::floor((this->ColourParameter(a) - ua) / step)));
    for (int k = first; k < TableSamples; ++k)
    {
      const double v = ua + k * step;
      const double x = this->ColourLog ? std::pow(10.0, v) : v; // the entry's scalar
      if (x >= b)
      {
        break;
      }
      if (x > a && !visit(x))
      {
        break;
      }
    }
    return true;
  }

  Sample operator()(double x) const
  {
    Sample v = { 1, 1, 1, 0 };
    const bool tabulated = this->Tabulated && this->TableColour(x, v.data());
    if (!tabulated && this->Color && this->Color->GetSize() > 0)
    {
      // the base class's evaluation: the continuous function, also under the
      // bands of a vtkDiscretizableColorTransferFunction
      this->Color->vtkColorTransferFunction::GetColor(x, v.data());
    }
    else if (this->Gray && this->Gray->GetSize() > 0)
    {
      v[0] = v[1] = v[2] = this->Gray->GetValue(x);
    }
    v[3] = std::min(1.0, std::max(0.0, this->Opacity->GetValue(x)));
    return v;
  }

  double ToParameter(double x) const { return this->LogScale ? std::log10(x) : x; }
  double FromParameter(double u) const { return this->LogScale ? std::pow(10.0, u) : u; }
};

bool Straight(const Sample& fa, const Sample& fb, double w, const Sample& f)
{
  for (int c = 0; c < 3; ++c)
  {
    if (!(std::fabs(f[c] - ((1 - w) * fa[c] + w * fb[c])) <= SampleColourTolerance))
    {
      return false;
    }
  }
  const double big = std::max({ fa[3], fb[3], f[3] });
  return std::fabs(f[3] - ((1 - w) * fa[3] + w * fb[3])) <= SampleOpacityTolerance * big;
}

// Appends the nodes in (a, b] that make the function piecewise linear within
// tolerance on [a, b]; the straight line is in x, the bisection in the
// function's parameter (log10 x with a log scale).
void Refine(const PropertyFunction& f, double a, const Sample& fa, double b, const Sample& fb,
  double minWidth, std::vector<std::pair<double, Sample>>& out)
{
  const double ua = f.ToParameter(a), ub = f.ToParameter(b);
  bool straight = true;
  for (int k = 1; k < 8 && straight; ++k)
  {
    const double x = f.FromParameter(ua + (ub - ua) * k / 8.0);
    straight = Straight(fa, fb, (x - a) / (b - a), f(x));
  }
  if (straight)
  {
    // a tabulated colour: a staircase (VTK rounds it to 8 bits) whose treads
    // can all lie on a line through the 7 points above; every entry decides
    f.ForEachTableEntry(a, b,
      [&](double x)
      {
        straight = Straight(fa, fb, (x - a) / (b - a), f(x));
        return straight;
      });
  }
  const double um = 0.5 * (ua + ub);
  const double m = f.FromParameter(um);
  if (straight || !(m > a && m < b))
  {
    out.emplace_back(b, fb);
    return;
  }
  if (!(ub - ua > minWidth) &&
    f.ForEachTableEntry(a, b,
      [&](double x)
      {
        out.emplace_back(x, f(x));
        return true;
      }))
  {
    // a tabulated colour still bent at the finest step: its own entries
    // (exact: it is linear between them)
    out.emplace_back(b, fb);
    return;
  }
  if (!(ub - ua > minWidth))
  {
    // still bent at the finest step: a jump (a step colour space, sharpness 1,
    // a range colour). Find it to double precision and keep it as a jump: the
    // last x on the left's side and the next double after it.
    double lo = a, hi = b;
    Sample flo = fa;
    for (int k = 0; k < 200 && std::nextafter(lo, hi) < hi; ++k)
    {
      const double x = 0.5 * (lo + hi);
      const Sample fx = f(x);
      double left = 0, right = 0;
      for (int c = 0; c < 4; ++c)
      {
        left = std::max(left, std::fabs(fx[c] - fa[c]));
        right = std::max(right, std::fabs(fx[c] - fb[c]));
      }
      if (left <= right)
      {
        lo = x;
        flo = fx;
      }
      else
      {
        hi = x;
      }
    }
    if (lo > a)
    {
      out.emplace_back(lo, flo);
    }
    if (hi < b)
    {
      out.emplace_back(hi, f(hi));
    }
    out.emplace_back(b, fb);
    return;
  }
  const Sample fm = f(m);
  Refine(f, a, fa, m, fm, minWidth, out);
  Refine(f, m, fm, b, fb, minWidth, out);
}
}

bool TransferFunctionFromProperty(vtkVolumeProperty* property, const double dataRange[2],
  Attenuation convention, int maxSamples, TransferFunction& tf, std::string& error, Part part)
{
  tf.Nodes.clear();
  tf.Values.clear();
  if (!property)
  {
    error = "no volume property";
    return false;
  }
  const double unit = property->GetScalarOpacityUnitDistance(0);
  if (!(unit > 0) || !std::isfinite(unit))
  {
    error = "ScalarOpacityUnitDistance must be positive and finite";
    return false;
  }
  PropertyFunction f;
  const bool gray = property->GetColorChannels(0) == 1;
  const bool colour = part != Part::Opacity;
  f.SetColor(gray || !colour ? nullptr : property->GetRGBTransferFunction(0));
  f.Gray = gray && colour ? property->GetGrayTransferFunction(0) : nullptr;
  f.Opacity = property->GetScalarOpacity(0);
  if (!f.Opacity || f.Opacity->GetSize() == 0)
  {
    return true; // no opacity: empty function, nothing is visible
  }
  vtkNew<vtkPiecewiseFunction> none; // the colour alone: attenuation 0, no opacity nodes
  if (part == Part::Colour)
  {
    none->AddPoint(0.0, 0.0);
    f.Opacity = none;
  }
  std::set<double> xs;
  double node[6];
  for (int i = 0; f.Color && i < f.Color->GetSize(); ++i)
  {
    f.Color->GetNodeValue(i, node);
    xs.insert(node[0]);
  }
  for (vtkPiecewiseFunction* pwf : { f.Gray, part == Part::Colour ? nullptr : f.Opacity })
  {
    for (int i = 0; pwf && i < pwf->GetSize(); ++i)
    {
      pwf->GetNodeValue(i, node);
      xs.insert(node[0]);
    }
  }
  if (xs.empty())
  {
    xs.insert(0.0); // the colour alone, with no colour nodes: constant
  }
  // outside the nodes the function is constant unless clamping is off (zero
  // there) or above/below-range colours are used: add those steps explicitly
  const bool clamped = f.Opacity->GetClamping() && (!f.Color || f.Color->GetClamping()) &&
    (!f.Gray || f.Gray->GetClamping());
  const bool rangeColours =
    f.Color && (f.Color->GetUseAboveRangeColor() || f.Color->GetUseBelowRangeColor());
  if ((!clamped || rangeColours) && dataRange && dataRange[0] <= dataRange[1])
  {
    const double lo = *xs.begin(), hi = *xs.rbegin();
    if (dataRange[0] < lo)
    {
      xs.insert(dataRange[0]);
      xs.insert(std::nextafter(lo, -HUGE_VAL));
    }
    if (dataRange[1] > hi)
    {
      xs.insert(dataRange[1]);
      xs.insert(std::nextafter(hi, HUGE_VAL));
    }
  }
  f.LogScale = f.Color && f.Color->GetScale() == VTK_CTF_LOG10 && *xs.begin() > 0;
  const double minWidth =
    (f.ToParameter(*xs.rbegin()) - f.ToParameter(*xs.begin())) / std::max(1, maxSamples);
  std::vector<std::pair<double, Sample>> samples;
  for (auto it = xs.begin(); it != xs.end(); ++it)
  {
    if (it == xs.begin())
    {
      samples.emplace_back(*it, f(*it));
      continue;
    }
    const std::pair<double, Sample> a = samples.back();
    Refine(f, a.first, a.second, *it, f(*it), minWidth, samples);
  }
  if (convention == Attenuation::Logarithmic && samples.size() > 1)
  {
    // tau = -ln(1 - opacity) is not linear where the opacity is: sub-nodes
    std::vector<std::pair<double, Sample>> fine;
    for (size_t i = 0; i + 1 < samples.size(); ++i)
    {
      const double a = samples[i].first, b = samples[i + 1].first;
      fine.push_back(samples[i]);
      for (int k = 1; k < LogarithmicSubdivisions; ++k)
      {
        const double x = a + (b - a) * k / LogarithmicSubdivisions;
        if (x > a && x < b)
        {
          fine.emplace_back(x, f(x));
        }
      }
    }
    fine.push_back(samples.back());
    samples.swap(fine);
  }
  for (const auto& s : samples)
  {
    const double tau = TauFromOpacity(s.second[3], unit, convention);
    tf.Nodes.push_back(s.first);
    tf.Values.push_back({ s.second[0], s.second[1], s.second[2], tau });
  }
  return true;
}
}
