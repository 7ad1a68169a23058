/* Test tool (LD_PRELOAD): an OpenGL driver that cannot build the mapper's
 * shaders. It wraps glXGetProcAddress(ARB), through which GLEW (hence VTK)
 * finds the GL entry points, and makes every shader whose source contains
 * MARKER (the mapper's geometry shader) fail to compile, with a driver-like
 * log; all other shaders (ParaView's surfaces, text, ...) compile as usual.
 * TestParaViewMessages.NoOpenGL runs pvpython with it. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <string.h>

#include <GL/gl.h>
#include <GL/glext.h>

#define MARKER "pieceTexture"
#define MAX_SHADERS 1024

typedef void (*Function)(void);
typedef Function (*GetProcAddress)(const GLubyte*);

static const char Log[] = "0:1(1): error: this driver cannot build this shader "
                          "(geometry shaders with texture buffers are not supported)";
static unsigned char Failing[MAX_SHADERS];

static PFNGLSHADERSOURCEPROC RealShaderSource;
static PFNGLGETSHADERIVPROC RealGetShaderiv;
static PFNGLGETSHADERINFOLOGPROC RealGetShaderInfoLog;

static int IsFailing(GLuint shader)
{
  return shader < MAX_SHADERS && Failing[shader];
}

static void ShaderSource(GLuint shader, GLsizei count, const GLchar* const* source,
  const GLint* length)
{
  int marked = 0;
  for (GLsizei i = 0; i < count; ++i)
  {
    if (source[i] && (!length || length[i] < 0) && strstr(source[i], MARKER))
    {
      marked = 1;
    }
  }
  if (shader < MAX_SHADERS)
  {
    Failing[shader] = (unsigned char)marked; /* a reused name starts afresh */
  }
  RealShaderSource(shader, count, source, length);
}

static void GetShaderiv(GLuint shader, GLenum name, GLint* value)
{
  RealGetShaderiv(shader, name, value);
  if (IsFailing(shader) && name == GL_COMPILE_STATUS)
  {
    *value = GL_FALSE;
  }
  else if (IsFailing(shader) && name == GL_INFO_LOG_LENGTH)
  {
    *value = (GLint)sizeof(Log);
  }
}

static void GetShaderInfoLog(GLuint shader, GLsizei size, GLsizei* length, GLchar* log)
{
  if (!IsFailing(shader))
  {
    RealGetShaderInfoLog(shader, size, length, log);
    return;
  }
  GLsizei n = size > 0 ? (GLsizei)sizeof(Log) - 1 : 0;
  if (n >= size)
  {
    n = size - 1;
  }
  if (size > 0)
  {
    memcpy(log, Log, (size_t)n);
    log[n] = '\0';
  }
  if (length)
  {
    *length = n;
  }
}

static Function Wrap(const GLubyte* name, Function real)
{
  const char* n = (const char*)name;
  if (!real)
  {
    return real;
  }
  if (strcmp(n, "glShaderSource") == 0)
  {
    RealShaderSource = (PFNGLSHADERSOURCEPROC)real;
    return (Function)ShaderSource;
  }
  if (strcmp(n, "glGetShaderiv") == 0)
  {
    RealGetShaderiv = (PFNGLGETSHADERIVPROC)real;
    return (Function)GetShaderiv;
  }
  if (strcmp(n, "glGetShaderInfoLog") == 0)
  {
    RealGetShaderInfoLog = (PFNGLGETSHADERINFOLOGPROC)real;
    return (Function)GetShaderInfoLog;
  }
  return real;
}

__attribute__((visibility("default"))) Function glXGetProcAddressARB(const GLubyte* name)
{
  static GetProcAddress real;
  if (!real)
  {
    real = (GetProcAddress)dlsym(RTLD_NEXT, "glXGetProcAddressARB");
  }
  return Wrap(name, real ? real(name) : 0);
}

__attribute__((visibility("default"))) Function glXGetProcAddress(const GLubyte* name)
{
  static GetProcAddress real;
  if (!real)
  {
    real = (GetProcAddress)dlsym(RTLD_NEXT, "glXGetProcAddress");
  }
  return Wrap(name, real ? real(name) : 0);
}
