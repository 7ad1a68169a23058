#include "vtkPartialPreIntegrationReference.h"

#include "ppiReference.h"
#include "ppiVTKIsosurfaces.h"
#include "ppiVTKTransferFunction.h"

#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkDataSetTriangleFilter.h"
#include "vtkFloatArray.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolumeMapper.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkPartialPreIntegrationReference);

vtkPartialPreIntegrationReference::~vtkPartialPreIntegrationReference()
{
  this->SetArrayName(nullptr);
  this->SetOpaqueDepth(nullptr);
  this->SetLights(nullptr);
}

void vtkPartialPreIntegrationReference::SetLights(vtkLightCollection* lights)
{
  vtkSetObjectBodyMacro(Lights, vtkLightCollection, lights);
}

void vtkPartialPreIntegrationReference::SetOpaqueDepth(vtkFloatArray* depth)
{
  vtkSetObjectBodyMacro(OpaqueDepth, vtkFloatArray, depth);
}

void vtkPartialPreIntegrationReference::AddTranslucentPlane(
  double a, double b, double c, double d, double r, double g, double bl, double opacity)
{
  this->TranslucentPlanes.insert(this->TranslucentPlanes.end(), { a, b, c, d, r, g, bl, opacity });
  this->Modified();
}

void vtkPartialPreIntegrationReference::RemoveAllTranslucentPlanes()
{
  this->TranslucentPlanes.clear();
  this->Modified();
}

void vtkPartialPreIntegrationReference::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TranslucentPlanes: " << this->GetNumberOfTranslucentPlanes() << "\n";
  os << indent << "ArrayName: " << (this->ArrayName ? this->ArrayName : "(active scalars)") << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "OpaqueDepth: " << (this->OpaqueDepth ? "set" : "none") << "\n";
  os << indent
     << "AttenuationConvention: " << (this->AttenuationConvention == 0 ? "Linear" : "Logarithmic")
     << "\n";
  os << indent << "IsosurfacesInVolume: " << this->IsosurfacesInVolume << "\n";
  os << indent << "IsosurfaceOpacity: " << this->IsosurfaceOpacity << "\n";
  os << indent << "BlendMode: " << this->BlendMode << "\n";
  os << indent << "Lights: " << (this->Lights ? "set" : "a headlight") << "\n";
}

