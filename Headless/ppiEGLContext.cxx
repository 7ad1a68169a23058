// See ppiEGLContext.h.
#include "ppiEGLContext.h"

// EGL types and constants only: libEGL is loaded at run time.
#ifndef EGL_NO_X11
#define EGL_NO_X11
#endif
#ifndef MESA_EGL_NO_X11_HEADERS
#define MESA_EGL_NO_X11_HEADERS
#endif
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <dlfcn.h>

#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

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
bool ppiEGLContext::TryDisplay(EGLDisplay display, const std::string& platform, std::string& error)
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
  auto fail = [&](const char* what)
  {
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
  const bool surfaceless =
    displayExtensions && std::strstr(displayExtensions, "EGL_KHR_surfaceless_context") != nullptr;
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

bool ppiEGLContext::Create(int deviceIndex)
{
  this->Error.clear();
  this->Skipped.clear();
  this->Platform.clear();
  this->ConfigurationError = false;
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
  auto tryDevice = [&](const std::pair<EGLDeviceEXT, int>& device, bool isSoftware)
  {
    std::ostringstream platform;
    platform << "EGL device " << device.second << (isSoftware ? " (software)" : "");
    std::string error;
    if (this->TryDisplay(egl.GetPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, device.first, nullptr),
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
      if (this->TryDisplay(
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

void ppiEGLContext::Destroy()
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

void ppiEGLContext::MakeCurrent()
{
  if (!this->HasContext())
  {
    return;
  }
  EGLLibrary& egl = EGLLibrary::Get();
  if (egl.GetCurrentContext() != this->Context)
  {
    egl.MakeCurrent(this->Display, this->Surface, this->Surface, this->Context);
  }
}

void ppiEGLContext::ReleaseCurrent()
{
  if (this->IsCurrent())
  {
    EGLLibrary::Get().MakeCurrent(this->Display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }
}

bool ppiEGLContext::IsCurrent() const
{
  return this->HasContext() && EGLLibrary::Get().GetCurrentContext() == this->Context;
}
