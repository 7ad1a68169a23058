/**
 * @class   vtkPartialPreIntegrationMapper
 * @brief   Projected-tetrahedra volume mapper with partial pre-integration.
 *
 * Renders the tetrahedra of a vtkUnstructuredGrid by cell projection. The mesh
 * is uploaded once; per frame the CPU only orders the cells back to front and
 * uploads that order (4 bytes per cell). A geometry shader projects each cell
 * (emitting its exit faces) and the fragment shader computes the exact,
 * perspective-correct ray segment through it (front scalar, back scalar,
 * length), looks up colour and attenuation in a float transfer-function
 * texture and evaluates the volume rendering integral for linearly varying
 * colour and attenuation with the Psi table of Moreland & Angel (2004),
 * indexed by u = 1 - 1/sqrt(1 + tau D) so the whole domain [0, inf) fits.
 * Fragments are blended (premultiplied, back to front) into a float buffer
 * that is then composited over the renderer's image.
 *
 * Attenuation is tau = opacity / ScalarOpacityUnitDistance, as in VTK's
 * unstructured-grid mappers. The first component of the selected scalars is
 * used, with point or cell data.
 *
 * Why a vtkOpenGLProjectedTetrahedraMapper: it is the projected-tetrahedra
 * mapper of VTK's OpenGL backend, so code that asks for one (ParaView's
 * unstructured-grid volume representation, IsSupported checks) takes this
 * class in its place. Of its superclass it uses the input and scalar
 * selection (SetScalarMode, SelectScalarArray) only: the visibility sort
 * (Get/SetVisibilitySort), UseFloatingPointFrameBuffer (the buffer here is
 * always float) and its shaders are not used.
 *
 * Settings out of their range are clamped to it (vtkSetClampMacro), for every
 * setting.
 *
 * @sa vtkOpenGLProjectedTetrahedraMapper vtkUnstructuredGridPartialPreIntegration
 */
#ifndef vtkPartialPreIntegrationMapper_h
#define vtkPartialPreIntegrationMapper_h

#include "vtkOpenGLProjectedTetrahedraMapper.h"
#include "vtkPartialPreIntegrationModule.h" // for export macro

class vtkFloatArray;
class vtkIdTypeArray;

