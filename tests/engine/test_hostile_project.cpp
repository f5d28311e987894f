// Hostile project files: numbers JSON cannot hold, integers that wrap, deep nesting, folders and FIFOs named
// project.json, symlinked and non-UTF-8 paths on save. Each case is a clear Status, never an exception or a hang.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <filesystem>
#include <string>

#include "engine/core/printable.h"
#include "engine/project/project.h"
#include "temp_dir.h"

namespace {

namespace fs = std::filesystem;
using test_support::TempDir;

// The smallest valid project: one shape, two face markers, global mode (no masks needed).
std::string projectText(const std::string& extra = "", const std::string& version = "1",
                        const std::string& frame = "0") {
  return R"({ "format": "mocapblend-project", "version": )" + version + R"(,
  "rig": {"neutral": "rig/neutral.obj", "shapes": [{"name": "smile", "mesh": "rig/smile.obj"}]},
  "markers": {"face": ["F01", "F02"]},
  "basis": {"neutral": {"take": "takes/t.csv", "frame": )" +
         frame + R"(}, "shapes": {"smile": {"take": "takes/t.csv", "frame": 1}}},
  "solver": {"mode": "global"})" +
         extra + "}";
}

engine::Status readText(const TempDir& dir, const std::string& text, engine::Project& project) {
  return engine::readProject(dir.write("project.json", text), project);
}

TEST(HostileProject, TheMinimalProjectReads) {
  TempDir dir;
  engine::Project p;
  const engine::Status s = readText(dir, projectText(), p);
  EXPECT_TRUE(s.ok()) << s.text();
}

// nlohmann throws out_of_range (not parse_error) for these; project.cpp used to let it escape (abort).
TEST(HostileProject, NumbersOutOfRangeAreErrorsNotExceptions) {
  TempDir dir;
  const std::string digits(400, '7');
  for (const std::string& extra : {std::string(R"(, "studio": {"zoom": 1e400})"),
                                   R"(, "studio": {"big": )" + digits + "}", std::string(R"(, "x": -1e400)")}) {
    SCOPED_TRACE(extra.substr(0, 40));
    engine::Project p;
    engine::Status s;
    EXPECT_NO_THROW(s = readText(dir, projectText(extra), p));
    EXPECT_FALSE(s.ok());
    EXPECT_NE(s.message.find("out of range"), std::string::npos) << s.message;
    std::vector<std::string> problems;
    EXPECT_NO_THROW(problems = engine::projectProblems(dir / "project.json"));
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_NE(problems[0].find("out of range"), std::string::npos) << problems[0];
  }
}

TEST(HostileProject, VersionIsComparedExactly) {
  TempDir dir;
  engine::Project p;
  const engine::Status s = readText(dir, projectText("", "4294967297"), p); // 2^32 + 1: read as 1 by get<int>
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message, "version: version 4294967297 is not supported (this mocapblend reads version 1)");
  EXPECT_FALSE(readText(dir, projectText("", "18446744073709551617"), p).ok()); // beyond uint64: a double
  EXPECT_FALSE(readText(dir, projectText("", "1.0"), p).ok());
}

TEST(HostileProject, FrameBeyondIntIsReportedAsWritten) {
  TempDir dir;
  engine::Project p;
  for (const std::string frame : {"18446744073709551615", "4294967296", "-1"}) {
    const engine::Status s = readText(dir, projectText("", "1", frame), p);
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.message, "basis.neutral.frame: frame " + frame + " is out of range (frames are 0-based)");
  }
}

// A deeply nested unknown key is kept on save; json::dump recurses, so loading must bound the depth.
TEST(HostileProject, DeepNestingIsRejectedOnLoad) {
  TempDir dir;
  engine::Project p;
  const auto nested = [](int depth) { return R"(, "deep": )" + std::string(depth, '[') + std::string(depth, ']'); };
  // the top-level object is level 1, so 63 arrays inside it reach the limit of 64 exactly
  ASSERT_TRUE(readText(dir, projectText(nested(63)), p).ok());
  EXPECT_TRUE(engine::writeProject(dir / "saved.json", p).ok());
  const engine::Status s = readText(dir, projectText(nested(64)), p);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message.find("nest more than 64 levels"), std::string::npos) << s.message;
  EXPECT_EQ(s.message.substr(0, 7), "line 5:");
  // brackets inside strings do not count
  EXPECT_TRUE(readText(dir, projectText(R"(, "text": ")" + std::string(100, '[') + R"(\"[")"), p).ok());
  // 100000 levels: rejected before the parser sees them
  EXPECT_FALSE(readText(dir, projectText(nested(100000)), p).ok());
}

TEST(HostileProject, HugeFileIsRejectedBeforeReading) {
  TempDir dir;
  const fs::path file = dir.write("project.json", projectText());
  fs::resize_file(file, (uintmax_t(64) << 20) + 1); // sparse: nothing is written
  engine::Project p;
  const engine::Status s = engine::readProject(file, p);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message.find("at most 67108864 bytes"), std::string::npos) << s.message;
}

