#include "vtkPartialPreIntegrationRepresentation.h"

#include "vtkAlgorithm.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPartialPreIntegrationMapper.h"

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
void vtkPartialPreIntegrationRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MapperName: " << GetMapperName() << "\n";
  os << indent << "IntegrationMode: " << this->GetIntegrationMode() << "\n";
  os << indent << "PsiTableSize: " << this->GetPsiTableSize() << "\n";
  os << indent << "Mapper:\n";
  this->Mapper->PrintSelf(os, indent.GetNextIndent());
}
