// The GL phases of vtkPartialPreIntegrationMapper::Render(): uploads, the Psi
// table, the shader program, drawing the pieces and compositing. The CPU
// phases are in vtkPartialPreIntegrationMapperData.cxx.
#include "vtkPartialPreIntegrationMapperInternals.h"

#include "ppiPsi.h"
#include "ppiTetra.h"

#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellType.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkOpenGLRenderPass.h"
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
#include "ppiListNodes.h"
#include "ppiListResolveCS.h"
#include "ppiPeelCompositeFS.h"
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
  if ((scalars || transferFunction) && this->Selection.Dependent)
  {
    this->PointValueTB.Upload(this->PointValues, GL_RGBA32F); // (r, g, b, tau: the unit distance's)
  }
  else if (!this->Selection.Dependent)
  {
    this->PointValueTB.Release();
  }
  if (transferFunction && this->Selection.Dependent == 2 && !this->CellData)
  {
    this->OpacityPositionTB.Upload(this->OpacityPositions, GL_R32F);
    this->OpacityValueTB.Upload(this->OpacityValues, GL_RGBA32F);
  }
  else if (transferFunction)
  {
    this->OpacityPositionTB.Release();
    this->OpacityValueTB.Release();
  }
  if (transferFunction)
  {
    this->NodePositionTB.Upload(this->NodePositions, GL_R32F);
    this->NodeValueTB.Upload(this->NodeValues, GL_RGBA32F);
    if (this->SurfaceNodes > 0)
    {
      this->NodeSurfaceTB.Upload(this->NodeSurfaces, GL_RGBA32F);
    }
    else
    {
      this->NodeSurfaceTB.Release();
    }
    ++self->TransferFunctionUploadCount;
  }
}

// The Psi table: built once per size in the process, uploaded once per size.
void vtkPartialPreIntegrationMapper::Internals::UpdatePsiTable(
  Mapper* self, vtkOpenGLRenderWindow* win, Frame& frame)
{
  frame.NeedPsi = self->IntegrationMode == Mapper::PARTIAL_PRE_INTEGRATION && !this->ConstantTau &&
    !this->Surfaces.SurfacesOnly;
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

// Opaque geometry in this renderer: segments stop at its depth (not in a
// multisampled window, whose depth cannot be copied as it is).
bool vtkPartialPreIntegrationMapper::Internals::HasOpaqueGeometry(
  Mapper* self, vtkRenderer* renderer)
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
      vtkWarningWithObjectMacro(self,
        "Opaque geometry is not cut into the volume in a "
        "multisampled window; use SetMultiSamples(0)");
      this->WarnedMultisample = true;
    }
    opaque = false;
  }
  return opaque;
}

const char* vtkPartialPreIntegrationMapper::Internals::PeelDefine(int stage)
{
  return stage == PEEL_INIT ? "#define PPI_PEEL_INIT\n"
    : stage == PEEL_PEELING ? "#define PPI_PEEL_PEELING\n"
    : stage == PEEL_BLENDING ? "#define PPI_PEEL_BLENDING\n"
                             : "";
}

bool vtkPartialPreIntegrationMapper::Internals::HasTranslucentGeometry(vtkRenderer* renderer)
{
  vtkPropCollection* props = renderer->GetViewProps();
  vtkCollectionSimpleIterator it;
  props->InitTraversal(it);
  while (vtkProp* prop = props->GetNextProp(it))
  {
    if (prop->GetVisibility() && !vtkVolume::SafeDownCast(prop) &&
      prop->HasTranslucentPolygonalGeometry())
    {
      return true;
    }
  }
  return false;
}

