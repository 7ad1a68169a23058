#include "vtkPartialPreIntegrationHeadlessWindow.h"

#include "vtkObjectFactory.h"
#include "vtkOpenGLState.h"
#include "vtkRenderingOpenGLConfigure.h"
#include "vtk_glew.h"

#ifdef VTK_OPENGL_HAS_OSMESA
#include "vtkOSOpenGLRenderWindow.h"
#endif

// EGL types and constants only: libEGL is loaded at run time.
#ifndef EGL_NO_X11
#define EGL_NO_X11
#endif
#ifndef MESA_EGL_NO_X11_HEADERS
#define MESA_EGL_NO_X11_HEADERS
#endif
#include <EGL/egl.h>
#include <EGL/eglext.h>

#ifndef _GNU_SOURCE
#define _GNU_SOURCE
#endif
#include <dlfcn.h>

#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkPartialPreIntegrationHeadlessWindow);

namespace
{
//------------------------------------------------------------------------------
// libEGL, loaded once. Core functions from the library, extensions through
// eglGetProcAddress.
struct EGLLibrary
{
  bool Loaded = false;
  std::string Error;
  decltype(&eglGetProcAddress) GetProcAddress = nullptr;
  decltype(&eglQueryString) QueryString = nullptr;
  decltype(&eglGetError) GetError = nullptr;
  decltype(&eglInitialize) Initialize = nullptr;
  decltype(&eglTerminate) Terminate = nullptr;
  decltype(&eglBindAPI) BindAPI = nullptr;
  decltype(&eglChooseConfig) ChooseConfig = nullptr;
  decltype(&eglCreateContext) CreateContext = nullptr;
  decltype(&eglDestroyContext) DestroyContext = nullptr;
  decltype(&eglCreatePbufferSurface) CreatePbufferSurface = nullptr;
  decltype(&eglDestroySurface) DestroySurface = nullptr;
  decltype(&eglMakeCurrent) MakeCurrent = nullptr;
  decltype(&eglGetCurrentContext) GetCurrentContext = nullptr;
  PFNEGLQUERYDEVICESEXTPROC QueryDevices = nullptr;
  PFNEGLQUERYDEVICESTRINGEXTPROC QueryDeviceString = nullptr;
  PFNEGLGETPLATFORMDISPLAYEXTPROC GetPlatformDisplay = nullptr;

  static EGLLibrary& Get()
  {
    static EGLLibrary library;
    static std::once_flag once;
    std::call_once(once, [] { library.Load(); });
    return library;
  }

private:
  template <typename T>
  bool Symbol(void* handle, const char* name, T& f)
  {
    f = reinterpret_cast<T>(dlsym(handle, name));
    if (!f)
    {
      this->Error = std::string("libEGL has no ") + name;
    }
    return f != nullptr;
  }

  void Load()
  {
    void* handle = dlopen("libEGL.so.1", RTLD_NOW | RTLD_LOCAL);
    if (!handle)
    {
      handle = dlopen("libEGL.so", RTLD_NOW | RTLD_LOCAL);
    }
    if (!handle)
    {
      this->Error = "cannot load libEGL.so.1 (install libegl1)";
      return;
    }
    if (!Symbol(handle, "eglGetProcAddress", this->GetProcAddress) ||
      !Symbol(handle, "eglQueryString", this->QueryString) ||
      !Symbol(handle, "eglGetError", this->GetError) ||
      !Symbol(handle, "eglInitialize", this->Initialize) ||
      !Symbol(handle, "eglTerminate", this->Terminate) ||
      !Symbol(handle, "eglBindAPI", this->BindAPI) ||
      !Symbol(handle, "eglChooseConfig", this->ChooseConfig) ||
      !Symbol(handle, "eglCreateContext", this->CreateContext) ||
      !Symbol(handle, "eglDestroyContext", this->DestroyContext) ||
      !Symbol(handle, "eglCreatePbufferSurface", this->CreatePbufferSurface) ||
      !Symbol(handle, "eglDestroySurface", this->DestroySurface) ||
      !Symbol(handle, "eglMakeCurrent", this->MakeCurrent) ||
      !Symbol(handle, "eglGetCurrentContext", this->GetCurrentContext))
    {
      return;
    }
    const char* clientExtensions = this->QueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    const std::string extensions = clientExtensions ? clientExtensions : "";
    if (extensions.find("EGL_EXT_platform_base") != std::string::npos)
    {
      this->GetPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        this->GetProcAddress("eglGetPlatformDisplayEXT"));
    }
    if (extensions.find("EGL_EXT_device_enumeration") != std::string::npos ||
      extensions.find("EGL_EXT_device_base") != std::string::npos)
    {
      this->QueryDevices =
        reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(this->GetProcAddress("eglQueryDevicesEXT"));
      this->QueryDeviceString = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(
        this->GetProcAddress("eglQueryDeviceStringEXT"));
    }
    this->HasDevicePlatform = this->GetPlatformDisplay && this->QueryDevices &&
      extensions.find("EGL_EXT_platform_device") != std::string::npos;
    this->HasSurfacelessPlatform = this->GetPlatformDisplay &&
      extensions.find("EGL_MESA_platform_surfaceless") != std::string::npos;
    this->Loaded = true;
  }

public:
  bool HasDevicePlatform = false;
  bool HasSurfacelessPlatform = false;

