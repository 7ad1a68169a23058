#include "vtkPartialPreIntegrationRepresentation.h"

#include "vtkAlgorithm.h"
#include "vtkCellType.h"
#include "vtkContourValues.h"
#include "vtkDataObject.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPartialPreIntegrationMapper.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolumeProperty.h"
#include "vtkVolumeRepresentationPreprocessor.h"

#include <cstring>

vtkStandardNewMacro(vtkPartialPreIntegrationRepresentation);

// One line per mapper setting: forwards Set<name>/Get<name> to the mapper and
// reports a value the mapper clamped or refused.
#define vtkPPIForwardSettingMacro(name, type)                                                    \
  void vtkPartialPreIntegrationRepresentation::Set##name(type value)                           \
  {                                                                                            \
    if (this->Mapper->Get##name() == value)                                                    \
    {                                                                                          \
      return;                                                                                  \
    }                                                                                          \
    this->Mapper->Set##name(value);                                                            \
    if (this->Mapper->Get##name() != value)                                                    \
    {                                                                                          \
      vtkErrorMacro(<< #name " = " << value << " is not accepted by "                          \
                    << this->Mapper->GetClassName() << "; it uses "                            \
                    << this->Mapper->Get##name());                                             \
    }                                                                                          \
  }                                                                                            \
  type vtkPartialPreIntegrationRepresentation::Get##name() { return this->Mapper->Get##name(); }

vtkPPIForwardSettingMacro(IntegrationMode, int)
vtkPPIForwardSettingMacro(PsiTableSize, int)
vtkPPIForwardSettingMacro(SplitAtTransferFunctionNodes, bool)
vtkPPIForwardSettingMacro(AttenuationConvention, int)
vtkPPIForwardSettingMacro(DepthSortMode, int)
vtkPPIForwardSettingMacro(ImageSampleDistance, double)
vtkPPIForwardSettingMacro(InteractiveImageSampleDistance, double)
vtkPPIForwardSettingMacro(IsosurfacesInVolume, bool)
vtkPPIForwardSettingMacro(IsosurfaceOpacity, double)
vtkPPIForwardSettingMacro(BlendMode, int)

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
{
  this->AddVolumeMapper(GetMapperName(), this->Mapper);
  this->Superclass::SetActiveVolumeMapper(GetMapperName());
}

//------------------------------------------------------------------------------
vtkPartialPreIntegrationRepresentation::~vtkPartialPreIntegrationRepresentation()
{
  this->Mapper->Delete();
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

//------------------------------------------------------------------------------
void vtkPartialPreIntegrationRepresentation::UpdateMapperParameters()
{
  this->Superclass::UpdateMapperParameters();
  // Without an array the volume is not drawn at all (as with the stock Volume
  // representation, which however picks an array when it is chosen). Say so,
  // unless there is nothing to draw anyway (no tetrahedra after the
  // preprocessor).
  vtkInformation* info = this->GetInputArrayInformation(0);
  const char* name = info && info->Has(vtkDataObject::FIELD_NAME())
    ? info->Get(vtkDataObject::FIELD_NAME())
    : nullptr;
  vtkUnstructuredGrid* tets =
    vtkUnstructuredGrid::SafeDownCast(this->Preprocessor->GetOutputDataObject(0));
  vtkUnsignedCharArray* types = tets ? tets->GetDistinctCellTypesArray() : nullptr;
  const bool hasTets = types && types->LookupValue(VTK_TETRA) >= 0;
  if ((!name || !name[0]) && hasTets)
  {
    if (!this->ReportedNoArray)
    {
      vtkErrorMacro("No array to volume render: colour the display by a point or cell array "
                    "(Coloring in the GUI, ColorBy(display, ('POINTS', name)) in Python)");
      this->ReportedNoArray = true;
    }
  }
  else
  {
    this->ReportedNoArray = false;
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
