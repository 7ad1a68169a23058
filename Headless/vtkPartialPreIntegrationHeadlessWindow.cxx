#include "vtkPartialPreIntegrationHeadlessWindow.h"

#include "ppiEGLContext.h"
#include "ppiOSMesaContext.h"

#include "vtkObjectFactory.h"
#include "vtkRenderingOpenGLConfigure.h"
#include "vtk_glew.h"

#ifdef VTK_OPENGL_HAS_OSMESA
#include "vtkOSOpenGLRenderWindow.h"
#endif

#ifndef _GNU_SOURCE
#define _GNU_SOURCE
#endif
#include <dlfcn.h>

#include <cstdlib>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkPartialPreIntegrationHeadlessWindow);

namespace
{
std::string LastFactoryError;
}

//------------------------------------------------------------------------------
class vtkPartialPreIntegrationHeadlessWindow::Internals
{
public:
  ppiEGLContext EGL;
  ppiOSMesaContext OSMesa;

  bool Failed = false; // InitializeContext failed; do not retry every render
  std::string Error;
  std::string Skipped;   // why the platforms tried before the one in use failed
  std::string InitError; // why VTK's OpenGL initialisation failed
  std::string Description;
};

//------------------------------------------------------------------------------
vtkPartialPreIntegrationHeadlessWindow::vtkPartialPreIntegrationHeadlessWindow()
  : Impl(new Internals)
{
  // VTK renders into its own framebuffer objects; there is no default
  // framebuffer worth blitting to (surfaceless EGL has none at all).
  this->SetFrameBlitModeToNoBlit();
  this->SetReadyForRendering(false);
  this->SetMultiSamples(0);
  this->SetWindowName("vtkPartialPreIntegrationHeadlessWindow");
}

vtkPartialPreIntegrationHeadlessWindow::~vtkPartialPreIntegrationHeadlessWindow()
{
  // Release VTK's resources while our context and overrides still exist.
  this->Finalize();
  delete this->Impl;
}

void vtkPartialPreIntegrationHeadlessWindow::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ContextType: " << GetContextTypeAsString(this->ContextType) << "\n";
  os << indent << "DeviceIndex: " << this->DeviceIndex << "\n";
  os << indent << "ActiveContextType: " << GetContextTypeAsString(this->ActiveContextType) << "\n";
  os << indent << "ContextDescription: " << this->Impl->Description << "\n";
  os << indent << "ContextError: " << this->Impl->Error << "\n";
  os << indent << "SkippedContexts: " << this->Impl->Skipped << "\n";
}

const char* vtkPartialPreIntegrationHeadlessWindow::GetContextTypeAsString(int type)
{
  switch (type)
  {
    case AUTO:
      return "auto";
    case EGL:
      return "egl";
    case OSMESA:
      return "osmesa";
    default:
      return "unknown";
  }
}

bool vtkPartialPreIntegrationHeadlessWindow::SetContextTypeFromString(const char* name)
{
  const std::string n = name ? name : "";
  for (int type : { AUTO, EGL, OSMESA })
  {
    if (n == GetContextTypeAsString(type))
    {
      this->SetContextType(type);
      return true;
    }
  }
  return false;
}

bool vtkPartialPreIntegrationHeadlessWindow::HasContext()
{
  return this->ActiveContextType != AUTO && this->Initialized;
}

const char* vtkPartialPreIntegrationHeadlessWindow::GetContextDescription()
{
  return this->Impl->Description.c_str();
}

const char* vtkPartialPreIntegrationHeadlessWindow::GetContextError()
{
  return this->Impl->Error.c_str();
}

const char* vtkPartialPreIntegrationHeadlessWindow::GetSkippedContexts()
{
  return this->Impl->Skipped.c_str();
}

