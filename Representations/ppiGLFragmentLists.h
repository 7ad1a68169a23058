/**
 * @file ppiGLFragmentLists.h
 * @brief Per-pixel lists of shaded fragments (raw GL 4.3 storage buffers:
 * VTK 9.2 has no class for them), where cells overlap: the fragment shader
 * appends each segment's premultiplied colour with its sort keys, and a
 * full-screen pass (ppiListResolveFS) composites each pixel's list in the
 * order of the segments' midpoints along its ray, as the reference does.
 *
 * Heads: two counters (fragments appended, pixels whose lists were longer
 * than the resolve sorts) then one head per pixel: PPI_LIST_END where no
 * list is kept, else the last fragment appended (PPI_LIST_MASKED: none yet).
 * Nodes: two uvec4 per fragment (next, cell key, piece key, 0; rgba bits).
 */
#ifndef ppiGLFragmentLists_h
#define ppiGLFragmentLists_h

#include "vtkOpenGLRenderWindow.h"
#include "vtkShaderProgram.h"
#include "vtk_glew.h"

#include <cstdint>
#include <vector>

namespace ppi
{
struct GLFragmentLists
{
  static constexpr uint32_t End = 0xffffffffu;
  static constexpr uint32_t Masked = 0xfffffffeu;
  static constexpr int Sorted = 128; // the longest list the resolve sorts
  GLuint Heads = 0, Nodes = 0;
  size_t Pixels = 0, Capacity = 0;
  std::vector<uint32_t> Empty; // the heads' start: counters 0, every head End

  static bool Supported()
  {
    return (glewIsSupported("GL_ARB_shader_storage_buffer_object") && glewIsSupported("GL_ARB_shader_bit_encoding")) ||
      glewIsSupported("GL_VERSION_4_3") != 0;
  }
  /// Heads for width x height pixels, all End, and room for capacity fragments.
  void Prepare(int width, int height, size_t capacity)
  {
    const size_t pixels = static_cast<size_t>(width) * height;
    if (!this->Heads)
    {
      glGenBuffers(1, &this->Heads);
      glGenBuffers(1, &this->Nodes);
    }
    // every frame from scratch (a frame drawn again after its lists overflowed too)
    this->Empty.assign(pixels + 2, End);
    this->Empty[0] = this->Empty[1] = 0;
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, this->Heads);
    if (pixels != this->Pixels)
    {
      glBufferData(GL_SHADER_STORAGE_BUFFER, 4 * this->Empty.size(), this->Empty.data(), GL_DYNAMIC_COPY);
      this->Pixels = pixels;
    }
    else
    {
      glBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, 4 * this->Empty.size(), this->Empty.data());
    }
    if (capacity > this->Capacity)
    {
      glBindBuffer(GL_SHADER_STORAGE_BUFFER, this->Nodes);
      glBufferData(GL_SHADER_STORAGE_BUFFER, 32 * capacity, nullptr, GL_DYNAMIC_COPY);
      this->Capacity = capacity;
    }
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
  }
  /// Binds both buffers to program's blocks ppiListHeads and ppiListNodes.
  void Bind(vtkShaderProgram* program)
  {
    const GLuint handle = static_cast<GLuint>(program->GetHandle());
    const GLuint heads = glGetProgramResourceIndex(handle, GL_SHADER_STORAGE_BLOCK, "ppiListHeads");
    const GLuint nodes = glGetProgramResourceIndex(handle, GL_SHADER_STORAGE_BLOCK, "ppiListNodes");
    if (heads != GL_INVALID_INDEX)
    {
      glShaderStorageBlockBinding(handle, heads, 0);
    }
    if (nodes != GL_INVALID_INDEX)
    {
      glShaderStorageBlockBinding(handle, nodes, 1);
    }
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, this->Heads);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, this->Nodes);
  }
  void Unbind()
  {
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, 0);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, 0);
  }
  /// The two counters (fragments appended, pixels beyond Sorted), after the passes so far.
  void Counts(uint32_t counts[2])
  {
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, this->Heads);
    glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, 2 * sizeof(uint32_t), counts);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
  }
  size_t Bytes() const { return 4 * (this->Pixels + 2) + 32 * this->Capacity; }
  void Release()
  {
    if (this->Heads)
    {
      glDeleteBuffers(1, &this->Heads);
      glDeleteBuffers(1, &this->Nodes);
    }
    this->Heads = this->Nodes = 0;
    this->Pixels = this->Capacity = 0;
    this->Empty = std::vector<uint32_t>();
  }
};
}

#endif
