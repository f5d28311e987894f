#pragma once
// TextureBuffer: a GL buffer object viewed as a samplerBuffer (GL_TEXTURE_BUFFER), the GL 3.3 core way to give a
// vertex shader random access to large float arrays (blendshape deltas, region weights, frame weights).
#include <cstddef>
#include <epoxy/gl.h>

namespace render {

class TextureBuffer {
public:
  TextureBuffer() = default;
  ~TextureBuffer();
  TextureBuffer(const TextureBuffer&) = delete;
  TextureBuffer& operator=(const TextureBuffer&) = delete;

  // Replaces the contents (reallocating when the size changes).
  // @param[in] format  GL_R32F (1 float per texel) or GL_RGB32F (3 floats per texel)
  // @param[in] data    `count` floats; count a multiple of the texel size
  void upload(GLenum format, const float* data, std::size_t count);
  // Binds the texture to texture unit `unit`.
  void bind(int unit) const;
  std::size_t floatCount() const { return count_; }

private:
  GLuint buffer_ = 0, texture_ = 0;
  GLenum format_ = 0;
  std::size_t count_ = 0;
};

} // namespace render