bool vtkPartialPreIntegrationHeadlessWindow::InitializeContext()
{
  Internals& I = *this->Impl;
  if (this->HasContext())
  {
    this->MakeCurrent();
    return true;
  }
  if (I.Failed)
  {
    return false;
  }
  I.Error.clear();
  std::vector<int> order;
  if (this->ContextType == EGL || this->ContextType == AUTO)
  {
    order.push_back(EGL);
  }
  if (this->ContextType == OSMESA || this->ContextType == AUTO)
  {
    order.push_back(OSMESA);
  }
  std::string errors;
  I.Skipped.clear();
  for (int type : order)
  {
    const bool made = type == EGL ? I.EGL.Create(this->DeviceIndex) : I.OSMesa.Create();
    const std::string& platform = type == EGL ? I.EGL.GetPlatform() : I.OSMesa.GetPlatform();
    const std::string skippedHere = type == EGL ? I.EGL.GetSkipped() : "";
    I.Error = type == EGL ? I.EGL.GetError() : I.OSMesa.GetError();
    if (made)
    {
      this->ActiveContextType = type;
      // The recipe for a context VTK did not make (vtkGenericOpenGLRenderWindow).
      this->SetIsCurrent(true);
      this->SetSupportsOpenGL(1);
      this->SetIsDirect(1);
      this->SetReadyForRendering(true);
      this->SetOwnContext(0);
      this->Mapped = 1;
      I.InitError = "OpenGL 3.2 or later needed";
      this->InitializeFromCurrentContext();
      if (this->Initialized)
      {
        const char* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
        const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
        I.Description =
          platform + ", " + (version ? version : "?") + ", " + (renderer ? renderer : "?");
        I.Error.clear();
        I.Skipped = errors;
        I.Skipped += (I.Skipped.empty() || skippedHere.empty() ? "" : "; ") + skippedHere;
        return true;
      }
      I.Error = platform + ": VTK could not initialise OpenGL (" + I.InitError + ")";
      this->SetReadyForRendering(false);
      this->Mapped = 0;
      this->ActiveContextType = AUTO;
      type == EGL ? I.EGL.Destroy() : I.OSMesa.Destroy();
    }
    errors += (errors.empty() ? "" : "; ") + I.Error;
    if (type == EGL && I.EGL.IsConfigurationError())
    {
      break;
    }
  }
  I.Error = errors;
  I.Failed = true;
  return false;
}

void vtkPartialPreIntegrationHeadlessWindow::OpenGLInitContext()
{
  if (!this->Initialized)
  {
#ifdef GLEW_OK
    const GLenum result = glewInit();
    bool accepted = result == GLEW_OK;
#ifdef GLEW_ERROR_NO_GLX_DISPLAY
    // GLX-built GLEW: every GL pointer is loaded; only GLX extensions are not.
    accepted = accepted || result == GLEW_ERROR_NO_GLX_DISPLAY;
#endif
    if (!accepted)
    {
      // Not the superclass: it would run glewInit again and report it twice.
      this->Impl->InitError = std::string("glewInit failed: ") +
        reinterpret_cast<const char*>(glewGetErrorString(result));
      return;
    }
    if (!GLEW_VERSION_3_2)
    {
      this->Impl->InitError = "the context does not offer OpenGL 3.2";
      return;
    }
    this->GlewInitValid = true;
    this->Initialized = true;
    GLfloat range[2] = { 1, 1 };
    this->MaximumHardwareLineWidth = 1;
    glGetFloatv(
      this->LineSmoothing ? GL_SMOOTH_LINE_WIDTH_RANGE : GL_ALIASED_LINE_WIDTH_RANGE, range);
    if (glGetError() == GL_NO_ERROR)
    {
      this->MaximumHardwareLineWidth = range[1];
    }
#endif
  }
  this->Superclass::OpenGLInitContext();
}

void vtkPartialPreIntegrationHeadlessWindow::Initialize()
{
  this->InitializeContext();
}

void vtkPartialPreIntegrationHeadlessWindow::Render()
{
  if (!this->InitializeContext())
  {
    // Once per window: a failed context is not retried.
    if (!this->Impl->Error.empty())
    {
      vtkErrorMacro("No headless OpenGL context: " << this->Impl->Error);
      this->Impl->Error.clear();
    }
    return;
  }
  this->Superclass::Render();
}

void vtkPartialPreIntegrationHeadlessWindow::MakeCurrent()
{
  if (this->ActiveContextType == EGL)
  {
    this->Impl->EGL.MakeCurrent();
  }
  else if (this->ActiveContextType == OSMESA)
  {
    this->Impl->OSMesa.MakeCurrent();
  }
}

void vtkPartialPreIntegrationHeadlessWindow::ReleaseCurrent()
{
  if (this->ActiveContextType == EGL)
  {
    this->Impl->EGL.ReleaseCurrent();
  }
  // OSMesa cannot release a context without making another current.
}

bool vtkPartialPreIntegrationHeadlessWindow::IsCurrent()
{
  if (this->ActiveContextType == EGL)
  {
    return this->Impl->EGL.IsCurrent();
  }
  if (this->ActiveContextType == OSMESA)
  {
    return this->Impl->OSMesa.IsCurrent();
  }
  return false;
}