TEST(HostileProject, FolderAndFifoAreNamedForWhatTheyAre) {
  TempDir dir;
  fs::create_directories(dir / "folder.json");
  engine::Project p;
  engine::Status s = engine::readProject(dir / "folder.json", p);
  EXPECT_EQ(s.message, "is a directory, not a file");
  ASSERT_EQ(::mkfifo((dir / "fifo.json").c_str(), 0600), 0);
  s = engine::readProject(dir / "fifo.json", p); // opening it would block forever
  EXPECT_NE(s.message.find("not a regular file"), std::string::npos) << s.message;
  EXPECT_EQ(engine::projectProblems(dir / "fifo.json").size(), 1u);
}

// fs::relative resolves symlinks, so a save used to write the link's target instead of the path as written.
TEST(HostileProject, SymlinkedRigPathStaysAsWritten) {
  TempDir dir;
  fs::create_directories(dir / "elsewhere/real_rig");
  fs::create_directory_symlink(dir / "elsewhere/real_rig", dir / "rig");
  fs::create_directories(dir / "sub");
  engine::Project p;
  ASSERT_TRUE(readText(dir, projectText(), p).ok());
  ASSERT_TRUE(engine::writeProject(dir / "project.json", p).ok());
  const std::string text = test_support::readText(dir / "project.json");
  EXPECT_NE(text.find("\"rig/neutral.obj\""), std::string::npos) << text;
  EXPECT_EQ(text.find("real_rig"), std::string::npos) << text;
  ASSERT_TRUE(engine::writeProject(dir / "sub/copy.json", p).ok());
  EXPECT_NE(test_support::readText(dir / "sub/copy.json").find("\"../rig/neutral.obj\""), std::string::npos);
}

// A project in a folder with a Latin-1 name, saved elsewhere: the relative rig path is not UTF-8, which JSON
// cannot hold (nlohmann's dump threw type_error.316).
TEST(HostileProject, NonUtf8PathOnSaveIsAClearError) {
  TempDir dir;
  const fs::path latin1 = dir.path() / "caf\xE9";
  fs::create_directories(latin1);
  const fs::path file = latin1 / "project.json";
  { std::ofstream(file) << projectText(); }
  engine::Project p;
  ASSERT_TRUE(engine::readProject(file, p).ok());
  ASSERT_TRUE(engine::writeProject(file, p).ok()); // in place: the paths stay relative and ASCII
  engine::Status s;
  EXPECT_NO_THROW(s = engine::writeProject(dir / "copy.json", p));
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message.find("not valid UTF-8"), std::string::npos) << s.message;
  EXPECT_FALSE(fs::exists(dir / "copy.json"));
}

TEST(Printable, EscapesControlCharactersAndInvalidUtf8) {
  EXPECT_EQ(engine::printable("plain text"), "plain text");
  EXPECT_EQ(engine::printable("caf\xC3\xA9 \xE2\x82\xAC"), "caf\xC3\xA9 \xE2\x82\xAC"); // é and € are valid UTF-8
  EXPECT_EQ(engine::printable("a\x1B[31mb\n\x7F"), "a\\x1B[31mb\\x0A\\x7F");
  EXPECT_EQ(engine::printable(std::string("nul\0", 4)), "nul\\x00");
  EXPECT_EQ(engine::printable("caf\xE9"), "caf\\xE9");             // Latin-1
  EXPECT_EQ(engine::printable("\xC0\xAF"), "\\xC0\\xAF");          // overlong '/'
  EXPECT_EQ(engine::printable("\xED\xA0\x80"), "\\xED\\xA0\\x80"); // a surrogate
  EXPECT_EQ(engine::printable("\xE2\x82"), "\\xE2\\x82");          // cut sequence
  const std::string once = engine::printable("x\x01\xFF\\y");
  EXPECT_EQ(engine::printable(once), once);
  EXPECT_TRUE(engine::isValidUtf8(once));
  EXPECT_FALSE(engine::isValidUtf8("\xFF"));
}

} // namespace
