// See ppiGLRedirect.h. Every entry point here forwards through a cached
// pointer, looked up again after each ppiGLRedirectSetLoader call.
#include "ppiGLRedirect.h"

#ifndef _GNU_SOURCE
#define _GNU_SOURCE // RTLD_NEXT, RTLD_DEFAULT
#endif
#include <dlfcn.h>

#include <GL/gl.h>

#include <atomic>
#include <cstring>
#include <initializer_list>

#define PPI_EXPORT __attribute__((visibility("default")))

namespace
{
std::atomic<ppiGLLoader> Loader{ nullptr };
std::atomic<unsigned> Generation{ 1 };

// A cached pointer and the generation it was resolved in.
struct Entry
{
  std::atomic<void*> Function{ nullptr };
  std::atomic<unsigned> ResolvedIn{ 0 };
};

// The next definition of name: the next library in the global lookup order,
// else GLVND's libraries if the process has loaded them privately (Python
// loads VTK with RTLD_LOCAL, so with LD_PRELOAD there is no "next" library).
void* Next(const char* name)
{
  if (void* f = dlsym(RTLD_NEXT, name))
  {
    return f;
  }
  for (const char* library : { "libOpenGL.so.0", "libGL.so.1", "libGLX.so.0", "libEGL.so.1" })
  {
    if (void* handle = dlopen(library, RTLD_LAZY | RTLD_LOCAL | RTLD_NOLOAD))
    {
      void* f = dlsym(handle, name);
      dlclose(handle);
      if (f)
      {
        return f;
      }
    }
  }
  return nullptr;
}

// GL names go to the loader when one is set; window-system names (glX*, egl*)
// always go to the next library.
void* Lookup(Entry& entry, const char* name)
{
  const unsigned generation = Generation.load(std::memory_order_acquire);
  if (entry.ResolvedIn.load(std::memory_order_acquire) != generation)
  {
    ppiGLLoader loader = Loader.load(std::memory_order_acquire);
    void* f = loader ? reinterpret_cast<void*>(loader(name)) : Next(name);
    entry.Function.store(f, std::memory_order_relaxed);
    if (f) // a miss is retried: the library may not be loaded yet
    {
      entry.ResolvedIn.store(generation, std::memory_order_release);
    }
  }
  return entry.Function.load(std::memory_order_relaxed);
}

// A value-initialised T (nothing for void).
template <typename T>
T Zero()
{
  return T();
}

bool IsWindowSystemName(const char* name)
{
  return std::strncmp(name, "glX", 3) == 0 || std::strncmp(name, "egl", 3) == 0;
}

// The name's function from the loader when one is set (window-system names
// excepted), else from the real get-proc-address function `real` of GLVND.
ppiGLProc GetProcAddress(const char* name, Entry& real, const char* realName)
{
  if (!name)
  {
    return nullptr;
  }
  ppiGLLoader loader = Loader.load(std::memory_order_acquire);
  if (loader && !IsWindowSystemName(name))
  {
    return loader(name);
  }
  using RealFn = ppiGLProc (*)(const char*);
  // The real function, never the loader: resolved once, outside generations.
  if (!real.ResolvedIn.load(std::memory_order_acquire))
  {
    void* f = Next(realName);
    real.Function.store(f, std::memory_order_relaxed);
    real.ResolvedIn.store(f ? 1 : 0, std::memory_order_release);
  }
  auto f = reinterpret_cast<RealFn>(real.Function.load(std::memory_order_relaxed));
  return f ? f(name) : nullptr;
}
}

