#include "render/texture_buffer.h"

namespace render {

TextureBuffer::~TextureBuffer() {
  if (texture_ != 0) glDeleteTextures(1, &texture_);
  if (buffer_ != 0) glDeleteBuffers(1, &buffer_);
}

void TextureBuffer::upload(GLenum format, const float* data, std::size_t count) {
  if (buffer_ == 0) {
    glGenBuffers(1, &buffer_);
    glGenTextures(1, &texture_);
  }
  // An empty buffer cannot back a texture; keep one zero texel so shaders always read something defined.
  const float zero[3] = {0.0f, 0.0f, 0.0f};
  if (count == 0) {
    data = zero;
    count = format == GL_RGB32F ? 3 : 1;
  }
  glBindBuffer(GL_TEXTURE_BUFFER, buffer_);
  if (count == count_ && format == format_) {
    glBufferSubData(GL_TEXTURE_BUFFER, 0, static_cast<GLsizeiptr>(count * sizeof(float)), data);
  } else {
    glBufferData(GL_TEXTURE_BUFFER, static_cast<GLsizeiptr>(count * sizeof(float)), data, GL_DYNAMIC_DRAW);
    glBindTexture(GL_TEXTURE_BUFFER, texture_);
    glTexBuffer(GL_TEXTURE_BUFFER, format, buffer_);
    glBindTexture(GL_TEXTURE_BUFFER, 0);
  }
  glBindBuffer(GL_TEXTURE_BUFFER, 0);
  count_ = count;
  format_ = format;
}

void TextureBuffer::bind(int unit) const {
  glActiveTexture(GL_TEXTURE0 + unit);
  glBindTexture(GL_TEXTURE_BUFFER, texture_);
}

} // namespace render
