// The project file: parsing, validation messages, and saving with unknown keys kept.
#include <gtest/gtest.h>

#include "engine/project/project.h"
#include "temp_dir.h"

namespace {

using test_support::TempDir;

const char* kProject = R"({ "format": "mocapblend-project", "version": 1,
  "rig": {"neutral": "rig/neutral.obj",
          "shapes": [{"name": "eyeBlink", "mesh": "rig/eyeBlink.obj"},
                     {"name": "smile", "mesh": ["rig/smile_L.obj", "rig/smile_R.obj"]}],
          "mask_materials": ["M_Face"]},
  "markers": {"face": ["F01", "F02"], "head": ["H1", "H2", "H3", "H4"],
              "uv": {"F01": [0.31, 0.72], "F02": [0.69, 0.72]}},
  "basis": {"neutral": {"take": "takes/training.c3d", "frame": 0},
            "shapes": {"eyeBlink": {"take": "takes/training.c3d", "frame": 40},
                       "smile": {"take": "takes/training.c3d", "frames": [80, 84]}}},
  "masks": [{"name": "left", "image": "masks/left.png"}, {"name": "right", "image": "masks/right.png"}],
  "solver": {"mode": "localized", "constraint": "simplex", "damping": 0.0, "smoothing": 0.0},
  "takes": ["takes/performance.c3d"],
  "studio": {"camera": [1, 2, 3]} })";

// Reads `text` as a project and returns the error message ("" when it reads).
std::string problemWith(const std::string& text) {
  TempDir dir;
  const auto file = dir.write("project.json", text);
  engine::Project project;
  const engine::Status status = engine::readProject(file, project);
  if (!status.ok()) {
    EXPECT_EQ(status.file, file.string());
  }
  return status.message;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(Project, ReadsTheDocumentedExample) {
  TempDir dir;
  const auto file = dir.write("project.json", kProject);
  engine::Project p;
  ASSERT_TRUE(engine::readProject(file, p).ok());
  EXPECT_EQ(p.rig.neutral, dir.path() / "rig/neutral.obj");
  ASSERT_EQ(p.rig.shapes.size(), 2u);
  EXPECT_EQ(p.rig.shapes[1].name, "smile");
  ASSERT_EQ(p.rig.shapes[1].meshes.size(), 2u);
  EXPECT_EQ(p.rig.shapes[1].meshes[1], dir.path() / "rig/smile_R.obj");
  EXPECT_EQ(p.rig.mask_materials, std::vector<std::string>{"M_Face"});
  EXPECT_EQ(p.face_markers, (std::vector<std::string>{"F01", "F02"}));
  EXPECT_EQ(p.head_markers.size(), 4u);
  EXPECT_DOUBLE_EQ(p.marker_uv.at("F02").x(), 0.69);
  EXPECT_EQ(p.basis_neutral.first, 0);
  EXPECT_EQ(p.basis_shapes.at("eyeBlink").first, 40);
  EXPECT_EQ(p.basis_shapes.at("smile").first, 80);
  EXPECT_EQ(p.basis_shapes.at("smile").last, 84);
  ASSERT_EQ(p.masks.size(), 2u);
  EXPECT_EQ(p.masks[1].region, "right");
  EXPECT_EQ(p.mode, engine::SolveMode::localized);
  EXPECT_EQ(p.solver.constraint, solver::Constraint::simplex);
  ASSERT_EQ(p.takes.size(), 1u);
  EXPECT_EQ(p.takes[0], dir.path() / "takes/performance.c3d");
}

TEST(Project, SavingKeepsUnknownKeysAndRelativePaths) {
  TempDir dir;
  const auto file = dir.write("project.json", kProject);
  engine::Project p;
  ASSERT_TRUE(engine::readProject(file, p).ok());
  p.marker_uv["F01"] = Eigen::Vector2d(0.25, 0.5);
  p.solver.smoothing = 0.5;
  const auto moved = dir / "sub/copy.json";
  std::filesystem::create_directories(moved.parent_path());
  ASSERT_TRUE(engine::writeProject(moved, p).ok());
  const std::string text = test_support::readText(moved);
  EXPECT_NE(text.find("\"studio\""), std::string::npos);
  EXPECT_NE(text.find("\"camera\""), std::string::npos);
  EXPECT_NE(text.find("\"../rig/neutral.obj\""), std::string::npos);
  engine::Project again;
  ASSERT_TRUE(engine::readProject(moved, again).ok());
  EXPECT_EQ(again.rig.neutral, p.rig.neutral);
  EXPECT_EQ(again.marker_uv.at("F01"), Eigen::Vector2d(0.25, 0.5));
  EXPECT_EQ(again.solver.smoothing, 0.5);
  EXPECT_EQ(again.basis_shapes.at("smile").last, 84);
  // no temporary file left beside it
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(moved.parent_path()))
    files += entry.is_regular_file();
  EXPECT_EQ(files, 1);
}

