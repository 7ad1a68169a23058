/**
 * @class   ppiEGLContext
 * @brief   An OpenGL 3.2 core context from libEGL, loaded at run time.
 *
 * The EGL side of vtkPartialPreIntegrationHeadlessWindow (a private header of
 * its module). libEGL (GLVND) is opened once per process with dlopen, never
 * linked; an EGLDisplay is initialised once and shared by every context on it.
 *
 * Create() searches the hardware devices of the EGL device platform
 * (EGL_EXT_platform_device), then Mesa's surfaceless platform
 * (EGL_MESA_platform_surfaceless, llvmpipe), then the software devices. A
 * display without EGL_KHR_surfaceless_context gets a 16x16 pbuffer. The
 * environment variable PPI_EGL_PLATFORM=device|surfaceless restricts the
 * search. A wrong PPI_EGL_PLATFORM, or a device index that does not exist, is
 * a configuration error (IsConfigurationError()): the caller should not fall
 * back to another kind of context.
 */
#ifndef ppiEGLContext_h
#define ppiEGLContext_h

#include <string>

class ppiEGLContext
{
public:
  ppiEGLContext() = default;
  ~ppiEGLContext() { this->Destroy(); }

  /**
   * Creates a context and makes it current. deviceIndex: the EGL device to
   * use (eglQueryDevicesEXT order), -1 for the search above. On failure
   * GetError() says why; on success GetSkipped() says why the platforms tried
   * before failed ("" if none did).
   */
  bool Create(int deviceIndex);

  /// Releases and destroys the context, if there is one.
  void Destroy();

  bool HasContext() const { return this->Display != nullptr; }
  void MakeCurrent();
  void ReleaseCurrent();
  bool IsCurrent() const;

  const std::string& GetError() const { return this->Error; }
  const std::string& GetSkipped() const { return this->Skipped; }
  bool IsConfigurationError() const { return this->ConfigurationError; }

  /// "EGL device 0", "EGL surfaceless (Mesa)", with ", pbuffer" when it has one.
  const std::string& GetPlatform() const { return this->Platform; }

private:
  ppiEGLContext(const ppiEGLContext&) = delete;
  void operator=(const ppiEGLContext&) = delete;

  bool TryDisplay(void* display, const std::string& platform, std::string& error);

  // EGLDisplay, EGLContext, EGLSurface (pointers; EGL_NO_* are null)
  void* Display = nullptr;
  void* Context = nullptr;
  void* Surface = nullptr;
  std::string Error;
  std::string Skipped;
  std::string Platform;
  bool ConfigurationError = false;
};

#endif
