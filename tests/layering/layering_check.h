#pragma once
// layeringViolations: the #include lines of solver/ and engine/ that break the dependency direction of
// docs/ARCHITECTURE.md (solver <- engine <- app). It reads the source tree as text; nothing is compiled.
//
// Rules, for every source file (.h .hpp .hh .inl .ipp .c .cc .cpp .cxx) under ROOT/solver and ROOT/engine:
//   - no window or GPU header: GL/, GLES*/, OpenGL/, GLFW/, glad/, GL/glew.h, epoxy/, glm/, imgui*,
//   backends/imgui_impl_*;
//   - no app header: render/, studio/, cli/, app/, a quoted path that resolves into ROOT/app, or a bare file name
//     that names a header of ROOT/app and is not a file of the including layer;
//   - solver/ only: nothing of the engine either (engine/, or a quoted path that resolves into ROOT/engine).
// `__has_include(...)` is read like `#include`, so a guarded GL include is reported too.

#include <filesystem>
#include <string>
#include <vector>

namespace layering {

/// One offending include.
struct Violation {
  std::string file;    ///< path relative to the root, with '/' separators, e.g. "engine/src/mask_paint.cpp"
  int line = 0;        ///< 1-based line number of the include
  std::string include; ///< the include as written, with its delimiters, e.g. "<GLFW/glfw3.h>"
  std::string reason;  ///< which rule it breaks, e.g. "engine/ is headless: no window, GL or ImGui header"
};

/// Scans ROOT/solver and ROOT/engine (a missing folder counts as empty) and returns every violation, sorted by file
/// then line. @param[in] root  the source tree (the folder that holds solver/, engine/ and app/).
std::vector<Violation> layeringViolations(const std::filesystem::path& root);

/// "engine/src/foo.cpp:12: #include <GLFW/glfw3.h>: engine/ is headless: ..." (one line, no newline).
std::string describe(const Violation& violation);

} // namespace layering
