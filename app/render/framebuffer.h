#pragma once
// Framebuffer: an offscreen RGBA8 colour texture with a depth buffer. The views render into one each; the UI shows
// the texture and tests read it back.
#include <cstdint>
#include <epoxy/gl.h>
#include <vector>

namespace render {

class Framebuffer {
public:
  Framebuffer() = default;
  ~Framebuffer();
  Framebuffer(const Framebuffer&) = delete;
  Framebuffer& operator=(const Framebuffer&) = delete;

  // (Re)allocates the attachments when the size changed, binds the framebuffer and sets the viewport.
  // @param[in] width, height  pixels, >= 1
  // @return false if the driver reports the framebuffer incomplete
  bool bind(int width, int height);
  GLuint colorTexture() const { return color_; }
  int width() const { return width_; }
  int height() const { return height_; }
  // Reads the colour attachment: width * height * 4 bytes, RGBA, row 0 = the TOP row of the image.
  void readPixels(std::vector<std::uint8_t>& out);

private:
  GLuint framebuffer_ = 0, color_ = 0, depth_ = 0;
  int width_ = 0, height_ = 0;
};

} // namespace render
