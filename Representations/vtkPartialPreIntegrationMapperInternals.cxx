#include "vtkPartialPreIntegrationMapperInternals.h"

#include "ppiPsi.h"
#include "ppiTetra.h"

#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellType.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPoints.h"
#include "vtkPropCollection.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtk_glew.h"

#include "ppiCompositeFS.h"
#include "ppiTetraFS.h"
#include "ppiTetraGS.h"
#include "ppiTetraVS.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace
{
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

vtkPartialPreIntegrationMapper::Internals::Profile::Profile(Mapper* self)
  : Self(self)
  , Start(std::chrono::steady_clock::now())
{
  std::fill(self->LastFrameProfile, self->LastFrameProfile + Mapper::NUMBER_OF_PROFILE_PHASES, 0.0);
}

void vtkPartialPreIntegrationMapper::Internals::Profile::Phase(int phase, bool gl)
{
  if (!this->Self->ProfileFrames)
  {
    return;
  }
  if (gl)
  {
    glFinish();
  }
  const auto now = std::chrono::steady_clock::now();
  this->Self->LastFrameProfile[phase] += std::chrono::duration<double>(now - this->Start).count();
  this->Start = now;
}

void vtkPartialPreIntegrationMapper::Internals::UseWindow(vtkOpenGLRenderWindow* win)
{
  if (this->Context && this->Context != win)
  {
    // another window: its context does not share our objects; free them in theirs
    vtkOpenGLRenderWindow* previous = this->Context;
    previous->MakeCurrent();
    this->Release(previous);
    win->MakeCurrent();
  }
}

// Other cells than tetrahedra: tetrahedralize (as ParaView's volume representation does).
vtkUnstructuredGrid* vtkPartialPreIntegrationMapper::Internals::Tetrahedra(Mapper* self, vtkUnstructuredGrid* input)
{
  if (!input || input->GetNumberOfCells() == 0 || input->GetNumberOfPoints() == 0)
  {
    return nullptr; // nothing to draw
  }
  if (input->IsHomogeneous() && input->GetCellType(0) == VTK_TETRA)
  {
    return input;
  }
  if (this->TetrahedralizedTime != input->GetMTime())
  {
    this->Tetrahedralize->SetInputData(input);
    this->Tetrahedralize->TetrahedraOnlyOn();
    this->Tetrahedralize->Update();
    this->TetrahedralizedTime = input->GetMTime();
    if (this->Tetrahedralize->GetOutput()->GetNumberOfCells() > 0)
    {
      vtkWarningWithObjectMacro(self,
        "The input has cells other than tetrahedra; rendering its tetrahedralization ("
          << this->Tetrahedralize->GetOutput()->GetNumberOfCells() << " tetrahedra)");
    }
  }
  vtkUnstructuredGrid* tets = this->Tetrahedralize->GetOutput();
  if (tets->GetNumberOfCells() == 0)
  {
    vtkErrorWithObjectMacro(self, "The input has no 3D cells: nothing to volume render");
    return nullptr;
  }
  return tets;
}

// The points (re-centred, float), the cells that are drawn and what the sorts need of them.
bool vtkPartialPreIntegrationMapper::Internals::UpdateMesh(Mapper* self, vtkUnstructuredGrid* input, vtkOpenGLRenderWindow* win)
{
  vtkPoints* pts = input->GetPoints();
  const vtkMTimeType geometryTime =
    std::max(pts->GetMTime(), input->GetCells() ? input->GetCells()->GetMTime() : 0);
  if (this->GeometryTime == geometryTime && this->Context == win)
  {
    return false;
  }
  (void)self;
  double bounds[6];
  pts->GetBounds(bounds);
  for (int c = 0; c < 3; ++c)
  {
    this->Center[c] =
      std::isfinite(bounds[2 * c]) ? 0.5 * (bounds[2 * c] + bounds[2 * c + 1]) : 0.0;
  }
  const vtkIdType np = pts->GetNumberOfPoints();
  this->Points.resize(4 * static_cast<size_t>(np));
  for (vtkIdType i = 0; i < np; ++i)
  {
    double p[3];
    pts->GetPoint(i, p);
    for (int c = 0; c < 3; ++c)
    {
      this->Points[4 * i + c] = static_cast<float>(p[c] - this->Center[c]);
    }
  }
  this->Tets.clear();
  this->Centroids.clear();
  this->Spheres.clear();
  this->Planes.clear();
  this->Neighbors.clear();
  this->CellIds.clear();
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
        q[k][j] -= this->Center[j];
      }
    }
    double g[16], centre[3], power;
    if (ppi::TetHalfSpaces(q, g) == 0.0 || !ppi::TetPowerSphere(q, centre, power))
    {
      continue;
    }
    for (int k = 0; k < 4; ++k)
    {
      this->Tets.push_back(static_cast<uint32_t>(ids[k]));
    }
    for (int j = 0; j < 3; ++j)
    {
      this->Centroids.push_back(
        static_cast<float>(0.25 * (q[0][j] + q[1][j] + q[2][j] + q[3][j])));
      this->Spheres.push_back(centre[j]);
    }
    this->Spheres.push_back(power);
    this->Planes.insert(this->Planes.end(), g, g + 16);
    this->CellIds.push_back(c);
  }
  this->Tets.shrink_to_fit(); // built by push_back: give back the slack
  this->Centroids.shrink_to_fit();
  this->Spheres.shrink_to_fit();
  this->Planes.shrink_to_fit();
  this->CellIds.shrink_to_fit();
  this->GeometryTime = geometryTime;
  return true;
}