// Where translucent geometry is not ordered with the volume, say so once:
// without the peels (VTK draws it before the volumes), and for the layers
// the peels did not reach (VTK alpha-blends them).
void vtkPartialPreIntegrationMapper::Internals::WarnTranslucentGeometry(
  Mapper* self, vtkRenderer* renderer, bool peeling, int stage)
{
  if (stage == PEEL_BLENDING && !this->WarnedPeelBlending)
  {
    vtkWarningWithObjectMacro(self,
      "Some pixels have more translucent layers than the renderer's MaximumNumberOfPeels ("
        << renderer->GetMaximumNumberOfPeels()
        << "; or fewer pixels were left than its OcclusionRatio): VTK alpha-blends the layers "
           "beyond, not in depth order with the volume; raise MaximumNumberOfPeels (in ParaView "
           "the view's Maximum Number Of Peels)");
    this->WarnedPeelBlending = true;
  }
  const bool unordered = !peeling && HasTranslucentGeometry(renderer);
  if (unordered && !this->WarnedTranslucentGeometry)
  {
    vtkWarningWithObjectMacro(self,
      "Translucent geometry is composited in depth order with this volume only with the "
      "renderer's depth peeling for volumes (UseDepthPeeling and UseDepthPeelingForVolumes; in "
      "ParaView the view's Depth Peeling and Depth Peeling for Volumes): without it the volume "
      "is drawn over the translucent geometry");
  }
  this->WarnedTranslucentGeometry = unordered;
}

// vtkDualDepthPeelingPass keeps its stage to itself; what it would put in a
// volume's shader for it (VTK 9.2's ray-caster code, the names of the
// textures it binds for that stage) tells which.
int vtkPartialPreIntegrationMapper::Internals::PeelStage(
  vtkOpenGLRenderPass* pass, Mapper* self, vtkVolume* volume)
{
  std::string vs, gs, fs = "//VTK::DepthPeeling::Dec\n//VTK::CallWorker::Impl\n";
  if (!pass->PreReplaceShaderValues(vs, gs, fs, self, volume))
  {
    return PEEL_NONE;
  }
  const bool inner = fs.find("innerDepthTex") != std::string::npos;
  const bool outer = fs.find("outerDepthTex") != std::string::npos;
  if (fs.find("lastFrontColorTex") != std::string::npos && inner && outer)
  {
    return PEEL_PEELING;
  }
  if (fs.find("depthRangeTex") != std::string::npos)
  {
    return PEEL_BLENDING;
  }
  return inner && outer ? PEEL_INIT : PEEL_NONE;
}

// The per-pixel lists' extension and constants (ppiGLFragmentLists), for both shaders that use them.
std::string ListDefines()
{
  std::ostringstream defines;
  defines << "#extension GL_ARB_shader_storage_buffer_object : require\n"
          << "#extension GL_ARB_shader_bit_encoding : require\n"
          << "#define PPI_LISTS\n"
          << "#define PPI_LIST_END " << ppi::GLFragmentLists::End << "u\n"
          << "#define PPI_LIST_MASKED " << ppi::GLFragmentLists::Masked << "u\n";
  return defines.str();
}

