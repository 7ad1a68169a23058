// The CPU phases of vtkPartialPreIntegrationMapper::Render(): the mesh, the
// scalars and the transfer function as the GPU sees them, the view, the
// visibility order and the pieces. The GL phases are in
// vtkPartialPreIntegrationMapperInternals.cxx.
#include "vtkPartialPreIntegrationMapperInternals.h"

#include "ppiOverlap.h"
#include "ppiTetra.h"
#include "ppiVTKIsosurfaces.h"

#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellType.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkLightCollection.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPoints.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolume.h"
#include "vtkVolumeMapper.h"
#include "vtkVolumeProperty.h"
#include "vtk_glew.h"

#include <algorithm>
#include <cmath>

// Other cells than tetrahedra: tetrahedralize (as ParaView's volume representation does).
vtkUnstructuredGrid* vtkPartialPreIntegrationMapper::Internals::Tetrahedra(
  Mapper* self, vtkUnstructuredGrid* input)
{
  if (!input || input->GetNumberOfCells() == 0 || input->GetNumberOfPoints() == 0)
  {
    return nullptr; // nothing to draw
  }
  // IsHomogeneous reads every cell's type: once per change of the input
  vtkUnsignedCharArray* types = input->GetCellTypesArray();
  const std::array<vtkMTimeType, 2> typesKey = { input->GetMTime(), types ? types->GetMTime() : 0 };
  if (typesKey != this->CellTypesKey)
  {
    this->AllTetrahedra = input->IsHomogeneous() && input->GetCellType(0) == VTK_TETRA;
    this->CellTypesKey = typesKey;
  }
  if (this->AllTetrahedra)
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
bool vtkPartialPreIntegrationMapper::Internals::UpdateMesh(
  Mapper* self, vtkUnstructuredGrid* input, vtkOpenGLRenderWindow* win)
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
  this->Overlapping.clear();
  this->OverlapCount = 0;
  this->OverlapSearched = false;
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
      this->Centroids.push_back(static_cast<float>(0.25 * (q[0][j] + q[1][j] + q[2][j] + q[3][j])));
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
bool vtkPartialPreIntegrationMapper::Internals::UpdateScalars(Mapper* self, vtkDataArray* scalars,
  bool cellData, vtkVolumeProperty* property, bool force, bool& changed)
{
  ppi::ScalarSelection selection;
  std::string error;
  if (!ppi::SelectScalars(property, scalars, selection, error))
  {
    if (error != this->ReportedScalarError) // once, not every frame
    {
      vtkErrorWithObjectMacro(self,
        "Cannot volume render the array " << (scalars->GetName() ? scalars->GetName() : "(unnamed)")
                                          << ": " << error);
      this->ReportedScalarError = error;
    }
    return false;
  }
  this->ReportedScalarError.clear();
  this->Scalars = scalars;
  changed = force || this->ScalarArray != scalars || this->ScalarTime != scalars->GetMTime() ||
    this->CellData != cellData || !(this->Selection == selection);
  if (!changed)
  {
    return true;
  }
  this->CellData = cellData;
  this->Selection = selection;
  // the selected values, their finite range and the points that have none
  vtkIdType nonFinite = 0;
  const auto valuesOf = [&](const ppi::ScalarSelection& which, std::vector<double>& values,
                          double range[2], std::vector<bool>& bad)
  {
    ppi::ScalarValues(scalars, which, cellData ? &this->CellIds : nullptr, values);
    range[0] = VTK_DOUBLE_MAX;
    range[1] = VTK_DOUBLE_MIN;
    bad.resize(values.size(), false);
    for (size_t i = 0; i < values.size(); ++i)
    {
      const double s = values[i];
      if (std::isfinite(s))
      {
        range[0] = std::min(range[0], s);
        range[1] = std::max(range[1], s);
      }
      nonFinite += !std::isfinite(s) && !bad[i];
      bad[i] = bad[i] || !std::isfinite(s);
    }
  };
  std::vector<double> values;
  std::vector<bool> bad;
  valuesOf(selection, values, this->ScalarRange, bad);
  this->PointValues.clear();
  this->CellColourOpacity.clear();
  if (selection.Dependent == 2 && cellData)
  {
    // colour and opacity scalars of each cell: its r, g, b, tau are made in
    // UpdateTransferFunction (they need the functions)
    ppi::ScalarSelection opacity;
    opacity.Component = 1;
    std::vector<double> o;
    valuesOf(opacity, o, this->OpacityRange, bad);
    this->CellColourOpacity.resize(2 * o.size());
    for (size_t k = 0; k < o.size(); ++k)
    {
      this->CellColourOpacity[2 * k] = values[k];
      this->CellColourOpacity[2 * k + 1] = o[k];
    }
  }
  else if (selection.Dependent == 2)
  {
    // the opacity scalar, component 1, in the frame of its own range
    ppi::ScalarSelection opacity;
    opacity.Component = 1;
    std::vector<double> o;
    valuesOf(opacity, o, this->OpacityRange, bad);
    this->OpacityFrame = ppi::ScalarFrame::ForRange(this->OpacityRange[0], this->OpacityRange[1]);
    this->PointValues.assign(4 * o.size(), 0.0f);
    for (size_t i = 0; i < o.size(); ++i)
    {
      this->PointValues[4 * i] = static_cast<float>(this->OpacityFrame(o[i]));
    }
  }
  else if (selection.Dependent == 4)
  {
    // r, g, b, tau: made in UpdateTransferFunction (tau needs the unit
    // distance); the scalar is not used
    nonFinite = 0;
    for (size_t k = 0; k < values.size(); ++k)
    {
      double rgba[4];
      scalars->GetTuple(cellData ? this->CellIds[k] : static_cast<vtkIdType>(k), rgba);
      nonFinite += !(std::isfinite(rgba[0] + rgba[1] + rgba[2] + rgba[3]));
    }
    std::fill(values.begin(), values.end(), 0.0);
    this->ScalarRange[0] = this->ScalarRange[1] = 0.0;
  }
  this->ValueFrame = ppi::ScalarFrame::ForRange(this->ScalarRange[0], this->ScalarRange[1]);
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

// The isosurfaces asked for (ppiVTKIsosurfaces): their values in the scalars'
// frame, colours and opacities. changed: they differ from the last render's
// (then the nodes are rebuilt).
bool vtkPartialPreIntegrationMapper::Internals::UpdateIsosurfaces(
  Mapper* self, vtkVolumeProperty* property, bool& changed)
{
  ppi::Isosurfaces next;
  next.SurfacesOnly = self->BlendMode == vtkVolumeMapper::ISOSURFACE_BLEND;
  int nan = 0;
  if (self->IsosurfacesInVolume || next.SurfacesOnly)
  {
    if (this->CellData || this->Selection.Dependent)
    {
      if (!this->WarnedCellDataSurfaces)
      {
        vtkWarningWithObjectMacro(
          self, << (this->CellData ? "Isosurfaces of cell scalars are not drawn (the scalar "
                                     "is constant in each cell)"
                                   : "Isosurfaces are not drawn for dependent components"));
        this->WarnedCellDataSurfaces = true;
      }
    }
    else
    {
      nan = ppi::IsosurfacesFromProperty(
        property, self->IsosurfaceOpacity, this->ScalarRange, this->ValueFrame, next);
    }
  }
  if (nan && nan != this->ReportedNaNIsoValues)
  {
    vtkWarningWithObjectMacro(
      self, << nan << " isosurface value" << (nan > 1 ? "s are" : " is") << " NaN and ignored");
  }
  this->ReportedNaNIsoValues = nan;
  changed = next.Values != this->Surfaces.Values || next.Colours != this->Surfaces.Colours ||
    next.SurfacesOnly != this->Surfaces.SurfacesOnly;
  this->Surfaces = std::move(next);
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
  const int dependent = this->Selection.Dependent;
  const ppi::Part part = dependent == 2 ? ppi::Part::Colour : ppi::Part::ColourAndOpacity;
  this->OpacityTF = ppi::TransferFunction();
  if (!ppi::TransferFunctionFromProperty(property, this->ScalarRange, convention,
        self->TransferFunctionSize, this->TF, error, part) ||
    (dependent == 2 &&
      !ppi::TransferFunctionFromProperty(property, this->OpacityRange, convention,
        self->TransferFunctionSize, this->OpacityTF, error, ppi::Part::Opacity)))
  {
    vtkErrorWithObjectMacro(self, "Invalid volume property: " << error);
    this->Property = nullptr;
    return false;
  }
  if (dependent == 2 && this->OpacityTF.Nodes.empty())
  {
    this->TF = ppi::TransferFunction(); // no opacity: nothing is visible
  }
  if (dependent == 4)
  {
    // direct RGBA: no function (one node, so the buffers are not empty); the
    // points' r, g, b, tau for this unit distance and convention
    this->TF.Nodes.assign(1, 0.0);
    this->TF.Values.assign(1, { 0, 0, 0, 0 });
    std::vector<double> rgbTau;
    ppi::RGBTauValues(
      this->Scalars, unitDistance, convention, rgbTau, this->CellData ? &this->CellIds : nullptr);
    this->PointValues.assign(rgbTau.begin(), rgbTau.end());
  }
  if (dependent == 2 && this->CellData)
  {
    // constant in each cell: r, g, b of the colour function at its colour
    // scalar, tau of the opacity function at its opacity scalar (in double)
    const size_t n = this->CellColourOpacity.size() / 2;
    this->PointValues.resize(4 * n);
    for (size_t k = 0; k < n; ++k)
    {
      const double c = this->CellColourOpacity[2 * k], o = this->CellColourOpacity[2 * k + 1];
      const std::array<double, 4> colour =
        this->TF.Nodes.empty() ? std::array<double, 4>{ 0, 0, 0, 0 } : this->TF.Evaluate(c);
      const double tau = this->OpacityTF.Nodes.empty() ? 0.0 : this->OpacityTF.Evaluate(o)[3];
      for (int j = 0; j < 3; ++j)
      {
        this->PointValues[4 * k + j] = static_cast<float>(std::isfinite(c) ? colour[j] : c);
      }
      this->PointValues[4 * k + 3] =
        static_cast<float>(std::isfinite(o) ? std::min(tau, ppi::MaximumTau) : o);
    }
  }
  const std::vector<double>& nodes = this->TF.Nodes;
  this->ConstantTau = !nodes.empty() && !dependent;
  for (const auto& v : this->TF.Values)
  {
    this->ConstantTau = this->ConstantTau && v[3] == this->TF.Values.front()[3];
  }
  this->OpacityPositions.clear();
  this->OpacityValues.clear();
  for (const size_t k : dependent == 2 ? ppi::KeyNodes(this->OpacityTF) : std::vector<size_t>())
  {
    this->OpacityPositions.push_back(
      static_cast<float>(this->OpacityFrame(this->OpacityTF.Nodes[k])));
    for (int c = 0; c < 4; ++c)
    {
      this->OpacityValues.push_back(
        static_cast<float>(std::min(this->OpacityTF.Values[k][c], ppi::MaximumTau)));
    }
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
  // each iso value is a node too (on the straight line between its key
  // nodes, so the function is unchanged) that carries its surface; a value
  // equal to a node (in float) makes that node (the last of equal ones) carry it
  this->NodeSurfaces.clear();
  this->SurfaceNodes = 0;
  if (!this->Surfaces.Empty())
  {
    std::vector<double> keyX; // the key nodes in double, in the frame
    for (const size_t k : ppi::KeyNodes(this->TF))
    {
      keyX.push_back(this->ValueFrame(nodes[k]));
    }
    this->NodeSurfaces.assign(this->NodePositions.size() * 4, 0.0f);
    for (size_t i = 0; i < this->Surfaces.Values.size(); ++i)
    {
      const double x = this->Surfaces.Values[i];
      const float xf = static_cast<float>(x);
      const size_t p = static_cast<size_t>(
        std::upper_bound(this->NodePositions.begin(), this->NodePositions.end(), xf) -
        this->NodePositions.begin());
      size_t at = p - 1;
      if (p == 0 || this->NodePositions[p - 1] != xf)
      {
        at = p;
        float value[4];
        for (int c = 0; c < 4; ++c)
        {
          const double v0 = this->NodeValues[4 * (p > 0 ? p - 1 : 0) + c];
          const double v1 = this->NodeValues[4 * (p < keyX.size() ? p : p - 1) + c];
          const double x0 = p > 0 ? keyX[p - 1] : x, x1 = p < keyX.size() ? keyX[p] : x;
          const double w = x1 > x0 ? (x - x0) / (x1 - x0) : 0.0;
          value[c] = static_cast<float>(v0 == v1 ? v0 : (1 - w) * v0 + w * v1);
        }
        this->NodePositions.insert(this->NodePositions.begin() + at, xf);
        this->NodeValues.insert(this->NodeValues.begin() + 4 * at, value, value + 4);
        this->NodeSurfaces.insert(this->NodeSurfaces.begin() + 4 * at, 4, 0.0f);
        keyX.insert(keyX.begin() + at, x);
      }
      if (this->NodeSurfaces[4 * at + 3] == 0.0f && this->Surfaces.Colours[i][3] > 0)
      {
        for (int c = 0; c < 4; ++c)
        {
          this->NodeSurfaces[4 * at + c] = static_cast<float>(this->Surfaces.Colours[i][c]);
        }
        ++this->SurfaceNodes;
      }
    }
  }
  // which cells they cut: a cut cell is one piece (its first interval) or, split, one per interval
  const float* values = this->CellData ? this->CellScalars.data() : this->Points.data() + 3;
  const size_t stride = this->CellData ? 1 : 4;
  const size_t nvalues = this->CellData ? this->CellScalars.size() : this->Points.size() / 4;
  ppi::NodeBrackets(this->NodePositions, values, nvalues, stride, this->PointNodes);
  this->NeedsSplit = ppi::CellNodes(this->Tets.data(), this->CellIds.size(), this->CellData,
    this->PointNodes, values, stride, this->CellNodes);
  // dependent components: cut cells are drawn once, the fragment shader
  // walks the nodes (each piece's interval: where its colour nodes begin)
  this->NeedsSplit = this->NeedsSplit && !dependent;
  // each cell's scalar as a plane, for the order of its pieces (point scalars only: cell data is
  // never split)
  if (this->NeedsSplit && !this->CellData)
  {
    ppi::ScalarPlanes(this->Planes.data(), this->Points.data(), this->Tets.data(),
      this->CellIds.size(), this->ScalarPlanes);
  }
  this->SplitPieces = 0;
  for (size_t c = 0; c < this->CellIds.size(); ++c)
  {
    this->SplitPieces += this->CellNodes[2 * c + 1] - this->CellNodes[2 * c] + 1;
  }
  this->TransferFunctionTime = tfTime;
  this->UnitDistance = unitDistance;
  this->Channels = channels;
  this->Property = property;
  this->Convention = self->AttenuationConvention;
  this->TransferFunctionSamples = self->TransferFunctionSize;
  return true;
}

// The camera in double: model (re-centred) to view, view to clip, the eye in
// model coordinates; the image size for this render's sample distance.
bool vtkPartialPreIntegrationMapper::Internals::SetUpFrame(
  Mapper* self, vtkRenderer* renderer, vtkVolume* volume, vtkOpenGLRenderWindow* win, Frame& frame)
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
  const std::array<double, 11> orderKey = { eye[0], eye[1], eye[2], dir[0], dir[1], dir[2],
    static_cast<double>(perspective), static_cast<double>(self->DepthSortMode),
    static_cast<double>(this->GeometryTime), static_cast<double>(self->GeometryUploadCount),
    static_cast<double>(self->PerPixelOverlaps) };
  if (orderKey == this->OrderKey && this->Order.size() == ncells)
  {
    return;
  }
  if (self->DepthSortMode == Mapper::TOPOLOGICAL)
  {
    if (this->Neighbors.size() != this->Tets.size()) // once per mesh
    {
      ppi::TetNeighbors(this->Tets.data(), ncells, this->Neighbors, this->Planes.data());
      this->Sorter.SetMesh(this->Points.data(), 4, this->Tets.data(), this->Spheres.data(),
        this->Neighbors.data(), ncells);
      this->OverlapSearched = false;
    }
    // a mesh with inverted cells: which cells overlap (the pixels they cover go per pixel)
    if (self->PerPixelOverlaps && !this->OverlapSearched)
    {
      this->Overlapping.clear();
      this->OverlapCount = 0;
      if (std::any_of(this->Neighbors.begin(), this->Neighbors.end(), [](int32_t m) { return m <= -2; }))
      {
        this->OverlapCount =
          ppi::OverlappingCells(this->Points.data(), 4, this->Tets.data(), ncells, this->Overlapping,
            this->Planes.data());
      }
      this->OverlapSearched = true;
    }
    self->LastSortCycles = static_cast<vtkIdType>(this->Sorter.SortTopological(this->Points.data(),
      this->Tets.data(), this->Planes.data(), this->Neighbors.data(), this->Centroids.data(),
      this->Spheres.data(), ncells, eye, dir, perspective, this->Order));
    // where cells overlap and the order also broke cycles or went without its boundary
    // pairs, it may be wrong on rays through no overlap too: every pixel keeps a list
    this->ListEveryPixel = this->OverlapCount > 0 &&
      (self->LastSortCycles > 0 || this->Sorter.LastPairsGivenUp());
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
// Isosurfaces need the pieces: with them cells are split whatever the
// settings, and surfaces alone (ISOSURFACE_BLEND) draw only the pieces that
// carry a surface at their lower bound.
void vtkPartialPreIntegrationMapper::Internals::UpdatePieces(Mapper* self, Frame& frame)
{
  const bool surfaces = this->SurfaceNodes > 0;
  // pieces, unless they would be many: then the fragment loop (exact too)
  const bool fewPieces = static_cast<double>(this->SplitPieces) <=
    self->MaximumPiecesPerCell * static_cast<double>(this->CellIds.size());
  frame.Split = this->NeedsSplit && !this->CellData &&
    (surfaces ||
      (self->SplitAtTransferFunctionNodes && fewPieces &&
        self->IntegrationMode != Mapper::AVERAGE));
  frame.Surfaces = surfaces && frame.Split;
  frame.SurfacesOnly = this->Surfaces.SurfacesOnly;
  const std::array<double, 2> piecesKey = { static_cast<double>(frame.Split),
    static_cast<double>(self->TransferFunctionUploadCount) };
  frame.Lists = self->PerPixelOverlaps && self->DepthSortMode == Mapper::TOPOLOGICAL &&
    this->OverlapCount > 0 && !frame.Peel && ppi::GLFragmentLists::Supported();
  self->LastRenderOverlappingCells =
    self->DepthSortMode == Mapper::TOPOLOGICAL ? static_cast<vtkIdType>(this->OverlapCount) : 0;
  if (piecesKey == this->PiecesKey)
  {
    return;
  }
  ppi::OrderPieces(this->Order, this->CellNodes.data(), frame.Split, this->NodePositions,
    this->ScalarPlanes.data(), frame.EyeMC, frame.DirMC, frame.Perspective, this->Pieces);
  if (frame.SurfacesOnly)
  {
    size_t kept = 0;
    for (size_t k = 0; frame.Surfaces && k + 1 < this->Pieces.size(); k += 2)
    {
      const uint32_t j = this->Pieces[k + 1] & ~ppi::PieceClip;
      if ((this->Pieces[k + 1] & ppi::PieceClip) && j > 0 &&
        this->NodeSurfaces[4 * (j - 1) + 3] > 0)
      {
        this->Pieces[kept++] = this->Pieces[k];
        this->Pieces[kept++] = this->Pieces[k + 1];
      }
    }
    this->Pieces.resize(kept);
  }
  this->PieceTB.Upload(this->Pieces, GL_RG32UI);
  this->OverlapPieces.clear();
  for (size_t k = 0; this->OverlapCount > 0 && k + 1 < this->Pieces.size(); k += 2)
  {
    if (this->Overlapping[this->Pieces[k]])
    {
      this->OverlapPieces.push_back(this->Pieces[k]);
      this->OverlapPieces.push_back(this->Pieces[k + 1]);
    }
  }
  this->OverlapPieceTB.Upload(this->OverlapPieces, GL_RG32UI);
  this->PiecesKey = piecesKey;
}

// The lights of the isosurfaces, in view coordinates (when they are lit).
void vtkPartialPreIntegrationMapper::Internals::UpdateLights(
  Mapper* self, vtkRenderer* renderer, Frame& frame)
{
  frame.Shade = frame.Surfaces && this->Surfaces.Lighting.Enabled;
  frame.LightCount = 0;
  if (!frame.Shade)
  {
    return;
  }
  const int positional = ppi::LightsFromCollection(renderer->GetLights(),
    renderer->GetActiveCamera()->GetModelViewTransformMatrix(), this->Lights);
  const int count = static_cast<int>(this->Lights.size());
  if ((positional || count > MaxLights) && !this->WarnedLights)
  {
    vtkWarningWithObjectMacro(self,
      "Isosurfaces are lit by directional lights only, at most "
        << MaxLights << ": " << positional << " positional light(s) lit as directional, "
        << std::max(0, count - MaxLights) << " light(s) beyond the first " << MaxLights
        << " ignored");
    this->WarnedLights = true;
  }
  frame.LightCount = std::min(count, static_cast<int>(MaxLights));
  for (int l = 0; l < frame.LightCount; ++l)
  {
    for (int c = 0; c < 3; ++c)
    {
      frame.LightDirections[3 * l + c] = static_cast<float>(this->Lights[l].Direction[c]);
      frame.LightColours[3 * l + c] = static_cast<float>(this->Lights[l].Colour[c]);
    }
  }
}

size_t vtkPartialPreIntegrationMapper::Internals::CPUMemoryBytes() const
{
  size_t bytes = this->Sorter.MemoryBytes();
  for (const std::vector<float>* v : { &this->Points, &this->CellScalars, &this->Centroids,
         &this->Planes, &this->NodePositions, &this->NodeValues, &this->NodeSurfaces,
         &this->PointValues, &this->OpacityPositions, &this->OpacityValues })
  {
    bytes += 4 * v->capacity();
  }
  for (const std::vector<uint32_t>* v : { &this->Tets, &this->PowerOrder, &this->Order,
         &this->CellNodes, &this->Pieces, &this->PointNodes, &this->OverlapPieces })
  {
    bytes += 4 * v->capacity();
  }
  bytes += 4 * this->Neighbors.capacity() + this->Overlapping.capacity() + 8 * this->Spheres.capacity() +
    8 * this->ScalarPlanes.capacity() + sizeof(vtkIdType) * this->CellIds.capacity();
  return bytes;
}
