#include "vtkPartialPreIntegrationMapper.h"

#include "ppiPsi.h"
#include "ppiSort.h"
#include "ppiTetra.h"
#include "ppiVTKTransferFunction.h"

#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellType.h"
#include "vtkColorTransferFunction.h"
#include "vtkPiecewiseFunction.h"
#include "vtkDataArray.h"
#include "vtkDataSetTriangleFilter.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkPoints.h"
#include "vtkPropCollection.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtkTextureUnitManager.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtk_glew.h"

#include "ppiCompositeFS.h"
#include "ppiTetraFS.h"
#include "ppiTetraGS.h"
#include "ppiTetraVS.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace
{
// A texture buffer over a buffer object (raw GL: integer formats are needed).
struct TextureBuffer
{
  vtkNew<vtkOpenGLBufferObject> Buffer;
  GLuint Texture = 0;
  int Unit = -1;
  size_t Bytes = 0;

  template <typename T>
  void Upload(const std::vector<T>& data, GLenum format)
  {
    const std::vector<T> one(4, T(0)); // GL wants a non-empty buffer
    const std::vector<T>& src = data.empty() ? one : data;
    this->Buffer->Upload(src, vtkOpenGLBufferObject::TextureBuffer);
    this->Bytes = src.size() * sizeof(T);
    if (!this->Texture)
    {
      glGenTextures(1, &this->Texture);
    }
    glBindTexture(GL_TEXTURE_BUFFER, this->Texture);
    glTexBuffer(GL_TEXTURE_BUFFER, format, this->Buffer->GetHandle());
    glBindTexture(GL_TEXTURE_BUFFER, 0);
  }
  void Activate(vtkOpenGLRenderWindow* win)
  {
    this->Unit = win->GetTextureUnitManager()->Allocate();
    win->GetState()->vtkglActiveTexture(GL_TEXTURE0 + this->Unit);
    glBindTexture(GL_TEXTURE_BUFFER, this->Texture);
  }
  void Deactivate(vtkOpenGLRenderWindow* win)
  {
    if (this->Unit >= 0)
    {
      win->GetState()->vtkglActiveTexture(GL_TEXTURE0 + this->Unit);
      glBindTexture(GL_TEXTURE_BUFFER, 0);
      win->GetTextureUnitManager()->Free(this->Unit);
      this->Unit = -1;
    }
  }
  void Release()
  {
    if (this->Texture)
    {
      glDeleteTextures(1, &this->Texture);
      this->Texture = 0;
    }
    this->Buffer->ReleaseGraphicsResources();
    this->Bytes = 0;
  }
};

template <size_t N>
std::array<double, N> NoKey()
{
  std::array<double, N> key;
  key.fill(std::numeric_limits<double>::quiet_NaN());
  return key;
}

// column-major float copy of a row-major VTK matrix, as glUniformMatrix4fv wants
void ToGL(const vtkMatrix4x4* m, float out[16])
{
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      out[4 * c + r] = static_cast<float>(m->GetElement(r, c));
    }
  }
}
}

class vtkPartialPreIntegrationMapper::Internals
{
public:
  // CPU copy of the mesh, re-centred on Center for float precision
  double Center[3] = { 0, 0, 0 };
  std::vector<float> Points;         // xyz + point scalar
  std::vector<uint32_t> Tets;        // 4 point ids per drawn cell
  std::vector<float> CellScalars;    // per drawn cell, when cell data
  std::vector<float> Centroids;      // xyz per drawn cell
  std::vector<double> Spheres;       // circumcentre xyz, |c|^2 - r^2 per drawn cell
  std::vector<float> Planes;         // barycentric half-spaces, 16 per drawn cell (topological sort)
  std::vector<int32_t> Neighbors;    // 4 per drawn cell, built on demand
  std::vector<uint32_t> PowerOrder;
  std::vector<vtkIdType> CellIds;    // input cell id per drawn cell
  std::vector<uint32_t> Order;       // drawn cells, back to front
  std::vector<uint32_t> CellNodes;   // per drawn cell: first node > its min scalar, first >= its max
  std::vector<uint32_t> Pieces;      // what is drawn, back to front: cell, interval (ppi::OrderPieces)
  // what Order and Pieces were made for: reused while the view and the data stay the same
  // (NaN: nothing made yet; NaN never compares equal, no allocation per frame)
  std::array<double, 10> OrderKey = NoKey<10>();
  std::array<double, 2> PiecesKey = NoKey<2>();
  ppi::DepthSorter Sorter;
  vtkNew<vtkDataSetTriangleFilter> Tetrahedralize; // for inputs with other cells
  vtkMTimeType TetrahedralizedTime = 0;
  vtkIdType NonFiniteScalars = 0;
  bool CellData = false;
  double ScalarRange[2] = { 0, 1 };

  // what the uploaded state was built from
  vtkMTimeType GeometryTime = 0;
  vtkMTimeType ScalarTime = 0;
  vtkDataArray* ScalarArray = nullptr;
  vtkMTimeType MapperTime = 0;
  vtkMTimeType TransferFunctionTime = 0;
  double UnitDistance = -1;
  int Channels = 0;
  vtkVolumeProperty* Property = nullptr;
  int Convention = -1;
  ppi::TransferFunction TF;      // what the GPU integrates (and the reference)
  bool NeedsSplit = false;       // some node strictly inside some cell's scalar range
  bool ConstantTau = false;      // one attenuation everywhere
  int TransferFunctionSamples = 0;
  int PsiTextureSize = 0;
  vtkOpenGLRenderWindow* Context = nullptr;
  bool Valid = false;

