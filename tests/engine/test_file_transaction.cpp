// FileTransaction: a set of files is replaced all or nothing. A failure half-way (a target that is a folder) leaves
// the old set and no staging folder; a process killed before the commit point is rolled back by the next run, one
// killed after it is rolled forward; stale `*.tmp-<pid>` files of dead processes are removed, live ones kept; a
// failed export leaves no empty folder.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <functional>
#include <map>

#include "engine/io/file_transaction.h"
#include "engine/mask/mask_set_export.h"
#include "engine/project/project.h"
#include "engine/sample/sample_project.h"
#include "temp_dir.h"
#include "write_leftovers.h"

namespace {

namespace fs = std::filesystem;
using test_support::TempDir;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void writeText(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

using test_support::writeLeftovers;

// Runs `body` in a child process (with MOCAPBLEND_TEST_CRASH = crash, if given) and waits for it; returns its pid,
// which is then the pid of a dead process.
pid_t runChild(const std::function<void()>& body, const char* crash = nullptr) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (crash) ::setenv("MOCAPBLEND_TEST_CRASH", crash, 1);
    body();
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return pid;
}

// Writes a.txt and b.txt into `dir` as one transaction.
void writePair(const fs::path& dir, const std::string& a, const std::string& b) {
  engine::FileTransaction tx;
  ASSERT_TRUE(tx.begin(dir).ok());
  writeText(tx.stage(dir / "a.txt"), a);
  writeText(tx.stage(dir / "b.txt"), b);
  const engine::Status s = tx.commit();
  ASSERT_TRUE(s.ok()) << s.text();
}

TEST(FileTransaction, CommitReplacesTheSetAndLeavesNothingBehind) {
  TempDir dir;
  writePair(dir.path(), "old a", "old b");
  writePair(dir.path(), "new a", "new b");
  EXPECT_EQ(read(dir / "a.txt"), "new a");
  EXPECT_EQ(read(dir / "b.txt"), "new b");
  EXPECT_TRUE(writeLeftovers(dir.path()).empty());
}

TEST(FileTransaction, TargetThatIsAFolderFailsBeforeAnythingIsReplaced) {
  TempDir dir;
  writePair(dir.path(), "old a", "old b");
  fs::create_directory(dir / "c.txt");
  engine::FileTransaction tx;
  ASSERT_TRUE(tx.begin(dir.path()).ok());
  writeText(tx.stage(dir / "a.txt"), "new a");
  writeText(tx.stage(dir / "b.txt"), "new b");
  writeText(tx.stage(dir / "c.txt"), "new c");
  const engine::Status s = tx.commit();
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.text().find("c.txt"), std::string::npos) << s.text();
  EXPECT_NE(s.text().find("is a folder"), std::string::npos) << s.text();
  EXPECT_EQ(read(dir / "a.txt"), "old a");
  EXPECT_EQ(read(dir / "b.txt"), "old b");
  EXPECT_TRUE(writeLeftovers(dir.path()).empty());
}

TEST(FileTransaction, KilledBeforeTheCommitPointIsRolledBack) {
  TempDir dir;
  writePair(dir.path(), "old a", "old b");
  runChild([&] { writePair(dir.path(), "new a", "new b"); }, "before-journal");
  EXPECT_EQ(writeLeftovers(dir.path()).size(), 1u); // the dead run's staging folder
  engine::recoverFolder(dir.path());
  EXPECT_EQ(read(dir / "a.txt"), "old a");
  EXPECT_EQ(read(dir / "b.txt"), "old b");
  EXPECT_TRUE(writeLeftovers(dir.path()).empty());
}

TEST(FileTransaction, KilledAfterTheCommitPointIsRolledForward) {
  for (const char* point : {"after-journal", "after-first-rename"}) {
    TempDir dir;
    writePair(dir.path(), "old a", "old b");
    runChild([&] { writePair(dir.path(), "new a", "new b"); }, point);
    EXPECT_FALSE(writeLeftovers(dir.path()).empty()) << point;
    engine::recoverFolder(dir.path());
    EXPECT_EQ(read(dir / "a.txt"), "new a") << point;
    EXPECT_EQ(read(dir / "b.txt"), "new b") << point;
    EXPECT_TRUE(writeLeftovers(dir.path()).empty()) << point;
  }
}