TEST(Project, SavingKeepsAbsolutePathsAbsolute) {
  // the neutral, one shape's second mesh, a basis take and a mask were absolute in the file; the rest relative
  TempDir dir;
  const std::string root = dir.path().generic_string();
  std::string text = replaced(kProject, "\"rig/neutral.obj\"", "\"" + root + "/rig/neutral.obj\"");
  text = replaced(text, "\"rig/smile_R.obj\"", "\"" + root + "/rig/../rig/smile_R.obj\"");
  text = replaced(text, "{\"take\": \"takes/training.c3d\", \"frame\": 40}",
                  "{\"take\": \"" + root + "/takes/training.c3d\", \"frame\": 40}");
  text = replaced(text, "\"masks/right.png\"", "\"" + root + "/masks/right.png\"");
  const auto file = dir.write("project.json", text);
  engine::Project p;
  ASSERT_TRUE(engine::readProject(file, p).ok());
  const auto moved = dir / "sub/copy.json";
  std::filesystem::create_directories(moved.parent_path());
  ASSERT_TRUE(engine::writeProject(moved, p).ok());
  const std::string saved = test_support::readText(moved);
  EXPECT_NE(saved.find("\"" + root + "/rig/neutral.obj\""), std::string::npos) << saved;
  EXPECT_NE(saved.find("\"" + root + "/rig/smile_R.obj\""), std::string::npos) << saved; // normalized
  EXPECT_NE(saved.find("\"" + root + "/masks/right.png\""), std::string::npos) << saved;
  EXPECT_NE(saved.find("\"" + root + "/takes/training.c3d\""), std::string::npos) << saved;
  // the relative ones stay relative, to the new folder
  EXPECT_NE(saved.find("\"../rig/eyeBlink.obj\""), std::string::npos) << saved;
  EXPECT_NE(saved.find("\"../masks/left.png\""), std::string::npos) << saved;
  EXPECT_NE(saved.find("\"../takes/performance.c3d\""), std::string::npos) << saved;
  engine::Project again;
  ASSERT_TRUE(engine::readProject(moved, again).ok());
  EXPECT_EQ(again.rig.neutral, p.rig.neutral);
  EXPECT_EQ(again.rig.shapes[1].meshes[1], p.rig.shapes[1].meshes[1]);
  EXPECT_EQ(again.basis_shapes.at("eyeBlink").take, p.basis_shapes.at("eyeBlink").take);
}

TEST(Project, SyntaxErrorNamesTheLineAndColumn) {
  const std::string message = problemWith("{\n  \"format\": \"mocapblend-project\",\n  \"version\": 1,,\n}");
  EXPECT_NE(message.find("not valid JSON"), std::string::npos) << message;
  EXPECT_NE(message.find("line 3"), std::string::npos) << message;
}

TEST(Project, MissingOrIncompleteBasisShapesLoadAndAreListedAsProblems) {
  TempDir dir;
  const std::string p = kProject;
  // no basis.shapes at all
  const auto none = dir.write("none.json", replaced(p, R"(,
            "shapes": {"eyeBlink": {"take": "takes/training.c3d", "frame": 40},
                       "smile": {"take": "takes/training.c3d", "frames": [80, 84]}})",
                                                    ""));
  engine::Project project;
  ASSERT_TRUE(engine::readProject(none, project).ok());
  EXPECT_EQ(project.shapesWithoutPose(), (std::vector<std::string>{"eyeBlink", "smile"}));
  const auto problems = engine::projectProblems(none);
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_EQ(problems[0], "basis.shapes: rig shape \"eyeBlink\" has no pose (find one with `mocapblend "
                         "suggest-basis`, or give it \"rig\")");
  // one shape missing
  const auto one =
      dir.write("one.json", replaced(p, "\"eyeBlink\": {\"take\": \"takes/training.c3d\", \"frame\": 40},", ""));
  ASSERT_TRUE(engine::readProject(one, project).ok());
  EXPECT_EQ(project.shapesWithoutPose(), std::vector<std::string>{"eyeBlink"});
  // "rig" for every shape, and for one
  const auto rig = dir.write("rig.json", replaced(p, R"({"eyeBlink": {"take": "takes/training.c3d", "frame": 40},
                       "smile": {"take": "takes/training.c3d", "frames": [80, 84]}})",
                                                  "\"rig\""));
  ASSERT_TRUE(engine::readProject(rig, project).ok());
  EXPECT_TRUE(project.basis_shapes.at("eyeBlink").from_rig && project.basis_shapes.at("smile").from_rig);
  EXPECT_TRUE(project.anyPoseFromRig());
  const auto mixed =
      dir.write("mixed.json", replaced(p, "{\"take\": \"takes/training.c3d\", \"frame\": 40}", "\"rig\""));
  ASSERT_TRUE(engine::readProject(mixed, project).ok());
  EXPECT_TRUE(project.basis_shapes.at("eyeBlink").from_rig);
  EXPECT_FALSE(project.basis_shapes.at("smile").from_rig);
  EXPECT_EQ(project.basis_shapes.at("smile").last, 84);
}