// The GL 1.x functions VTK 9.2 (RenderingOpenGL2, RenderingVolumeOpenGL2) and
// our module call directly, plus the rest of the commonly used GL 1.0/1.1 state
// functions. TestGLRedirectCoverage checks the list against the binaries.
// X(return type, name, parameters, arguments)
#define PPI_GL_FUNCTIONS(X)                                                                        \
  X(void, glBindTexture, (GLenum a, GLuint b), (a, b))                                             \
  X(void, glBlendFunc, (GLenum a, GLenum b), (a, b))                                               \
  X(void, glClear, (GLbitfield a), (a))                                                            \
  X(void, glClearColor, (GLclampf a, GLclampf b, GLclampf c, GLclampf d), (a, b, c, d))            \
  X(void, glClearDepth, (GLclampd a), (a))                                                         \
  X(void, glClearStencil, (GLint a), (a))                                                          \
  X(void, glColorMask, (GLboolean a, GLboolean b, GLboolean c, GLboolean d), (a, b, c, d))         \
  X(void, glCopyTexImage2D,                                                                        \
    (GLenum a, GLint b, GLenum c, GLint d, GLint e, GLsizei f, GLsizei g, GLint h),                \
    (a, b, c, d, e, f, g, h))                                                                      \
  X(void, glCopyTexSubImage2D,                                                                     \
    (GLenum a, GLint b, GLint c, GLint d, GLint e, GLint f, GLsizei g, GLsizei h),                 \
    (a, b, c, d, e, f, g, h))                                                                      \
  X(void, glCullFace, (GLenum a), (a))                                                             \
  X(void, glDeleteTextures, (GLsizei a, const GLuint* b), (a, b))                                  \
  X(void, glDepthFunc, (GLenum a), (a))                                                            \
  X(void, glDepthMask, (GLboolean a), (a))                                                         \
  X(void, glDepthRange, (GLclampd a, GLclampd b), (a, b))                                          \
  X(void, glDisable, (GLenum a), (a))                                                              \
  X(void, glDrawArrays, (GLenum a, GLint b, GLsizei c), (a, b, c))                                 \
  X(void, glDrawBuffer, (GLenum a), (a))                                                           \
  X(void, glDrawElements, (GLenum a, GLsizei b, GLenum c, const GLvoid* d), (a, b, c, d))          \
  X(void, glEnable, (GLenum a), (a))                                                               \
  X(void, glFinish, (void), ())                                                                    \
  X(void, glFlush, (void), ())                                                                     \
  X(void, glFrontFace, (GLenum a), (a))                                                            \
  X(void, glGenTextures, (GLsizei a, GLuint * b), (a, b))                                          \
  X(void, glGetBooleanv, (GLenum a, GLboolean * b), (a, b))                                        \
  X(void, glGetDoublev, (GLenum a, GLdouble * b), (a, b))                                          \
  X(GLenum, glGetError, (void), ())                                                                \
  X(void, glGetFloatv, (GLenum a, GLfloat * b), (a, b))                                            \
  X(void, glGetIntegerv, (GLenum a, GLint * b), (a, b))                                            \
  X(void, glGetPointerv, (GLenum a, GLvoid * *b), (a, b))                                          \
  X(const GLubyte*, glGetString, (GLenum a), (a))                                                  \
  X(void, glGetTexImage, (GLenum a, GLint b, GLenum c, GLenum d, GLvoid * e), (a, b, c, d, e))     \
  X(void, glGetTexLevelParameteriv, (GLenum a, GLint b, GLenum c, GLint * d), (a, b, c, d))        \
  X(void, glGetTexParameterfv, (GLenum a, GLenum b, GLfloat * c), (a, b, c))                       \
  X(void, glGetTexParameteriv, (GLenum a, GLenum b, GLint * c), (a, b, c))                         \
  X(void, glHint, (GLenum a, GLenum b), (a, b))                                                    \
  X(GLboolean, glIsEnabled, (GLenum a), (a))                                                       \
  X(GLboolean, glIsTexture, (GLuint a), (a))                                                       \
  X(void, glLineWidth, (GLfloat a), (a))                                                           \
  X(void, glLogicOp, (GLenum a), (a))                                                              \
  X(void, glPixelStoref, (GLenum a, GLfloat b), (a, b))                                            \
  X(void, glPixelStorei, (GLenum a, GLint b), (a, b))                                              \
  X(void, glPointSize, (GLfloat a), (a))                                                           \
  X(void, glPolygonMode, (GLenum a, GLenum b), (a, b))                                             \
  X(void, glPolygonOffset, (GLfloat a, GLfloat b), (a, b))                                         \
  X(void, glReadBuffer, (GLenum a), (a))                                                           \
  X(void, glReadPixels, (GLint a, GLint b, GLsizei c, GLsizei d, GLenum e, GLenum f, GLvoid * g),  \
    (a, b, c, d, e, f, g))                                                                         \
  X(void, glScissor, (GLint a, GLint b, GLsizei c, GLsizei d), (a, b, c, d))                       \
  X(void, glStencilFunc, (GLenum a, GLint b, GLuint c), (a, b, c))                                 \
  X(void, glStencilMask, (GLuint a), (a))                                                          \
  X(void, glStencilOp, (GLenum a, GLenum b, GLenum c), (a, b, c))                                  \
  X(void, glTexImage1D,                                                                            \
    (GLenum a, GLint b, GLint c, GLsizei d, GLint e, GLenum f, GLenum g, const GLvoid* h),         \
    (a, b, c, d, e, f, g, h))                                                                      \
  X(void, glTexImage2D,                                                                            \
    (GLenum a, GLint b, GLint c, GLsizei d, GLsizei e, GLint f, GLenum g, GLenum h,                \
      const GLvoid* i),                                                                            \
    (a, b, c, d, e, f, g, h, i))                                                                   \
  X(void, glTexParameterf, (GLenum a, GLenum b, GLfloat c), (a, b, c))                             \
  X(void, glTexParameterfv, (GLenum a, GLenum b, const GLfloat* c), (a, b, c))                     \
  X(void, glTexParameteri, (GLenum a, GLenum b, GLint c), (a, b, c))                               \
  X(void, glTexParameteriv, (GLenum a, GLenum b, const GLint* c), (a, b, c))                       \
  X(void, glTexSubImage1D,                                                                         \
    (GLenum a, GLint b, GLint c, GLsizei d, GLenum e, GLenum f, const GLvoid* g),                  \
    (a, b, c, d, e, f, g))                                                                         \
  X(void, glTexSubImage2D,                                                                         \
    (GLenum a, GLint b, GLint c, GLint d, GLsizei e, GLsizei f, GLenum g, GLenum h,                \
      const GLvoid* i),                                                                            \
    (a, b, c, d, e, f, g, h, i))                                                                   \
  X(void, glViewport, (GLint a, GLint b, GLsizei c, GLsizei d), (a, b, c, d))