TEST(FileTransaction, UncommittedTransactionIsRemovedAndItsNewFoldersToo) {
  TempDir dir;
  {
    engine::FileTransaction tx;
    ASSERT_TRUE(tx.begin(dir / "new" / "deeper").ok());
    writeText(tx.stage(dir / "new" / "deeper" / "masks" / "a.png"), "x");
    EXPECT_TRUE(fs::is_directory(dir / "new" / "deeper" / "masks"));
  }
  EXPECT_FALSE(fs::exists(dir / "new"));
}

TEST(FileTransaction, StaleTemporariesOfDeadProcessesAreRemovedLiveOnesKept) {
  TempDir dir;
  const pid_t dead = runChild([] {});
  const fs::path stale = dir / ("out.csv.tmp-" + std::to_string(dead));
  const fs::path live = dir / ("out.csv.tmp-" + std::to_string(::getppid()));
  writeText(stale, "half");
  writeText(live, "in progress");
  writeText(dir / "notes.tmp-draft", "user file");
  engine::recoverFolder(dir.path());
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(live));
  EXPECT_TRUE(fs::exists(dir / "notes.tmp-draft"));
}

TEST(FileTransaction, StagingOfALiveProcessIsLeftAlone) {
  TempDir dir;
  engine::FileTransaction tx;
  ASSERT_TRUE(tx.begin(dir.path()).ok());
  writeText(tx.stage(dir / "a.txt"), "new a");
  engine::recoverFolder(dir.path()); // this process's own, in use
  EXPECT_EQ(writeLeftovers(dir.path()).size(), 1u);
  EXPECT_TRUE(tx.commit().ok());
  EXPECT_EQ(read(dir / "a.txt"), "new a");
}

TEST(MaskSetExportAtomic, TargetThatIsAFolderLeavesTheOldSetWhole) {
  TempDir dir;
  engine::SampleProjectSummary summary;
  ASSERT_TRUE(engine::writeSampleProject(dir / "p", &summary).ok());
  engine::Project project;
  ASSERT_TRUE(engine::readProject(summary.project, project).ok());
  ASSERT_TRUE(engine::exportMaskSet(project.masks, dir / "set", nullptr).ok());
  std::map<std::string, std::string> before;
  for (const auto& e : fs::directory_iterator(dir / "set"))
    before[e.path().filename().string()] = read(e.path());
  // a second export with other region names: the fourth target is a folder
  for (size_t k = 0; k < project.masks.size(); ++k)
    project.masks[k].region = "r" + std::to_string(k);
  fs::create_directory(dir / "set" / "r3.png");
  const engine::Status s = engine::exportMaskSet(project.masks, dir / "set", nullptr);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.text().find("r3.png"), std::string::npos) << s.text();
  for (const auto& [name, bytes] : before)
    EXPECT_EQ(read(dir / "set" / name), bytes) << name;
  for (int k = 0; k < 3; ++k)
    EXPECT_FALSE(fs::exists(dir / "set" / ("r" + std::to_string(k) + ".png"))) << k;
  EXPECT_TRUE(writeLeftovers(dir / "set").empty());
}

TEST(MaskSetExportAtomic, FailedExportLeavesNoEmptyFolder) {
  TempDir dir;
  std::vector<engine::MaskSource> masks = {{"a", dir / "missing.png"}};
  EXPECT_FALSE(engine::exportMaskSet(masks, dir / "out" / "set", nullptr).ok());
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(SampleProjectAtomic, FailedMakeSampleLeavesNothingHalfWritten) {
  TempDir dir;
  fs::create_directories(dir / "p" / "masks" / "left_upper.png"); // a target that is a folder
  EXPECT_FALSE(engine::writeSampleProject(dir / "p", nullptr).ok());
  EXPECT_FALSE(fs::exists(dir / "p" / "project.json"));
  EXPECT_FALSE(fs::exists(dir / "p" / "rig"));
  EXPECT_FALSE(fs::exists(dir / "p" / "takes"));
  EXPECT_TRUE(writeLeftovers(dir.path()).empty());
}

} // namespace