// The scalar of each point (or drawn cell): the selected value of each tuple
// (ppi::SelectScalars), computed in double and stored in float in the frame of
// the data's finite range (ppi::ScalarFrame), whatever their offset from zero.
bool vtkPartialPreIntegrationMapper::Internals::UpdateScalars(Mapper* self,
  vtkDataArray* scalars, bool cellData, vtkVolumeProperty* property,
  bool force, bool& changed)
{
  ppi::ScalarSelection selection;
  std::string error;
  if (!ppi::SelectScalars(property, scalars, selection, error))
  {
    if (error != this->ReportedScalarError) // once, not every frame
    {
      vtkErrorWithObjectMacro(self, "Cannot volume render the array "
          << (scalars->GetName() ? scalars->GetName() : "(unnamed)") << ": " << error);
      this->ReportedScalarError = error;
    }
    return false;
  }
  this->ReportedScalarError.clear();
  changed = force || this->ScalarArray != scalars || this->ScalarTime != scalars->GetMTime() ||
    this->CellData != cellData || !(this->Selection == selection);
  if (!changed)
  {
    return true;
  }
  this->CellData = cellData;
  this->Selection = selection;
  std::vector<double> values;
  ppi::ScalarValues(scalars, selection, cellData ? &this->CellIds : nullptr, values);
  double lo = VTK_DOUBLE_MAX, hi = VTK_DOUBLE_MIN;
  vtkIdType nonFinite = 0;
  for (const double s : values)
  {
    if (std::isfinite(s))
    {
      lo = std::min(lo, s);
      hi = std::max(hi, s);
    }
    nonFinite += !std::isfinite(s);
  }
  this->ScalarRange[0] = lo;
  this->ScalarRange[1] = hi;
  this->ValueFrame = ppi::ScalarFrame::ForRange(lo, hi);
  if (cellData)
  {
    this->CellScalars.resize(values.size());
    for (size_t k = 0; k < values.size(); ++k)
    {
      this->CellScalars[k] = static_cast<float>(this->ValueFrame(values[k]));
    }
  }
  else
  {
    for (size_t i = 0; i < values.size(); ++i)
    {
      this->Points[4 * i + 3] = static_cast<float>(this->ValueFrame(values[i]));
    }
  }
  if (nonFinite && nonFinite != this->NonFiniteScalars)
  {
    vtkWarningWithObjectMacro(self, << nonFinite << (cellData ? " cells" : " points")
                                    << " have NaN or infinite scalars; the cells using them are "
                                       "not rendered");
  }
  this->NonFiniteScalars = nonFinite;
  return true;
}

