#include "vtkPartialPreIntegrationRepresentation.h"

#include "vtkAlgorithm.h"
#include "vtkAlgorithmOutput.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkCommand.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkContourValues.h"
#include "vtkDataSetTriangleFilter.h"
#include "vtkDataObject.h"
#include "vtkDataSet.h"
#include "vtkInformation.h"
#include "vtkInformationRequestKey.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPVLODVolume.h"
#include "vtkPVRenderView.h"
#include "vtkPartialPreIntegrationMapper.h"
#include "vtkPointData.h"
#include "vtkResampleToImage.h"
#include "vtkThreshold.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolumeProperty.h"
#include "vtkVolumeRepresentationPreprocessor.h"

#include <algorithm>
#include <cmath>
#include <cstring>

vtkStandardNewMacro(vtkPartialPreIntegrationRepresentation);

// One line per mapper setting: forwards Set<name>/Get<name> to the mapper and
// reports a value the mapper clamped or refused. A changed setting may need
// other shaders: the mapper tries to build them again.
#define vtkPPIForwardSettingMacro(name, type)                                                      \
  void vtkPartialPreIntegrationRepresentation::Set##name(type value)                               \
  {                                                                                                \
    if (this->Mapper->Get##name() == value)                                                        \
    {                                                                                              \
      return;                                                                                      \
    }                                                                                              \
    this->Mapper->Set##name(value);                                                                \
    this->ShadersFailed = false;                                                                   \
    if (this->Mapper->Get##name() != value)                                                        \
    {                                                                                              \
      vtkErrorMacro(<< #name " = " << value << " is not accepted by "                              \
                    << this->Mapper->GetClassName() << "; it uses " << this->Mapper->Get##name()); \
    }                                                                                              \
  }                                                                                                \
  type vtkPartialPreIntegrationRepresentation::Get##name()                                         \
  {                                                                                                \
    return this->Mapper->Get##name();                                                              \
  }

vtkPPIForwardSettingMacro(IntegrationMode, int) vtkPPIForwardSettingMacro(PsiTableSize, int)
  vtkPPIForwardSettingMacro(SplitAtTransferFunctionNodes, bool) vtkPPIForwardSettingMacro(
    AttenuationConvention, int) vtkPPIForwardSettingMacro(DepthSortMode, int)
      vtkPPIForwardSettingMacro(PerPixelOverlaps, bool)
    vtkPPIForwardSettingMacro(ImageSampleDistance, double) vtkPPIForwardSettingMacro(
      InteractiveImageSampleDistance, double) vtkPPIForwardSettingMacro(IsosurfacesInVolume, bool)
      vtkPPIForwardSettingMacro(IsosurfaceOpacity, double) vtkPPIForwardSettingMacro(BlendMode, int)

  //------------------------------------------------------------------------------
  void vtkPartialPreIntegrationRepresentation::SetIsosurfaceValue(int i, double value)
{
  this->Property->GetIsoSurfaceValues()->SetValue(i, value);
}

//------------------------------------------------------------------------------
void vtkPartialPreIntegrationRepresentation::SetNumberOfIsosurfaces(int number)
{
  this->Property->GetIsoSurfaceValues()->SetNumberOfContours(number);
}

//------------------------------------------------------------------------------
void vtkPartialPreIntegrationRepresentation::SetShade(bool shade)
{
  this->Property->SetShade(shade);
}

//------------------------------------------------------------------------------
vtkPartialPreIntegrationRepresentation::vtkPartialPreIntegrationRepresentation()
  : Mapper(vtkPartialPreIntegrationMapper::New())
  , LODVolumeMapper(vtkPartialPreIntegrationMapper::New())
{
  this->AddVolumeMapper(GetMapperName(), this->Mapper);
  this->Superclass::SetActiveVolumeMapper(GetMapperName());
  this->Mapper->AddObserver(
    vtkCommand::ErrorEvent, this, &vtkPartialPreIntegrationRepresentation::OnMapperMessage);
  this->Mapper->AddObserver(
    vtkCommand::WarningEvent, this, &vtkPartialPreIntegrationRepresentation::OnMapperMessage);
  // the LOD mapper's messages are reported as the mapper's
  this->LODVolumeMapper->AddObserver(
    vtkCommand::ErrorEvent, this, &vtkPartialPreIntegrationRepresentation::OnMapperMessage);
  this->LODVolumeMapper->AddObserver(
    vtkCommand::WarningEvent, this, &vtkPartialPreIntegrationRepresentation::OnMapperMessage);
}

//------------------------------------------------------------------------------
vtkPartialPreIntegrationRepresentation::~vtkPartialPreIntegrationRepresentation()
{
  this->Mapper->RemoveObservers(vtkCommand::ErrorEvent);
  this->Mapper->RemoveObservers(vtkCommand::WarningEvent);
  this->Mapper->Delete();
  this->LODVolumeMapper->RemoveObservers(vtkCommand::ErrorEvent);
  this->LODVolumeMapper->RemoveObservers(vtkCommand::WarningEvent);
  this->LODVolumeMapper->Delete();
}

//------------------------------------------------------------------------------
void vtkPartialPreIntegrationRepresentation::SetActiveVolumeMapper(const char* name)
{
  if (!name || std::strcmp(name, GetMapperName()) != 0)
  {
    vtkErrorMacro("vtkPartialPreIntegrationRepresentation renders with the \""
      << GetMapperName() << "\" mapper only, not \"" << (name ? name : "(null)")
      << "\"; use the \"Volume\" representation for ParaView's other mappers");
  }
  this->Superclass::SetActiveVolumeMapper(GetMapperName());
}

//------------------------------------------------------------------------------
int vtkPartialPreIntegrationRepresentation::FillInputPortInformation(int, vtkInformation* info)
{
  // vtkVolumeRepresentationPreprocessor tetrahedralizes any vtkDataSet; the
  // stock class limits itself to unstructured grids (structured grids have
  // their own subclass).
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGridBase");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkStructuredGrid");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkCompositeDataSet");
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

namespace
{
const char* const NoCellsMessage =
  "Partial Pre-Integration: the data has no 3D cells: nothing to volume render. The "
  "representation draws 3D cells (tetrahedra, hexahedra, wedges, ...); show 2D data as "
  "Surface.";
}

//------------------------------------------------------------------------------
void vtkPartialPreIntegrationRepresentation::Report(bool error, const std::string& message)
{
  ++this->MessagesSinceRender;
  if (!this->Reported.insert(message).second)
  {
    return;
  }
  if (error)
  {
    vtkErrorMacro(<< message);
  }
  else
  {
    vtkWarningMacro(<< message);
  }
}

//------------------------------------------------------------------------------
void vtkPartialPreIntegrationRepresentation::OnMapperMessage(
  vtkObject*, unsigned long event, void* data)
{
  // "ERROR: In <file>, line <n>\n<class> (<address>): <message>\n\n": keep the message
  std::string text = data ? static_cast<const char*>(data) : "";
  const size_t object = text.find(this->Mapper->GetClassName());
  const size_t colon = text.find("): ", object == std::string::npos ? 0 : object);
  if (colon != std::string::npos)
  {
    text = text.substr(colon + 3);
  }
  text.erase(text.find_last_not_of(" \n") + 1);

  // What to do about it in ParaView (the mapper's messages name the cause).
  std::string todo;
  if (text.find("is not in the array") != std::string::npos ||
    text.find("VectorMode") != std::string::npos)
  {
    todo = "Colour by the array's Magnitude or by one of its components (the component list "
           "next to the array in the Coloring controls; in Python ColorBy(display, ('POINTS', "
           "name, 'Magnitude'))). Nothing is drawn until then.";
  }
  else if (text.find("shaders") != std::string::npos ||
    text.find("OpenGL render window") != std::string::npos)
  {
    this->ShadersFailed = true;
    todo = "This OpenGL context cannot run Partial Pre-Integration: it needs OpenGL 3.2 with "
           "geometry shaders, texture buffers and 32-bit float render targets (the driver's "
           "log, if any, is above). Nothing is drawn: use the \"Volume\" representation, or "
           "start ParaView with a driver that has them (Mesa's llvmpipe: "
           "LIBGL_ALWAYS_SOFTWARE=1).";
  }
  else if (text.find("ScalarOpacityUnitDistance") != std::string::npos)
  {
    todo = "Set Scalar Opacity Unit Distance (Properties panel) to a positive value. Nothing "
           "is drawn until then.";
  }
  else if (text.find("no 3D cells") != std::string::npos)
  {
    this->Report(event == vtkCommand::ErrorEvent, NoCellsMessage);
    return;
  }
  this->Report(event == vtkCommand::ErrorEvent,
    "Partial Pre-Integration: " + text + (todo.empty() ? "" : ". " + todo));
}

//------------------------------------------------------------------------------
void vtkPartialPreIntegrationRepresentation::SetVolumeLOD(bool on)
{
  if (this->VolumeLOD != on)
  {
    this->VolumeLOD = on;
    this->MarkModified(); // the LOD piece is made again
  }
}

//------------------------------------------------------------------------------
void vtkPartialPreIntegrationRepresentation::SetVolumeLODCells(int cells)
{
  cells = std::max(1000, cells);
  if (this->VolumeLODCells != cells)
  {
    this->VolumeLODCells = cells;
    this->MarkModified();
  }
}

//------------------------------------------------------------------------------
namespace
{
// The mesh resampled on a grid of about `cells` tetrahedra over its bounds
// (every point array interpolated), tetrahedralized, keeping the cells whose
// corners all lie in the mesh. nullptr for meshes this small.
vtkSmartPointer<vtkDataObject> CoarseVolume(vtkUnstructuredGrid* grid, int cells)
{
  if (!grid || grid->GetNumberOfCells() <= cells)
  {
    return nullptr;
  }
  double b[6];
  grid->GetBounds(b);
  const double size[3] = { b[1] - b[0], b[3] - b[2], b[5] - b[4] };
  const double volume = std::max(size[0], 1e-30) * std::max(size[1], 1e-30) * std::max(size[2], 1e-30);
  // 5 tetrahedra per voxel
  const double h = std::cbrt(volume * 5.0 / cells);
  int dims[3];
  for (int a = 0; a < 3; ++a)
  {
    dims[a] = std::max(2, static_cast<int>(std::lround(size[a] / h)) + 1);
  }
  vtkNew<vtkResampleToImage> resample;
  resample->SetInputDataObject(grid);
  resample->SetUseInputBounds(true);
  resample->SetSamplingDimensions(dims);
  vtkNew<vtkDataSetTriangleFilter> tetrahedra;
  tetrahedra->SetInputConnection(resample->GetOutputPort());
  tetrahedra->TetrahedraOnlyOn();
  vtkNew<vtkThreshold> inside;
  inside->SetInputConnection(tetrahedra->GetOutputPort());
  inside->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, resample->GetMaskArrayName());
  inside->SetUpperThreshold(0.5); // THRESHOLD_UPPER keeps values >= it
  inside->SetThresholdFunction(vtkThreshold::THRESHOLD_UPPER);
  inside->AllScalarsOn();
  inside->Update();
  vtkNew<vtkUnstructuredGrid> out;
  out->ShallowCopy(inside->GetOutput());
  return out.Get();
}
}

//------------------------------------------------------------------------------
int vtkPartialPreIntegrationRepresentation::ProcessViewRequest(
  vtkInformationRequestKey* request, vtkInformation* inInfo, vtkInformation* outInfo)
{
  if (request == vtkPVView::REQUEST_UPDATE_LOD())
  {
    // the coarse volume where the mesh is large enough, else the stock outline
    // (the first piece a request sets is the one delivered: one or the other)
    this->LODVolume = this->VolumeLOD
      ? CoarseVolume(vtkUnstructuredGrid::SafeDownCast(vtkPVView::GetPiece(inInfo, this)),
          this->VolumeLODCells)
      : nullptr;
    if (!this->LODVolume)
    {
      return this->Superclass::ProcessViewRequest(request, inInfo, outInfo);
    }
    if (!this->vtkVolumeRepresentation::ProcessViewRequest(request, inInfo, outInfo))
    {
      return 0;
    }
    vtkPVRenderView::SetPieceLOD(inInfo, this, this->LODVolume);
    return 1;
  }
  if (!this->Superclass::ProcessViewRequest(request, inInfo, outInfo))
  {
    return 0;
  }
  if (request == vtkPVView::REQUEST_RENDER() && this->VolumeLOD &&
    inInfo->Has(vtkPVRenderView::USE_LOD()))
  {
    vtkAlgorithmOutput* lod = vtkPVRenderView::GetPieceProducerLOD(inInfo, this);
    vtkDataObject* data =
      lod && lod->GetProducer() ? lod->GetProducer()->GetOutputDataObject(0) : nullptr;
    if (vtkUnstructuredGrid::SafeDownCast(data))
    {
      // this frame's volume is the coarse one, drawn by the LOD mapper with
      // the mapper's settings and array (the superclass just set them; the
      // resampled mesh has every array as point data); the next still
      // render gives the actor its mapper back (UpdateMapperParameters)
      vtkPartialPreIntegrationMapper* to = this->LODVolumeMapper;
      to->ShallowCopy(this->Mapper);
      to->SetInputConnection(lod);
      const int mode = to->GetScalarMode();
      to->SetScalarMode(mode == VTK_SCALAR_MODE_USE_CELL_FIELD_DATA
          ? VTK_SCALAR_MODE_USE_POINT_FIELD_DATA
          : (mode == VTK_SCALAR_MODE_USE_CELL_DATA ? VTK_SCALAR_MODE_USE_POINT_DATA : mode));
      this->Actor->SetMapper(to);
      this->Actor->SetEnableLOD(0);
    }
  }
  return 1;
}

//------------------------------------------------------------------------------
std::string vtkPartialPreIntegrationRepresentation::SeparateOpacityProblem(vtkDataSet* input)
{
  const int association = this->OpacityArrayFieldAssociation;
  vtkFieldData* fields = association == vtkDataObject::FIELD_ASSOCIATION_POINTS ||
      association == vtkDataObject::FIELD_ASSOCIATION_CELLS
    ? input->GetAttributes(association)
    : nullptr;
  vtkDataArray* opacity = fields ? fields->GetArray(this->OpacityArrayName.c_str()) : nullptr;
  vtkDataArray* colour = this->GetInputArrayToProcess(0, input);
  const char* where = association == vtkDataObject::FIELD_ASSOCIATION_CELLS ? "cell" : "point";
  if (!opacity)
  {
    return "there is no " + std::string(where) + " array named '" + this->OpacityArrayName +
      "' to take the opacity from. Pick one in Opacity Array, or turn Use Separate Opacity "
      "Array off.";
  }
  if (colour && colour->GetNumberOfTuples() != opacity->GetNumberOfTuples())
  {
    return "the opacity array '" + this->OpacityArrayName + "' has " +
      std::to_string(opacity->GetNumberOfTuples()) + " tuples (" + where +
      " data), the coloured array '" + (colour->GetName() ? colour->GetName() : "") + "' " +
      std::to_string(colour->GetNumberOfTuples()) +
      ": pick an opacity array of the same kind (both point data or both cell data).";
  }
  return std::string();
}

//------------------------------------------------------------------------------
int vtkPartialPreIntegrationRepresentation::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // Use Separate Opacity Array: the opacity array must exist and pair with
  // the coloured array tuple by tuple, in the data set or in every non-empty
  // block of a composite one (the preprocessor merges the blocks and keeps
  // both arrays as they are)
  this->SeparateOpacityError.clear();
  vtkDataObject* input = inputVector[0]->GetNumberOfInformationObjects() == 1
    ? vtkDataObject::GetData(inputVector[0], 0)
    : nullptr;
  if (this->UseSeparateOpacityArray && vtkDataSet::SafeDownCast(input))
  {
    const std::string problem = this->SeparateOpacityProblem(vtkDataSet::SafeDownCast(input));
    if (!problem.empty())
    {
      this->SeparateOpacityError =
        "Use Separate Opacity Array: " + problem + " Nothing is drawn until then.";
    }
  }
  else if (this->UseSeparateOpacityArray && vtkCompositeDataSet::SafeDownCast(input))
  {
    vtkSmartPointer<vtkCompositeDataIterator> it;
    it.TakeReference(vtkCompositeDataSet::SafeDownCast(input)->NewIterator());
    it->SkipEmptyNodesOn();
    int blocks = 0, bad = 0;
    std::string first;
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      vtkDataSet* block = vtkDataSet::SafeDownCast(it->GetCurrentDataObject());
      if (!block || (block->GetNumberOfPoints() == 0 && block->GetNumberOfCells() == 0))
      {
        continue;
      }
      ++blocks;
      const std::string problem = this->SeparateOpacityProblem(block);
      if (!problem.empty() && bad++ == 0)
      {
        vtkInformation* meta = it->HasCurrentMetaData() ? it->GetCurrentMetaData() : nullptr;
        const char* name = meta && meta->Has(vtkCompositeDataSet::NAME())
          ? meta->Get(vtkCompositeDataSet::NAME())
          : nullptr;
        first = "block " + std::to_string(it->GetCurrentFlatIndex()) +
          (name && *name ? " ('" + std::string(name) + "')" : std::string()) + ": " + problem;
      }
    }
    if (bad)
    {
      this->SeparateOpacityError = "Use Separate Opacity Array: in " + std::to_string(bad) +
        " of the " + std::to_string(blocks) + " blocks the opacity array '" +
        this->OpacityArrayName + "' cannot be paired with the coloured array (every block needs " +
        "it, of the same kind); the first, " + first + " Nothing is drawn until then.";
    }
  }
  if (this->SeparateOpacityError.empty())
  {
    return this->Superclass::RequestData(request, inputVector, outputVector);
  }
  this->UseSeparateOpacityArray = false; // not appended: the superclass would read past it
  const int result = this->Superclass::RequestData(request, inputVector, outputVector);
  this->UseSeparateOpacityArray = true;
  return result;
}

