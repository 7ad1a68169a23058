/**
 * @file ppiReference.h
 * @brief Exact emission-absorption rendering of a tetrahedral mesh on the CPU,
 * in double precision, VTK-free: the reference every GPU result is measured
 * against.
 *
 * Per pixel-centre ray: exact ray-tetrahedron intersection (barycentric
 * half-spaces), scalars at entry and exit, each segment split at every
 * transfer-function node it crosses, each piece integrated in closed form
 * (ppi::IntegrateSegment), pieces and cells composited front to back. Cells
 * with a NaN or infinite scalar are skipped, as the GPU mapper skips them.
 * Optional isosurfaces (ppi::Isosurfaces): where a segment's scalar crosses an
 * iso value, that surface's layer is composited in depth order between the
 * volume before and behind it.
 */
#ifndef ppiReference_h
#define ppiReference_h

#include "ppiIsosurface.h"
#include "ppiTransferFunction.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace ppi
{
/// Composite the exact integral of one linear-scalar segment (scalar sF at the
/// front, sB at the back, length D) behind what rgba already holds
/// (premultiplied, front to back). Splits at every node of tf in (sF, sB).
/// With surfaces: also at every iso value strictly between sF and sB, where
/// that surface's layer is composited, lit (when the surfaces' Lighting is
/// enabled) with `normal`, the cell's scalar gradient turned towards the
/// eye's side, and toEye, the cell's unit direction towards the eye
/// (ppi::ShadeSurface); SurfacesOnly composites the layers alone.
void CompositeSegment(const TransferFunction& tf, double sF, double sB, double D, double rgba[4],
  const Isosurfaces* surfaces = nullptr, const double normal[3] = nullptr,
  const double toEye[3] = nullptr);

/// ColourOpacity layout (two scalars, vtkVolumeProperty's dependent
/// components): the colour scalar goes from cF to cB along the segment, the
/// opacity scalar from oF to oB, both linearly. Splits it at every node of
/// colour in (cF, cB) and of opacity in (oF, oB), merged in ray order; on
/// each part colour (colour's r, g, b) and attenuation (opacity's tau) are
/// linear, and each part is integrated exactly, front to back.
void CompositeSegment2(const TransferFunction& colour, const TransferFunction& opacity, double cF,
  double cB, double oF, double oB, double D, double rgba[4]);

/// A thin layer of colour rgb and opacity alpha (an isosurface, a
/// translucent plane) composited behind what rgba already holds.
void CompositeLayer(const double rgb[3], double alpha, double rgba[4]);

/// RGBTau layout: colour and attenuation (r, g, b, tau) linear from front to
/// back, one exact step.
void CompositeLinear(
  const std::array<double, 4>& front, const std::array<double, 4>& back, double D, double rgba[4]);

/// What drives colour and attenuation at a point.
enum class Layout
{
  Scalar,        ///< one scalar (Scalars) through tf's colour and attenuation
  ColourOpacity, ///< colour from tf at Scalars, attenuation from the opacity function at Values
  RGBTau         ///< r, g, b, tau per point (Values, 4 per point), linear across the cell
};

struct Mesh
{
  const double* Points = nullptr; // xyz per point
  const int64_t* Tets = nullptr;  // 4 point ids per tetrahedron
  int64_t NumberOfTets = 0;
  const double* Scalars = nullptr;    // per point, or per tet if CellScalars (not RGBTau)
  bool CellScalars = false;           // Scalars and Values per tet: constant in each
  Layout Components = Layout::Scalar; // what drives colour and attenuation
  const double* Values = nullptr;     // ColourOpacity: 1 per point (tet); RGBTau: 4 per point (tet)
};

/// A translucent plane (another actor's surface, a slice): where a ray
/// crosses it, composited as one layer of this colour and opacity between the
/// volume in front and behind (the emission-absorption integral cut there).
struct Layer
{
  double Plane[4] = { 0, 0, 1, 0 }; // a x + b y + c z + d = 0, world coordinates
  double Colour[3] = { 1, 1, 1 };
  double Opacity = 0.5;
};

/// The pixel grid and camera: rays through pixel centres from the near plane
/// (NDC z = -1) to the far plane (z = +1); pixel (0,0) is the bottom left.
struct View
{
  double WorldToClip[16]; // row-major, x_clip = M x_world
  int Width = 0;
  int Height = 0;
  /// Optional window depth (0..1, Width*Height, row 0 at the bottom) of opaque
  /// geometry: each ray stops there. nullptr or 1: nothing opaque.
  const float* Depth = nullptr;
  /// Optional translucent planes, composited where rays through the volume
  /// cross them, in depth order with the volume (pixels no cell covers stay empty).
  const Layer* Layers = nullptr;
  int NumberOfLayers = 0;
};

/// Renders premultiplied RGBA (Width*Height*4 floats, row 0 at the bottom) over
/// a transparent black background. threads <= 0: all hardware threads. Each
/// ray composites each cell's whole segment in the order of the segments'
/// midpoints: the entry order wherever they are apart, a defined one where
/// inverted cells overlap.
/// surfaces (optional): isosurfaces of the point scalars, in the scalars'
/// coordinates as tf's nodes, their lights' directions in world coordinates
/// (Scalar layout only). opacity: the ColourOpacity layout's attenuation
/// function of Values (tf then gives the colour of Scalars).
void RenderExact(const Mesh& mesh, const TransferFunction& tf, const View& view,
  std::vector<float>& rgba, int threads = 0, const Isosurfaces* surfaces = nullptr,
  const TransferFunction* opacity = nullptr);
}

#endif