// What the GPU integrates: the function (ppiVTKTransferFunction), its key
// nodes in float, and which cells they cut. Rebuilt only when changed (the
// functions' own times and the unit distance: a vtkVolumeProperty's MTime
// also moves whenever another volume starts using it).
bool vtkPartialPreIntegrationMapper::Internals::UpdateTransferFunction(
  Mapper* self, vtkVolumeProperty* property, bool force, bool& changed)
{
  vtkMTimeType tfTime = 0;
  const int channels = property->GetColorChannels(0);
  for (vtkObject* f : { static_cast<vtkObject*>(property->GetRGBTransferFunction(0)),
         static_cast<vtkObject*>(property->GetScalarOpacity(0)),
         static_cast<vtkObject*>(channels == 1 ? property->GetGrayTransferFunction(0) : nullptr) })
  {
    tfTime = std::max(tfTime, f ? f->GetMTime() : 0);
  }
  const double unitDistance = property->GetScalarOpacityUnitDistance(0);
  changed = force || this->Property != property || this->TransferFunctionTime != tfTime ||
    this->UnitDistance != unitDistance || this->Channels != channels ||
    this->Convention != self->AttenuationConvention ||
    this->TransferFunctionSamples != self->TransferFunctionSize;
  if (!changed)
  {
    return true;
  }
  std::string error;
  const ppi::Attenuation convention = self->AttenuationConvention == Mapper::LINEAR
    ? ppi::Attenuation::Linear
    : ppi::Attenuation::Logarithmic;
  if (!ppi::TransferFunctionFromProperty(
        property, this->ScalarRange, convention, self->TransferFunctionSize, this->TF, error))
  {
    vtkErrorWithObjectMacro(self, "Invalid volume property: " << error);
    this->Property = nullptr;
    return false;
  }
  const std::vector<double>& nodes = this->TF.Nodes;
  this->ConstantTau = !nodes.empty();
  for (const auto& v : this->TF.Values)
  {
    this->ConstantTau = this->ConstantTau && v[3] == this->TF.Values.front()[3];
  }
  // the nodes the GPU sees, in float and in the scalars' frame: those where the
  // function bends (a smooth colour map of hundreds of nodes needs a few)
  this->NodePositions.clear();
  this->NodeValues.clear();
  for (const size_t k : ppi::KeyNodes(this->TF))
  {
    this->NodePositions.push_back(static_cast<float>(this->ValueFrame(nodes[k])));
    for (int c = 0; c < 4; ++c)
    {
      this->NodeValues.push_back(static_cast<float>(std::min(this->TF.Values[k][c], 1e30)));
    }
  }
  // which cells they cut: a cut cell is one piece (its first interval) or, split, one per interval
  const float* values = this->CellData ? this->CellScalars.data() : this->Points.data() + 3;
  const size_t stride = this->CellData ? 1 : 4;
  const size_t nvalues = this->CellData ? this->CellScalars.size() : this->Points.size() / 4;
  ppi::NodeBrackets(this->NodePositions, values, nvalues, stride, this->PointNodes);
  this->NeedsSplit = ppi::CellNodes(this->Tets.data(), this->CellIds.size(), this->CellData,
    this->PointNodes, values, stride, this->CellNodes);
  this->TransferFunctionTime = tfTime;
  this->UnitDistance = unitDistance;
  this->Channels = channels;
  this->Property = property;
  this->Convention = self->AttenuationConvention;
  this->TransferFunctionSamples = self->TransferFunctionSize;
  return true;
}

void vtkPartialPreIntegrationMapper::Internals::Upload(
  Mapper* self, bool geometry, bool scalars, bool transferFunction, vtkDataArray* array)
{
  if (geometry)
  {
    this->TetTB.Upload(this->Tets, GL_RGBA32UI);
    ++self->GeometryUploadCount;
  }
  if (scalars)
  {
    this->PointTB.Upload(this->Points, GL_RGBA32F);
    if (this->CellData)
    {
      this->CellScalarTB.Upload(this->CellScalars, GL_R32F);
    }
    this->ScalarArray = array;
    this->ScalarTime = array->GetMTime();
    ++self->ScalarUploadCount;
  }
  if (transferFunction)
  {
    this->NodePositionTB.Upload(this->NodePositions, GL_R32F);
    this->NodeValueTB.Upload(this->NodeValues, GL_RGBA32F);
    ++self->TransferFunctionUploadCount;
  }
}

