// The dependency direction of docs/ARCHITECTURE.md, checked on the source tree: solver/ and engine/ stay headless
// (no GL, GLFW, glad/glew, epoxy, glm, ImGui or render header), solver/ includes nothing of engine/ or app/, and
// engine/ nothing of app/. The checker itself is tested on small trees written to a temporary folder, so a rule that
// stopped firing would fail here too.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "layering_check.h"
#include "temp_dir.h"

namespace fs = std::filesystem;

namespace {

std::string listed(const std::vector<layering::Violation>& violations) {
  std::string text;
  for (const layering::Violation& violation : violations)
    text += "  " + layering::describe(violation) + "\n";
  return text;
}

// "file:line include" of each violation, for exact comparisons.
std::vector<std::string> located(const std::vector<layering::Violation>& violations) {
  std::vector<std::string> out;
  for (const layering::Violation& violation : violations) {
    out.push_back(violation.file + ":" + std::to_string(violation.line) + " " + violation.include);
  }
  return out;
}

} // namespace

TEST(Layering, SolverAndEngineIncludeNothingAbove) {
  const fs::path root = MOCAPBLEND_SOURCE_DIR;
  ASSERT_TRUE(fs::is_directory(root / "solver" / "include")) << root << " is not the source tree";
  ASSERT_TRUE(fs::is_directory(root / "engine" / "include")) << root << " is not the source tree";
  const std::vector<layering::Violation> violations = layering::layeringViolations(root);
  EXPECT_TRUE(violations.empty()) << "includes that break solver <- engine <- app (docs/ARCHITECTURE.md):\n"
                                  << listed(violations);
}

// The checker on a tree of known bad includes: each is reported with its file and line.
TEST(Layering, CheckerReportsEachBadIncludeWithFileAndLine) {
  test_support::TempDir tree;
  const fs::path root = tree.path();
  tree.write("app/render/renderer.h", "#pragma once\n");
  tree.write("app/studio/studio.h", "#pragma once\n");
  tree.write("engine/include/engine/mask_image.h", "#pragma once\n");
  tree.write("engine/src/window.cpp",
             "#include \"engine/mask_image.h\"\n"       // 1: fine
             "#include <GLFW/glfw3.h>\n"                // 2
             "  #  include <GL/gl.h>\n"                 // 3
             "#include <epoxy/gl.h>\n"                  // 4
             "#include <glad/glad.h>\n"                 // 5
             "#include <GL/glew.h>\n"                   // 6
             "#include \"imgui.h\"\n"                   // 7
             "#include <backends/imgui_impl_glfw.h>\n"  // 8
             "#include \"render/renderer.h\"\n"         // 9
             "#include \"studio/studio.h\"\n"           // 10
             "#include \"../../app/studio/studio.h\"\n" // 11
             "#include \"renderer.h\"\n"                // 12 (bare name of an app/ header)
             "#if __has_include(<imgui_internal.h>)\n"  // 13
             "#endif\n");
  tree.write("solver/src/solve.cpp",
             "#include <Eigen/Core>\n"                                   // 1: fine
             "#include \"engine/mask_image.h\"\n"                        // 2
             "#include <glm/glm.hpp>\n"                                  // 3
             "#include \"../../engine/include/engine/mask_image.h\"\n"); // 4

  const std::vector<layering::Violation> violations = layering::layeringViolations(root);
  const std::vector<std::string> expected = {
      "engine/src/window.cpp:2 <GLFW/glfw3.h>",
      "engine/src/window.cpp:3 <GL/gl.h>",
      "engine/src/window.cpp:4 <epoxy/gl.h>",
      "engine/src/window.cpp:5 <glad/glad.h>",
      "engine/src/window.cpp:6 <GL/glew.h>",
      "engine/src/window.cpp:7 \"imgui.h\"",
      "engine/src/window.cpp:8 <backends/imgui_impl_glfw.h>",
      "engine/src/window.cpp:9 \"render/renderer.h\"",
      "engine/src/window.cpp:10 \"studio/studio.h\"",
      "engine/src/window.cpp:11 \"../../app/studio/studio.h\"",
      "engine/src/window.cpp:12 \"renderer.h\"",
      "engine/src/window.cpp:13 <imgui_internal.h>",
      "solver/src/solve.cpp:2 \"engine/mask_image.h\"",
      "solver/src/solve.cpp:3 <glm/glm.hpp>",
      "solver/src/solve.cpp:4 \"../../engine/include/engine/mask_image.h\"",
  };
  EXPECT_EQ(located(violations), expected) << listed(violations);
  ASSERT_FALSE(violations.empty());
  EXPECT_EQ(layering::describe(violations.front()),
            "engine/src/window.cpp:2: #include <GLFW/glfw3.h>: engine/ is headless: no window, GL, ImGui or render "
            "header (only app/ sees them)");
  EXPECT_NE(violations.back().reason.find("solver/ must not include engine/"), std::string::npos);
}

// What is allowed: commented-out includes, strings that look like comments, names that merely start like GL
// folders, the layer's own bare names even when app/ has a file of the same name, and solver headers in the engine.
TEST(Layering, CheckerAcceptsTheAllowedIncludes) {
  test_support::TempDir tree;
  const fs::path root = tree.path();
  tree.write("app/studio/document.h", "#pragma once\n");
  tree.write("engine/src/document.h", "#pragma once\n");
  tree.write("engine/src/ok.cpp", "#include \"document.h\"\n"
                                  "#include \"engine/gl_free_name.h\"\n"
                                  "#include \"gltf_model.h\"\n"
                                  "#include \"solver/blend_solver.h\"\n"
                                  "#include <Eigen/Core>\n"
                                  "// #include <GLFW/glfw3.h>\n"
                                  "/* #include <GL/gl.h>\n"
                                  "#include \"imgui.h\"\n"
                                  "*/\n"
                                  "const char* glob = \"takes/*.c3d\";\n"
                                  "#include <tiny_gltf.h>\n");
  tree.write("solver/src/ok.cpp", "#include \"solver/settings.h\"\n#include <Eigen/Core>\n");
  const std::vector<layering::Violation> violations = layering::layeringViolations(root);
  EXPECT_TRUE(violations.empty()) << listed(violations);
}

// A string literal that opens "/*" must not hide the includes after it.
TEST(Layering, CheckerSeesIncludesAfterACommentLikeString) {
  test_support::TempDir tree;
  const fs::path root = tree.path();
  tree.write("engine/src/glob.cpp", "const char* glob = \"takes/*.c3d\";\n"
                                    "#include <GLFW/glfw3.h>\n");
  EXPECT_EQ(located(layering::layeringViolations(root)),
            std::vector<std::string>{"engine/src/glob.cpp:2 <GLFW/glfw3.h>"});
}