// The shader program for this frame's features. Every constant the shaders
// share with C++ is written here, from its one C++ source.
bool vtkPartialPreIntegrationMapper::Internals::ReadyProgram(
  Mapper* self, vtkOpenGLRenderWindow* win, const Frame& frame)
{
  const bool constantTau = this->ConstantTau && self->IntegrationMode != Mapper::AVERAGE;
  std::ostringstream defines;
  if (frame.Lists)
  {
    defines << ListDefines();
  }
  defines << "#define PPI_MODE_AVERAGE " << Mapper::AVERAGE << "\n"
          << "#define PPI_MODE_TABLE " << Mapper::PARTIAL_PRE_INTEGRATION << "\n"
          << "#define PPI_MODE_EXACT " << Mapper::EXACT << "\n"
          << "#define PPI_MODE " << self->IntegrationMode << "\n"
          << "#define PPI_PIECE_CLIP " << ppi::PieceClip << "u\n"
          << "#define PPI_PSI_SERIES_ORDER " << ppi::PsiSeriesOrder << "\n"
          << "#define PPI_COVERAGE_MARGIN " << CoverageMargin << "\n"
          << "#define PPI_COVERAGE_MAX_MOVE " << CoverageMaxMove << "\n";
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
  if (frame.Peel)
  {
    defines << "#define PPI_PEEL\n" << PeelDefine(frame.Peel);
  }
  if (frame.Surfaces)
  {
    defines << "#define PPI_ISOSURFACES\n";
  }
  if (frame.Surfaces && frame.SurfacesOnly)
  {
    defines << "#define PPI_SURFACES_ONLY\n";
  }
  // dependent components of cell data: r, g, b, tau per cell, both layouts
  const bool twoScalars = this->Selection.Dependent == 2 && !this->CellData;
  if (twoScalars)
  {
    defines << "#define PPI_TWO_SCALARS\n";
  }
  if (this->Selection.Dependent && !twoScalars)
  {
    defines << "#define PPI_DIRECT_RGBA\n";
  }
  if (frame.Shade)
  {
    defines << "#define PPI_SHADE\n"
            << "#define PPI_LIGHT_COUNT " << frame.LightCount << "\n";
  }
  self->LastRenderIsosurfaces = frame.Surfaces ? this->SurfaceNodes : 0;
  self->LastRenderLights = frame.Shade ? frame.LightCount : 0;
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
  vtkShaderProgram::Substitute(fs, "//PPI::ListNodes", ppiListNodes);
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
void vtkPartialPreIntegrationMapper::Internals::CopyOpaqueDepth(
  vtkOpenGLRenderWindow* win, const Frame& frame)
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
  // inside a peel, two images: the parts behind the peel's layers and in front
  vtkOpenGLFramebufferObject* fbo = frame.Peel ? this->PeelFramebuffer.Get() : this->Framebuffer.Get();
  int* fboSize = frame.Peel ? this->PeelFramebufferSize : this->FramebufferSize;
  fbo->SetContext(win);
  ostate->PushFramebufferBindings();
  if (fboSize[0] != width || fboSize[1] != height)
  {
    if (fboSize[0] == 0)
    {
      fbo->PopulateFramebuffer(width, height, true, frame.Peel ? 2 : 1, VTK_FLOAT, false, 0, 0);
    }
    else
    {
      fbo->Bind();
      fbo->Resize(width, height);
    }
    fboSize[0] = width;
    fboSize[1] = height;
  }
  fbo->Bind(GL_DRAW_FRAMEBUFFER);
  if (frame.Peel)
  {
    fbo->ActivateDrawBuffers(2);
    // vtkOpenGLState caches draw buffers per binding, not per framebuffer: it
    // skips the call when the peel's framebuffer had the same two active
    const GLenum buffers[2] = { GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1 };
    glDrawBuffers(2, buffers);
  }
  else
  {
    fbo->ActivateDrawBuffer(0);
  }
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
    // adding (a peel leaves MAX blending on)
    GLint equation[2] = { GL_FUNC_ADD, GL_FUNC_ADD };
    glGetIntegerv(GL_BLEND_EQUATION_RGB, &equation[0]);
    glGetIntegerv(GL_BLEND_EQUATION_ALPHA, &equation[1]);
    ostate->vtkglBlendEquationSeparate(GL_FUNC_ADD, GL_FUNC_ADD);

    vtkShaderProgram* prog = this->Program;
    float m[16];
    ToGL(frame.MCVC, m);
    prog->SetUniformMatrix4x4("MCVCMatrix", m);
    ToGL(frame.VCDC, m);
    prog->SetUniformMatrix4x4("VCDCMatrix", m);
    const float halfSize[2] = { 0.5f * width, 0.5f * height };
    prog->SetUniform2f("viewportHalfSize", halfSize);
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
      const float psiMap[2] = { static_cast<float>((pn - 1.0) / pn), static_cast<float>(0.5 / pn) };
      prog->SetUniform2f("psiMap", psiMap);
      this->PsiTexture->Activate();
      prog->SetUniformi("psiTexture", this->PsiTexture->GetTextureUnit());
    }
    if (frame.Opaque)
    {
      this->DepthTexture->Activate();
      prog->SetUniformi("opaqueDepthTexture", this->DepthTexture->GetTextureUnit());
    }
    if (frame.Peel)
    {
      frame.PeelPass->SetShaderParameters(prog, self, frame.Volume, nullptr); // its textures
    }
    if (frame.Opaque || frame.Peel)
    {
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
    if (frame.Surfaces)
    {
      this->NodeSurfaceTB.Activate(win);
      prog->SetUniformi("nodeSurfaces", this->NodeSurfaceTB.Unit);
    }
    if (frame.Shade)
    {
      const ppi::Shading& shading = this->Surfaces.Lighting;
      const float material[4] = { static_cast<float>(shading.Ambient),
        static_cast<float>(shading.Diffuse), static_cast<float>(shading.Specular),
        static_cast<float>(shading.SpecularPower) };
      prog->SetUniform4f("material", material);
      if (frame.LightCount > 0)
      {
        prog->SetUniform3fv("lightDirections", frame.LightCount,
          reinterpret_cast<const float(*)[3]>(frame.LightDirections));
        prog->SetUniform3fv("lightColours", frame.LightCount,
          reinterpret_cast<const float(*)[3]>(frame.LightColours));
      }
    }
    this->PointTB.Activate(win);
    prog->SetUniformi("pointTexture", this->PointTB.Unit);
    this->TetTB.Activate(win);
    prog->SetUniformi("tetTexture", this->TetTB.Unit);
    if (this->CellData)
    {
      this->CellScalarTB.Activate(win);
      prog->SetUniformi("cellScalarTexture", this->CellScalarTB.Unit);
    }
    if (this->Selection.Dependent)
    {
      this->PointValueTB.Activate(win);
      prog->SetUniformi("pointValueTexture", this->PointValueTB.Unit);
    }
    if (this->Selection.Dependent == 2 && !this->CellData)
    {
      this->OpacityPositionTB.Activate(win);
      prog->SetUniformi("opacityPositions", this->OpacityPositionTB.Unit);
      this->OpacityValueTB.Activate(win);
      prog->SetUniformi("opacityValues", this->OpacityValueTB.Unit);
      prog->SetUniformi("opacityCount", static_cast<int>(this->OpacityPositions.size()));
    }

    // No clipping at the near plane: the fragment shader clips each segment
    // there exactly, and a clipped outline would be the rasteriser's tie
    // again (the coverage margin moves only the cells' own outlines).
    const GLboolean depthClamp = glIsEnabled(GL_DEPTH_CLAMP);
    glEnable(GL_DEPTH_CLAMP);
    this->VAO->Bind();
    auto draw = [&](ppi::GLTextureBuffer& pieces, size_t count)
    {
      pieces.Activate(win);
      prog->SetUniformi("pieceTexture", pieces.Unit);
      glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(count / 2));
      pieces.Deactivate(win);
    };
    self->LastRenderListFragments = self->LastRenderListOverflow = 0;
    if (frame.Lists)
    {
      // overlapping cells: mark the pixels they cover (pass 0), then draw
      // every piece, the fragments on marked pixels into the lists (pass 1);
      // lists that overflowed are drawn again with room for them all
      if (this->ListMask->GetHandle() == 0 ||
        this->ListMask->GetWidth() != static_cast<unsigned int>(width) ||
        this->ListMask->GetHeight() != static_cast<unsigned int>(height))
      {
        this->ListMask->SetContext(win);
        this->ListMask->SetMinificationFilter(vtkTextureObject::Nearest);
        this->ListMask->SetMagnificationFilter(vtkTextureObject::Nearest);
        this->ListMask->Allocate2D(width, height, 1, VTK_UNSIGNED_CHAR);
      }
      // the mask's unit held through both passes and both attempts: a unit
      // freed between draws would be taken by a buffer texture while the
      // program's sampler still names it (two sampler types on one unit: the draw fails)
      this->ListMask->Activate();
      prog->SetUniformi("listMask", this->ListMask->GetTextureUnit());
      for (int attempt = 0; attempt < 2; ++attempt)
      {
        // room for a fragment a pixel at first, then for what the last frame needed
        this->Lists.Prepare(
          width, height, std::max(this->ListCapacity, static_cast<size_t>(width) * height));
        this->Lists.Bind(static_cast<GLuint>(prog->GetHandle()));
        prog->SetUniformi("listWidth", width);
        prog->SetUniformi("listCapacity", static_cast<int>(this->Lists.Capacity));
        prog->SetUniformi("listPass", 0);
        if (this->ListEveryPixel)
        {
          draw(this->PieceTB, this->Pieces.size());
        }
        else
        {
          draw(this->OverlapPieceTB, this->OverlapPieces.size());
        }
        this->ListPass(self, win, 0, width, height);
        this->Lists.Bind(static_cast<GLuint>(prog->GetHandle()));
        prog->SetUniformi("listPass", 1);
        draw(this->PieceTB, this->Pieces.size());
        uint32_t counts[2];
        this->Lists.Counts(counts);
        self->LastRenderListFragments = counts[0];
        const size_t most = ppi::GLFragmentLists::MaximumCapacity();
        if (counts[0] <= this->Lists.Capacity || this->Lists.Capacity >= most)
        {
          break;
        }
        this->ListCapacity = std::min(most, static_cast<size_t>(counts[0]) + counts[0] / 4);
        ostate->vtkglClear(GL_COLOR_BUFFER_BIT);
      }
      this->Lists.Unbind();
      this->ListPass(self, win, 1, width, height);
      this->ListMask->Deactivate();
      // fragments that did not fit (more than one storage block holds here)
      const vtkIdType room = static_cast<vtkIdType>(this->Lists.Capacity);
      self->LastRenderListOverflow = std::max<vtkIdType>(0, self->LastRenderListFragments - room);
      if (self->LastRenderListOverflow > 0 && !this->WarnedListOverflow)
      {
        vtkWarningWithObjectMacro(self, "Where cells overlap, "
            << self->LastRenderListOverflow << " of " << self->LastRenderListFragments
            << " fragments did not fit the per-pixel lists (a storage block holds " << room
            << "): they are left out");
        this->WarnedListOverflow = true;
      }
    }
    else
    {
      draw(this->PieceTB, this->Pieces.size());
      if (this->Lists.Heads) // no longer needed: their memory back
      {
        this->Lists.Release();
        this->ListMask->ReleaseGraphicsResources(win);
        this->ListCapacity = 0;
      }
    }
    this->VAO->Release();
    if (!depthClamp)
    {
      glDisable(GL_DEPTH_CLAMP);
    }
    profile.Phase(Mapper::PROFILE_DRAW, true);

    this->CellScalarTB.Deactivate(win);
    this->PointValueTB.Deactivate(win);
    this->OpacityPositionTB.Deactivate(win);
    this->OpacityValueTB.Deactivate(win);
    this->TetTB.Deactivate(win);
    this->PointTB.Deactivate(win);
    if (frame.NeedPsi)
    {
      this->PsiTexture->Deactivate();
    }
    this->NodeValueTB.Deactivate(win);
    this->NodePositionTB.Deactivate(win);
    this->NodeSurfaceTB.Deactivate(win);
    if (frame.Opaque)
    {
      this->DepthTexture->Deactivate();
    }
    ostate->vtkglBlendEquationSeparate(
      static_cast<unsigned int>(equation[0]), static_cast<unsigned int>(equation[1]));
  }
  ostate->PopFramebufferBindings();
}