  // eglInitialize/eglTerminate per display, counted: the same EGLDisplay is
  // returned to every window that asks for the same platform and device.
  std::map<EGLDisplay, int> DisplayUsers;
  std::mutex DisplayMutex;
  bool InitializeDisplay(EGLDisplay display)
  {
    std::lock_guard<std::mutex> lock(this->DisplayMutex);
    EGLint major = 0, minor = 0;
    if (!this->Initialize(display, &major, &minor))
    {
      return false;
    }
    ++this->DisplayUsers[display];
    return true;
  }
  void TerminateDisplay(EGLDisplay display)
  {
    std::lock_guard<std::mutex> lock(this->DisplayMutex);
    auto it = this->DisplayUsers.find(display);
    if (it != this->DisplayUsers.end() && --it->second == 0)
    {
      this->DisplayUsers.erase(it);
      this->Terminate(display);
    }
  }
};

const char* EGLErrorName(EGLint error)
{
  switch (error)
  {
    case EGL_SUCCESS:
      return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED:
      return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS:
      return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC:
      return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE:
      return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG:
      return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT:
      return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY:
      return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH:
      return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER:
      return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE:
      return "EGL_BAD_SURFACE";
    default:
      return "EGL error";
  }
}

//------------------------------------------------------------------------------
// libOSMesa, loaded once (never linked: its gl* exports would shadow GLVND's
// for every context in the process). The constants are OSMesa's ABI (osmesa.h).
constexpr int OSMESA_FORMAT_ = 0x22;
constexpr int OSMESA_DEPTH_BITS_ = 0x30;
constexpr int OSMESA_STENCIL_BITS_ = 0x31;
constexpr int OSMESA_ACCUM_BITS_ = 0x32;
constexpr int OSMESA_PROFILE_ = 0x33;
constexpr int OSMESA_CORE_PROFILE_ = 0x34;
constexpr int OSMESA_CONTEXT_MAJOR_VERSION_ = 0x36;
constexpr int OSMESA_CONTEXT_MINOR_VERSION_ = 0x37;
constexpr int OSMESA_RGBA_ = 0x1908; // GL_RGBA

using ppiGLProc = void (*)(void);
using ppiGLLoader = ppiGLProc (*)(const char*);

struct OSMesaLibrary
{
  bool Loaded = false;
  std::string Error;
  void* Handle = nullptr;
  void* (*CreateContextAttribs)(const int*, void*) = nullptr;
  void (*DestroyContext)(void*) = nullptr;
  unsigned char (*MakeCurrent)(void*, void*, unsigned int, int, int) = nullptr;
  void* (*GetCurrentContext)() = nullptr;
  ppiGLLoader GetProcAddress = nullptr;