class VTKPARTIALPREINTEGRATION_EXPORT vtkPartialPreIntegrationMapper
  : public vtkOpenGLProjectedTetrahedraMapper
{
public:
  static vtkPartialPreIntegrationMapper* New();
  vtkTypeMacro(vtkPartialPreIntegrationMapper, vtkOpenGLProjectedTetrahedraMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Copies every setting of another vtkPartialPreIntegrationMapper (those
   * PrintSelf prints, the scalar mode and array, the blend mode): a second
   * mapper that draws like this one (the ParaView representation's volume
   * LOD). Not the input, and nothing of the last render.
   */
  void ShallowCopy(vtkAbstractMapper* mapper) override;

  enum IntegrationModes
  {
    AVERAGE = 0,                 ///< Shirley-Tuchman average colour and attenuation
    PARTIAL_PRE_INTEGRATION = 1, ///< linear colour and attenuation, Psi from the table
    EXACT = 2,                   ///< linear colour and attenuation, Psi in closed form
  };

  enum DepthSortModes
  {
    CENTROID = 0,       ///< distance of the cell centre (VTK's vtkCellCenterDepthSort)
    POWER_DISTANCE = 1, ///< power distance of the circumsphere: exact for Delaunay meshes
    TOPOLOGICAL = 2,    ///< face adjacency (MPVO) and boundary faces: exact unless cells overlap
  };

  enum AttenuationConventions
  {
    LINEAR = 0,      ///< tau = opacity / unit distance (VTK's unstructured-grid mappers)
    LOGARITHMIC = 1, ///< tau = -ln(1 - opacity) / unit distance (image volume rendering)
  };

  ///@{
  /**
   * How each ray segment is integrated. Default: PARTIAL_PRE_INTEGRATION
   * (Psi from the table); EXACT evaluates Psi in closed form per fragment
   * (erfcx/Dawson in float, no table): the accuracy ceiling of the GPU path;
   * AVERAGE is the Shirley-Tuchman approximation of VTK's mapper.
   */
  vtkSetClampMacro(IntegrationMode, int, AVERAGE, EXACT);
  vtkGetMacro(IntegrationMode, int);
  void SetIntegrationModeToAverage() { this->SetIntegrationMode(AVERAGE); }
  void SetIntegrationModeToPartialPreIntegration()
  {
    this->SetIntegrationMode(PARTIAL_PRE_INTEGRATION);
  }
  void SetIntegrationModeToExact() { this->SetIntegrationMode(EXACT); }
  ///@}

  ///@{
  /**
   * Each segment is integrated between the colour and opacity nodes it
   * crosses, separately: exact for piecewise-linear transfer functions (up to
   * the table error). Only nodes where the function bends by more than 1/2048
   * in colour or 1e-3 (relative) in attenuation count (ppi::KeyNodes). On
   * (default): a cell that such nodes cut is drawn once per interval between
   * them (ppi::OrderPieces), while the pieces number at most
   * MaximumPiecesPerCell per cell on average; beyond that, and with this
   * off, each cell is drawn once and the fragment shader integrates the parts
   * of its segment between the nodes front to back (a loop over the nodes
   * the segment crosses). Isosurfaces always split. In AVERAGE mode neither:
   * the average of the function at the segment's two ends.
   */
  vtkSetMacro(SplitAtTransferFunctionNodes, bool);
  vtkGetMacro(SplitAtTransferFunctionNodes, bool);
  vtkBooleanMacro(SplitAtTransferFunctionNodes, bool);
  ///@}

  ///@{
  /**
   * The pieces per cell (total pieces / cells) above which cut cells are not
   * split but integrated node by node in the fragment shader (see
   * SplitAtTransferFunctionNodes). Default 2.5, measured on llvmpipe
   * (Benchmarks/bench_split.py: at 2 pieces a cell the loop costs 8-17% more,
   * from 3.3 on 25-51% less); 0: never split.
   */
  vtkSetClampMacro(MaximumPiecesPerCell, double, 0.0, 1.0e9);
  vtkGetMacro(MaximumPiecesPerCell, double);
  ///@}

  ///@{
  /**
   * How cells are ordered back to front each frame. TOPOLOGICAL (default, see
   * below) refines POWER_DISTANCE, which sorts (an LSD radix sort on 32-bit keys) by
   * |c - eye|^2 - r^2 of each cell's circumsphere, a correct visibility order
   * for Delaunay meshes (Edelsbrunner 1989) that also accounts for cell size;
   * CENTROID sorts by the distance of the cell centre, as VTK does.
   * TOPOLOGICAL draws a cell only after every neighbour behind it through a
   * shared face (MPVO, Williams 1992) and, on a non-convex mesh, after every
   * cell whose boundary face a ray re-enters the mesh through behind one it
   * left through; the centroid order (power distance on non-convex Delaunay
   * meshes) decides the rest: exact for any mesh with an acyclic order whose
   * cells do not overlap (inverted cells), convex or not; it costs a
   * heap-ordered pass per frame (n log n), and on a non-convex mesh the
   * pairing of its boundary faces (docs/visibility-order.md).
   */
  vtkSetClampMacro(DepthSortMode, int, CENTROID, TOPOLOGICAL);
  vtkGetMacro(DepthSortMode, int);
  void SetDepthSortModeToCentroid() { this->SetDepthSortMode(CENTROID); }
  void SetDepthSortModeToPowerDistance() { this->SetDepthSortMode(POWER_DISTANCE); }
  void SetDepthSortModeToTopological() { this->SetDepthSortMode(TOPOLOGICAL); }
  /// Cycles the last TOPOLOGICAL sort had to break (0: the order is exact).
  vtkGetMacro(LastSortCycles, vtkIdType);
  ///@}

  ///@{
  /**
   * Where cells overlap (a deformed mesh: inverted cells, walls pushed through
   * each other), no order of whole cells composites every ray as the
   * reference does, by the segments' midpoints. With PerPixelOverlaps on
   * (default) and the TOPOLOGICAL order, a mesh with inverted cells is
   * searched once for the cells that overlap another, and each frame the
   * pixels they cover keep a list of their fragments (OpenGL 4.3 storage
   * buffers), composited per pixel in that order: exact there too, at the
   * cost of memory (32 bytes a fragment on those pixels) and a second draw of
   * the overlapping cells. Without storage buffers, or inside depth peeling,
   * the order alone.
   */
  vtkSetMacro(PerPixelOverlaps, bool);
  vtkGetMacro(PerPixelOverlaps, bool);
  vtkBooleanMacro(PerPixelOverlaps, bool);
  /// Cells found to overlap another (0: none, or not searched: no inverted cells, another order).
  vtkGetMacro(LastRenderOverlappingCells, vtkIdType);
  /// Fragments the last render sorted per pixel (0: none), and those of them left out (more
  /// than one storage block holds, warned once; 0 expected).
  vtkGetMacro(LastRenderListFragments, vtkIdType);
  vtkGetMacro(LastRenderListOverflow, vtkIdType);
  ///@}

  ///@{
  /**
   * How opacity becomes attenuation: LINEAR (default, tau = opacity / unit
   * distance, as VTK's unstructured-grid mappers) or LOGARITHMIC
   * (tau = -ln(1 - opacity) / unit distance, what image volume rendering
   * implies, so one transfer function looks the same on image data; opacity 1
   * is opaque).
   */
  vtkSetClampMacro(AttenuationConvention, int, LINEAR, LOGARITHMIC);
  vtkGetMacro(AttenuationConvention, int);
  void SetAttenuationConventionToLinear() { this->SetAttenuationConvention(LINEAR); }
  void SetAttenuationConventionToLogarithmic() { this->SetAttenuationConvention(LOGARITHMIC); }
  ///@}

  ///@{
  /**
   * Size N of the N x N Psi table (float texture, N^2 * 4 bytes). Between 2
   * and 4096; default 512 (largest interpolation error 6.4e-5 in Psi).
   */
  vtkSetClampMacro(PsiTableSize, int, 2, 4096);
  vtkGetMacro(PsiTableSize, int);
  ///@}

  ///@{
  /**
   * The transfer function reaches the GPU as its nodes (float scalar, RGB and
   * attenuation per node), evaluated exactly. A function with non-default
   * midpoint or sharpness is not piecewise linear; it is sampled at this many
   * intervals instead (1024 to 65536, default 4096), as is the reference.
   */
  vtkSetClampMacro(TransferFunctionSize, int, 1024, 65536);
  vtkGetMacro(TransferFunctionSize, int);
  ///@}

  ///@{
  /**
   * Isosurfaces of the rendered scalar, drawn inside the volume, exactly and
   * in depth order, with no polygons: the values are the volume property's
   * GetIsoSurfaceValues(). In a tetrahedron the scalar is linear, so each
   * isosurface is a plane polygon inside the cell; every iso value is a node
   * that cuts the cells it crosses into pieces (as transfer-function nodes
   * do), and the piece above the value composites the surface layer where
   * its ray segment meets it: the volume in front, the surface, the volume
   * behind. Off by default (then nothing is drawn differently). With
   * isosurfaces, cells are split at nodes whatever
   * SplitAtTransferFunctionNodes and the integration mode say.
   *
   * The surface's colour is the colour function at the value; its opacity
   * IsosurfaceOpacity (default 0.5; a negative value: the scalar opacity
   * function at the value). With the property's Shade on, the surfaces are
   * lit (Phong, as VTK lights polygons: the property's ambient, diffuse,
   * specular and specular power, white specular colour, two-sided) by the
   * renderer's switched-on lights taken as directional lights (a positional
   * light lights from its position towards its focal point, with no
   * attenuation or cone; up to 8 lights), flat per cell: the normal is the
   * cell's scalar gradient (constant over a tetrahedron), the view direction
   * that from the cell's centroid, so each cell's polygon has one colour,
   * computed once per piece. The volume itself stays unlit.
   *
   * The blend mode vtkVolumeMapper::ISOSURFACE_BLEND (SetBlendMode(5)) draws
   * the surfaces alone, with or without IsosurfacesInVolume. Values outside
   * the scalars' range draw nothing; NaN values are ignored (one warning).
   * Cell scalars have no isosurfaces inside cells: none are drawn (one
   * warning).
   */
  vtkSetMacro(IsosurfacesInVolume, bool);
  vtkGetMacro(IsosurfacesInVolume, bool);
  vtkBooleanMacro(IsosurfacesInVolume, bool);
  vtkSetClampMacro(IsosurfaceOpacity, double, -1.0, 1.0);
  vtkGetMacro(IsosurfaceOpacity, double);
  /// The number of isosurfaces the last render drew (0: the feature was off or had no usable
  /// value).
  vtkGetMacro(LastRenderIsosurfaces, int);
  /// The number of lights the last render lit the isosurfaces with (0: unlit or no surfaces).
  vtkGetMacro(LastRenderLights, int);
  ///@}

  void Render(vtkRenderer* renderer, vtkVolume* volume) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;
  bool IsSupported(vtkRenderWindow* window) override;

  /**
   * Translucent geometry (other actors with opacity below 1) is composited in
   * depth order with the volume, per pixel, by VTK's dual depth peeling with
   * depth peeling for volumes on (vtkRenderer::UseDepthPeeling and
   * UseDepthPeelingForVolumes; ParaView's views have both on): VTK then
   * draws the volume inside its peels, and each time the mapper integrates
   * the parts of its segments in front of and behind the peel's layers
   * (the depth ranges the pass gives the GPU ray caster), so the layers cut
   * the segments. Without it VTK draws the volume over the translucent
   * geometry, and the mapper warns once. Should the pass be in a stage the
   * mapper does not know (another VTK), this turns depth peeling for volumes
   * off for the renderer with one warning and returns true (that frame draws
   * no volume); Render() calls it.
   */
  bool AvoidDepthPeelingForVolumes(vtkRenderer* renderer);

  /**
   * Copies the volume-only image of the last render (premultiplied float
   * RGBA, width*height tuples, row 0 at the bottom) into rgba. Makes the
   * window's context current. Returns false if there is no such image (the last
   * render drew nothing: bad input, an empty grid).
   */
  bool GetLastImage(vtkRenderWindow* window, vtkFloatArray* rgba);
  ///@{
  /// Size of the image GetLastImage returns.
  vtkGetVector2Macro(LastImageSize, int);
  ///@}

  /**
   * The input cell ids in the order of the last render, back to front (cells
   * of zero volume are not drawn). For tests of the visibility order.
   */
  void GetLastCellOrder(vtkIdTypeArray* ids);

  /// Bytes of GPU memory held by this mapper's buffers and textures.
  vtkGetMacro(GPUMemoryBytes, vtkIdType);
  /// Bytes of CPU memory held by this mapper (its copy of the mesh, the
  /// sort's and the pieces' buffers; not the input).
  vtkIdType GetCPUMemoryBytes() const;
  /// Number of cells drawn in the last render (non-degenerate tetrahedra).
  vtkGetMacro(NumberOfCellsRendered, vtkIdType);
  /// Number of primitives drawn in the last render: one per cell, plus one
  /// per extra interval of the cells that transfer-function nodes cut (split).
  vtkGetMacro(NumberOfPiecesRendered, vtkIdType);

  ///@{
  /**
   * Image sample distance: the volume is rendered at 1/distance of the
   * viewport's resolution in each direction and magnified (bilinear) when
   * composited; 1 (the default) renders every pixel. The fragment work, which
   * dominates large images, falls with its square. Interactive renders (the
   * window's desired update rate at least InteractiveUpdateRate, as VTK's
   * interactors set it while the mouse moves) use InteractiveImageSampleDistance
   * (default 2: a quarter of the pixels; 1 turns the trade off). The
   * integral along each ray stays exact; only the image is coarser. Still
   * renders (VTK's default rate, ParaView's still renders) are unaffected.
   */
  vtkSetClampMacro(ImageSampleDistance, double, 1.0, 16.0);
  vtkGetMacro(ImageSampleDistance, double);
  vtkSetClampMacro(InteractiveImageSampleDistance, double, 1.0, 16.0);
  vtkGetMacro(InteractiveImageSampleDistance, double);
  vtkSetClampMacro(InteractiveUpdateRate, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(InteractiveUpdateRate, double);
  /// The sample distance the last render used.
  vtkGetMacro(LastImageSampleDistance, double);
  ///@}

  /// The phases of a render, in the order they run (GetLastFrameProfile's indices).
  enum ProfilePhases
  {
    PROFILE_PREPARE = 0,   ///< what changed: mesh, scalars, transfer function, uploads
    PROFILE_SORT = 1,      ///< visibility order
    PROFILE_PIECES = 2,    ///< pieces of the cells that nodes cut, and their upload
    PROFILE_DRAW = 3,      ///< drawing the cells (geometry and fragment shaders)
    PROFILE_COMPOSITE = 4, ///< compositing the volume over the renderer's image
    NUMBER_OF_PROFILE_PHASES = 5
  };

  ///@{
  /**
   * Frame profile: with ProfileFrames on, each render waits for the GPU after
   * each of its phases (which costs a little) and records their wall times in
   * seconds, indexed by ProfilePhases. Off: all 0.
   */
  vtkSetMacro(ProfileFrames, bool);
  vtkGetMacro(ProfileFrames, bool);
  vtkBooleanMacro(ProfileFrames, bool);
  vtkGetVectorMacro(LastFrameProfile, double, 5);
  ///@}

  ///@{
  /**
   * What the last render needed (its shader features) and how often each GPU
   * object was (re)built since construction: for tests of "only the work the
   * scene requires" and "nothing rebuilt that did not change".
   */
  vtkGetMacro(LastRenderSplit, bool);
  vtkGetMacro(LastRenderConstantAttenuation, bool);
  vtkGetMacro(LastRenderCellScalars, bool);
  vtkGetMacro(LastRenderOpaqueDepth, bool);
  vtkGetMacro(GeometryUploadCount, int);
  vtkGetMacro(ScalarUploadCount, int);
  vtkGetMacro(TransferFunctionUploadCount, int);
  vtkGetMacro(PsiTableUploadCount, int);
  vtkGetMacro(ShaderBuildCount, int);
  /// Visibility sorts done: a render of an unchanged view of unchanged cells reuses the order.
  vtkGetMacro(SortCount, int);
  ///@}

protected:
  vtkPartialPreIntegrationMapper();
  ~vtkPartialPreIntegrationMapper() override;

  int IntegrationMode = PARTIAL_PRE_INTEGRATION;
  bool SplitAtTransferFunctionNodes = true;
  int DepthSortMode = TOPOLOGICAL;
  vtkIdType LastSortCycles = 0;
  bool PerPixelOverlaps = true;
  vtkIdType LastRenderOverlappingCells = 0;
  vtkIdType LastRenderListFragments = 0;
  vtkIdType LastRenderListOverflow = 0;
  int AttenuationConvention = LINEAR;
  bool IsosurfacesInVolume = false;
  double IsosurfaceOpacity = 0.5;
  int LastRenderIsosurfaces = 0;
  int LastRenderLights = 0;
  bool LastRenderSplit = false;
  bool LastRenderConstantAttenuation = false;
  bool LastRenderCellScalars = false;
  bool LastRenderOpaqueDepth = false;
  int GeometryUploadCount = 0;
  int ScalarUploadCount = 0;
  int TransferFunctionUploadCount = 0;
  int PsiTableUploadCount = 0;
  int ShaderBuildCount = 0;
  int SortCount = 0;
  int PsiTableSize = 512;
  int TransferFunctionSize = 4096;
  double MaximumPiecesPerCell = 2.5;
  int LastImageSize[2] = { 0, 0 };
  vtkIdType GPUMemoryBytes = 0;
  vtkIdType NumberOfCellsRendered = 0;
  vtkIdType NumberOfPiecesRendered = 0;
  double ImageSampleDistance = 1.0;
  double InteractiveImageSampleDistance = 2.0;
  double InteractiveUpdateRate = 1.0;
  double LastImageSampleDistance = 1.0;
  bool ProfileFrames = false;
  double LastFrameProfile[NUMBER_OF_PROFILE_PHASES] = { 0, 0, 0, 0, 0 };

private:
  vtkPartialPreIntegrationMapper(const vtkPartialPreIntegrationMapper&) = delete;
  void operator=(const vtkPartialPreIntegrationMapper&) = delete;

  class Internals;
  Internals* Impl;
};

#endif
