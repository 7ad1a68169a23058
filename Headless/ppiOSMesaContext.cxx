// See ppiOSMesaContext.h.
#include "ppiOSMesaContext.h"

#ifndef _GNU_SOURCE
#define _GNU_SOURCE
#endif
#include <dlfcn.h>

#include <cstdlib>
#include <mutex>
#include <string>
#include <vector>

namespace
{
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
constexpr unsigned int GL_UNSIGNED_BYTE_ = 0x1401;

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

// Number of OSMesa contexts that use the redirect: it points at OSMesa while
// there is at least one.
int OSMesaUsers = 0;
std::mutex OSMesaMutex;
}

//------------------------------------------------------------------------------
bool ppiOSMesaContext::Create()
{
  this->Error.clear();
  this->Platform.clear();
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
  this->Context = osmesa.CreateContextAttribs(attributes, nullptr);
  if (!this->Context)
  {
    this->Error = "OSMesa: no OpenGL 3.2 core context";
    return false;
  }
  this->Buffer.assign(4 * BufferSize * BufferSize, 0);
  if (!osmesa.MakeCurrent(
        this->Context, this->Buffer.data(), GL_UNSIGNED_BYTE_, BufferSize, BufferSize))
  {
    osmesa.DestroyContext(this->Context);
    this->Context = nullptr;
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

void ppiOSMesaContext::Destroy()
{
  if (!this->Context)
  {
    return;
  }
  OSMesaLibrary& osmesa = OSMesaLibrary::Get();
  osmesa.DestroyContext(this->Context);
  this->Context = nullptr;
  if (this->UsesRedirect)
  {
    std::lock_guard<std::mutex> lock(OSMesaMutex);
    if (--OSMesaUsers == 0)
    {
      GLRedirect().SetLoader(nullptr);
    }
  }
}

void ppiOSMesaContext::MakeCurrent()
{
  if (!this->Context)
  {
    return;
  }
  OSMesaLibrary& osmesa = OSMesaLibrary::Get();
  if (osmesa.GetCurrentContext() != this->Context)
  {
    osmesa.MakeCurrent(
      this->Context, this->Buffer.data(), GL_UNSIGNED_BYTE_, BufferSize, BufferSize);
  }
}

bool ppiOSMesaContext::IsCurrent() const
{
  return this->Context && OSMesaLibrary::Get().GetCurrentContext() == this->Context;
}