// The Psi table: built once per size in the process, uploaded once per size.
void vtkPartialPreIntegrationMapper::Internals::UpdatePsiTable(Mapper* self, vtkOpenGLRenderWindow* win, Frame& frame)
{
  frame.NeedPsi = self->IntegrationMode == Mapper::PARTIAL_PRE_INTEGRATION && !this->ConstantTau;
  if (!frame.NeedPsi || this->PsiTextureSize == self->PsiTableSize)
  {
    return;
  }
  const int n = self->PsiTableSize;
  const std::vector<float>& table = ppi::PsiTable(n, ppi::PsiIndex::FourthRoot);
  vtkTextureObject* tex = this->PsiTexture;
  tex->SetContext(win);
  tex->SetInternalFormat(GL_R32F);
  tex->SetFormat(GL_RED);
  tex->SetDataType(GL_FLOAT);
  tex->SetWrapS(vtkTextureObject::ClampToEdge);
  tex->SetWrapT(vtkTextureObject::ClampToEdge);
  tex->SetMinificationFilter(vtkTextureObject::Linear);
  tex->SetMagnificationFilter(vtkTextureObject::Linear);
  tex->Create2DFromRaw(n, n, 1, VTK_FLOAT, const_cast<float*>(table.data()));
  this->PsiTextureSize = n;
  ++self->PsiTableUploadCount;
}

// The camera in double: model (re-centred) to view, view to clip, the eye in
// model coordinates; the image size for this render's sample distance.
bool vtkPartialPreIntegrationMapper::Internals::SetUpFrame(Mapper* self, vtkRenderer* renderer, vtkVolume* volume,
  vtkOpenGLRenderWindow* win, Frame& frame)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  frame.Perspective = !camera->GetParallelProjection();
  renderer->GetTiledSizeAndOrigin(
    &frame.ViewSize[0], &frame.ViewSize[1], &frame.ViewOrigin[0], &frame.ViewOrigin[1]);
  if (frame.ViewSize[0] <= 0 || frame.ViewSize[1] <= 0)
  {
    return false;
  }
  // the volume's own image: coarser for interactive renders when asked
  const bool interactive = win->GetDesiredUpdateRate() >= self->InteractiveUpdateRate;
  frame.SampleDistance =
    interactive ? self->InteractiveImageSampleDistance : self->ImageSampleDistance;
  self->LastImageSampleDistance = frame.SampleDistance;
  for (int c = 0; c < 2; ++c)
  {
    frame.ImageSize[c] =
      std::max(1, static_cast<int>(std::ceil(frame.ViewSize[c] / frame.SampleDistance)));
  }
  vtkNew<vtkMatrix4x4> recentre;
  for (int c = 0; c < 3; ++c)
  {
    recentre->SetElement(c, 3, this->Center[c]);
  }
  vtkMatrix4x4::Multiply4x4(volume->GetMatrix(), recentre, frame.MCVC);
  vtkMatrix4x4::Multiply4x4(camera->GetModelViewTransformMatrix(), frame.MCVC, frame.MCVC);
  frame.VCDC = camera->GetProjectionTransformMatrix(renderer->GetTiledAspectRatio(), -1, 1);
  for (int c = 0; c < 4; ++c)
  {
    frame.NearPlaneVC[c] = frame.VCDC->GetElement(2, c) + frame.VCDC->GetElement(3, c);
  }
  frame.EyeVC[2] = frame.Perspective ? 0.0 : -1.0;
  vtkNew<vtkMatrix4x4> vcmc;
  vtkMatrix4x4::Invert(frame.MCVC, vcmc);
  vcmc->MultiplyPoint(frame.EyeMC, frame.EyeMC);
  vcmc->MultiplyPoint(frame.DirMC, frame.DirMC);
  for (int c = 0; c < 3; ++c)
  {
    frame.EyeMC[c] /= frame.EyeMC[3];
  }
  return true;
}

