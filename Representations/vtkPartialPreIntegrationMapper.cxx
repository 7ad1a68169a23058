#include "vtkPartialPreIntegrationMapper.h"
#include "vtkPartialPreIntegrationMapperInternals.h"

#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationObjectBaseVectorKey.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLRenderPass.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkRenderer.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolume.h"
#include "vtk_glew.h"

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
  const char* sorts[] = { "Centroid", "PowerDistance", "Topological" };
  const char* conventions[] = { "Linear", "Logarithmic" };
  os << indent << "IntegrationMode: " << modes[this->IntegrationMode] << "\n";
  os << indent << "SplitAtTransferFunctionNodes: " << this->SplitAtTransferFunctionNodes << "\n";
  os << indent << "PerPixelOverlaps: " << this->PerPixelOverlaps << "\n";
  os << indent << "MaximumPiecesPerCell: " << this->MaximumPiecesPerCell << "\n";
  os << indent << "DepthSortMode: " << sorts[this->DepthSortMode] << "\n";
  os << indent << "AttenuationConvention: " << conventions[this->AttenuationConvention] << "\n";
  os << indent << "IsosurfacesInVolume: " << this->IsosurfacesInVolume << "\n";
  os << indent << "IsosurfaceOpacity: " << this->IsosurfaceOpacity << "\n";
  os << indent << "PsiTableSize: " << this->PsiTableSize << "\n";
  os << indent << "TransferFunctionSize: " << this->TransferFunctionSize << "\n";
  os << indent << "ImageSampleDistance: " << this->ImageSampleDistance << "\n";
  os << indent << "InteractiveImageSampleDistance: " << this->InteractiveImageSampleDistance
     << "\n";
  os << indent << "InteractiveUpdateRate: " << this->InteractiveUpdateRate << "\n";
  os << indent << "ProfileFrames: " << this->ProfileFrames << "\n";
  os << indent << "GPUMemoryBytes: " << this->GPUMemoryBytes << "\n";
  os << indent << "NumberOfCellsRendered: " << this->NumberOfCellsRendered << "\n";
  os << indent << "NumberOfPiecesRendered: " << this->NumberOfPiecesRendered << "\n";
  os << indent << "Uploads: geometry " << this->GeometryUploadCount << ", scalars "
     << this->ScalarUploadCount << ", transfer function " << this->TransferFunctionUploadCount
     << ", Psi table " << this->PsiTableUploadCount << "; shader builds " << this->ShaderBuildCount
     << "; sorts " << this->SortCount << "\n";
}

void vtkPartialPreIntegrationMapper::ShallowCopy(vtkAbstractMapper* mapper)
{
  this->Superclass::ShallowCopy(mapper);
  auto* from = vtkPartialPreIntegrationMapper::SafeDownCast(mapper);
  if (!from)
  {
    return;
  }
  this->SetScalarMode(from->GetScalarMode());
  if (from->GetArrayAccessMode() == VTK_GET_ARRAY_BY_ID)
  {
    this->SelectScalarArray(from->GetArrayId());
  }
  else
  {
    this->SelectScalarArray(from->GetArrayName());
  }
  this->SetBlendMode(from->GetBlendMode());
  this->SetIntegrationMode(from->IntegrationMode);
  this->SetSplitAtTransferFunctionNodes(from->SplitAtTransferFunctionNodes);
  this->SetMaximumPiecesPerCell(from->MaximumPiecesPerCell);
  this->SetDepthSortMode(from->DepthSortMode);
  this->SetPerPixelOverlaps(from->PerPixelOverlaps);
  this->SetAttenuationConvention(from->AttenuationConvention);
  this->SetIsosurfacesInVolume(from->IsosurfacesInVolume);
  this->SetIsosurfaceOpacity(from->IsosurfaceOpacity);
  this->SetPsiTableSize(from->PsiTableSize);
  this->SetTransferFunctionSize(from->TransferFunctionSize);
  this->SetImageSampleDistance(from->ImageSampleDistance);
  this->SetInteractiveImageSampleDistance(from->InteractiveImageSampleDistance);
  this->SetInteractiveUpdateRate(from->InteractiveUpdateRate);
  this->SetProfileFrames(from->ProfileFrames);
}

