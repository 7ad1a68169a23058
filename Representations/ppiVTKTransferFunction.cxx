#include "ppiVTKTransferFunction.h"

#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkPiecewiseFunction.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace ppi
{
namespace
{
// true if the function between nodes is not linear
bool HasShapedSegments(vtkColorTransferFunction* ctf, vtkPiecewiseFunction* pwf)
{
  double node[6];
  for (int i = 0; ctf && i < ctf->GetSize(); ++i)
  {
    ctf->GetNodeValue(i, node);
    if (node[4] != 0.5 || node[5] != 0.0)
    {
      return true;
    }
  }
  for (int i = 0; pwf && i < pwf->GetSize(); ++i)
  {
    pwf->GetNodeValue(i, node);
    if (node[2] != 0.5 || node[3] != 0.0)
    {
      return true;
    }
  }
  return false;
}
}

bool SelectScalars(vtkVolumeProperty* property, vtkDataArray* array, ScalarSelection& selection,
  std::string& error)
{
  selection = ScalarSelection();
  const int n = array->GetNumberOfComponents();
  vtkColorTransferFunction* ctf =
    property && property->GetColorChannels(0) == 3 ? property->GetRGBTransferFunction(0) : nullptr;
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
        error = "component " + std::to_string(selection.Component) + " of the colour function's "
          "VectorComponent is not in the array " + (array->GetName() ? array->GetName() : "") +
          " of " + std::to_string(n) + " components";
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

bool TransferFunctionFromProperty(vtkVolumeProperty* property, const double dataRange[2],
  Attenuation convention, int shapedSamples, TransferFunction& tf, std::string& error)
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
  const bool gray = property->GetColorChannels(0) == 1;
  vtkColorTransferFunction* ctf = gray ? nullptr : property->GetRGBTransferFunction(0);
  vtkPiecewiseFunction* gtf = gray ? property->GetGrayTransferFunction(0) : nullptr;
  vtkPiecewiseFunction* pwf = property->GetScalarOpacity(0);
  if (!pwf || pwf->GetSize() == 0)
  {
    return true; // no opacity: empty function, nothing is visible
  }
  std::set<double> xs;
  double node[6];
  for (int i = 0; ctf && i < ctf->GetSize(); ++i)
  {
    ctf->GetNodeValue(i, node);
    xs.insert(node[0]);
  }
  for (int i = 0; gtf && i < gtf->GetSize(); ++i)
  {
    gtf->GetNodeValue(i, node);
    xs.insert(node[0]);
  }
  for (int i = 0; i < pwf->GetSize(); ++i)
  {
    pwf->GetNodeValue(i, node);
    xs.insert(node[0]);
  }
  const bool clamped = pwf->GetClamping() && (!ctf || ctf->GetClamping()) && (!gtf || gtf->GetClamping());
  if (!clamped && dataRange && dataRange[0] <= dataRange[1])
  {
    // outside the nodes the function is zero: add the steps explicitly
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
  if (HasShapedSegments(ctf, pwf) || (gtf && HasShapedSegments(nullptr, gtf)))
  {
    const double lo = *xs.begin(), hi = *xs.rbegin();
    const int n = std::max(1, shapedSamples);
    for (int i = 0; i <= n; ++i)
    {
      xs.insert(lo + (hi - lo) * i / static_cast<double>(n));
    }
  }
  if (convention == Attenuation::Logarithmic && xs.size() > 1)
  {
    std::vector<double> base(xs.begin(), xs.end());
    for (size_t i = 0; i + 1 < base.size(); ++i)
    {
      for (int k = 1; k < LogarithmicSubdivisions; ++k)
      {
        xs.insert(base[i] + (base[i + 1] - base[i]) * k / LogarithmicSubdivisions);
      }
    }
  }
  for (double x : xs)
  {
    double rgb[3] = { 1, 1, 1 };
    if (ctf && ctf->GetSize() > 0)
    {
      ctf->GetColor(x, rgb);
    }
    else if (gtf && gtf->GetSize() > 0)
    {
      rgb[0] = rgb[1] = rgb[2] = gtf->GetValue(x);
    }
    const double opacity = std::min(1.0, std::max(0.0, pwf->GetValue(x)));
    tf.Nodes.push_back(x);
    const double tau = convention == Attenuation::Linear
      ? opacity / unit
      : (opacity >= 1.0 ? HUGE_VAL : -std::log1p(-opacity) / unit);
    tf.Values.push_back({ rgb[0], rgb[1], rgb[2], tau });
  }
  return true;
}
}
