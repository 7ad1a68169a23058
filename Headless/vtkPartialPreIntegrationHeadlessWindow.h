/**
 * @class   vtkPartialPreIntegrationHeadlessWindow
 * @brief   Render window with its own EGL or OSMesa context: no X server, no GLX.
 *
 * Makes a VTK that only knows GLX (Debian's ParaView 5.11 VTK 9.2: no
 * vtkEGLRenderWindow, no vtkOSOpenGLRenderWindow) render without a display.
 * The window creates an OpenGL 3.2+ core context itself and hands it to
 * vtkGenericOpenGLRenderWindow; VTK renders into its own framebuffer objects,
 * which the window never blits anywhere (NoBlit), so no default framebuffer is
 * needed and every read-back (vtkWindowToImageFilter, GetPixelData, the
 * mapper's float image) works as with any other window.
 *
 * Contexts (SetContextType):
 * - EGL: the EGL device platform first (EGL_EXT_platform_device: a GPU when
 *   there is one; software devices last), then Mesa's surfaceless platform
 *   (EGL_MESA_platform_surfaceless, llvmpipe). Needs libEGL (GLVND).
 * - OSMESA: Mesa's off-screen library, loaded at run time (libOSMesa.so.8).
 *   With GLVND's libOpenGL/libGL in the process it also needs the GL redirect
 *   (libppiGLRedirect, see ppiGLRedirect.h) first in the lookup order; the
 *   window checks and reports when it is not.
 * - AUTO (default): EGL, then OSMesa. A wrong setting (PPI_EGL_PLATFORM, a
 *   device index that does not exist) is an error, not a reason to fall back.
 * The contexts come from ppiEGLContext and ppiOSMesaContext (this module's
 * private classes: library loading, device search, context creation).
 *
 * GLEW built for GLX returns GLEW_ERROR_NO_GLX_DISPLAY from glewInit once it
 * has loaded every GL entry point and finds no X display; the window accepts
 * that code. That GLEW still calls glXGetProcAddressARB and
 * glXGetCurrentDisplay inside glewInit (no X connection is made).
 *
 * NewRenderWindow() is the factory the tools and tests use: "glx" gives VTK's
 * default (X) window, "egl", "osmesa" and "auto" a headless one with its
 * context already made, or nullptr with GetLastErrorMessage(). With no name it
 * reads the environment variable PPI_CONTEXT (default: auto). On a VTK built
 * with its own OSMesa window (VTK_OPENGL_HAS_OSMESA), "osmesa" returns that
 * window instead.
 *
 * One process should use one kind of context: GLEW's function pointers are
 * global, and OSMesa redirects the process's GL 1.x entry points.
 */
#ifndef vtkPartialPreIntegrationHeadlessWindow_h
#define vtkPartialPreIntegrationHeadlessWindow_h

#include "vtkGenericOpenGLRenderWindow.h"
#include "vtkPartialPreIntegrationHeadlessModule.h" // for export macro
#include "vtkWrappingHints.h"                       // for VTK_NEWINSTANCE

class VTKPARTIALPREINTEGRATIONHEADLESS_EXPORT vtkPartialPreIntegrationHeadlessWindow
  : public vtkGenericOpenGLRenderWindow
{
public:
  static vtkPartialPreIntegrationHeadlessWindow* New();
  vtkTypeMacro(vtkPartialPreIntegrationHeadlessWindow, vtkGenericOpenGLRenderWindow);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum ContextTypes
  {
    AUTO = 0,   ///< EGL, then OSMesa
    EGL = 1,    ///< EGL device platform, then Mesa surfaceless
    OSMESA = 2, ///< Mesa's off-screen library
  };

  ///@{
  /**
   * Which context to create (before the first render; default AUTO).
   * SetContextTypeFromString accepts "auto", "egl", "osmesa" and returns false
   * for anything else.
   */
  vtkSetClampMacro(ContextType, int, AUTO, OSMESA);
  vtkGetMacro(ContextType, int);
  bool SetContextTypeFromString(const char* name);
  static const char* GetContextTypeAsString(int type);
  ///@}

  ///@{
  /**
   * EGL device to use (eglQueryDevicesEXT order); -1 (default): the first
   * hardware device that gives a context, then software ones.
   */
  vtkSetMacro(DeviceIndex, int);
  vtkGetMacro(DeviceIndex, int);
  ///@}

  /**
   * Creates the context now (it is otherwise created by the first render) and
   * makes it current. Returns false, with GetContextError(), when no context
   * of the requested type could be made or VTK could not initialise with it.
   */
  bool InitializeContext();

  /// True once a context exists and VTK has initialised its OpenGL state.
  bool HasContext();

  /// The context in use: EGL or OSMESA (AUTO until one is made).
  vtkGetMacro(ActiveContextType, int);

  /**
   * One line on the context: platform, device, GL_VERSION and GL_RENDERER,
   * e.g. "EGL surfaceless (Mesa), 4.5 (Core Profile) Mesa 22.3.6, llvmpipe
   * (LLVM 15.0.6, 256 bits)".
   */
  const char* GetContextDescription();

  /// Why the last InitializeContext failed ("" if it did not).
  const char* GetContextError();

  /**
   * Why the platforms tried before the one in use failed, e.g. a GPU's EGL
   * device before Mesa surfaceless ("" if the first one worked).
   */
  const char* GetSkippedContexts();

  /**
   * A new render window for the named context ("auto", "egl", "osmesa",
   * "glx"; nullptr or "": $PPI_CONTEXT, else "auto"), its context created;
   * nullptr on failure, with GetLastErrorMessage() saying why in one line.
   * The caller owns the window (Delete() it, or take it into a
   * vtkSmartPointer with TakeReference).
   */
  VTK_NEWINSTANCE static vtkRenderWindow* NewRenderWindow(const char* context = nullptr);
  static const char* GetLastErrorMessage();

  ///@{
  /// vtkGenericOpenGLRenderWindow overrides: the window owns its context.
  void Initialize() override;
  void Render() override;
  void MakeCurrent() override;
  void ReleaseCurrent() override;
  bool IsCurrent() override;
  int SupportsOpenGL() override;
  vtkTypeBool IsDirect() override;
  void Finalize() override;
  int GetColorBufferSizes(int* rgba) override;
  int GetDepthBufferSize() override;
  ///@}

protected:
  vtkPartialPreIntegrationHeadlessWindow();
  ~vtkPartialPreIntegrationHeadlessWindow() override;

  /// Accepts GLEW_ERROR_NO_GLX_DISPLAY from a GLX-built GLEW (see above).
  void OpenGLInitContext() override;

  int ContextType = AUTO;
  int DeviceIndex = -1;
  int ActiveContextType = AUTO;

private:
  vtkPartialPreIntegrationHeadlessWindow(const vtkPartialPreIntegrationHeadlessWindow&) = delete;
  void operator=(const vtkPartialPreIntegrationHeadlessWindow&) = delete;

  class Internals;
  Internals* Impl;
};

#endif