// Orders the cells back to front (in re-centred model coordinates); the same
// view of the same mesh (a re-render, a transfer function edit) keeps the order.
void vtkPartialPreIntegrationMapper::Internals::Sort(Mapper* self, const Frame& frame)
{
  const double* eye = frame.EyeMC;
  const double* dir = frame.DirMC;
  const bool perspective = frame.Perspective;
  const size_t ncells = this->Tets.size() / 4;
  const std::array<double, 10> orderKey = { eye[0], eye[1], eye[2], dir[0], dir[1], dir[2],
    static_cast<double>(perspective), static_cast<double>(self->DepthSortMode),
    static_cast<double>(this->GeometryTime), static_cast<double>(self->GeometryUploadCount) };
  if (orderKey == this->OrderKey && this->Order.size() == ncells)
  {
    return;
  }
  if (self->DepthSortMode == Mapper::TOPOLOGICAL)
  {
    if (this->Neighbors.size() != this->Tets.size())
    {
      ppi::TetNeighbors(this->Tets.data(), ncells, this->Neighbors);
    }
    this->Sorter.SortPower(this->Spheres.data(), this->Centroids.data(), ncells, eye, dir,
      perspective, this->PowerOrder);
    self->LastSortCycles = static_cast<vtkIdType>(this->Sorter.SortTopological(this->Planes.data(),
      this->Neighbors.data(), ncells, eye, dir, perspective, this->PowerOrder, this->Order));
  }
  else if (self->DepthSortMode == Mapper::POWER_DISTANCE)
  {
    self->LastSortCycles = 0;
    this->Sorter.SortPower(
      this->Spheres.data(), this->Centroids.data(), ncells, eye, dir, perspective, this->Order);
  }
  else
  {
    self->LastSortCycles = 0;
    this->Sorter.Sort(this->Centroids.data(), ncells, eye, dir, perspective, this->Order);
  }
  if (orderKey != this->OrderKey)
  {
    this->OrderKey = orderKey;
    this->PiecesKey = NoKey<2>();
    ++self->SortCount;
  }
}

// What is drawn: the cells, split into pieces between nodes where nodes cut them.
void vtkPartialPreIntegrationMapper::Internals::UpdatePieces(Mapper* self, Frame& frame)
{
  frame.Split = self->SplitAtTransferFunctionNodes && this->NeedsSplit &&
    self->IntegrationMode != Mapper::AVERAGE && !this->CellData;
  const std::array<double, 2> piecesKey = { static_cast<double>(frame.Split),
    static_cast<double>(self->TransferFunctionUploadCount) };
  if (piecesKey == this->PiecesKey)
  {
    return;
  }
  ppi::OrderPieces(this->Order, this->CellNodes.data(), frame.Split, this->NodePositions,
    this->Planes.data(), this->Points.data(), this->Tets.data(), frame.EyeMC, frame.DirMC,
    frame.Perspective, this->Pieces);
  this->PieceTB.Upload(this->Pieces, GL_RG32UI);
  this->PiecesKey = piecesKey;
}

// Opaque geometry in this renderer: segments stop at its depth (not in a
// multisampled window, whose depth cannot be copied as it is).
bool vtkPartialPreIntegrationMapper::Internals::HasOpaqueGeometry(Mapper* self, vtkRenderer* renderer)
{
  bool opaque = false;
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
    if (!this->WarnedMultisample)
    {
      vtkWarningWithObjectMacro(self, "Opaque geometry is not cut into the volume in a "
                                      "multisampled window; use SetMultiSamples(0)");
      this->WarnedMultisample = true;
    }
    opaque = false;
  }
  return opaque;
}