  static OSMesaLibrary& Get()
  {
    static OSMesaLibrary library;
    static std::once_flag once;
    std::call_once(once, [] { library.Load(); });
    return library;
  }

private:
  void Load()
  {
    // PPI_OSMESA_LIBRARY, when set, is the only library tried.
    std::vector<std::string> names = { "libOSMesa.so.8", "libOSMesa.so.6", "libOSMesa.so" };
    const char* path = std::getenv("PPI_OSMESA_LIBRARY");
    if (path && *path)
    {
      names = { path };
    }
    for (const std::string& name : names)
    {
      if ((this->Handle = dlopen(name.c_str(), RTLD_NOW | RTLD_LOCAL)))
      {
        break;
      }
    }
    if (!this->Handle)
    {
      const char* why = dlerror();
      this->Error = path && *path
        ? std::string("cannot load PPI_OSMESA_LIBRARY=") + path + " (" + (why ? why : "?") + ")"
        : "cannot load libOSMesa.so.8 (install libosmesa6, or set PPI_OSMESA_LIBRARY)";
      return;
    }
    this->CreateContextAttribs = reinterpret_cast<decltype(this->CreateContextAttribs)>(
      dlsym(this->Handle, "OSMesaCreateContextAttribs"));
    this->DestroyContext =
      reinterpret_cast<decltype(this->DestroyContext)>(dlsym(this->Handle, "OSMesaDestroyContext"));
    this->MakeCurrent =
      reinterpret_cast<decltype(this->MakeCurrent)>(dlsym(this->Handle, "OSMesaMakeCurrent"));
    this->GetCurrentContext = reinterpret_cast<decltype(this->GetCurrentContext)>(
      dlsym(this->Handle, "OSMesaGetCurrentContext"));
    this->GetProcAddress =
      reinterpret_cast<ppiGLLoader>(dlsym(this->Handle, "OSMesaGetProcAddress"));
    if (!this->CreateContextAttribs || !this->DestroyContext || !this->MakeCurrent ||
      !this->GetCurrentContext || !this->GetProcAddress)
    {
      this->Error = "libOSMesa lacks OSMesaCreateContextAttribs (Mesa 11.2 or later needed)";
      return;
    }
    this->Loaded = true;
  }
};

// The GL redirect (ppiGLRedirect.h), if the process has it.
struct GLRedirect
{
  void (*SetLoader)(ppiGLLoader) = nullptr;
  int (*IsActive)() = nullptr;
  GLRedirect()
  {
    this->SetLoader =
      reinterpret_cast<decltype(this->SetLoader)>(dlsym(RTLD_DEFAULT, "ppiGLRedirectSetLoader"));
    this->IsActive =
      reinterpret_cast<decltype(this->IsActive)>(dlsym(RTLD_DEFAULT, "ppiGLRedirectIsActive"));
  }
};

// Number of OSMesa windows with a context: the redirect points at OSMesa
// while there is at least one.
int OSMesaUsers = 0;
std::mutex OSMesaMutex;

std::string LastFactoryError;

std::string Join(const std::vector<std::string>& parts)
{
  std::string all;
  for (const std::string& p : parts)
  {
    all += (all.empty() ? "" : "; ") + p;
  }
  return all;
}
}

//------------------------------------------------------------------------------
class vtkPartialPreIntegrationHeadlessWindow::Internals
{
public:
  // EGL
  EGLDisplay Display = EGL_NO_DISPLAY;
  EGLContext Context = EGL_NO_CONTEXT;
  EGLSurface Surface = EGL_NO_SURFACE;
  // OSMesa
  void* OSMesaContext = nullptr;
  std::vector<unsigned char> OSMesaBuffer;
  bool UsesRedirect = false;
  static constexpr int OSMesaBufferSize = 16; // never drawn into (NoBlit)

  bool Failed = false; // InitializeContext failed; do not retry every render
  bool ConfigurationError = false; // a setting is wrong: no fallback to another context
  std::string Error;
  std::string Skipped; // why the platforms tried before the one in use failed
  std::string InitError; // why VTK's OpenGL initialisation failed
  std::string Platform; // "EGL device 0 (...)", "EGL surfaceless (Mesa)", "OSMesa"
  std::string Description;

  bool CreateEGL(int deviceIndex);
  bool TryEGLDisplay(EGLDisplay display, const std::string& platform, std::string& error);
  void DestroyEGL();
  bool CreateOSMesa();
  void DestroyOSMesa();
};

