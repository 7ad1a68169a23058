/**
 * @class   ppiOSMesaContext
 * @brief   An OpenGL 3.2 core context from Mesa's OSMesa, loaded at run time.
 *
 * The OSMesa side of vtkPartialPreIntegrationHeadlessWindow (a private header
 * of its module). libOSMesa is opened once per process with dlopen, never
 * linked: its gl* exports would shadow GLVND's for every context in the
 * process. The environment variable PPI_OSMESA_LIBRARY names the library to
 * use instead of libOSMesa.so.8.
 *
 * When the process's GL calls go to GLVND (libOpenGL/libGL loaded before
 * libOSMesa), the context needs the GL redirect (libppiGLRedirect, see
 * ppiGLRedirect.h) ahead of them: Create() fails with a message when it is
 * missing or comes too late, and points the redirect at OSMesa while at least
 * one such context exists.
 *
 * The context renders into a 16x16 buffer that is never drawn into: VTK uses
 * its own framebuffer objects.
 */
#ifndef ppiOSMesaContext_h
#define ppiOSMesaContext_h

#include <string>
#include <vector>

class ppiOSMesaContext
{
public:
  ppiOSMesaContext() = default;
  ~ppiOSMesaContext() { this->Destroy(); }

  /// Creates a context and makes it current; on failure GetError() says why.
  bool Create();

  /// Destroys the context, if there is one.
  void Destroy();

  bool HasContext() const { return this->Context != nullptr; }
  void MakeCurrent();
  bool IsCurrent() const;

  const std::string& GetError() const { return this->Error; }

  /// "OSMesa", or "OSMesa (GL redirected)" when it uses the GL redirect.
  const std::string& GetPlatform() const { return this->Platform; }

private:
  ppiOSMesaContext(const ppiOSMesaContext&) = delete;
  void operator=(const ppiOSMesaContext&) = delete;

  static constexpr int BufferSize = 16; // never drawn into

  void* Context = nullptr; // OSMesaContext
  std::vector<unsigned char> Buffer;
  bool UsesRedirect = false;
  std::string Error;
  std::string Platform;
};

#endif