// The shader program for this frame's features. Every constant the shaders
// share with C++ is written here, from its one C++ source.
bool vtkPartialPreIntegrationMapper::Internals::ReadyProgram(Mapper* self, vtkOpenGLRenderWindow* win, const Frame& frame)
{
  const bool constantTau = this->ConstantTau && self->IntegrationMode != Mapper::AVERAGE;
  std::ostringstream defines;
  defines << "#define PPI_MODE_AVERAGE " << Mapper::AVERAGE << "\n"
          << "#define PPI_MODE_TABLE " << Mapper::PARTIAL_PRE_INTEGRATION << "\n"
          << "#define PPI_MODE_EXACT " << Mapper::EXACT << "\n"
          << "#define PPI_MODE " << self->IntegrationMode << "\n"
          << "#define PPI_PIECE_CLIP " << ppi::PieceClip << "u\n"
          << "#define PPI_PSI_SERIES_ORDER " << ppi::PsiSeriesOrder << "\n";
  if (frame.Perspective)
  {
    defines << "#define PPI_PERSPECTIVE\n";
  }
  if (this->CellData)
  {
    defines << "#define PPI_CELL_SCALARS\n";
  }
  if (this->NeedsSplit && !frame.Split && !this->CellData)
  {
    defines << "#define PPI_NODES\n";
  }
  if (frame.Split)
  {
    defines << "#define PPI_SPLIT\n";
  }
  if (constantTau)
  {
    defines << "#define PPI_CONSTANT_TAU\n";
  }
  if (frame.Opaque)
  {
    defines << "#define PPI_OPAQUE_DEPTH\n";
  }
  self->LastRenderSplit = frame.Split;
  self->LastRenderConstantAttenuation = constantTau;
  self->LastRenderCellScalars = this->CellData;
  self->LastRenderOpaqueDepth = frame.Opaque;
  if (this->Program && this->ProgramKey == defines.str())
  {
    win->GetShaderCache()->ReadyShaderProgram(this->Program);
    return true;
  }
  std::string vs = ppiTetraVS, gs = ppiTetraGS, fs = ppiTetraFS;
  vtkShaderProgram::Substitute(gs, "//PPI::Defines", defines.str());
  vtkShaderProgram::Substitute(fs, "//PPI::Defines", defines.str());
  this->Program = win->GetShaderCache()->ReadyShaderProgram(vs.c_str(), fs.c_str(), gs.c_str());
  this->ProgramKey = defines.str();
  this->VAO->ShaderProgramChanged();
  ++self->ShaderBuildCount;
  if (!this->Program)
  {
    vtkErrorWithObjectMacro(self, "Could not build the partial pre-integration shaders");
    this->ProgramKey.clear();
    return false;
  }
  return true;
}

// The depth the opaque passes left in the framebuffer we are drawing into.
void vtkPartialPreIntegrationMapper::Internals::CopyOpaqueDepth(vtkOpenGLRenderWindow* win, const Frame& frame)
{
  const int* size = frame.ViewSize;
  vtkTextureObject* depth = this->DepthTexture;
  if (this->DepthSize[0] != size[0] || this->DepthSize[1] != size[1])
  {
    depth->SetContext(win);
    depth->SetWrapS(vtkTextureObject::ClampToEdge);
    depth->SetWrapT(vtkTextureObject::ClampToEdge);
    depth->SetMinificationFilter(vtkTextureObject::Nearest);
    depth->SetMagnificationFilter(vtkTextureObject::Nearest);
    depth->AllocateDepth(size[0], size[1], vtkTextureObject::Float32);
    this->DepthSize[0] = size[0];
    this->DepthSize[1] = size[1];
  }
  vtkOpenGLState* ostate = win->GetState();
  GLint drawFramebuffer = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &drawFramebuffer);
  ostate->PushReadFramebufferBinding();
  ostate->vtkglBindFramebuffer(GL_READ_FRAMEBUFFER, drawFramebuffer);
  depth->Activate();
  glCopyTexSubImage2D(
    GL_TEXTURE_2D, 0, 0, 0, frame.ViewOrigin[0], frame.ViewOrigin[1], size[0], size[1]);
  depth->Deactivate();
  ostate->PopReadFramebufferBinding();
}