  TextureBuffer PointTB, TetTB, PieceTB, CellScalarTB, NodePositionTB, NodeValueTB;
  std::vector<float> NodePositions, NodeValues; // the transfer function's nodes, as uploaded
  std::vector<uint32_t> PointNodes; // per point (or cell): first node > s, first node >= s
  vtkNew<vtkTextureObject> PsiTexture;
  vtkNew<vtkTextureObject> DepthTexture; // opaque geometry's depth, this viewport
  int DepthSize[2] = { 0, 0 };
  bool WarnedMultisample = false;
  vtkNew<vtkOpenGLFramebufferObject> Framebuffer;
  int FramebufferSize[2] = { 0, 0 };
  vtkNew<vtkOpenGLVertexArrayObject> VAO;
  vtkShaderProgram* Program = nullptr;
  std::string ProgramKey;
  std::unique_ptr<vtkOpenGLQuadHelper> Composite;

  void Release(vtkWindow* win)
  {
    if (this->Context)
    {
      this->PointTB.Release();
      this->TetTB.Release();
      this->PieceTB.Release();
      this->CellScalarTB.Release();
      this->NodePositionTB.Release();
      this->NodeValueTB.Release();
    }
    this->PsiTexture->ReleaseGraphicsResources(win);
    this->DepthTexture->ReleaseGraphicsResources(win);
    this->DepthSize[0] = this->DepthSize[1] = 0;
    this->Framebuffer->ReleaseGraphicsResources(win);
    this->VAO->ReleaseGraphicsResources();
    this->Composite.reset();
    this->Program = nullptr;
    this->ProgramKey.clear();
    this->FramebufferSize[0] = this->FramebufferSize[1] = 0;
    this->GeometryTime = this->ScalarTime = this->TransferFunctionTime = 0;
    this->ScalarArray = nullptr;
    this->Property = nullptr;
    this->Convention = -1;
    this->PsiTextureSize = 0;
    this->Context = nullptr;
    this->OrderKey = NoKey<10>();
    this->PiecesKey = NoKey<2>();
  }
};

vtkStandardNewMacro(vtkPartialPreIntegrationMapper);

vtkPartialPreIntegrationMapper::vtkPartialPreIntegrationMapper()
  : Impl(new Internals)
{
}

vtkPartialPreIntegrationMapper::~vtkPartialPreIntegrationMapper()
{
  delete this->Impl;
}

void vtkPartialPreIntegrationMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const char* modes[] = { "Average", "PartialPreIntegration", "Exact" };
  os << indent << "IntegrationMode: " << modes[this->IntegrationMode] << "\n";
  os << indent << "SplitAtTransferFunctionNodes: " << this->SplitAtTransferFunctionNodes << "\n";
  os << indent << "AttenuationConvention: "
     << (this->AttenuationConvention == LINEAR ? "Linear" : "Logarithmic") << "\n";
  os << indent << "PsiTableSize: " << this->PsiTableSize << "\n";
  const char* sorts[] = { "Centroid", "PowerDistance", "Topological" };
  os << indent << "DepthSortMode: " << sorts[this->DepthSortMode] << "\n";
  os << indent << "TransferFunctionSize: " << this->TransferFunctionSize << "\n";
  os << indent << "GPUMemoryBytes: " << this->GPUMemoryBytes << "\n";
  os << indent << "NumberOfCellsRendered: " << this->NumberOfCellsRendered << "\n";
  os << indent << "Uploads: geometry " << this->GeometryUploadCount << ", scalars "
     << this->ScalarUploadCount << ", transfer function " << this->TransferFunctionUploadCount
     << ", Psi table " << this->PsiTableUploadCount << "; shader builds " << this->ShaderBuildCount
     << "\n";
}

void vtkPartialPreIntegrationMapper::SetPsiTableSize(int n)
{
  if (n < 2 || n > 4096)
  {
    vtkErrorMacro("PsiTableSize must be in [2, 4096], got " << n << "; keeping "
                                                             << this->PsiTableSize);
    return;
  }
  if (n != this->PsiTableSize)
  {
    this->PsiTableSize = n;
    this->Modified();
  }
}

bool vtkPartialPreIntegrationMapper::IsSupported(vtkRenderWindow* window)
{
  vtkOpenGLRenderWindow* win = vtkOpenGLRenderWindow::SafeDownCast(window);
  if (!win)
  {
    return false;
  }
  // GLSL 1.50 with geometry shaders, texture buffers and float render targets
  // are all part of OpenGL 3.2 core, which VTK's OpenGL2 backend requires.
  return true;
}

void vtkPartialPreIntegrationMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Impl->Release(window);
  this->Superclass::ReleaseGraphicsResources(window);
}

bool vtkPartialPreIntegrationMapper::GetLastImage(vtkRenderWindow* window, vtkFloatArray* rgba)
{
  vtkOpenGLRenderWindow* win = vtkOpenGLRenderWindow::SafeDownCast(window);
  Internals& I = *this->Impl;
  if (!win || !rgba || win != I.Context || this->LastImageSize[0] <= 0)
  {
    return false;
  }
  win->MakeCurrent();
  const int w = this->LastImageSize[0], h = this->LastImageSize[1];
  rgba->SetNumberOfComponents(4);
  rgba->SetNumberOfTuples(static_cast<vtkIdType>(w) * h);
  vtkOpenGLState* ostate = win->GetState();
  ostate->PushFramebufferBindings();
  I.Framebuffer->Bind(GL_READ_FRAMEBUFFER);
  I.Framebuffer->ActivateReadBuffer(0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, rgba->GetPointer(0));
  ostate->PopFramebufferBindings();
  return true;
}