// A missing function (no loader entry, no next library) returns a
// value-initialised result instead of jumping to null.
#define PPI_GL_FORWARD(ret, name, params, args)                                                    \
  extern "C" PPI_EXPORT ret GLAPIENTRY name params                                                 \
  {                                                                                                \
    static Entry entry;                                                                            \
    using Fn = ret(GLAPIENTRY*) params;                                                            \
    Fn next_ = reinterpret_cast<Fn>(Lookup(entry, #name));                                         \
    if (!next_)                                                                                    \
    {                                                                                              \
      return Zero<ret>();                                                                          \
    }                                                                                              \
    return next_ args;                                                                             \
  }
PPI_GL_FUNCTIONS(PPI_GL_FORWARD)

#define PPI_GL_NAME(ret, name, params, args) #name,
namespace
{
const char* const FunctionNames[] = { PPI_GL_FUNCTIONS(PPI_GL_NAME) };
Entry RealGLXGetProcAddressARB, RealGLXGetProcAddress, RealEGLGetProcAddress;
}

extern "C"
{
  PPI_EXPORT ppiGLProc glXGetProcAddressARB(const GLubyte* name)
  {
    return GetProcAddress(
      reinterpret_cast<const char*>(name), RealGLXGetProcAddressARB, "glXGetProcAddressARB");
  }

  PPI_EXPORT ppiGLProc glXGetProcAddress(const GLubyte* name)
  {
    return GetProcAddress(
      reinterpret_cast<const char*>(name), RealGLXGetProcAddress, "glXGetProcAddress");
  }

  // GLEW built for EGL loads through eglGetProcAddress.
  PPI_EXPORT ppiGLProc eglGetProcAddress(const char* name)
  {
    return GetProcAddress(name, RealEGLGetProcAddress, "eglGetProcAddress");
  }

  PPI_EXPORT void ppiGLRedirectSetLoader(ppiGLLoader loader)
  {
    Loader.store(loader, std::memory_order_release);
    Generation.fetch_add(1, std::memory_order_acq_rel);
  }

  PPI_EXPORT int ppiGLRedirectIsActive(void)
  {
    return dlsym(RTLD_DEFAULT, "glEnable") == reinterpret_cast<void*>(&glEnable) &&
      dlsym(RTLD_DEFAULT, "glXGetProcAddressARB") == reinterpret_cast<void*>(&glXGetProcAddressARB);
  }

  PPI_EXPORT int ppiGLRedirectNumberOfFunctions(void)
  {
    return static_cast<int>(sizeof(FunctionNames) / sizeof(FunctionNames[0]));
  }

  PPI_EXPORT const char* ppiGLRedirectFunctionName(int i)
  {
    return i >= 0 && i < ppiGLRedirectNumberOfFunctions() ? FunctionNames[i] : nullptr;
  }
}
