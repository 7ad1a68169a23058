/**
 * @file ppiGLRedirect.h
 * @brief Lets an OSMesa context serve a process whose GL entry points belong to
 * GLVND (Debian's X-only VTK: GLEW built for GLX, libOpenGL/libGL linked).
 *
 * Such a process reaches OpenGL two ways: GLEW's function pointers, loaded
 * through glXGetProcAddressARB, and about 40 GL 1.x functions VTK calls
 * directly. Both go to GLVND's dispatch, which knows nothing of OSMesa (it is
 * not a GLVND vendor), so with an OSMesa context current they do nothing.
 *
 * This small library defines glXGetProcAddressARB, glXGetProcAddress,
 * eglGetProcAddress and those GL 1.x functions. By default every one forwards
 * to the next library that defines it (GLVND), so GLX and EGL rendering are
 * unaffected. After ppiGLRedirectSetLoader(OSMesaGetProcAddress) non-glX/egl
 * names resolve through OSMesa instead. It only takes effect when it comes
 * before libOpenGL/libGL/libGLX in the process's symbol lookup order: link it
 * first into the executable (CMake: link PartialPreIntegration::GLRedirect
 * before anything else) or LD_PRELOAD it. ppiGLRedirectIsActive() tells.
 *
 * The headless window's OSMesa context (ppiOSMesaContext, Headless/) finds
 * these functions with dlsym at run time; nothing links to them.
 */
#ifndef ppiGLRedirect_h
#define ppiGLRedirect_h

#ifdef __cplusplus
extern "C"
{
#endif

  typedef void (*ppiGLProc)(void);
  typedef ppiGLProc (*ppiGLLoader)(const char* name);

  /**
   * Resolve GL names through loader from now on (NULL: back to the next
   * library, i.e. GLVND). Entry points already resolved are looked up again.
   */
  void ppiGLRedirectSetLoader(ppiGLLoader loader);

  /**
   * 1 when this library's entry points are the ones the process uses (it
   * precedes GLVND in the global lookup order), else 0.
   */
  int ppiGLRedirectIsActive(void);

  /** Number of GL 1.x functions this library forwards; their names. */
  int ppiGLRedirectNumberOfFunctions(void);
  const char* ppiGLRedirectFunctionName(int i);

#ifdef __cplusplus
}
#endif

#endif