// Draws every piece into the float framebuffer (premultiplied, back to front).
void vtkPartialPreIntegrationMapper::Internals::DrawCells(
  Mapper* self, vtkOpenGLRenderWindow* win, const Frame& frame, Profile& profile)
{
  const int width = frame.ImageSize[0], height = frame.ImageSize[1];
  vtkOpenGLState* ostate = win->GetState();
  if (frame.Opaque)
  {
    this->CopyOpaqueDepth(win, frame);
  }
  this->Framebuffer->SetContext(win);
  ostate->PushFramebufferBindings();
  if (this->FramebufferSize[0] != width || this->FramebufferSize[1] != height)
  {
    if (this->FramebufferSize[0] == 0)
    {
      this->Framebuffer->PopulateFramebuffer(width, height, true, 1, VTK_FLOAT, false, 0, 0);
    }
    else
    {
      this->Framebuffer->Bind();
      this->Framebuffer->Resize(width, height);
    }
    this->FramebufferSize[0] = width;
    this->FramebufferSize[1] = height;
  }
  this->Framebuffer->Bind(GL_DRAW_FRAMEBUFFER);
  this->Framebuffer->ActivateDrawBuffer(0);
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

    vtkShaderProgram* prog = this->Program;
    float m[16];
    ToGL(frame.MCVC, m);
    prog->SetUniformMatrix4x4("MCVCMatrix", m);
    ToGL(frame.VCDC, m);
    prog->SetUniformMatrix4x4("VCDCMatrix", m);
    prog->SetUniform3f("eyeVC", frame.EyeVC);
    const float nearf[4] = { static_cast<float>(frame.NearPlaneVC[0]),
      static_cast<float>(frame.NearPlaneVC[1]), static_cast<float>(frame.NearPlaneVC[2]),
      static_cast<float>(frame.NearPlaneVC[3]) };
    prog->SetUniform4f("nearPlaneVC", nearf);
    this->NodePositionTB.Activate(win);
    prog->SetUniformi("nodePositions", this->NodePositionTB.Unit);
    this->NodeValueTB.Activate(win);
    prog->SetUniformi("nodeValues", this->NodeValueTB.Unit);
    prog->SetUniformi("nodeCount", static_cast<int>(this->NodePositions.size()));
    if (self->IntegrationMode == Mapper::EXACT)
    {
      static const std::vector<float> series = ppi::PsiSeriesCoefficients(ppi::PsiSeriesOrder);
      prog->SetUniform1fv("psiSeries", static_cast<int>(series.size()), series.data());
    }
    if (frame.NeedPsi)
    {
      const int pn = this->PsiTextureSize;
      const float psiMap[2] = { static_cast<float>((pn - 1.0) / pn),
        static_cast<float>(0.5 / pn) };
      prog->SetUniform2f("psiMap", psiMap);
      this->PsiTexture->Activate();
      prog->SetUniformi("psiTexture", this->PsiTexture->GetTextureUnit());
    }
    if (frame.Opaque)
    {
      this->DepthTexture->Activate();
      prog->SetUniformi("opaqueDepthTexture", this->DepthTexture->GetTextureUnit());
      const float scale[2] = { 2.0f / width, 2.0f / height };
      prog->SetUniform2f("viewportScale", scale);
      const float depthScale[2] = { static_cast<float>(frame.ViewSize[0]) / width,
        static_cast<float>(frame.ViewSize[1]) / height };
      prog->SetUniform2f("depthScale", depthScale);
      vtkNew<vtkMatrix4x4> dcvc;
      vtkMatrix4x4::Invert(frame.VCDC, dcvc);
      ToGL(dcvc, m);
      prog->SetUniformMatrix4x4("DCVCMatrix", m);
    }
    this->PointTB.Activate(win);
    prog->SetUniformi("pointTexture", this->PointTB.Unit);
    this->TetTB.Activate(win);
    prog->SetUniformi("tetTexture", this->TetTB.Unit);
    this->PieceTB.Activate(win);
    prog->SetUniformi("pieceTexture", this->PieceTB.Unit);
    if (this->CellData)
    {
      this->CellScalarTB.Activate(win);
      prog->SetUniformi("cellScalarTexture", this->CellScalarTB.Unit);
    }

    this->VAO->Bind();
    glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(this->Pieces.size() / 2));
    this->VAO->Release();
    profile.Phase(Mapper::PROFILE_DRAW, true);

    this->CellScalarTB.Deactivate(win);
    this->PieceTB.Deactivate(win);
    this->TetTB.Deactivate(win);
    this->PointTB.Deactivate(win);
    if (frame.NeedPsi)
    {
      this->PsiTexture->Deactivate();
    }
    this->NodeValueTB.Deactivate(win);
    this->NodePositionTB.Deactivate(win);
    if (frame.Opaque)
    {
      this->DepthTexture->Deactivate();
    }
  }
  ostate->PopFramebufferBindings();
}

