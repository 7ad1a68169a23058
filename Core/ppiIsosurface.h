/**
 * @file ppiIsosurface.h
 * @brief Isosurfaces of the volume's own scalar, drawn inside the volume,
 * VTK-free: the surfaces (values, colour and opacity), how they are lit, and
 * the lit colour of a surface point. The mapper and the exact reference both
 * use these; the fragment shader mirrors ShadeSurface.
 *
 * In a tetrahedron the scalar is linear, so an isosurface is a plane polygon
 * inside the cell and a ray segment through the cell crosses it at most once
 * (the scalar is monotonic along the segment). Each crossing composites one
 * surface layer, of the surface's colour and opacity, in depth order with the
 * volume before and behind it.
 */
#ifndef ppiIsosurface_h
#define ppiIsosurface_h

#include <array>
#include <vector>

namespace ppi
{
/// A directional light: the direction its light travels (unit length) and its
/// colour (diffuse colour times intensity).
struct Light
{
  std::array<double, 3> Direction = { { 0.0, 0.0, -1.0 } };
  std::array<double, 3> Colour = { { 1.0, 1.0, 1.0 } };
  bool operator==(const Light& o) const
  {
    return this->Direction == o.Direction && this->Colour == o.Colour;
  }
};

/**
 * How the surfaces are lit: Phong, as VTK lights polygons, with the cell's
 * scalar gradient as the normal (constant over a tetrahedron). Disabled: the
 * surface colour as it is.
 */
struct Shading
{
  bool Enabled = false;
  double Ambient = 0.1;
  double Diffuse = 0.7;
  double Specular = 0.2;
  double SpecularPower = 10.0;
  std::vector<Light> Lights;
};

/**
 * The lit colour of a surface of colour rgb with normal `normal` (any
 * length, turned towards the side the eye is on) seen from direction toEye
 * (unit length, towards the eye): with n the unit normal and, per light, L
 * its direction, d = max(0, -n.L) and R = L - 2 (n.L) n,
 *
 *   clamp(Ambient rgb + Diffuse rgb sum d C_L + Specular sum [d > 0] max(0, R.toEye)^SpecularPower
 * C_L, 0, 1)
 *
 * per channel (specular colour white; 0^0 = 0). A zero normal gives the
 * ambient term. Disabled shading returns rgb. The surfaces are shaded flat,
 * once per cell: the normal is the cell's scalar gradient, toEye the
 * direction from the cell's centroid (perspective; parallel: against the
 * direction of view).
 */
std::array<double, 3> ShadeSurface(const Shading& shading, const std::array<double, 3>& rgb,
  const double normal[3], const double toEye[3]);

/**
 * The isosurfaces to draw: Values sorted, distinct and finite (in the frame
 * the scalars are integrated in), each with the colour and opacity (not
 * premultiplied) of its surface layer. SurfacesOnly: the volume between them
 * contributes nothing (VTK's ISOSURFACE_BLEND).
 */
struct Isosurfaces
{
  std::vector<double> Values;
  std::vector<std::array<double, 4>> Colours; // r, g, b, opacity
  bool SurfacesOnly = false;
  Shading Lighting;
  bool Empty() const { return this->Values.empty(); }
};
}

#endif