bool vtkPartialPreIntegrationHeadlessWindow::Internals::TryEGLDisplay(
  EGLDisplay display, const std::string& platform, std::string& error)
{
  EGLLibrary& egl = EGLLibrary::Get();
  if (display == EGL_NO_DISPLAY)
  {
    error = platform + ": no display";
    return false;
  }
  if (!egl.InitializeDisplay(display))
  {
    error = platform + ": eglInitialize failed (" + EGLErrorName(egl.GetError()) + ")";
    return false;
  }
  auto fail = [&](const char* what) {
    error = platform + ": " + what + " (" + EGLErrorName(egl.GetError()) + ")";
    if (this->Context != EGL_NO_CONTEXT)
    {
      egl.DestroyContext(display, this->Context);
      this->Context = EGL_NO_CONTEXT;
    }
    if (this->Surface != EGL_NO_SURFACE)
    {
      egl.DestroySurface(display, this->Surface);
      this->Surface = EGL_NO_SURFACE;
    }
    egl.TerminateDisplay(display);
    return false;
  };
  if (!egl.BindAPI(EGL_OPENGL_API))
  {
    return fail("eglBindAPI(EGL_OPENGL_API) failed");
  }
  const char* displayExtensions = egl.QueryString(display, EGL_EXTENSIONS);
  const bool surfaceless = displayExtensions &&
    std::strstr(displayExtensions, "EGL_KHR_surfaceless_context") != nullptr;
  // A pbuffer-capable config when the display cannot go surfaceless.
  EGLint configAttributes[] = { EGL_SURFACE_TYPE, surfaceless ? 0 : EGL_PBUFFER_BIT, EGL_RED_SIZE,
    8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8, EGL_DEPTH_SIZE, 24,
    EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE };
  EGLConfig config = nullptr;
  EGLint numberOfConfigs = 0;
  if (!egl.ChooseConfig(display, configAttributes, &config, 1, &numberOfConfigs) ||
    numberOfConfigs < 1)
  {
    return fail("no RGBA8/depth-24 OpenGL config");
  }
  const EGLint contextAttributes[] = { EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 2,
    EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE };
  this->Context = egl.CreateContext(display, config, EGL_NO_CONTEXT, contextAttributes);
  if (this->Context == EGL_NO_CONTEXT)
  {
    return fail("no OpenGL 3.2 core context");
  }
  if (!surfaceless)
  {
    const EGLint pbufferAttributes[] = { EGL_WIDTH, 16, EGL_HEIGHT, 16, EGL_NONE };
    this->Surface = egl.CreatePbufferSurface(display, config, pbufferAttributes);
    if (this->Surface == EGL_NO_SURFACE)
    {
      return fail("eglCreatePbufferSurface failed");
    }
  }
  if (!egl.MakeCurrent(display, this->Surface, this->Surface, this->Context))
  {
    return fail("eglMakeCurrent failed");
  }
  this->Display = display;
  this->Platform = platform + (surfaceless ? "" : ", pbuffer");
  return true;
}

bool vtkPartialPreIntegrationHeadlessWindow::Internals::CreateEGL(int deviceIndex)
{
  EGLLibrary& egl = EGLLibrary::Get();
  if (!egl.Loaded)
  {
    this->Error = "EGL: " + egl.Error;
    return false;
  }
  // PPI_EGL_PLATFORM=device|surfaceless restricts the search (tests, diagnosis).
  const char* only = std::getenv("PPI_EGL_PLATFORM");
  const std::string platformChoice = only ? only : "";
  if (!platformChoice.empty() && platformChoice != "device" && platformChoice != "surfaceless")
  {
    this->Error = "PPI_EGL_PLATFORM must be device or surfaceless, not '" + platformChoice + "'";
    this->ConfigurationError = true;
    return false;
  }
  const bool tryDevices = platformChoice != "surfaceless";
  const bool trySurfaceless = platformChoice != "device" && deviceIndex < 0;

  // Hardware devices, then Mesa surfaceless, then software devices.
  std::vector<std::pair<EGLDeviceEXT, int>> hardware, software;
  std::vector<std::string> errors;
  if (tryDevices && egl.HasDevicePlatform)
  {
    EGLint count = 0;
    egl.QueryDevices(0, nullptr, &count);
    std::vector<EGLDeviceEXT> devices(static_cast<size_t>(count > 0 ? count : 0));
    if (count > 0 && egl.QueryDevices(count, devices.data(), &count))
    {
      for (int i = 0; i < count; ++i)
      {
        if (deviceIndex >= 0 && i != deviceIndex)
        {
          continue;
        }
        const char* ext =
          egl.QueryDeviceString ? egl.QueryDeviceString(devices[i], EGL_EXTENSIONS) : nullptr;
        const bool isSoftware = ext && std::strstr(ext, "EGL_MESA_device_software");
        (isSoftware ? software : hardware).emplace_back(devices[i], i);
      }
    }
    if (deviceIndex >= 0 && hardware.empty() && software.empty())
    {
      std::ostringstream msg;
      msg << "EGL device " << deviceIndex << " does not exist (devices: " << count << ")";
      this->Error = msg.str();
      this->ConfigurationError = true;
      return false;
    }
  }
  else if (tryDevices)
  {
    errors.emplace_back("no EGL device platform (EGL_EXT_platform_device)");
  }
  auto tryDevice = [&](const std::pair<EGLDeviceEXT, int>& device, bool isSoftware) {
    std::ostringstream platform;
    platform << "EGL device " << device.second << (isSoftware ? " (software)" : "");
    std::string error;
    if (this->TryEGLDisplay(egl.GetPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, device.first, nullptr),
          platform.str(), error))
    {
      return true;
    }
    errors.push_back(error);
    return false;
  };
  for (const auto& device : hardware)
  {
    if (tryDevice(device, false))
    {
      this->Skipped = Join(errors);
      return true;
    }
  }
  if (trySurfaceless)
  {
    if (egl.HasSurfacelessPlatform)
    {
      std::string error;
      if (this->TryEGLDisplay(
            egl.GetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr),
            "EGL surfaceless (Mesa)", error))
      {
        this->Skipped = Join(errors);
        return true;
      }
      errors.push_back(error);
    }
    else
    {
      errors.emplace_back("no Mesa surfaceless platform (EGL_MESA_platform_surfaceless)");
    }
  }
  for (const auto& device : software)
  {
    if (tryDevice(device, true))
    {
      this->Skipped = Join(errors);
      return true;
    }
  }
  this->Error = "EGL: no context: " + Join(errors);
  return false;
}

