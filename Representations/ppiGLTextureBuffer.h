/**
 * @file ppiGLTextureBuffer.h
 * @brief A buffer texture over a vtkOpenGLBufferObject (raw GL: VTK 9.2's
 * vtkTextureObject has no integer buffer formats), for the mapper's
 * per-point, per-cell and per-piece data.
 */
#ifndef ppiGLTextureBuffer_h
#define ppiGLTextureBuffer_h

#include "vtkNew.h"
#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkTextureUnitManager.h"
#include "vtk_glew.h"

#include <vector>

namespace ppi
{
struct GLTextureBuffer
{
  vtkNew<vtkOpenGLBufferObject> Buffer;
  GLuint Texture = 0;
  int Unit = -1;
  size_t Bytes = 0;

  template <typename T>
  void Upload(const std::vector<T>& data, GLenum format)
  {
    const std::vector<T> one(4, T(0)); // GL wants a non-empty buffer
    const std::vector<T>& src = data.empty() ? one : data;
    this->Buffer->Upload(src, vtkOpenGLBufferObject::TextureBuffer);
    this->Bytes = src.size() * sizeof(T);
    if (!this->Texture)
    {
      glGenTextures(1, &this->Texture);
    }
    glBindTexture(GL_TEXTURE_BUFFER, this->Texture);
    glTexBuffer(GL_TEXTURE_BUFFER, format, this->Buffer->GetHandle());
    glBindTexture(GL_TEXTURE_BUFFER, 0);
  }
  void Activate(vtkOpenGLRenderWindow* win)
  {
    this->Unit = win->GetTextureUnitManager()->Allocate();
    win->GetState()->vtkglActiveTexture(GL_TEXTURE0 + this->Unit);
    glBindTexture(GL_TEXTURE_BUFFER, this->Texture);
  }
  void Deactivate(vtkOpenGLRenderWindow* win)
  {
    if (this->Unit >= 0)
    {
      win->GetState()->vtkglActiveTexture(GL_TEXTURE0 + this->Unit);
      glBindTexture(GL_TEXTURE_BUFFER, 0);
      win->GetTextureUnitManager()->Free(this->Unit);
      this->Unit = -1;
    }
  }
  void Release()
  {
    if (this->Texture)
    {
      glDeleteTextures(1, &this->Texture);
      this->Texture = 0;
    }
    this->Buffer->ReleaseGraphicsResources();
    this->Bytes = 0;
  }
};
}

#endif
