#include "ppiVTKIsosurfaces.h"

#include "vtkColorTransferFunction.h"
#include "vtkContourValues.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMatrix4x4.h"
#include "vtkPiecewiseFunction.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>

namespace ppi
{
int IsosurfacesFromProperty(vtkVolumeProperty* property, double opacity, const double dataRange[2],
  const ScalarFrame& frame, Isosurfaces& surfaces)
{
  surfaces.Values.clear();
  surfaces.Colours.clear();
  vtkContourValues* contours = property->GetIsoSurfaceValues();
  std::vector<double> values;
  int nan = 0;
  for (int i = 0; i < contours->GetNumberOfContours(); ++i)
  {
    const double v = contours->GetValue(i);
    nan += std::isnan(v);
    if (v > dataRange[0] && v < dataRange[1]) // false for NaN and the infinities
    {
      values.push_back(v);
    }
  }
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
  vtkColorTransferFunction* color =
    property->GetColorChannels(0) == 3 ? property->GetRGBTransferFunction(0) : nullptr;
  vtkPiecewiseFunction* gray =
    property->GetColorChannels(0) == 1 ? property->GetGrayTransferFunction(0) : nullptr;
  vtkPiecewiseFunction* scalarOpacity = property->GetScalarOpacity(0);
  for (const double v : values)
  {
    std::array<double, 4> c = { { 1, 1, 1, 0 } };
    if (color && color->GetSize() > 0)
    {
      // as ppiVTKTransferFunction evaluates the volume's colour: the continuous
      // function, also under the bands of a vtkDiscretizableColorTransferFunction
      color->vtkColorTransferFunction::GetColor(v, c.data());
    }
    else if (gray && gray->GetSize() > 0)
    {
      c[0] = c[1] = c[2] = gray->GetValue(v);
    }
    c[3] = opacity >= 0 ? opacity : (scalarOpacity ? scalarOpacity->GetValue(v) : 0.0);
    c[3] = std::min(1.0, std::max(0.0, c[3]));
    surfaces.Values.push_back(frame(v));
    surfaces.Colours.push_back(c);
  }
  Shading& shading = surfaces.Lighting;
  shading.Enabled = property->GetShade(0) != 0;
  shading.Ambient = property->GetAmbient(0);
  shading.Diffuse = property->GetDiffuse(0);
  shading.Specular = property->GetSpecular(0);
  shading.SpecularPower = property->GetSpecularPower(0);
  shading.Lights.clear();
  return nan;
}

int LightsFromCollection(
  vtkLightCollection* lights, const vtkMatrix4x4* toCoordinates, std::vector<Light>& out)
{
  out.clear();
  int positional = 0;
  if (!lights)
  {
    return 0;
  }
  vtkCollectionSimpleIterator it;
  lights->InitTraversal(it);
  while (vtkLight* light = lights->GetNextLight(it))
  {
    if (!light->GetSwitch() || !(light->GetIntensity() > 0))
    {
      continue;
    }
    positional += light->GetPositional() != 0;
    double p[3], f[3], d[3];
    light->GetTransformedPosition(p);
    light->GetTransformedFocalPoint(f);
    for (int c = 0; c < 3; ++c)
    {
      d[c] = f[c] - p[c];
    }
    Light l;
    for (int r = 0; r < 3; ++r)
    {
      l.Direction[r] = toCoordinates ? toCoordinates->GetElement(r, 0) * d[0] +
          toCoordinates->GetElement(r, 1) * d[1] + toCoordinates->GetElement(r, 2) * d[2]
                                     : d[r];
    }
    const double length = std::sqrt(l.Direction[0] * l.Direction[0] +
      l.Direction[1] * l.Direction[1] + l.Direction[2] * l.Direction[2]);
    if (!(length > 0))
    {
      continue; // no direction: lights nothing
    }
    double colour[3];
    light->GetDiffuseColor(colour);
    for (int c = 0; c < 3; ++c)
    {
      l.Direction[c] /= length;
      l.Colour[c] = colour[c] * light->GetIntensity();
    }
    out.push_back(l);
  }
  return positional;
}
}