TEST(Project, MissingFileIsReported) {
  engine::Project p;
  const auto status = engine::readProject("/nonexistent/project.json", p);
  EXPECT_EQ(status.text(), "/nonexistent/project.json: no such file");
}

TEST(Project, EveryRuleHasItsOwnMessage) {
  const std::string p = kProject;
  EXPECT_EQ(problemWith(replaced(p, "\"mocapblend-project\"", "\"other\"")),
            "format: expected \"mocapblend-project\", got \"other\"");
  EXPECT_EQ(problemWith(replaced(p, "\"version\": 1", "\"version\": 2")),
            "version: version 2 is not supported (this mocapblend reads version 1)");
  EXPECT_EQ(problemWith(replaced(p, "\"head\": [\"H1\", \"H2\", \"H3\", \"H4\"]", "\"head\": [\"H1\", \"H2\"]")),
            "markers.head: lists 2 head markers; stabilization needs none or at least 3");
  EXPECT_EQ(problemWith(replaced(p, "[0.69, 0.72]", "[1.5, 0.72]")),
            "markers.uv.F02: UV (1.500000, 0.720000) is outside [0,1]^2");
  EXPECT_EQ(problemWith(replaced(p, "\"eyeBlink\": {", "\"wink\": {")), "basis.shapes.wink: is not a rig shape");
  EXPECT_EQ(problemWith(replaced(p, "{\"take\": \"takes/training.c3d\", \"frames\": [80, 84]}", "\"cig\"")),
            "basis.shapes.smile: expected an object {\"take\": ..., \"frame\": N} or {\"take\": ..., \"frames\": "
            "[first, last]}, or \"rig\"");
  EXPECT_EQ(problemWith(replaced(p, "\"frame\": 40", "\"frame\": -3")),
            "basis.shapes.eyeBlink.frame: frame -3 is out of range (frames are 0-based)");
  EXPECT_EQ(problemWith(replaced(p, "[80, 84]", "[84, 80]")),
            "basis.shapes.smile.frames: last frame 80 is before first frame 84");
  EXPECT_EQ(problemWith(replaced(p, "\"frame\": 40", "\"frame\": \"forty\"")),
            "basis.shapes.eyeBlink.frame: expected an integer, got a string");
  EXPECT_EQ(problemWith(replaced(p, "\"constraint\": \"simplex\"", "\"constraint\": \"cone\"")),
            "solver.constraint: expected \"simplex\" or \"box\", got \"cone\"");
  EXPECT_EQ(problemWith(replaced(p, "\"damping\": 0.0", "\"damping\": -1")),
            "solver: damping must be finite and >= 0, got -1.000000");
  EXPECT_EQ(problemWith(replaced(p, "\"face\": [\"F01\", \"F02\"]", "\"face\": [\"F01\", \"F01\"]")),
            "markers.face[1]: \"F01\" is listed twice");
  EXPECT_EQ(problemWith(replaced(p, "\"neutral\": \"rig/neutral.obj\",", "")), "rig.neutral: is missing");
  EXPECT_EQ(problemWith(replaced(p, "\"name\": \"right\"", "\"name\": \"left\"")),
            "masks (names)[1]: \"left\" is listed twice");
  EXPECT_EQ(problemWith(replaced(p, "\"takes\": [\"takes/performance.c3d\"]", "\"takes\": \"x.c3d\"")),
            "takes: expected an array of paths, got a string");
}

TEST(Project, ProblemsListsAllOfThem) {
  TempDir dir;
  std::string text = replaced(kProject, "\"version\": 1", "\"version\": 2");
  text = replaced(text, "[0.69, 0.72]", "[1.5, 0.72]");
  const auto file = dir.write("project.json", text);
  const auto problems = engine::projectProblems(file);
  EXPECT_EQ(problems.size(), 2u);
}

} // namespace
