/**
 * @file ppiGLFragmentLists.h
 * @brief Per-pixel lists of shaded fragments (raw GL 4.3 storage buffers and
 * a compute shader: VTK 9.2 has classes for neither), where cells overlap: the fragment shader
 * appends each segment's premultiplied colour with its sort keys, and a
 * compute pass (ppiListResolveCS) composites each pixel's list in the
 * order of the segments' midpoints along its ray, as the reference does.
 *
 * Heads: two counters (fragments appended, one unused) then one head per pixel: PPI_LIST_END where no
 * list is kept, else the last fragment appended (PPI_LIST_MASKED: none yet).
 * Nodes: two uvec4 per fragment (next, cell key, piece key, 0; rgba bits), in
 * one buffer bound as Blocks storage blocks (ppiListNodes.glsl): one block
 * may hold less than a large image needs (llvmpipe: 128 MiB, 4M fragments).
 */
#ifndef ppiGLFragmentLists_h
#define ppiGLFragmentLists_h

#include "vtkOpenGLRenderWindow.h"
#include "vtkShaderProgram.h"
#include "vtk_glew.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

namespace ppi
{
struct GLFragmentLists
{
  static constexpr uint32_t End = 0xffffffffu;
  static constexpr uint32_t Masked = 0xfffffffeu;
  GLuint Heads = 0, Nodes = 0;
  size_t Pixels = 0, Capacity = 0;
  std::vector<uint32_t> Empty; // the heads' start: counters 0, every head End

  GLuint Resolve = 0; // the compute program
  static constexpr int Blocks = 4; // storage blocks the fragments are bound as (ppiListNodes.glsl)

  static bool Supported() { return glewIsSupported("GL_VERSION_4_3") != 0; }
  /// The most fragments one storage block holds here (a multiple of the
  /// binding offsets' alignment), and all Blocks.
  static size_t PerBlock()
  {
    GLint64 bytes = 0;
    glGetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &bytes);
    GLint alignment = 256;
    glGetIntegerv(GL_SHADER_STORAGE_BUFFER_OFFSET_ALIGNMENT, &alignment);
    const size_t unit = std::max<size_t>(1, static_cast<size_t>(std::max(alignment, 32)) / 32);
    size_t per = static_cast<size_t>(bytes > 0 ? bytes : 0) / 32;
    // PPI_LIST_BLOCK (fragments): smaller blocks, so that a test's small image spans them all
    const char* env = std::getenv("PPI_LIST_BLOCK");
    const long smaller = env ? std::atol(env) : 0;
    per = smaller > 0 ? std::min(per, static_cast<size_t>(smaller)) : per;
    return per / unit * unit;
  }
  static size_t MaximumCapacity() { return Blocks * PerBlock(); }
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
  /// Binds the heads to the program's block ppiListHeads (binding 0) and the
  /// fragments, PerBlock at a time, to ppiListNodes0..3 (bindings 1..4; a
  /// block past the capacity gets the first range again, never read).
  void Bind(GLuint handle)
  {
    const GLuint heads = glGetProgramResourceIndex(handle, GL_SHADER_STORAGE_BLOCK, "ppiListHeads");
    if (heads != GL_INVALID_INDEX)
    {
      glShaderStorageBlockBinding(handle, heads, 0);
    }
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, this->Heads);
    const size_t per = PerBlock();
    for (int b = 0; b < Blocks; ++b)
    {
      const std::string name = "ppiListNodes" + std::to_string(b);
      const GLuint block = glGetProgramResourceIndex(handle, GL_SHADER_STORAGE_BLOCK, name.c_str());
      if (block != GL_INVALID_INDEX)
      {
        glShaderStorageBlockBinding(handle, block, static_cast<GLuint>(1 + b));
      }
      const size_t first = b * per < this->Capacity ? b * per : 0;
      const size_t count = std::min(per, this->Capacity - first);
      glBindBufferRange(GL_SHADER_STORAGE_BUFFER, static_cast<GLuint>(1 + b), this->Nodes,
        static_cast<GLintptr>(32 * first), static_cast<GLsizeiptr>(32 * count));
    }
    glProgramUniform1ui(handle, glGetUniformLocation(handle, "listPerBlock"),
      static_cast<GLuint>(per));
  }
  void Unbind()
  {
    for (int b = 0; b <= Blocks; ++b)
    {
      glBindBufferBase(GL_SHADER_STORAGE_BUFFER, static_cast<GLuint>(b), 0);
    }
  }
  /// The two counters (fragments appended, unused), after the passes so far.
  void Counts(uint32_t counts[2])
  {
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, this->Heads);
    glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, 2 * sizeof(uint32_t), counts);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
  }
  size_t Bytes() const { return 4 * (this->Pixels + 2) + 32 * this->Capacity; }
  /// The compute program (built from source on first use) over width x
  /// height: stage 0 writes the mask of the pixels keeping a list into mask
  /// (R8), stage 1 composites the lists over image (RGBA32F). False where it
  /// does not build (log: why).
  bool Dispatch(int stage, const std::string& source, GLuint image, GLuint mask, int width,
    int height, std::string& log)
  {
    if (!this->Resolve)
    {
      const GLuint shader = glCreateShader(GL_COMPUTE_SHADER);
      const char* text = source.c_str();
      glShaderSource(shader, 1, &text, nullptr);
      glCompileShader(shader);
      GLint ok = 0;
      glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
      const GLuint program = glCreateProgram();
      if (ok)
      {
        glAttachShader(program, shader);
        glLinkProgram(program);
        glGetProgramiv(program, GL_LINK_STATUS, &ok);
      }
      char info[2048] = "";
      glGetShaderInfoLog(shader, sizeof(info), nullptr, info);
      log = info;
      glGetProgramInfoLog(program, sizeof(info), nullptr, info);
      log += info;
      glDeleteShader(shader);
      if (!ok)
      {
        glDeleteProgram(program);
        return false;
      }
      this->Resolve = program;
    }
    glUseProgram(this->Resolve);
    this->Bind(this->Resolve);
    glUniform1i(glGetUniformLocation(this->Resolve, "listWidth"), width);
    glUniform1i(glGetUniformLocation(this->Resolve, "listHeight"), height);
    glUniform1i(glGetUniformLocation(this->Resolve, "listStage"), stage);
    glUniform1i(glGetUniformLocation(this->Resolve, "volumeImage"), 0);
    glUniform1i(glGetUniformLocation(this->Resolve, "maskImage"), 1);
    glBindImageTexture(0, image, 0, GL_FALSE, 0, GL_READ_WRITE, GL_RGBA32F);
    glBindImageTexture(1, mask, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R8);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
    glDispatchCompute(static_cast<GLuint>((width + 7) / 8), static_cast<GLuint>((height + 7) / 8), 1);
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_FRAMEBUFFER_BARRIER_BIT |
      GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_SHADER_STORAGE_BARRIER_BIT);
    glBindImageTexture(0, 0, 0, GL_FALSE, 0, GL_READ_WRITE, GL_RGBA32F);
    glBindImageTexture(1, 0, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R8);
    this->Unbind();
    glUseProgram(0);
    return true;
  }
  void Release()
  {
    if (this->Heads)
    {
      glDeleteBuffers(1, &this->Heads);
      glDeleteBuffers(1, &this->Nodes);
    }
    if (this->Resolve)
    {
      glDeleteProgram(this->Resolve);
      this->Resolve = 0;
    }
    this->Heads = this->Nodes = 0;
    this->Pixels = this->Capacity = 0;
    this->Empty = std::vector<uint32_t>();
  }
};
}

#endif