vtkIdType vtkPartialPreIntegrationMapper::GetCPUMemoryBytes() const
{
  const Internals& I = *this->Impl;
  size_t bytes = I.Sorter.MemoryBytes();
  for (const std::vector<float>* v : { &I.Points, &I.CellScalars, &I.Centroids, &I.Planes,
         &I.NodePositions, &I.NodeValues })
  {
    bytes += 4 * v->capacity();
  }
  for (const std::vector<uint32_t>* v : { &I.Tets, &I.PowerOrder, &I.Order, &I.CellNodes,
         &I.Pieces, &I.PointNodes })
  {
    bytes += 4 * v->capacity();
  }
  bytes += 4 * I.Neighbors.capacity() + 8 * I.Spheres.capacity() +
    sizeof(vtkIdType) * I.CellIds.capacity();
  return static_cast<vtkIdType>(bytes);
}

void vtkPartialPreIntegrationMapper::GetLastCellOrder(vtkIdTypeArray* ids)
{
  const Internals& I = *this->Impl;
  ids->SetNumberOfComponents(1);
  ids->SetNumberOfTuples(static_cast<vtkIdType>(I.Order.size()));
  for (size_t k = 0; k < I.Order.size(); ++k)
  {
    ids->SetValue(static_cast<vtkIdType>(k), I.CellIds[I.Order[k]]);
  }
}

