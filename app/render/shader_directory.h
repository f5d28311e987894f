#pragma once
// Where the GLSL files are found at run time.
#include <filesystem>

namespace render {

// The shader folder: `shaders/` beside the running executable if it holds mesh.vert (the POST_BUILD copy, or an
// installed tree), else the source tree's shaders/ (compile definition MOCAPBLEND_SHADER_DIR).
// @return an absolute folder path; it may not exist if neither does
std::filesystem::path shaderDirectory();

} // namespace render
