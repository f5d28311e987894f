// A take the user names (`retarget --take`, `batch` TAKEs, `suggest-basis --take`, the studio's --take): a path,
// or the file name or stem of one of the project's takes, with the same rules in every tool.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "engine/project/take_lookup.h"
#include "temp_dir.h"

namespace {

namespace fs = std::filesystem;
using engine::TakeScope;

// A project in dir/project.json with takes takes/jaw.trc and takes/brow.c3d, and a training take (the neutral's
// basis take) takes/training.c3d; every file exists, and so does dir/loose.trc, which the project does not name.
struct NamedTakes : ::testing::Test {
  NamedTakes() {
    fs::create_directories(dir / "takes");
    for (const char* name : {"takes/jaw.trc", "takes/brow.c3d", "takes/training.c3d", "loose.trc"})
      std::ofstream(dir / name) << "x";
    project.file = dir / "project.json";
    project.takes = {dir / "takes/jaw.trc", dir / "takes/brow.c3d"};
    project.basis_neutral.take = dir / "takes/training.c3d";
  }
  engine::TakeLookup find(const std::string& given, TakeScope scope, engine::Status& status) {
    engine::TakeLookup found;
    status = engine::findTake(project, engine::projectTakes(project), given, scope, "--take", found);
    return found;
  }
  test_support::TempDir dir;
  engine::Project project;
};

TEST_F(NamedTakes, TheProjectsTakesComeFirstThenItsBasisTakesEachOnce) {
  project.basis_shapes["smile"].take = dir / "takes/jaw.trc";
  EXPECT_EQ(engine::projectTakes(project),
            (std::vector<fs::path>{dir / "takes/jaw.trc", dir / "takes/brow.c3d", dir / "takes/training.c3d"}));
}

TEST_F(NamedTakes, AFileNameOrAStemNamesTheOneTakeWithIt) {
  for (const TakeScope scope : {TakeScope::project_takes, TakeScope::any_file}) {
    engine::Status status;
    engine::TakeLookup found = find("brow.c3d", scope, status);
    ASSERT_TRUE(status) << status.text();
    EXPECT_EQ(found.path, dir / "takes/brow.c3d");
    EXPECT_EQ(found.index, 1);
    found = find("training", scope, status);
    ASSERT_TRUE(status) << status.text();
    EXPECT_EQ(found.path, dir / "takes/training.c3d");
    EXPECT_EQ(found.index, 2);
  }
}

TEST_F(NamedTakes, APathRelativeToTheProjectsFolderNamesItsTake) {
  engine::Status status;
  const engine::TakeLookup found = find("takes/jaw.trc", TakeScope::project_takes, status);
  ASSERT_TRUE(status) << status.text();
  EXPECT_EQ(found.path, dir / "takes/jaw.trc");
  EXPECT_EQ(found.index, 0);
  // absolute, and not normalized
  const engine::TakeLookup absolute = find((dir / "takes/../takes/jaw.trc").string(), TakeScope::project_takes, status);
  ASSERT_TRUE(status) << status.text();
  EXPECT_EQ(absolute.index, 0);
}

TEST_F(NamedTakes, AnyOtherFileIsATakeOnlyWhereAnyFileMayBe) {
  const std::string loose = (dir / "loose.trc").string();
  engine::Status status;
  const engine::TakeLookup found = find(loose, TakeScope::any_file, status);
  ASSERT_TRUE(status) << status.text();
  EXPECT_EQ(found.path, fs::path(loose));
  EXPECT_EQ(found.index, -1);
  // relative to the project's folder, too
  EXPECT_EQ(find("loose.trc", TakeScope::any_file, status).path, dir / "loose.trc");
  EXPECT_TRUE(status) << status.text();
  // the studio's timeline lists the project's takes only
  find(loose, TakeScope::project_takes, status);
  EXPECT_FALSE(status);
  EXPECT_EQ(status.text(), (dir / "project.json").string() + ": --take \"" + loose +
                               "\": not one of the project's takes (jaw.trc, brow.c3d, training.c3d)");
}

TEST_F(NamedTakes, ANameNoTakeHasListsTheTakesAndAnAmbiguousOneAsksForAPath) {
  engine::Status status;
  find("cheeks.trc", TakeScope::any_file, status);
  EXPECT_EQ(status.text(), (dir / "project.json").string() +
                               ": --take \"cheeks.trc\": no such file, and not one of the project's takes (jaw.trc, "
                               "brow.c3d, training.c3d)");
  project.takes.push_back(dir / "takes/jaw.c3d");
  std::ofstream(dir / "takes/jaw.c3d") << "x";
  find("jaw", TakeScope::any_file, status);
  EXPECT_EQ(status.text(),
            (dir / "project.json").string() + ": --take \"jaw\": several takes have that name, give its path");
  // a file name still tells them apart
  EXPECT_EQ(find("jaw.c3d", TakeScope::any_file, status).index, 2); // after the project's other takes
  EXPECT_TRUE(status) << status.text();
}

} // namespace