// Composites the volume's image over the renderer's (magnified when coarser).
void vtkPartialPreIntegrationMapper::Internals::CompositeImage(vtkOpenGLRenderWindow* win, const Frame& frame)
{
  if (!this->Composite)
  {
    this->Composite.reset(new vtkOpenGLQuadHelper(win, nullptr, ppiCompositeFS, ""));
  }
  else
  {
    win->GetShaderCache()->ReadyShaderProgram(this->Composite->Program);
  }
  if (!this->Composite->Program)
  {
    return;
  }
  vtkOpenGLState* ostate = win->GetState();
  vtkOpenGLState::ScopedglBlendFuncSeparate sBlend(ostate);
  vtkOpenGLState::ScopedglEnableDisable sDepthTest(ostate, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable sBlendOn(ostate, GL_BLEND);
  vtkOpenGLState::ScopedglDepthMask sDepthMask(ostate);
  ostate->vtkglDisable(GL_DEPTH_TEST);
  ostate->vtkglDepthMask(GL_FALSE);
  ostate->vtkglEnable(GL_BLEND);
  ostate->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  vtkTextureObject* color = this->Framebuffer->GetColorAttachmentAsTextureObject(0);
  const int filter =
    frame.SampleDistance > 1.0 ? vtkTextureObject::Linear : vtkTextureObject::Nearest;
  color->SetMinificationFilter(filter);
  color->SetMagnificationFilter(filter);
  color->Activate();
  this->Composite->Program->SetUniformi("volumeTexture", color->GetTextureUnit());
  this->Composite->Render();
  color->Deactivate();
}

// The read-outs of the last render.
void vtkPartialPreIntegrationMapper::Internals::RecordFrame(Mapper* self, const Frame& frame)
{
  const int width = frame.ImageSize[0], height = frame.ImageSize[1];
  self->LastImageSize[0] = width;
  self->LastImageSize[1] = height;
  self->NumberOfCellsRendered = static_cast<vtkIdType>(this->Tets.size() / 4);
  self->NumberOfPiecesRendered = static_cast<vtkIdType>(this->Pieces.size() / 2);
  self->GPUMemoryBytes = static_cast<vtkIdType>(this->PointTB.Bytes + this->TetTB.Bytes +
    this->PieceTB.Bytes + (this->CellData ? this->CellScalarTB.Bytes : 0) +
    this->NodePositionTB.Bytes + this->NodeValueTB.Bytes +
    (this->DepthSize[0] > 0 ? 4 * static_cast<size_t>(this->DepthSize[0]) * this->DepthSize[1]
                            : 0) +
    4 * static_cast<size_t>(this->PsiTextureSize) * this->PsiTextureSize +
    16 * static_cast<size_t>(width) * height);
}

void vtkPartialPreIntegrationMapper::Internals::Release(vtkWindow* win)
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

size_t vtkPartialPreIntegrationMapper::Internals::CPUMemoryBytes() const
{
  size_t bytes = this->Sorter.MemoryBytes();
  for (const std::vector<float>* v : { &this->Points, &this->CellScalars, &this->Centroids,
         &this->Planes, &this->NodePositions, &this->NodeValues })
  {
    bytes += 4 * v->capacity();
  }
  for (const std::vector<uint32_t>* v : { &this->Tets, &this->PowerOrder, &this->Order,
         &this->CellNodes, &this->Pieces, &this->PointNodes })
  {
    bytes += 4 * v->capacity();
  }
  bytes += 4 * this->Neighbors.capacity() + 8 * this->Spheres.capacity() +
    sizeof(vtkIdType) * this->CellIds.capacity();
  return bytes;
}