//------------------------------------------------------------------------------
void vtkPartialPreIntegrationRepresentation::UpdateMapperParameters()
{
  // A frame drawn without a message: problems reported so far are solved, and
  // are reported again if they come back.
  if (this->MessagesSinceRender == 0 && this->Mapper->GetNumberOfCellsRendered() > 0)
  {
    this->Reported.clear();
  }
  this->MessagesSinceRender = 0;

  this->Superclass::UpdateMapperParameters();
  // Without an array nothing is drawn (the stock Volume representation picks
  // one when it is chosen, and so do we: vtkPartialPreIntegrationAutoColoring).
  // Say so, unless there is nothing to draw anyway (no tetrahedra after the
  // preprocessor).
  vtkInformation* info = this->GetInputArrayInformation(0);
  const char* name = info && info->Has(vtkDataObject::FIELD_NAME())
    ? info->Get(vtkDataObject::FIELD_NAME())
    : nullptr;
  vtkUnstructuredGrid* tets =
    vtkUnstructuredGrid::SafeDownCast(this->Preprocessor->GetOutputDataObject(0));
  vtkUnsignedCharArray* types = tets ? tets->GetDistinctCellTypesArray() : nullptr;
  const bool hasTets = types && types->LookupValue(VTK_TETRA) >= 0;
  if (!hasTets && tets && tets->GetNumberOfCells() > 0)
  {
    this->Report(true, NoCellsMessage);
    this->Actor->SetMapper(nullptr);
  }
  else if ((!name || !name[0]) && hasTets)
  {
    const bool noArrays = tets->GetPointData()->GetNumberOfArrays() == 0 &&
      tets->GetCellData()->GetNumberOfArrays() == 0;
    this->Report(true,
      noArrays
        ? std::string("No array to volume render: the data has no point or cell array. Add one "
                      "(e.g. with the Calculator filter) and colour the display by it.")
        : std::string("No array to volume render: the display has a solid colour. Colour it by "
                      "a point or cell array (the Coloring list in the toolbar or the "
                      "Properties panel; in Python ColorBy(display, ('POINTS', name)))."));
    this->Actor->SetMapper(nullptr);
  }
  else if (!this->SeparateOpacityError.empty() && this->UseSeparateOpacityArray)
  {
    this->Report(true, this->SeparateOpacityError);
    this->Actor->SetMapper(nullptr);
  }
  else if (this->ShadersFailed)
  {
    // the mapper would try to build them again each frame, to the same end
    ++this->MessagesSinceRender;
    this->Actor->SetMapper(nullptr);
  }
}

//------------------------------------------------------------------------------
void vtkPartialPreIntegrationRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MapperName: " << GetMapperName() << "\n";
  os << indent << "IntegrationMode: " << this->GetIntegrationMode() << "\n";
  os << indent << "PsiTableSize: " << this->GetPsiTableSize() << "\n";
  os << indent << "Mapper:\n";
  this->Mapper->PrintSelf(os, indent.GetNextIndent());
}
