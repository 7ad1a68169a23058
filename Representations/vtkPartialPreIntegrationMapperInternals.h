/**
 * @file vtkPartialPreIntegrationMapperInternals.h
 * @brief The private state of vtkPartialPreIntegrationMapper and one method
 * per phase of its Render(): what is uploaded and what it was built from, so
 * each phase redoes only the work that changed.
 */
#ifndef vtkPartialPreIntegrationMapperInternals_h
#define vtkPartialPreIntegrationMapperInternals_h

#include "vtkPartialPreIntegrationMapper.h"

#include "ppiGLFragmentLists.h"
#include "ppiGLTextureBuffer.h"
#include "ppiIsosurface.h"
#include "ppiSort.h"
#include "ppiTransferFunction.h"
#include "ppiVTKTransferFunction.h"

#include "vtkDataSetTriangleFilter.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkTextureObject.h"

#include <array>
#include <chrono>
#include <limits>
#include <memory>
#include <string>
#include <vector>

class vtkDataArray;
class vtkOpenGLRenderPass;
class vtkRenderer;
class vtkShaderProgram;
class vtkUnstructuredGrid;
class vtkVolume;
class vtkVolumeProperty;

class vtkPartialPreIntegrationMapper::Internals
{
public:
  using Mapper = vtkPartialPreIntegrationMapper;
  /// The most lights the isosurfaces are lit by (the shader's arrays).
  static constexpr int MaxLights = 8;

  /// Pixels by which each cell's footprint is moved out, so that the fragment
  /// shader's exact test decides which rays meet the cell, not the rasteriser
  /// (which snaps vertices to 1/256 pixel).
  static constexpr double CoverageMargin = 1.0 / 64.0;
  /// The most a corner moves for the margin, in multiples of the cell's own
  /// edges: a face seen nearly edge-on (narrower than margin / max) is widened
  /// by max times its width only.
  static constexpr double CoverageMaxMove = 4.0;

  /// What one frame draws: the camera, the image and the features it needs.
  struct Frame
  {
    bool Perspective = true;
    int ViewSize[2] = { 0, 0 }; // the renderer's tile
    int ViewOrigin[2] = { 0, 0 };
    int ImageSize[2] = { 0, 0 }; // the volume's image (ViewSize / SampleDistance)
    double SampleDistance = 1.0;
    vtkNew<vtkMatrix4x4> MCVC;    // re-centred model to view
    vtkMatrix4x4* VCDC = nullptr; // view to clip (the camera's)
    double NearPlaneVC[4] = { 0, 0, 0, 0 };
    double EyeVC[3] = { 0, 0, 0 };
    double EyeMC[4] = { 0, 0, 0, 1 };  // the eye (parallel: unused) in re-centred model coordinates
    double DirMC[4] = { 0, 0, -1, 0 }; // the direction of view there
    bool Split = false;
    bool Lists = false; // the pixels overlapping cells cover are sorted per pixel
    bool Opaque = false;
    bool NeedPsi = false;
    bool Surfaces = false;     // isosurfaces are drawn (some node is one, cells are split)
    bool SurfacesOnly = false; // ... alone (ISOSURFACE_BLEND)
    bool Shade = false;        // ... lit
    int LightCount = 0;
    float LightDirections[3 * MaxLights]; // view coordinates, unit
    float LightColours[3 * MaxLights];
    // inside VTK's dual depth peeling (translucent geometry with depth
    // peeling for volumes): the pass's stage (PeelStage), 0 outside
    int Peel = 0;
    vtkOpenGLRenderPass* PeelPass = nullptr;
    vtkVolume* Volume = nullptr;
  };

  /// vtkDualDepthPeelingPass's stages a volume is drawn in (the shader's PPI_PEEL_*).
  enum PeelStages
  {
    PEEL_NONE = 0,
    PEEL_INIT = 1,     ///< the volume in front of and behind all translucent layers
    PEEL_PEELING = 2,  ///< the volume between this peel's layers and the last's
    PEEL_BLENDING = 3, ///< the volume between the layers left, alpha-blended
  };
  /// The shaders' #define of a stage (empty for PEEL_NONE).
  static const char* PeelDefine(int stage);
  /// The stage pass is drawing volumes in (its volume shader replacements tell it), or PEEL_NONE.
  static int PeelStage(vtkOpenGLRenderPass* pass, Mapper* self, vtkVolume* volume);
  /// Visible translucent geometry other than volumes in the renderer.
  static bool HasTranslucentGeometry(vtkRenderer* renderer);
  /// One warning where translucent geometry is not ordered with the volume.
  void WarnTranslucentGeometry(Mapper* self, vtkRenderer* renderer, bool peeling, int stage);

