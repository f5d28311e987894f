#pragma once
// MaskTexture: the GL cache of an engine::MaskImage, a GL_TEXTURE_2D_ARRAY with one R32F layer per region
// (layer row 0 = the image's top row, as in MaskImage). Painting re-uploads only the dirty rectangle.
#include <epoxy/gl.h>

#include "engine/core/texel_rect.h"
#include "engine/mask/mask_image.h"

namespace render {

class MaskTexture {
public:
  MaskTexture() = default;
  ~MaskTexture();
  MaskTexture(const MaskTexture&) = delete;
  MaskTexture& operator=(const MaskTexture&) = delete;

  // Uploads `rect` of every region plane; reallocates (and uploads everything) when the mask's width, height or
  // #regions differ from the texture's.
  void update(const engine::MaskImage& mask, const engine::TexelRect& rect);
  void bind(int unit) const;
  int regions() const { return regions_; }

private:
  GLuint texture_ = 0;
  int width_ = 0, height_ = 0, regions_ = 0;
};

} // namespace render
