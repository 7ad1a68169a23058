#include "ppiIsosurface.h"

#include <algorithm>
#include <cmath>

namespace ppi
{
std::array<double, 3> ShadeSurface(const Shading& shading, const std::array<double, 3>& rgb,
  const double normal[3], const double toEye[3])
{
  if (!shading.Enabled)
  {
    return rgb;
  }
  double n[3] = { normal[0], normal[1], normal[2] };
  const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  double diffuse[3] = { 0, 0, 0 }, specular[3] = { 0, 0, 0 };
  if (length > 0)
  {
    for (double& c : n)
    {
      c /= length;
    }
    for (const Light& light : shading.Lights)
    {
      const double* L = light.Direction.data();
      const double nl = n[0] * L[0] + n[1] * L[1] + n[2] * L[2];
      const double d = std::max(0.0, -nl);
      if (!(d > 0))
      {
        continue;
      }
      double rv = 0;
      for (int c = 0; c < 3; ++c)
      {
        rv += (L[c] - 2.0 * nl * n[c]) * toEye[c];
      }
      const double s = rv > 0 ? std::pow(rv, shading.SpecularPower) : 0.0; // 0^0 = 0
      for (int c = 0; c < 3; ++c)
      {
        diffuse[c] += d * light.Colour[c];
        specular[c] += s * light.Colour[c];
      }
    }
  }
  std::array<double, 3> out;
  for (int c = 0; c < 3; ++c)
  {
    const double v = shading.Ambient * rgb[c] + shading.Diffuse * rgb[c] * diffuse[c] +
      shading.Specular * specular[c];
    out[c] = std::min(1.0, std::max(0.0, v));
  }
  return out;
}
}