  /// Wall time of each phase (Mapper::ProfilePhases), waiting for the GPU when asked.
  class Profile
  {
  public:
    explicit Profile(Mapper* self);
    void Phase(int phase, bool gl);

  private:
    Mapper* Self;
    std::chrono::steady_clock::time_point Start;
  };

  // Phases of Render(), in order. Each returns false when nothing can be drawn.
  vtkUnstructuredGrid* Tetrahedra(Mapper* self, vtkUnstructuredGrid* input);
  void UseWindow(vtkOpenGLRenderWindow* win);
  bool UpdateMesh(Mapper* self, vtkUnstructuredGrid* input, vtkOpenGLRenderWindow* win);
  bool UpdateScalars(Mapper* self, vtkDataArray* scalars, bool cellData,
    vtkVolumeProperty* property, bool force, bool& changed);
  bool UpdateIsosurfaces(Mapper* self, vtkVolumeProperty* property, bool& changed);
  bool UpdateTransferFunction(Mapper* self, vtkVolumeProperty* property, bool force, bool& changed);
  void Upload(
    Mapper* self, bool geometry, bool scalars, bool transferFunction, vtkDataArray* array);
  void UpdatePsiTable(Mapper* self, vtkOpenGLRenderWindow* win, Frame& frame);
  bool SetUpFrame(Mapper* self, vtkRenderer* renderer, vtkVolume* volume,
    vtkOpenGLRenderWindow* win, Frame& frame);
  void UpdateLights(Mapper* self, vtkRenderer* renderer, Frame& frame);
  void Sort(Mapper* self, const Frame& frame);
  void UpdatePieces(Mapper* self, Frame& frame);
  bool HasOpaqueGeometry(Mapper* self, vtkRenderer* renderer);
  bool ReadyProgram(Mapper* self, vtkOpenGLRenderWindow* win, const Frame& frame);
  void CopyOpaqueDepth(vtkOpenGLRenderWindow* win, const Frame& frame);
  void DrawCells(Mapper* self, vtkOpenGLRenderWindow* win, const Frame& frame, Profile& profile);
  void ListPass(Mapper* self, vtkOpenGLRenderWindow* win, int stage, int width, int height);
  void CompositeImage(vtkOpenGLRenderWindow* win, const Frame& frame);
  void CompositePeel(vtkOpenGLRenderWindow* win, const Frame& frame);
  void RecordFrame(Mapper* self, const Frame& frame);

  void Release(vtkWindow* win);
  size_t CPUMemoryBytes() const;

  // CPU copy of the mesh, re-centred on Center for float precision
  double Center[3] = { 0, 0, 0 };
  std::vector<float> Points;      // xyz + point scalar (in ValueFrame)
  std::vector<uint32_t> Tets;     // 4 point ids per drawn cell
  std::vector<float> CellScalars; // per drawn cell, when cell data (in ValueFrame)
  std::vector<float> Centroids;   // xyz per drawn cell
  std::vector<double> Spheres;    // circumcentre xyz, |c|^2 - r^2 per drawn cell
  std::vector<float> Planes;      // barycentric half-spaces, 16 per drawn cell
  std::vector<int32_t> Neighbors; // 4 per drawn cell, built on demand (topological sort)
  std::vector<uint32_t> PowerOrder;
  std::vector<vtkIdType> CellIds;   // input cell id per drawn cell
  std::vector<uint32_t> Order;      // drawn cells, back to front
  std::vector<uint32_t> PointNodes; // per point (or cell): ppi::NodeBrackets
  std::vector<uint32_t> CellNodes;  // per drawn cell: ppi::CellNodes
  std::vector<double> ScalarPlanes; // per drawn cell, when cut cells are split: ppi::ScalarPlanes
  std::vector<uint32_t> Pieces; // what is drawn, back to front: cell, interval (ppi::OrderPieces)
  // cells that overlap another (ppi::OverlappingCells; found on meshes with inverted cells,
  // TOPOLOGICAL), and their pieces: the pixels they cover are composited per pixel
  std::vector<uint8_t> Overlapping;
  size_t OverlapCount = 0;
  bool OverlapSearched = false; // since the mesh changed (the search waits for PerPixelOverlaps)
  bool ListEveryPixel = false;  // this order broke cycles or went without boundary pairs too
  std::vector<uint32_t> OverlapPieces;
  // what Order and Pieces were made for: reused while the view and the data stay the same
  // (NaN: nothing made yet; NaN never compares equal, no allocation per frame)
  std::array<double, 11> OrderKey = NoKey<11>();
  std::array<double, 2> PiecesKey = NoKey<2>();
  ppi::DepthSorter Sorter;
  vtkNew<vtkDataSetTriangleFilter> Tetrahedralize; // for inputs with other cells
  vtkMTimeType TetrahedralizedTime = 0;
  // whether the input is all tetrahedra (a pass over its cells: once per change)
  std::array<vtkMTimeType, 2> CellTypesKey = { 0, 0 };
  bool AllTetrahedra = false;
  vtkIdType NonFiniteScalars = 0;
  bool CellData = false;
  double ScalarRange[2] = { 0, 1 }; // of the finite values, in data units
  ppi::ScalarFrame ValueFrame;      // data units -> what float32 holds on the GPU
  ppi::ScalarSelection Selection;   // which value of each tuple
  // dependent components (Selection.Dependent): per point the opacity scalar
  // (2; in OpacityFrame) or r, g, b, tau (4), uploaded beside the points; of
  // cell data, r, g, b, tau per drawn cell (constant in it) for both
  std::vector<float> PointValues;
  std::vector<double> CellColourOpacity; // 2 dependent components of cell data: per drawn cell
  double OpacityRange[2] = { 0, 1 };
  ppi::ScalarFrame OpacityFrame;
  vtkDataArray* Scalars = nullptr; // this render's array (the RGBA of 4 dependent components)
  std::string ReportedScalarError; // the last unusable selection reported

