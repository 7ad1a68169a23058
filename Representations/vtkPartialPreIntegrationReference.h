/**
 * @class   vtkPartialPreIntegrationReference
 * @brief   Exact CPU reference image of a tetrahedral grid (double precision).
 *
 * For the pixel-centre ray of a vtkCamera through a width x height image,
 * computes the emission-absorption integral exactly: ray-tetrahedron
 * intersection, scalars at entry and exit, every segment split at each colour
 * and opacity node, Psi in closed form, front-to-back compositing. Rays start
 * at the near clipping plane, as the GPU mapper's do. It uses the same maths
 * core and the same transfer-function conversion as
 * vtkPartialPreIntegrationMapper, so the two differ only by the GPU's
 * approximations (table, float, rasterisation).
 */
#ifndef vtkPartialPreIntegrationReference_h
#define vtkPartialPreIntegrationReference_h

#include "vtkObject.h"
#include "vtkPartialPreIntegrationModule.h" // for export macro

#include <vector> // TranslucentPlanes

class vtkCamera;
class vtkFloatArray;
class vtkLightCollection;
class vtkUnstructuredGrid;
class vtkVolumeProperty;

class VTKPARTIALPREINTEGRATION_EXPORT vtkPartialPreIntegrationReference : public vtkObject
{
public:
  static vtkPartialPreIntegrationReference* New();
  vtkTypeMacro(vtkPartialPreIntegrationReference, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Scalars to integrate: the named array (point data first, then cell data),
  /// or the active point scalars, else the active cell scalars, when empty.
  vtkSetStringMacro(ArrayName);
  vtkGetStringMacro(ArrayName);
  ///@}

  ///@{
  /// Attenuation convention, as vtkPartialPreIntegrationMapper's: 0 linear
  /// (tau = opacity / unit distance, default), 1 logarithmic (-ln(1 - opacity)).
  vtkSetClampMacro(AttenuationConvention, int, 0, 1);
  vtkGetMacro(AttenuationConvention, int);
  ///@}

  ///@{
  /**
   * Isosurfaces, as vtkPartialPreIntegrationMapper's settings of the same
   * names: IsosurfacesInVolume (default off) composites a surface layer where
   * a ray crosses each of the property's iso values; IsosurfaceOpacity
   * (default 0.5; negative: the scalar opacity function at the value);
   * BlendMode vtkVolumeMapper::ISOSURFACE_BLEND (5) draws the surfaces alone,
   * whatever IsosurfacesInVolume says. With the property's Shade on, the
   * surfaces are lit by Lights (their transformed positions and focal points,
   * as after a render), or by a headlight (white, intensity 1, along the
   * camera's direction of projection) when Lights is nullptr.
   */
  vtkSetMacro(IsosurfacesInVolume, bool);
  vtkGetMacro(IsosurfacesInVolume, bool);
  vtkBooleanMacro(IsosurfacesInVolume, bool);
  vtkSetClampMacro(IsosurfaceOpacity, double, -1.0, 1.0);
  vtkGetMacro(IsosurfaceOpacity, double);
  vtkSetMacro(BlendMode, int);
  vtkGetMacro(BlendMode, int);
  void SetLights(vtkLightCollection* lights);
  vtkLightCollection* GetLights() { return this->Lights; }
  ///@}

  ///@{
  /// Worker threads; 0 (default) uses every hardware thread.
  vtkSetClampMacro(NumberOfThreads, int, 0, 1024);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  ///@{
  /**
   * Optional depth of opaque geometry: width*height window depth values (0..1,
   * as vtkRenderWindow::GetZbufferData returns them, row 0 at the bottom).
   * Each ray stops at that depth; 1 means nothing opaque. nullptr: none.
   */
  void SetOpaqueDepth(vtkFloatArray* depth);
  vtkFloatArray* GetOpaqueDepth() { return this->OpaqueDepth; }
  ///@}

  ///@{
  /**
   * Translucent planes a x + b y + c z + d = 0 (world coordinates) of colour
   * (r, g, b) and the given opacity, as an unlit translucent actor draws
   * them: composited where each ray through the volume crosses them, in depth
   * order with the volume's segments (cut there). Pixels no cell covers are
   * left empty.
   */
  void AddTranslucentPlane(
    double a, double b, double c, double d, double r, double g, double bl, double opacity);
  void RemoveAllTranslucentPlanes();
  int GetNumberOfTranslucentPlanes() const
  {
    return static_cast<int>(this->TranslucentPlanes.size() / 8);
  }
  ///@}

  /**
   * Renders premultiplied RGBA (width*height tuples, row 0 at the bottom,
   * transparent black background) into rgba. Returns false with an error for
   * bad input.
   */
  bool Render(vtkUnstructuredGrid* input, vtkVolumeProperty* property, vtkCamera* camera, int width,
    int height, vtkFloatArray* rgba);

protected:
  vtkPartialPreIntegrationReference() = default;
  ~vtkPartialPreIntegrationReference() override;

  char* ArrayName = nullptr;
  vtkFloatArray* OpaqueDepth = nullptr;
  int NumberOfThreads = 0;
  int AttenuationConvention = 0;
  bool IsosurfacesInVolume = false;
  double IsosurfaceOpacity = 0.5;
  int BlendMode = 0;
  vtkLightCollection* Lights = nullptr;
  std::vector<double> TranslucentPlanes; // 8 per plane: a, b, c, d, r, g, b, opacity

private:
  vtkPartialPreIntegrationReference(const vtkPartialPreIntegrationReference&) = delete;
  void operator=(const vtkPartialPreIntegrationReference&) = delete;
};

#endif