void vtkPartialPreIntegrationHeadlessWindow::Internals::DestroyEGL()
{
  if (this->Display == EGL_NO_DISPLAY)
  {
    return;
  }
  EGLLibrary& egl = EGLLibrary::Get();
  if (egl.GetCurrentContext() == this->Context)
  {
    egl.MakeCurrent(this->Display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }
  egl.DestroyContext(this->Display, this->Context);
  if (this->Surface != EGL_NO_SURFACE)
  {
    egl.DestroySurface(this->Display, this->Surface);
  }
  egl.TerminateDisplay(this->Display);
  this->Display = EGL_NO_DISPLAY;
  this->Context = EGL_NO_CONTEXT;
  this->Surface = EGL_NO_SURFACE;
}

bool vtkPartialPreIntegrationHeadlessWindow::Internals::CreateOSMesa()
{
  OSMesaLibrary& osmesa = OSMesaLibrary::Get();
  if (!osmesa.Loaded)
  {
    this->Error = "OSMesa: " + osmesa.Error;
    return false;
  }
  // Does the process call OSMesa's GL already (libOSMesa first, as in a VTK
  // built for OSMesa), or GLVND's (then the redirect must be in front)?
  this->UsesRedirect = dlsym(RTLD_DEFAULT, "glEnable") != dlsym(osmesa.Handle, "glEnable");
  GLRedirect redirect;
  if (this->UsesRedirect && (!redirect.SetLoader || !redirect.IsActive || !redirect.IsActive()))
  {
    this->Error = redirect.SetLoader
      ? "OSMesa: libppiGLRedirect is loaded after libOpenGL/libGL; link it first or "
        "LD_PRELOAD it"
      : "OSMesa: this process's GL calls go to GLVND; link libppiGLRedirect first or "
        "LD_PRELOAD it (see ppiGLRedirect.h)";
    return false;
  }
  const int attributes[] = { OSMESA_FORMAT_, OSMESA_RGBA_, OSMESA_DEPTH_BITS_, 24,
    OSMESA_STENCIL_BITS_, 8, OSMESA_ACCUM_BITS_, 0, OSMESA_PROFILE_, OSMESA_CORE_PROFILE_,
    OSMESA_CONTEXT_MAJOR_VERSION_, 3, OSMESA_CONTEXT_MINOR_VERSION_, 2, 0 };
  this->OSMesaContext = osmesa.CreateContextAttribs(attributes, nullptr);
  if (!this->OSMesaContext)
  {
    this->Error = "OSMesa: no OpenGL 3.2 core context";
    return false;
  }
  this->OSMesaBuffer.assign(4 * OSMesaBufferSize * OSMesaBufferSize, 0);
  if (!osmesa.MakeCurrent(this->OSMesaContext, this->OSMesaBuffer.data(), GL_UNSIGNED_BYTE,
        OSMesaBufferSize, OSMesaBufferSize))
  {
    osmesa.DestroyContext(this->OSMesaContext);
    this->OSMesaContext = nullptr;
    this->Error = "OSMesa: OSMesaMakeCurrent failed";
    return false;
  }
  if (this->UsesRedirect)
  {
    std::lock_guard<std::mutex> lock(OSMesaMutex);
    if (OSMesaUsers++ == 0)
    {
      redirect.SetLoader(osmesa.GetProcAddress);
    }
  }
  this->Platform = this->UsesRedirect ? "OSMesa (GL redirected)" : "OSMesa";
  return true;
}

void vtkPartialPreIntegrationHeadlessWindow::Internals::DestroyOSMesa()
{
  if (!this->OSMesaContext)
  {
    return;
  }
  OSMesaLibrary& osmesa = OSMesaLibrary::Get();
  osmesa.DestroyContext(this->OSMesaContext);
  this->OSMesaContext = nullptr;
  if (this->UsesRedirect)
  {
    std::lock_guard<std::mutex> lock(OSMesaMutex);
    if (--OSMesaUsers == 0)
    {
      GLRedirect().SetLoader(nullptr);
    }
  }
}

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
  os << indent << "ActiveContextType: " << GetContextTypeAsString(this->ActiveContextType)
     << "\n";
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
  I.ConfigurationError = false;
  for (int type : order)
  {
    std::string skippedHere;
    const bool made = type == EGL ? I.CreateEGL(this->DeviceIndex) : I.CreateOSMesa();
    skippedHere.swap(I.Skipped);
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
        I.Description = I.Platform + ", " + (version ? version : "?") + ", " +
          (renderer ? renderer : "?");
        I.Error.clear();
        I.Skipped = errors;
        I.Skipped += (I.Skipped.empty() || skippedHere.empty() ? "" : "; ") + skippedHere;
        return true;
      }
      I.Error = I.Platform + ": VTK could not initialise OpenGL (" + I.InitError + ")";
      this->SetReadyForRendering(false);
      this->Mapped = 0;
      this->ActiveContextType = AUTO;
      type == EGL ? I.DestroyEGL() : I.DestroyOSMesa();
    }
    errors += (errors.empty() ? "" : "; ") + I.Error;
    if (I.ConfigurationError)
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
    glGetFloatv(this->LineSmoothing ? GL_SMOOTH_LINE_WIDTH_RANGE : GL_ALIASED_LINE_WIDTH_RANGE,
      range);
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
  Internals& I = *this->Impl;
  if (this->ActiveContextType == EGL)
  {
    EGLLibrary& egl = EGLLibrary::Get();
    if (egl.GetCurrentContext() != I.Context)
    {
      egl.MakeCurrent(I.Display, I.Surface, I.Surface, I.Context);
    }
  }
  else if (this->ActiveContextType == OSMESA)
  {
    OSMesaLibrary& osmesa = OSMesaLibrary::Get();
    if (osmesa.GetCurrentContext() != I.OSMesaContext)
    {
      osmesa.MakeCurrent(I.OSMesaContext, I.OSMesaBuffer.data(), GL_UNSIGNED_BYTE,
        Internals::OSMesaBufferSize, Internals::OSMesaBufferSize);
    }
  }
}

void vtkPartialPreIntegrationHeadlessWindow::ReleaseCurrent()
{
  if (this->ActiveContextType == EGL && this->IsCurrent())
  {
    EGLLibrary::Get().MakeCurrent(
      this->Impl->Display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }
  // OSMesa cannot release a context without making another current.
}

bool vtkPartialPreIntegrationHeadlessWindow::IsCurrent()
{
  if (this->ActiveContextType == EGL)
  {
    return EGLLibrary::Get().GetCurrentContext() == this->Impl->Context;
  }
  if (this->ActiveContextType == OSMESA)
  {
    return OSMesaLibrary::Get().GetCurrentContext() == this->Impl->OSMesaContext;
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
  this->Impl->DestroyEGL();
  this->Impl->DestroyOSMesa();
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