int vtkPartialPreIntegrationHeadlessWindow::SupportsOpenGL()
{
  return this->InitializeContext() ? 1 : 0;
}

vtkTypeBool vtkPartialPreIntegrationHeadlessWindow::IsDirect()
{
  return this->HasContext() ? 1 : 0;
}

int vtkPartialPreIntegrationHeadlessWindow::GetColorBufferSizes(int* rgba)
{
  // VTK's render framebuffer is RGBA8; there may be no default framebuffer.
  if (!rgba)
  {
    return 0;
  }
  rgba[0] = rgba[1] = rgba[2] = rgba[3] = 8;
  return 32;
}

int vtkPartialPreIntegrationHeadlessWindow::GetDepthBufferSize()
{
  if (this->Initialized)
  {
    this->MakeCurrent();
    GLint framebuffer = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &framebuffer);
    if (framebuffer != 0)
    {
      return this->Superclass::GetDepthBufferSize();
    }
  }
  // No default framebuffer to ask: what a GLX visual has (Xvfb: 24), so that
  // vtkRenderer picks the same near-plane tolerance as under GLX.
  return 24;
}

void vtkPartialPreIntegrationHeadlessWindow::Finalize()
{
  if (this->ActiveContextType == AUTO)
  {
    return;
  }
  this->MakeCurrent();
  this->ReleaseGraphicsResources(this);
  this->Impl->EGL.Destroy();
  this->Impl->OSMesa.Destroy();
  this->ActiveContextType = AUTO;
  this->SetReadyForRendering(false);
  this->Mapped = 0;
  this->Impl->Failed = false;
}

//------------------------------------------------------------------------------
vtkRenderWindow* vtkPartialPreIntegrationHeadlessWindow::NewRenderWindow(const char* context)
{
  LastFactoryError.clear();
  std::string name = context ? context : "";
  if (name.empty())
  {
    const char* env = std::getenv("PPI_CONTEXT");
    name = env && *env ? env : "auto";
  }
  if (name == "glx")
  {
    // VTK's default window; it aborts the process when it cannot open the
    // display, so check first.
    const char* display = std::getenv("DISPLAY");
    if (!display || !*display)
    {
      LastFactoryError = "glx: no X display (DISPLAY is not set)";
      return nullptr;
    }
    using OpenDisplay = void* (*)(const char*);
    using CloseDisplay = int (*)(void*);
    auto open = reinterpret_cast<OpenDisplay>(dlsym(RTLD_DEFAULT, "XOpenDisplay"));
    auto close = reinterpret_cast<CloseDisplay>(dlsym(RTLD_DEFAULT, "XCloseDisplay"));
    if (open && close)
    {
      void* x = open(display);
      if (!x)
      {
        LastFactoryError = std::string("glx: cannot open X display '") + display + "'";
        return nullptr;
      }
      close(x);
    }
    vtkRenderWindow* window = vtkRenderWindow::New();
    window->SetMultiSamples(0);
    return window;
  }
#ifdef VTK_OPENGL_HAS_OSMESA
  if (name == "osmesa")
  {
    // This VTK renders through OSMesa itself (its GLEW loads from OSMesa).
    return vtkOSOpenGLRenderWindow::New();
  }
#endif
  auto* window = vtkPartialPreIntegrationHeadlessWindow::New();
  if (!window->SetContextTypeFromString(name.c_str()))
  {
    window->Delete();
    LastFactoryError = "unknown context '" + name + "' (use auto, egl, osmesa or glx)";
    return nullptr;
  }
  if (const char* device = std::getenv("PPI_EGL_DEVICE"))
  {
    char* end = nullptr;
    const long index = std::strtol(device, &end, 10);
    if (!*device || *end || index < 0 || index > 1024)
    {
      window->Delete();
      LastFactoryError = std::string("PPI_EGL_DEVICE must be a device index, not '") + device + "'";
      return nullptr;
    }
    window->SetDeviceIndex(static_cast<int>(index));
  }
  if (!window->InitializeContext())
  {
    LastFactoryError = window->GetContextError();
    window->Delete();
    return nullptr;
  }
  return window;
}

const char* vtkPartialPreIntegrationHeadlessWindow::GetLastErrorMessage()
{
  return LastFactoryError.c_str();
}