  // what the uploaded state was built from
  vtkMTimeType GeometryTime = 0;
  vtkMTimeType ScalarTime = 0;
  vtkDataArray* ScalarArray = nullptr;
  vtkMTimeType TransferFunctionTime = 0;
  double UnitDistance = -1;
  int Channels = 0;
  vtkVolumeProperty* Property = nullptr;
  int Convention = -1;
  ppi::TransferFunction TF;        // what the GPU integrates (and the reference)
  ppi::TransferFunction OpacityTF; // 2 dependent components: the opacity's, TF the colour's
  bool NeedsSplit = false;         // some node strictly inside some cell's scalar range
  size_t SplitPieces = 0;          // the pieces the cells would be split into
  bool ConstantTau = false;        // one attenuation everywhere
  int TransferFunctionSamples = 0;
  int PsiTextureSize = 0;
  vtkOpenGLRenderWindow* Context = nullptr;

  // isosurfaces: those asked for (values in ValueFrame), and the nodes that are one
  ppi::Isosurfaces Surfaces;
  int SurfaceNodes = 0;         // nodes that carry a surface
  int ReportedNaNIsoValues = 0; // the NaN iso values last warned about
  bool WarnedCellDataSurfaces = false;
  bool WarnedLights = false;
  std::vector<ppi::Light> Lights; // this frame's, view coordinates

  ppi::GLFragmentLists Lists;
  vtkNew<vtkTextureObject> ListMask; // 1 where a pixel keeps a list (R8, the volume image's size)
  size_t ListCapacity = 0; // fragments the lists were last grown to hold
  ppi::GLTextureBuffer OverlapPieceTB, PointTB, TetTB, PieceTB, CellScalarTB, NodePositionTB, NodeValueTB,
    NodeSurfaceTB, PointValueTB, OpacityPositionTB, OpacityValueTB;
  std::vector<float> NodePositions, NodeValues;       // the key nodes (and iso values), as uploaded
  std::vector<float> OpacityPositions, OpacityValues; // 2 dependent components: the opacity's
  std::vector<float>
    NodeSurfaces; // per node: rgb, opacity of its isosurface (0: none); empty without
  vtkNew<vtkTextureObject> PsiTexture;
  vtkNew<vtkTextureObject> DepthTexture; // opaque geometry's depth, this viewport
  int DepthSize[2] = { 0, 0 };
  bool WarnedMultisample = false;
  bool WarnedTranslucentGeometry = false; // translucent geometry drawn unordered, warned
  bool WarnedListOverflow = false;        // per-pixel lists too long, warned
  bool WarnedPeelBlending = false;        // layers beyond the peels alpha-blended, warned
  vtkNew<vtkOpenGLFramebufferObject> Framebuffer;
  int FramebufferSize[2] = { 0, 0 };
  // inside a peel: the segments' parts behind (0) and in front of (1) the peel's layers
  vtkNew<vtkOpenGLFramebufferObject> PeelFramebuffer;
  int PeelFramebufferSize[2] = { 0, 0 };
  std::unique_ptr<vtkOpenGLQuadHelper> PeelComposite[4]; // per stage (PeelStages)
  vtkNew<vtkOpenGLVertexArrayObject> VAO;
  vtkShaderProgram* Program = nullptr;
  std::string ProgramKey;
  std::unique_ptr<vtkOpenGLQuadHelper> Composite;

private:
  template <size_t N>
  static std::array<double, N> NoKey()
  {
    std::array<double, N> key;
    key.fill(std::numeric_limits<double>::quiet_NaN());
    return key;
  }
};

#endif