void vtkPartialPreIntegrationMapper::Render(vtkRenderer* renderer, vtkVolume* volume)
{
  Internals& I = *this->Impl;
  this->NumberOfCellsRendered = 0;
  vtkOpenGLRenderWindow* win = vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow());
  if (!win)
  {
    vtkErrorMacro("vtkPartialPreIntegrationMapper needs an OpenGL render window");
    return;
  }
  if (I.Context && I.Context != win)
  {
    // another window: its context does not share our objects; free them in theirs
    vtkOpenGLRenderWindow* previous = I.Context;
    previous->MakeCurrent();
    I.Release(previous);
    win->MakeCurrent();
  }
  vtkOpenGLClearErrorMacro();
  // frame profile: wall time of each phase, waiting for the GPU when asked
  using Clock = std::chrono::steady_clock;
  Clock::time_point phaseStart = Clock::now();
  std::fill(this->LastFrameProfile, this->LastFrameProfile + 5, 0.0);
  const auto phase = [this, &phaseStart](int k, bool gl) {
    if (!this->ProfileFrames)
    {
      return;
    }
    if (gl)
    {
      glFinish();
    }
    const Clock::time_point now = Clock::now();
    this->LastFrameProfile[k] += std::chrono::duration<double>(now - phaseStart).count();
    phaseStart = now;
  };

  vtkUnstructuredGrid* input = vtkUnstructuredGrid::SafeDownCast(this->GetInput());
  vtkVolumeProperty* property = volume->GetProperty();
  if (!input || input->GetNumberOfCells() == 0 || input->GetNumberOfPoints() == 0)
  {
    return; // nothing to draw
  }
  if (!property)
  {
    vtkErrorMacro("The volume has no property");
    return;
  }
  // Other cells than tetrahedra: tetrahedralize (as ParaView's volume representation does).
  if (!input->IsHomogeneous() || input->GetCellType(0) != VTK_TETRA)
  {
    if (I.TetrahedralizedTime != input->GetMTime())
    {
      I.Tetrahedralize->SetInputData(input);
      I.Tetrahedralize->TetrahedraOnlyOn();
      I.Tetrahedralize->Update();
      I.TetrahedralizedTime = input->GetMTime();
      if (I.Tetrahedralize->GetOutput()->GetNumberOfCells() > 0)
      {
        vtkWarningMacro("The input has cells other than tetrahedra; rendering its "
                        "tetrahedralization ("
          << I.Tetrahedralize->GetOutput()->GetNumberOfCells() << " tetrahedra)");
      }
    }
    input = I.Tetrahedralize->GetOutput();
    if (input->GetNumberOfCells() == 0)
    {
      vtkErrorMacro("The input has no 3D cells: nothing to volume render");
      return;
    }
  }

  // 1. Mesh: geometry (points, cells) and scalars, rebuilt only when changed.
  int cellFlag = 0;
  vtkDataArray* scalars = vtkAbstractMapper::GetScalars(input, this->ScalarMode,
    this->ArrayAccessMode, this->ArrayId, this->ArrayName, cellFlag);
  if (!scalars)
  {
    vtkErrorMacro("No scalars to render: the input has no active scalars or no array "
      << (this->ArrayName ? this->ArrayName : "") << " selected by the mapper");
    return;
  }
  const vtkMTimeType geometryTime = std::max(input->GetPoints()->GetMTime(),
    input->GetCells() ? input->GetCells()->GetMTime() : 0);
  const bool geometryChanged = I.GeometryTime != geometryTime || I.Context != win;
  const bool scalarsChanged = geometryChanged || I.ScalarArray != scalars ||
    I.ScalarTime != scalars->GetMTime() || I.CellData != (cellFlag == 1);
  if (geometryChanged)
  {
    vtkPoints* pts = input->GetPoints();
    double bounds[6];
    pts->GetBounds(bounds);
    for (int c = 0; c < 3; ++c)
    {
      I.Center[c] = std::isfinite(bounds[2 * c]) ? 0.5 * (bounds[2 * c] + bounds[2 * c + 1]) : 0.0;
    }
    const vtkIdType np = pts->GetNumberOfPoints();
    I.Points.resize(4 * static_cast<size_t>(np));
    for (vtkIdType i = 0; i < np; ++i)
    {
      double p[3];
      pts->GetPoint(i, p);
      for (int c = 0; c < 3; ++c)
      {
        I.Points[4 * i + c] = static_cast<float>(p[c] - I.Center[c]);
      }
    }
    I.Tets.clear();
    I.Centroids.clear();
    I.Spheres.clear();
    I.Planes.clear();
    I.Neighbors.clear();
    I.CellIds.clear();
    const vtkIdType nc = input->GetNumberOfCells();
    vtkIdType npts;
    const vtkIdType* ids;
    for (vtkIdType c = 0; c < nc; ++c)
    {
      input->GetCellPoints(c, npts, ids);
      if (npts != 4)
      {
        continue; // cannot happen: the input is all tetrahedra here
      }
      // re-centred corners; zero-volume cells are skipped (their integral is zero)
      double q[4][3];
      for (int k = 0; k < 4; ++k)
      {
        pts->GetPoint(ids[k], q[k]);
        for (int j = 0; j < 3; ++j)
        {
          q[k][j] -= I.Center[j];
        }
      }
      double g[16], centre[3], power;
      if (ppi::TetHalfSpaces(q, g) == 0.0 || !ppi::TetPowerSphere(q, centre, power))
      {
        continue;
      }
      for (int k = 0; k < 4; ++k)
      {
        I.Tets.push_back(static_cast<uint32_t>(ids[k]));
      }
      for (int j = 0; j < 3; ++j)
      {
        I.Centroids.push_back(static_cast<float>(0.25 * (q[0][j] + q[1][j] + q[2][j] + q[3][j])));
        I.Spheres.push_back(centre[j]);
      }
      I.Spheres.push_back(power);
      I.Planes.insert(I.Planes.end(), g, g + 16);
      I.CellIds.push_back(c);
    }
    I.Tets.shrink_to_fit(); // built by push_back: give back the slack
    I.Centroids.shrink_to_fit();
    I.Spheres.shrink_to_fit();
    I.Planes.shrink_to_fit();
    I.CellIds.shrink_to_fit();
    I.GeometryTime = geometryTime;
  }
  if (scalarsChanged)
  {
    I.CellData = cellFlag == 1;
    const int comp = 0;
    double lo = VTK_DOUBLE_MAX, hi = VTK_DOUBLE_MIN;
    if (I.CellData)
    {
      I.CellScalars.resize(I.CellIds.size());
      for (size_t k = 0; k < I.CellIds.size(); ++k)
      {
        const double s = scalars->GetComponent(I.CellIds[k], comp);
        I.CellScalars[k] = static_cast<float>(s);
        if (std::isfinite(s))
        {
          lo = std::min(lo, s);
          hi = std::max(hi, s);
        }
      }

    }
    else
    {
      const vtkIdType np = input->GetNumberOfPoints();
      for (vtkIdType i = 0; i < np; ++i)
      {
        const double s = scalars->GetComponent(i, comp);
        I.Points[4 * i + 3] = static_cast<float>(s);
        if (std::isfinite(s))
        {
          lo = std::min(lo, s);
          hi = std::max(hi, s);
        }
      }
    }
    I.ScalarRange[0] = lo;
    I.ScalarRange[1] = hi;
    vtkIdType nonFinite = 0;
    const vtkIdType nvalues = I.CellData ? static_cast<vtkIdType>(I.CellScalars.size())
                                         : input->GetNumberOfPoints();
    for (vtkIdType i = 0; i < nvalues; ++i)
    {
      nonFinite += !std::isfinite(I.CellData ? I.CellScalars[i] : I.Points[4 * i + 3]);
    }
    if (nonFinite && nonFinite != I.NonFiniteScalars)
    {
      vtkWarningMacro(<< nonFinite << (I.CellData ? " cells" : " points")
                      << " have NaN or infinite scalars; the cells using them are not rendered");
    }
    I.NonFiniteScalars = nonFinite;
  }
  if (I.Tets.empty())
  {
    return;
  }

  // 2. Transfer function: what the GPU integrates, rebuilt only when changed.
  // (the functions' own times and the unit distance: a vtkVolumeProperty's
  // MTime also moves whenever another volume starts using it)
  vtkMTimeType tfTime = 0;
  for (vtkObject* f : { static_cast<vtkObject*>(property->GetRGBTransferFunction(0)),
         static_cast<vtkObject*>(property->GetScalarOpacity(0)),
         static_cast<vtkObject*>(property->GetColorChannels(0) == 1 ? property->GetGrayTransferFunction(0)
                                                                    : nullptr) })
  {
    tfTime = std::max(tfTime, f ? f->GetMTime() : 0);
  }
  const double unitDistance = property->GetScalarOpacityUnitDistance(0);
  const int channels = property->GetColorChannels(0);
  const bool tfChanged = I.Property != property || I.TransferFunctionTime != tfTime ||
    I.UnitDistance != unitDistance || I.Channels != channels ||
    I.Convention != this->AttenuationConvention || scalarsChanged || I.Context != win ||
    I.TransferFunctionSamples != this->TransferFunctionSize;
  if (tfChanged)
  {
    std::string error;
    const ppi::Attenuation convention = this->AttenuationConvention == LINEAR
      ? ppi::Attenuation::Linear
      : ppi::Attenuation::Logarithmic;
    if (!ppi::TransferFunctionFromProperty(
          property, I.ScalarRange, convention, this->TransferFunctionSize, I.TF, error))
    {
      vtkErrorMacro("Invalid volume property: " << error);
      I.Property = nullptr;
      return;
    }
    const std::vector<double>& nodes = I.TF.Nodes;
    I.ConstantTau = !nodes.empty();
    for (const auto& v : I.TF.Values)
    {
      I.ConstantTau = I.ConstantTau && v[3] == I.TF.Values.front()[3];
    }
    // The nodes the GPU sees, in float: those where the function bends by
    // more than 1/2048 in colour or 1e-3 (relative) in attenuation (a smooth
    // colour map of hundreds of nodes needs a few); and, per point (cell data:
    // per cell), the first node > s and >= s: the nodes strictly inside a
    // cell's scalar range are [min of the first, max of the second), and the
    // cell is one piece (its first interval) or, split, one per interval.
    I.NodePositions.clear();
    I.NodeValues.clear();
    for (const size_t k : ppi::KeyNodes(I.TF, 1.0 / 2048.0, 1e-3))
    {
      I.NodePositions.push_back(static_cast<float>(nodes[k]));
      for (int c = 0; c < 4; ++c)
      {
        I.NodeValues.push_back(static_cast<float>(std::min(I.TF.Values[k][c], 1e30)));
      }
    }
    const std::vector<float>& positions = I.NodePositions;
    const size_t nv = I.CellData ? I.CellScalars.size() : I.Points.size() / 4;
    I.PointNodes.resize(2 * nv);
    for (size_t i = 0; i < nv; ++i)
    {
      const float sf = I.CellData ? I.CellScalars[i] : I.Points[4 * i + 3];
      const bool finite = std::isfinite(sf);
      I.PointNodes[2 * i] = finite ? static_cast<uint32_t>(
        std::upper_bound(positions.begin(), positions.end(), sf) - positions.begin()) : 0;
      I.PointNodes[2 * i + 1] = finite ? static_cast<uint32_t>(
        std::lower_bound(positions.begin(), positions.end(), sf) - positions.begin()) : 0;
    }
    const size_t ncells = I.CellIds.size();
    I.CellNodes.resize(2 * ncells);
    I.NeedsSplit = false;
    for (size_t c = 0; c < ncells; ++c)
    {
      uint32_t first = UINT32_MAX, last = 0;
      bool finite = true;
      for (int k = 0; k < (I.CellData ? 1 : 4); ++k)
      {
        const size_t i = I.CellData ? c : I.Tets[4 * c + k];
        first = std::min(first, I.PointNodes[2 * i]);
        last = std::max(last, I.PointNodes[2 * i + 1]);
        finite = finite && std::isfinite(I.CellData ? I.CellScalars[i] : I.Points[4 * i + 3]);
      }
      // cell data, and cells the GPU skips (non-finite scalars), are one piece
      I.CellNodes[2 * c] = first;
      I.CellNodes[2 * c + 1] = I.CellData || !finite ? first : std::max(first, last);
      I.NeedsSplit = I.NeedsSplit || I.CellNodes[2 * c] < I.CellNodes[2 * c + 1];
    }
  }
  if (I.TF.Nodes.empty())
  {
    return; // no opacity anywhere: nothing is visible
  }

  I.Context = win;
  // GL work from here on
  if (geometryChanged)
  {
    I.TetTB.Upload(I.Tets, GL_RGBA32UI);
    ++this->GeometryUploadCount;
  }
  if (scalarsChanged)
  {
    I.PointTB.Upload(I.Points, GL_RGBA32F);
    if (I.CellData)
    {
      I.CellScalarTB.Upload(I.CellScalars, GL_R32F);
    }
    I.ScalarArray = scalars;
    I.ScalarTime = scalars->GetMTime();
    ++this->ScalarUploadCount;
  }
  if (tfChanged)
  {
    I.NodePositionTB.Upload(I.NodePositions, GL_R32F);
    I.NodeValueTB.Upload(I.NodeValues, GL_RGBA32F);
    I.TransferFunctionSamples = this->TransferFunctionSize;
    I.TransferFunctionTime = tfTime;
    I.UnitDistance = unitDistance;
    I.Channels = channels;
    I.Property = property;
    I.Convention = this->AttenuationConvention;
    ++this->TransferFunctionUploadCount;
  }

  // 3. Psi table: built once per size in the process, uploaded once per size.
  const bool needPsi = this->IntegrationMode == PARTIAL_PRE_INTEGRATION && !I.ConstantTau;
  if (needPsi && I.PsiTextureSize != this->PsiTableSize)
  {
    const int n = this->PsiTableSize;
    const std::vector<float>& table = ppi::PsiTable(n, ppi::PsiIndex::Sqrt);
    vtkTextureObject* tex = I.PsiTexture;
    tex->SetContext(win);
    tex->SetInternalFormat(GL_R32F);
    tex->SetFormat(GL_RED);
    tex->SetDataType(GL_FLOAT);
    tex->SetWrapS(vtkTextureObject::ClampToEdge);
    tex->SetWrapT(vtkTextureObject::ClampToEdge);
    tex->SetMinificationFilter(vtkTextureObject::Linear);
    tex->SetMagnificationFilter(vtkTextureObject::Linear);
    tex->Create2DFromRaw(n, n, 1, VTK_FLOAT, const_cast<float*>(table.data()));
    I.PsiTextureSize = n;
    ++this->PsiTableUploadCount;
  }

  phase(0, true);

  // 4. Matrices: model (re-centred) to view, view to clip, in double.
  vtkCamera* camera = renderer->GetActiveCamera();
  const bool perspective = !camera->GetParallelProjection();
  int viewWidth, viewHeight, originX, originY;
  renderer->GetTiledSizeAndOrigin(&viewWidth, &viewHeight, &originX, &originY);
  if (viewWidth <= 0 || viewHeight <= 0)
  {
    return;
  }
  // the volume's own image: coarser for interactive renders when asked
  const bool interactive = win->GetDesiredUpdateRate() >= this->InteractiveUpdateRate;
  const double sampleDistance =
    interactive ? this->InteractiveImageSampleDistance : this->ImageSampleDistance;
  this->LastImageSampleDistance = sampleDistance;
  const int width = std::max(1, static_cast<int>(std::ceil(viewWidth / sampleDistance)));
  const int height = std::max(1, static_cast<int>(std::ceil(viewHeight / sampleDistance)));
  vtkNew<vtkMatrix4x4> recentre;
  for (int c = 0; c < 3; ++c)
  {
    recentre->SetElement(c, 3, I.Center[c]);
  }
  vtkNew<vtkMatrix4x4> mcvc;
  vtkMatrix4x4::Multiply4x4(volume->GetMatrix(), recentre, mcvc);
  vtkMatrix4x4::Multiply4x4(camera->GetModelViewTransformMatrix(), mcvc, mcvc);
  vtkMatrix4x4* vcdc =
    camera->GetProjectionTransformMatrix(renderer->GetTiledAspectRatio(), -1, 1);
  double nearPlane[4];
  for (int c = 0; c < 4; ++c)
  {
    nearPlane[c] = vcdc->GetElement(2, c) + vcdc->GetElement(3, c);
  }
  const double eyeVC[3] = { 0.0, 0.0, perspective ? 0.0 : -1.0 };

  // 5. Order the cells back to front (in re-centred model coordinates).
  vtkNew<vtkMatrix4x4> vcmc;
  vtkMatrix4x4::Invert(mcvc, vcmc);
  double eyeMC[4] = { 0, 0, 0, 1 }, dirMC[4] = { 0, 0, -1, 0 };
  vcmc->MultiplyPoint(eyeMC, eyeMC);
  vcmc->MultiplyPoint(dirMC, dirMC);
  for (int c = 0; c < 3; ++c)
  {
    eyeMC[c] /= eyeMC[3];
  }
  const size_t ncells = I.Tets.size() / 4;
  const std::array<double, 10> orderKey = { eyeMC[0], eyeMC[1], eyeMC[2], dirMC[0], dirMC[1],
    dirMC[2], static_cast<double>(perspective), static_cast<double>(this->DepthSortMode),
    static_cast<double>(I.GeometryTime), static_cast<double>(this->GeometryUploadCount) };
  if (orderKey == I.OrderKey && I.Order.size() == ncells)
  {
    // the same view of the same mesh (a re-render, a transfer function edit): the same order
  }
  else if (this->DepthSortMode == TOPOLOGICAL)
  {
    if (I.Neighbors.size() != I.Tets.size())
    {
      ppi::TetNeighbors(I.Tets.data(), ncells, I.Neighbors);
    }
    I.Sorter.SortPower(
      I.Spheres.data(), I.Centroids.data(), ncells, eyeMC, dirMC, perspective, I.PowerOrder);
    this->LastSortCycles = static_cast<vtkIdType>(I.Sorter.SortTopological(I.Planes.data(),
      I.Neighbors.data(), ncells, eyeMC, dirMC, perspective, I.PowerOrder, I.Order));
  }
  else if (this->DepthSortMode == POWER_DISTANCE)
  {
    this->LastSortCycles = 0;
    I.Sorter.SortPower(I.Spheres.data(), I.Centroids.data(), ncells, eyeMC, dirMC, perspective, I.Order);
  }
  else
  {
    this->LastSortCycles = 0;
    I.Sorter.Sort(I.Centroids.data(), ncells, eyeMC, dirMC, perspective, I.Order);
  }
  if (orderKey != I.OrderKey)
  {
    I.OrderKey = orderKey;
    I.PiecesKey = NoKey<2>();
    ++this->SortCount;
  }
  phase(1, false);

  // 6. What is drawn: the cells, split into pieces between nodes where nodes cut them.
  const bool split = this->SplitAtTransferFunctionNodes && I.NeedsSplit &&
    this->IntegrationMode != AVERAGE && !I.CellData;
  const std::array<double, 2> piecesKey = { static_cast<double>(split),
    static_cast<double>(this->TransferFunctionUploadCount) };
  if (piecesKey != I.PiecesKey)
  {
    ppi::OrderPieces(I.Order, I.CellNodes.data(), split, I.NodePositions, I.Planes.data(),
      I.Points.data(), I.Tets.data(), eyeMC, dirMC, perspective, I.Pieces);
    I.PieceTB.Upload(I.Pieces, GL_RG32UI);
    I.PiecesKey = piecesKey;
  }
  const size_t npieces = I.Pieces.size() / 2;
  phase(2, true);

  // 7. Shader program for this set of features.
  // Opaque geometry in this renderer: segments stop at its depth.
  bool opaque = false;
  {
    vtkPropCollection* props = renderer->GetViewProps();
    vtkCollectionSimpleIterator it;
    props->InitTraversal(it);
    while (vtkProp* prop = props->GetNextProp(it))
    {
      if (prop->GetVisibility() && !vtkVolume::SafeDownCast(prop) && prop->HasOpaqueGeometry())
      {
        opaque = true;
      }
    }
    GLint samples = 0;
    glGetIntegerv(GL_SAMPLE_BUFFERS, &samples);
    if (opaque && samples > 0)
    {
      if (!I.WarnedMultisample)
      {
        vtkWarningMacro("Opaque geometry is not cut into the volume in a multisampled window; "
                        "use SetMultiSamples(0)");
        I.WarnedMultisample = true;
      }
      opaque = false;
    }
  }
  const bool constantTau = I.ConstantTau && this->IntegrationMode != AVERAGE;
  std::ostringstream defines;
  defines << "#define PPI_MODE " << this->IntegrationMode << "\n";
  if (perspective)
  {
    defines << "#define PPI_PERSPECTIVE\n";
  }
  if (I.CellData)
  {
    defines << "#define PPI_CELL_SCALARS\n";
  }
  if (I.NeedsSplit && !split && !I.CellData)
  {
    defines << "#define PPI_NODES\n";
  }
  if (split)
  {
    defines << "#define PPI_SPLIT\n";
  }
  if (constantTau)
  {
    defines << "#define PPI_CONSTANT_TAU\n";
  }
  if (opaque)
  {
    defines << "#define PPI_OPAQUE_DEPTH\n";
  }
  this->LastRenderSplit = split;
  this->LastRenderConstantAttenuation = constantTau;
  this->LastRenderCellScalars = I.CellData;
  this->LastRenderOpaqueDepth = opaque;
  if (!I.Program || I.ProgramKey != defines.str())
  {
    std::string vs = ppiTetraVS, gs = ppiTetraGS, fs = ppiTetraFS;
    vtkShaderProgram::Substitute(gs, "//PPI::Defines", defines.str());
    vtkShaderProgram::Substitute(fs, "//PPI::Defines", defines.str());
    I.Program = win->GetShaderCache()->ReadyShaderProgram(vs.c_str(), fs.c_str(), gs.c_str());
    I.ProgramKey = defines.str();
    I.VAO->ShaderProgramChanged();
    ++this->ShaderBuildCount;
    if (!I.Program)
    {
      vtkErrorMacro("Could not build the partial pre-integration shaders");
      I.ProgramKey.clear();
      return;
    }
  }
  else
  {
    win->GetShaderCache()->ReadyShaderProgram(I.Program);
  }

  // 8. Float framebuffer of the renderer's size.
  vtkOpenGLState* ostate = win->GetState();
  if (opaque)
  {
    // the depth the opaque passes left in the framebuffer we are drawing into
    vtkTextureObject* depth = I.DepthTexture;
    if (I.DepthSize[0] != viewWidth || I.DepthSize[1] != viewHeight)
    {
      depth->SetContext(win);
      depth->SetWrapS(vtkTextureObject::ClampToEdge);
      depth->SetWrapT(vtkTextureObject::ClampToEdge);
      depth->SetMinificationFilter(vtkTextureObject::Nearest);
      depth->SetMagnificationFilter(vtkTextureObject::Nearest);
      depth->AllocateDepth(viewWidth, viewHeight, vtkTextureObject::Float32);
      I.DepthSize[0] = viewWidth;
      I.DepthSize[1] = viewHeight;
    }
    GLint drawFramebuffer = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &drawFramebuffer);
    ostate->PushReadFramebufferBinding();
    ostate->vtkglBindFramebuffer(GL_READ_FRAMEBUFFER, drawFramebuffer);
    depth->Activate();
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, originX, originY, viewWidth, viewHeight);
    depth->Deactivate();
    ostate->PopReadFramebufferBinding();
  }
  I.Framebuffer->SetContext(win);
  ostate->PushFramebufferBindings();
  if (I.FramebufferSize[0] != width || I.FramebufferSize[1] != height)
  {
    if (I.FramebufferSize[0] == 0)
    {
      I.Framebuffer->PopulateFramebuffer(width, height, true, 1, VTK_FLOAT, false, 0, 0);
    }
    else
    {
      I.Framebuffer->Bind();
      I.Framebuffer->Resize(width, height);
    }
    I.FramebufferSize[0] = width;
    I.FramebufferSize[1] = height;
  }
  I.Framebuffer->Bind(GL_DRAW_FRAMEBUFFER);
  I.Framebuffer->ActivateDrawBuffer(0);
  {
    vtkOpenGLState::ScopedglViewport sViewport(ostate);
    vtkOpenGLState::ScopedglScissor sScissor(ostate);
    vtkOpenGLState::ScopedglClearColor sClear(ostate);
    vtkOpenGLState::ScopedglDepthMask sDepthMask(ostate);
    vtkOpenGLState::ScopedglBlendFuncSeparate sBlend(ostate);
    vtkOpenGLState::ScopedglEnableDisable sDepthTest(ostate, GL_DEPTH_TEST);
    vtkOpenGLState::ScopedglEnableDisable sCull(ostate, GL_CULL_FACE);
    vtkOpenGLState::ScopedglEnableDisable sBlendOn(ostate, GL_BLEND);
    ostate->vtkglViewport(0, 0, width, height);
    ostate->vtkglScissor(0, 0, width, height);
    ostate->vtkglClearColor(0, 0, 0, 0);
    ostate->vtkglClear(GL_COLOR_BUFFER_BIT);
    ostate->vtkglDisable(GL_DEPTH_TEST);
    ostate->vtkglDisable(GL_CULL_FACE);
    ostate->vtkglDepthMask(GL_FALSE);
    ostate->vtkglEnable(GL_BLEND);
    ostate->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);

    vtkShaderProgram* prog = I.Program;
    float m[16];
    ToGL(mcvc, m);
    prog->SetUniformMatrix4x4("MCVCMatrix", m);
    ToGL(vcdc, m);
    prog->SetUniformMatrix4x4("VCDCMatrix", m);
    prog->SetUniform3f("eyeVC", eyeVC);
    const float nearf[4] = { static_cast<float>(nearPlane[0]), static_cast<float>(nearPlane[1]),
      static_cast<float>(nearPlane[2]), static_cast<float>(nearPlane[3]) };
    prog->SetUniform4f("nearPlaneVC", nearf);
    I.NodePositionTB.Activate(win);
    prog->SetUniformi("nodePositions", I.NodePositionTB.Unit);
    I.NodeValueTB.Activate(win);
    prog->SetUniformi("nodeValues", I.NodeValueTB.Unit);
    prog->SetUniformi("nodeCount", static_cast<int>(I.NodePositions.size()));
    if (this->IntegrationMode == EXACT)
    {
      static const std::vector<float> series = ppi::PsiSeriesCoefficients(5);
      prog->SetUniform1fv("psiSeries", static_cast<int>(series.size()), series.data());
    }
    if (needPsi)
    {
      const int pn = I.PsiTextureSize;
      const float psiMap[2] = { static_cast<float>((pn - 1.0) / pn), static_cast<float>(0.5 / pn) };
      prog->SetUniform2f("psiMap", psiMap);
      I.PsiTexture->Activate();
      prog->SetUniformi("psiTexture", I.PsiTexture->GetTextureUnit());
    }
    if (opaque)
    {
      I.DepthTexture->Activate();
      prog->SetUniformi("opaqueDepthTexture", I.DepthTexture->GetTextureUnit());
      const float scale[2] = { 2.0f / width, 2.0f / height };
      prog->SetUniform2f("viewportScale", scale);
      const float depthScale[2] = { static_cast<float>(viewWidth) / width,
        static_cast<float>(viewHeight) / height };
      prog->SetUniform2f("depthScale", depthScale);
      vtkNew<vtkMatrix4x4> dcvc;
      vtkMatrix4x4::Invert(vcdc, dcvc);
      ToGL(dcvc, m);
      prog->SetUniformMatrix4x4("DCVCMatrix", m);
    }
    I.PointTB.Activate(win);
    prog->SetUniformi("pointTexture", I.PointTB.Unit);
    I.TetTB.Activate(win);
    prog->SetUniformi("tetTexture", I.TetTB.Unit);
    I.PieceTB.Activate(win);
    prog->SetUniformi("pieceTexture", I.PieceTB.Unit);
    if (I.CellData)
    {
      I.CellScalarTB.Activate(win);
      prog->SetUniformi("cellScalarTexture", I.CellScalarTB.Unit);
    }

    I.VAO->Bind();
    glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(npieces));
    I.VAO->Release();
    phase(3, true);

    I.CellScalarTB.Deactivate(win);
    I.PieceTB.Deactivate(win);
    I.TetTB.Deactivate(win);
    I.PointTB.Deactivate(win);
    if (needPsi)
    {
      I.PsiTexture->Deactivate();
    }
    I.NodeValueTB.Deactivate(win);
    I.NodePositionTB.Deactivate(win);
    if (opaque)
    {
      I.DepthTexture->Deactivate();
    }
  }
  ostate->PopFramebufferBindings();

  // 9. Composite the volume over the renderer's image.
  if (!I.Composite)
  {
    I.Composite.reset(new vtkOpenGLQuadHelper(win, nullptr, ppiCompositeFS, ""));
  }
  else
  {
    win->GetShaderCache()->ReadyShaderProgram(I.Composite->Program);
  }
  if (I.Composite->Program)
  {
    vtkOpenGLState::ScopedglBlendFuncSeparate sBlend(ostate);
    vtkOpenGLState::ScopedglEnableDisable sDepthTest(ostate, GL_DEPTH_TEST);
    vtkOpenGLState::ScopedglEnableDisable sBlendOn(ostate, GL_BLEND);
    vtkOpenGLState::ScopedglDepthMask sDepthMask(ostate);
    ostate->vtkglDisable(GL_DEPTH_TEST);
    ostate->vtkglDepthMask(GL_FALSE);
    ostate->vtkglEnable(GL_BLEND);
    ostate->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    vtkTextureObject* color = I.Framebuffer->GetColorAttachmentAsTextureObject(0);
    const int filter =
      sampleDistance > 1.0 ? vtkTextureObject::Linear : vtkTextureObject::Nearest;
    color->SetMinificationFilter(filter);
    color->SetMagnificationFilter(filter);
    color->Activate();
    I.Composite->Program->SetUniformi("volumeTexture", color->GetTextureUnit());
    I.Composite->Render();
    color->Deactivate();
  }
  phase(4, true);

  this->LastImageSize[0] = width;
  this->LastImageSize[1] = height;
  this->NumberOfCellsRendered = static_cast<vtkIdType>(ncells);
  this->NumberOfPiecesRendered = static_cast<vtkIdType>(npieces);
  this->GPUMemoryBytes = static_cast<vtkIdType>(I.PointTB.Bytes + I.TetTB.Bytes +
    I.PieceTB.Bytes + (I.CellData ? I.CellScalarTB.Bytes : 0) + I.NodePositionTB.Bytes +
    I.NodeValueTB.Bytes +
    (I.DepthSize[0] > 0 ? 4 * static_cast<size_t>(I.DepthSize[0]) * I.DepthSize[1] : 0) +
    4 * static_cast<size_t>(I.PsiTextureSize) * I.PsiTextureSize +
    16 * static_cast<size_t>(width) * height);
  for (GLenum error = glGetError(); error != GL_NO_ERROR; error = glGetError())
  {
    vtkErrorMacro("OpenGL error 0x" << std::hex << error << std::dec << " while rendering");
  }
}
