#include "render/shader_directory.h"

#include <system_error>

namespace render {

std::filesystem::path shaderDirectory() {
  std::error_code ec;
  // Linux: the executable's own path, so a copied build tree still finds its shaders.
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const std::filesystem::path beside = exe.parent_path() / "shaders";
    if (std::filesystem::exists(beside / "mesh.vert", ec)) return beside;
  }
  return std::filesystem::path(MOCAPBLEND_SHADER_DIR);
}

} // namespace render