// A compute pass over the lists (ppiListResolveCS; the shader cache's
// program is released around it and bound again after): stage 0 the mask of
// the pixels that keep a list, stage 1 the lists composited over the volume image.
void vtkPartialPreIntegrationMapper::Internals::ListPass(
  Mapper* self, vtkOpenGLRenderWindow* win, int stage, int width, int height)
{
  std::string cs = ppiListResolveCS;
  vtkShaderProgram::Substitute(cs, "//PPI::Defines", "#version 430 core\n" + ListDefines());
  vtkShaderProgram::Substitute(cs, "//PPI::ListNodes", ppiListNodes);
  win->GetShaderCache()->ReleaseCurrentShader();
  std::string log;
  const GLuint image =
    static_cast<GLuint>(this->Framebuffer->GetColorAttachmentAsTextureObject(0)->GetHandle());
  if (!this->Lists.Dispatch(stage, cs, image, static_cast<GLuint>(this->ListMask->GetHandle()),
        width, height, log))
  {
    vtkErrorWithObjectMacro(self, "Could not build the per-pixel lists' shader: " << log);
  }
  win->GetShaderCache()->ReadyShaderProgram(this->Program);
}

// Composites the volume's image over the renderer's (magnified when coarser).
void vtkPartialPreIntegrationMapper::Internals::CompositeImage(
  vtkOpenGLRenderWindow* win, const Frame& frame)
{
  if (frame.Peel)
  {
    this->CompositePeel(win, frame);
    return;
  }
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

// Inside a peel: the two images into the pass's targets, in its blending
// (ppiPeelCompositeFS), one program per stage.
void vtkPartialPreIntegrationMapper::Internals::CompositePeel(
  vtkOpenGLRenderWindow* win, const Frame& frame)
{
  std::unique_ptr<vtkOpenGLQuadHelper>& helper = this->PeelComposite[frame.Peel];
  if (!helper)
  {
    std::string fs = ppiPeelCompositeFS;
    vtkShaderProgram::Substitute(fs, "//PPI::Defines", PeelDefine(frame.Peel));
    helper.reset(new vtkOpenGLQuadHelper(win, nullptr, fs.c_str(), ""));
  }
  else
  {
    win->GetShaderCache()->ReadyShaderProgram(helper->Program);
  }
  if (!helper->Program)
  {
    return;
  }
  vtkOpenGLState* ostate = win->GetState();
  vtkOpenGLState::ScopedglEnableDisable sDepthTest(ostate, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglDepthMask sDepthMask(ostate);
  ostate->vtkglDisable(GL_DEPTH_TEST);
  ostate->vtkglDepthMask(GL_FALSE);
  const int filter =
    frame.SampleDistance > 1.0 ? vtkTextureObject::Linear : vtkTextureObject::Nearest;
  vtkTextureObject* images[2] = { this->PeelFramebuffer->GetColorAttachmentAsTextureObject(0),
    this->PeelFramebuffer->GetColorAttachmentAsTextureObject(1) };
  const char* names[2] = { "volumeBack", "volumeFront" };
  for (int k = 0; k < 2; ++k)
  {
    images[k]->SetMinificationFilter(filter);
    images[k]->SetMagnificationFilter(filter);
    images[k]->Activate();
    helper->Program->SetUniformi(names[k], images[k]->GetTextureUnit());
  }
  frame.PeelPass->SetShaderParameters(helper->Program, nullptr, frame.Volume, nullptr);
  helper->Render();
  images[0]->Deactivate();
  images[1]->Deactivate();
}

// The read-outs of the last render.
void vtkPartialPreIntegrationMapper::Internals::RecordFrame(Mapper* self, const Frame& frame)
{
  const int width = frame.ImageSize[0], height = frame.ImageSize[1];
  // inside a peel the image is in parts (GetLastImage has none)
  self->LastImageSize[0] = frame.Peel ? 0 : width;
  self->LastImageSize[1] = frame.Peel ? 0 : height;
  self->NumberOfCellsRendered = static_cast<vtkIdType>(this->Tets.size() / 4);
  self->NumberOfPiecesRendered = static_cast<vtkIdType>(this->Pieces.size() / 2);
  self->GPUMemoryBytes = static_cast<vtkIdType>(this->PointTB.Bytes + this->TetTB.Bytes +
    this->PieceTB.Bytes + this->OverlapPieceTB.Bytes + this->Lists.Bytes() + (this->CellData ? this->CellScalarTB.Bytes : 0) +
    this->NodePositionTB.Bytes + this->NodeValueTB.Bytes + this->NodeSurfaceTB.Bytes +
    this->PointValueTB.Bytes + this->OpacityPositionTB.Bytes + this->OpacityValueTB.Bytes +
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
    this->OverlapPieceTB.Release();
    this->Lists.Release();
    this->ListMask->ReleaseGraphicsResources(win);
    this->CellScalarTB.Release();
    this->NodePositionTB.Release();
    this->NodeValueTB.Release();
    this->NodeSurfaceTB.Release();
    this->PointValueTB.Release();
    this->OpacityPositionTB.Release();
    this->OpacityValueTB.Release();
  }
  this->PsiTexture->ReleaseGraphicsResources(win);
  this->DepthTexture->ReleaseGraphicsResources(win);
  this->DepthSize[0] = this->DepthSize[1] = 0;
  this->Framebuffer->ReleaseGraphicsResources(win);
  this->PeelFramebuffer->ReleaseGraphicsResources(win);
  this->PeelFramebufferSize[0] = this->PeelFramebufferSize[1] = 0;
  this->VAO->ReleaseGraphicsResources();
  this->Composite.reset();
  for (std::unique_ptr<vtkOpenGLQuadHelper>& helper : this->PeelComposite)
  {
    helper.reset();
  }
  this->Program = nullptr;
  this->ProgramKey.clear();
  this->FramebufferSize[0] = this->FramebufferSize[1] = 0;
  this->GeometryTime = this->ScalarTime = this->TransferFunctionTime = 0;
  this->ScalarArray = nullptr;
  this->Property = nullptr;
  this->Convention = -1;
  this->PsiTextureSize = 0;
  this->Context = nullptr;
  this->OrderKey = NoKey<11>();
  this->PiecesKey = NoKey<2>();
}