bool vtkPartialPreIntegrationMapper::IsSupported(vtkRenderWindow* window)
{
  // GLSL 1.50 with geometry shaders, texture buffers and float render targets
  // are all part of OpenGL 3.2 core, which VTK's OpenGL2 backend requires.
  return vtkOpenGLRenderWindow::SafeDownCast(window) != nullptr;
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
  return static_cast<vtkIdType>(this->Impl->CPUMemoryBytes());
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

bool vtkPartialPreIntegrationMapper::AvoidDepthPeelingForVolumes(vtkRenderer* renderer)
{
  if (!renderer || !renderer->GetUseDepthPeeling() || !renderer->GetUseDepthPeelingForVolumes() ||
    !Internals::HasTranslucentGeometry(renderer))
  {
    return false;
  }
  renderer->SetUseDepthPeelingForVolumes(false);
  vtkWarningMacro("This stage of depth peeling for volumes is not known to the mapper: turned "
                  "off for this renderer (UseDepthPeelingForVolumes; in ParaView the view's Depth "
                  "Peeling for Volumes); the volume is drawn after the translucent geometry, over "
                  "it, not ordered with it");
  return true;
}

namespace
{
// VTK's dual depth peeling, when it draws this volume inside its peels.
vtkOpenGLRenderPass* DepthPeelingPass(vtkVolume* volume)
{
  vtkInformation* keys = volume->GetPropertyKeys();
  vtkInformationObjectBaseVectorKey* passes = vtkOpenGLRenderPass::RenderPasses();
  for (int i = 0; keys && keys->Has(passes) && i < keys->Length(passes); ++i)
  {
    vtkObjectBase* pass = passes->Get(keys, i);
    if (pass && pass->IsA("vtkDualDepthPeelingPass"))
    {
      return static_cast<vtkOpenGLRenderPass*>(pass);
    }
  }
  return nullptr;
}
}

// One render: bring the mesh, the scalars, the isosurfaces and the transfer
// function up to date (each only when it changed), order the cells for this
// view, cut the cells that nodes (and iso values) cut into pieces, draw them
// into a float image and composite it over the renderer's. Internals has one
// method per phase.
void vtkPartialPreIntegrationMapper::Render(vtkRenderer* renderer, vtkVolume* volume)
{
  Internals& I = *this->Impl;
  this->NumberOfCellsRendered = 0;
  this->LastImageSize[0] = this->LastImageSize[1] = 0; // until this frame draws one
  vtkOpenGLRenderWindow* win = vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow());
  if (!win)
  {
    vtkErrorMacro("vtkPartialPreIntegrationMapper needs an OpenGL render window");
    return;
  }
  // inside VTK's dual depth peeling (translucent geometry and depth peeling
  // for volumes): this frame draws the parts of the volume the peel's stage asks for
  vtkOpenGLRenderPass* peelPass = DepthPeelingPass(volume);
  const int peel = peelPass ? Internals::PeelStage(peelPass, this, volume) : Internals::PEEL_NONE;
  if (peelPass && peel == Internals::PEEL_NONE)
  {
    this->AvoidDepthPeelingForVolumes(renderer); // a stage not known: from the next frame on
    return;
  }
  I.WarnTranslucentGeometry(this, renderer, peelPass != nullptr, peel);
  I.UseWindow(win);
  vtkOpenGLClearErrorMacro();
  Internals::Profile profile(this);

  vtkUnstructuredGrid* input =
    I.Tetrahedra(this, vtkUnstructuredGrid::SafeDownCast(this->GetInput()));
  vtkVolumeProperty* property = volume->GetProperty();
  if (!input)
  {
    return;
  }
  if (!property)
  {
    vtkErrorMacro("The volume has no property");
    return;
  }
  int cellFlag = 0;
  vtkDataArray* scalars = vtkAbstractMapper::GetScalars(
    input, this->ScalarMode, this->ArrayAccessMode, this->ArrayId, this->ArrayName, cellFlag);
  if (!scalars)
  {
    vtkErrorMacro("No scalars to render: the input has no active scalars or no array "
      << (this->ArrayName ? this->ArrayName : "") << " selected by the mapper");
    return;
  }
  const bool newContext = I.Context != win;
  const bool geometryChanged = I.UpdateMesh(this, input, win);
  bool scalarsChanged = false, surfacesChanged = false, tfChanged = false;
  if (!I.UpdateScalars(
        this, scalars, cellFlag == 1, property, geometryChanged || newContext, scalarsChanged) ||
    I.Tets.empty() || !I.UpdateIsosurfaces(this, property, surfacesChanged) ||
    !I.UpdateTransferFunction(
      this, property, scalarsChanged || newContext || surfacesChanged, tfChanged) ||
    I.TF.Nodes.empty())
  {
    return; // unusable scalars, no cells, an invalid property or no opacity: nothing to draw
  }
  I.Context = win;
  I.Upload(this, geometryChanged, scalarsChanged, tfChanged, scalars);
  Internals::Frame frame;
  frame.Peel = peel;
  frame.PeelPass = peelPass;
  frame.Volume = volume;
  I.UpdatePsiTable(this, win, frame);
  profile.Phase(PROFILE_PREPARE, true);

  if (!I.SetUpFrame(this, renderer, volume, win, frame))
  {
    return;
  }
  I.Sort(this, frame);
  profile.Phase(PROFILE_SORT, false);
  I.UpdatePieces(this, frame);
  I.UpdateLights(this, renderer, frame);
  profile.Phase(PROFILE_PIECES, true);

  frame.Opaque = !frame.Peel && I.HasOpaqueGeometry(this, renderer); // a peel's ranges stop at it
  if (!I.ReadyProgram(this, win, frame))
  {
    return;
  }
  I.DrawCells(this, win, frame, profile);
  I.CompositeImage(win, frame);
  profile.Phase(PROFILE_COMPOSITE, true);
  I.RecordFrame(this, frame);
  for (GLenum error = glGetError(); error != GL_NO_ERROR; error = glGetError())
  {
    vtkErrorMacro("OpenGL error 0x" << std::hex << error << std::dec << " while rendering");
  }
}