bool vtkPartialPreIntegrationReference::Render(vtkUnstructuredGrid* input,
  vtkVolumeProperty* property, vtkCamera* camera, int width, int height, vtkFloatArray* rgba)
{
  if (!input || !property || !camera || !rgba || width <= 0 || height <= 0)
  {
    vtkErrorMacro("Render needs a grid, a volume property, a camera, an output array and a "
                  "positive size");
    return false;
  }
  vtkNew<vtkDataSetTriangleFilter> tetrahedralize;
  if (input->GetNumberOfCells() > 0 &&
    (!input->IsHomogeneous() || input->GetCellType(0) != VTK_TETRA))
  {
    // as the mapper does
    tetrahedralize->SetInputData(input);
    tetrahedralize->TetrahedraOnlyOn();
    tetrahedralize->Update();
    input = tetrahedralize->GetOutput();
  }
  vtkDataArray* scalars = nullptr;
  bool cellData = false;
  if (this->ArrayName && *this->ArrayName)
  {
    scalars = input->GetPointData()->GetArray(this->ArrayName);
    if (!scalars)
    {
      scalars = input->GetCellData()->GetArray(this->ArrayName);
      cellData = scalars != nullptr;
    }
  }
  else
  {
    scalars = input->GetPointData()->GetScalars();
    if (!scalars)
    {
      scalars = input->GetCellData()->GetScalars();
      cellData = scalars != nullptr;
    }
  }
  rgba->SetNumberOfComponents(4);
  rgba->SetNumberOfTuples(static_cast<vtkIdType>(width) * height);
  rgba->FillValue(0.0f);
  if (input->GetNumberOfCells() == 0)
  {
    return true;
  }
  if (!scalars)
  {
    vtkErrorMacro("No scalars to integrate");
    return false;
  }

  std::vector<double> points(3 * static_cast<size_t>(input->GetNumberOfPoints()));
  for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
  {
    input->GetPoint(i, &points[3 * i]);
  }
  ppi::ScalarSelection selection;
  std::string error;
  if (!ppi::SelectScalars(property, scalars, selection, error))
  {
    vtkErrorMacro("Cannot integrate the array " << (scalars->GetName() ? scalars->GetName() : "")
                                                << ": " << error);
    return false;
  }
  std::vector<int64_t> tets;
  std::vector<vtkIdType> cellIds;
  vtkIdType npts;
  const vtkIdType* ids;
  vtkIdType skipped = 0;
  for (vtkIdType c = 0; c < input->GetNumberOfCells(); ++c)
  {
    input->GetCellPoints(c, npts, ids);
    if (input->GetCellType(c) != VTK_TETRA || npts != 4)
    {
      ++skipped;
      continue;
    }
    tets.insert(tets.end(), ids, ids + 4);
    cellIds.push_back(c);
  }
  if (skipped)
  {
    vtkErrorMacro(<< skipped << " cells are not tetrahedra and are ignored");
  }
  const ppi::Attenuation convention =
    this->AttenuationConvention == 0 ? ppi::Attenuation::Linear : ppi::Attenuation::Logarithmic;
  // the selected values (two dependent components: the colour scalar here,
  // the opacity scalar in opacityValues), each with its function of it in the
  // frame of its finite range, as the mapper does (precision for data far from zero)
  const auto prepare = [&](const ppi::ScalarSelection& which, ppi::Part part,
                         std::vector<double>& values, ppi::TransferFunction& tf,
                         double range[2]) -> bool
  {
    ppi::ScalarValues(scalars, which, cellData ? &cellIds : nullptr, values);
    range[0] = VTK_DOUBLE_MAX;
    range[1] = VTK_DOUBLE_MIN;
    for (double v : values)
    {
      if (std::isfinite(v))
      {
        range[0] = std::min(range[0], v);
        range[1] = std::max(range[1], v);
      }
    }
    if (!ppi::TransferFunctionFromProperty(property, range, convention, 4096, tf, error, part))
    {
      vtkErrorMacro("Invalid volume property: " << error);
      return false;
    }
    const ppi::ScalarFrame frame = ppi::ScalarFrame::ForRange(range[0], range[1]);
    for (double& v : values)
    {
      v = frame(v);
    }
    for (double& x : tf.Nodes)
    {
      x = frame(x);
    }
    return true;
  };
  std::vector<double> values, opacityValues;
  ppi::TransferFunction tf, opacityTF;
  double range[2] = { 0.0, 1.0 };
  ppi::Mesh mesh;
  if (selection.Dependent == 4)
  {
    const double unit = property->GetScalarOpacityUnitDistance(0);
    if (!(unit > 0) || !std::isfinite(unit))
    {
      vtkErrorMacro(
        "Invalid volume property: ScalarOpacityUnitDistance must be positive and finite");
      return false;
    }
    ppi::RGBTauValues(scalars, unit, convention, values, cellData ? &cellIds : nullptr);
    mesh.Components = ppi::Layout::RGBTau;
    mesh.Values = values.data();
  }
  else
  {
    const ppi::Part part =
      selection.Dependent == 2 ? ppi::Part::Colour : ppi::Part::ColourAndOpacity;
    ppi::ScalarSelection opacitySelection;
    opacitySelection.Component = 1;
    double opacityRange[2];
    if (!prepare(selection, part, values, tf, range) ||
      (selection.Dependent == 2 &&
        !prepare(opacitySelection, ppi::Part::Opacity, opacityValues, opacityTF, opacityRange)))
    {
      return false;
    }
    mesh.Scalars = values.data();
    mesh.Components = selection.Dependent == 2 ? ppi::Layout::ColourOpacity : ppi::Layout::Scalar;
    mesh.Values = selection.Dependent == 2 ? opacityValues.data() : nullptr;
  }
  const ppi::ScalarFrame frame = ppi::ScalarFrame::ForRange(range[0], range[1]);
  mesh.Points = points.data();
  mesh.Tets = tets.data();
  mesh.NumberOfTets = static_cast<int64_t>(tets.size() / 4);
  mesh.CellScalars = cellData;
  ppi::View view;
  vtkMatrix4x4* m =
    camera->GetCompositeProjectionTransformMatrix(static_cast<double>(width) / height, -1, 1);
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      view.WorldToClip[4 * r + c] = m->GetElement(r, c);
    }
  }
  view.Width = width;
  view.Height = height;
  std::vector<ppi::Layer> layers(this->TranslucentPlanes.size() / 8);
  for (size_t l = 0; l < layers.size(); ++l)
  {
    const double* p = this->TranslucentPlanes.data() + 8 * l;
    std::copy(p, p + 4, layers[l].Plane);
    std::copy(p + 4, p + 7, layers[l].Colour);
    layers[l].Opacity = std::min(1.0, std::max(0.0, p[7]));
  }
  view.Layers = layers.data();
  view.NumberOfLayers = static_cast<int>(layers.size());
  if (this->OpaqueDepth)
  {
    if (this->OpaqueDepth->GetNumberOfValues() != static_cast<vtkIdType>(width) * height)
    {
      vtkErrorMacro("OpaqueDepth has " << this->OpaqueDepth->GetNumberOfValues()
                                       << " values, the image " << width * height);
      return false;
    }
    view.Depth = this->OpaqueDepth->GetPointer(0);
  }
  // isosurfaces, as the mapper draws them (none for cell data: the scalar is
  // constant in each cell)
  ppi::Isosurfaces surfaces;
  const bool surfacesOnly = this->BlendMode == vtkVolumeMapper::ISOSURFACE_BLEND;
  if ((this->IsosurfacesInVolume || surfacesOnly) && !cellData && !selection.Dependent)
  {
    ppi::IsosurfacesFromProperty(property, this->IsosurfaceOpacity, range, frame, surfaces);
    surfaces.SurfacesOnly = surfacesOnly;
    if (surfaces.Lighting.Enabled)
    {
      if (this->Lights)
      {
        ppi::LightsFromCollection(this->Lights, nullptr, surfaces.Lighting.Lights);
      }
      else
      {
        ppi::Light headlight;
        double d[3];
        camera->GetDirectionOfProjection(d);
        std::copy(d, d + 3, headlight.Direction.begin());
        surfaces.Lighting.Lights.push_back(headlight);
      }
    }
  }
  else if (surfacesOnly)
  {
    surfaces.SurfacesOnly = true; // cell data: no surfaces, nothing drawn
  }
  std::vector<float> image;
  ppi::RenderExact(mesh, tf, view, image, this->NumberOfThreads,
    surfaces.Empty() && !surfaces.SurfacesOnly ? nullptr : &surfaces, &opacityTF);
  std::copy(image.begin(), image.end(), rgba->GetPointer(0));
  rgba->Modified();
  return true;
}
