#include "render/mask_texture.h"

#include <algorithm>

namespace render {

MaskTexture::~MaskTexture() {
  if (texture_ != 0) glDeleteTextures(1, &texture_);
}

void MaskTexture::update(const engine::MaskImage& mask, const engine::TexelRect& rect_in) {
  if (mask.width <= 0 || mask.height <= 0 || mask.regions <= 0) return;
  if (texture_ == 0) glGenTextures(1, &texture_);
  glBindTexture(GL_TEXTURE_2D_ARRAY, texture_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  if (mask.width != width_ || mask.height != height_ || mask.regions != regions_) {
    width_ = mask.width, height_ = mask.height, regions_ = mask.regions;
    // planar [region][y][x] is exactly a texture array's layer layout
    glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_R32F, width_, height_, regions_, 0, GL_RED, GL_FLOAT, mask.data.data());
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    return;
  }
  engine::TexelRect rect = rect_in;
  rect.x0 = std::max(rect.x0, 0), rect.y0 = std::max(rect.y0, 0);
  rect.x1 = std::min(rect.x1, width_), rect.y1 = std::min(rect.y1, height_);
  if (rect.empty()) return;
  // GL_UNPACK_ROW_LENGTH lets GL read the rect straight out of the plane, no packing copy.
  glPixelStorei(GL_UNPACK_ROW_LENGTH, width_);
  for (int k = 0; k < regions_; ++k) {
    const float* first = mask.plane(k) + static_cast<size_t>(rect.y0) * width_ + rect.x0;
    glTexSubImage3D(GL_TEXTURE_2D_ARRAY, 0, rect.x0, rect.y0, k, rect.width(), rect.height(), 1, GL_RED, GL_FLOAT,
                    first);
  }
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
}

void MaskTexture::bind(int unit) const {
  glActiveTexture(GL_TEXTURE0 + unit);
  glBindTexture(GL_TEXTURE_2D_ARRAY, texture_);
}

} // namespace render
