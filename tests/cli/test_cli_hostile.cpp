// Hostile input through the real binary: nothing escapes main (one `mocapblend: error:` line, exit 1), a failing
// take in a batch fails alone, write failures name the output and the reason, echoed bytes are printable, and
// place-markers keeps symlinked and refuses non-UTF-8 paths instead of aborting.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "cli_run.h"
#include "temp_dir.h"

namespace {

namespace fs = std::filesystem;
using test_support::CliRun;
using test_support::mocapblend;
using test_support::quoted;
using test_support::readText;
using test_support::TempDir;

// Runs `<prefix> mocapblend <args>` through sh, for an environment variable or a ulimit before the binary.
CliRun mocapblendWith(const std::string& prefix, const std::string& args, const TempDir& dir) {
  const auto out = dir / "stdout.txt", err = dir / "stderr.txt";
  const std::string command = prefix + " '" + std::string(MOCAPBLEND_CLI) + "' " + args + " >'" + out.string() +
                              "' 2>'" + err.string() + "' </dev/null";
  const int status = std::system(command.c_str()); // std::system runs `command` through sh -c
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, readText(out), readText(err)};
}

int lines(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

void expectOneErrorLine(const CliRun& run, const std::string& part) {
  EXPECT_EQ(run.code, 1) << run.err;
  EXPECT_EQ(run.err.rfind("mocapblend: error: ", 0), 0u) << run.err;
  EXPECT_EQ(lines(run.err), 1) << run.err;
  // info lists the problems on stdout and ends with the one error line
  EXPECT_NE((run.err + run.out).find(part), std::string::npos) << run.err << run.out;
}

class CliHostile : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir();
    const CliRun run = mocapblend("make-sample " + quoted(sample()), *dir_);
    ASSERT_EQ(run.code, 0) << run.err;
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  static fs::path sample() { return dir_->path() / "sample"; }
  static std::string project() { return quoted(sample() / "project.json"); }
  // A copy of the sample project with `text` inserted after its opening brace, beside the original.
  static std::string projectWith(const std::string& name, const std::string& text) {
    std::string document = readText(sample() / "project.json");
    document.insert(document.find('{') + 1, text);
    return quoted(dir_->write("sample/" + name, document));
  }
  static TempDir* dir_;
  TempDir scratch_;
};
TempDir* CliHostile::dir_ = nullptr;

TEST_F(CliHostile, NoExceptionEscapesMain) {
  const CliRun run = mocapblendWith("MOCAPBLEND_TEST_FAULT=main", "info " + project(), scratch_);
  EXPECT_EQ(run.code, 1); // not 134 (std::terminate)
  EXPECT_EQ(run.err, "mocapblend: error: internal error: test fault at main\n");
}

TEST_F(CliHostile, OutOfRangeNumbersInTheProjectAreOneErrorLine) {
  const std::string huge = projectWith("huge.json", R"("studio": {"zoom": 1e400},)");
  const std::string digits = projectWith("digits.json", R"("studio": {"zoom": )" + std::string(400, '9') + "},");
  const auto out = scratch_ / "out.csv";
  for (const std::string& p : {huge, digits}) {
    for (const std::string& command :
         {"info " + p, "retarget " + p + " --out " + quoted(out), "marker-weights " + p + " --out " + quoted(out),
          "batch " + p + " --out " + quoted(scratch_ / "batch"), "place-markers " + p}) {
      SCOPED_TRACE(command);
      expectOneErrorLine(mocapblend(command, scratch_), "out of range");
    }
  }
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(CliHostile, FrameBeyondIntIsReportedAsWritten) {
  std::string document = readText(sample() / "project.json");
  const size_t at = document.find("\"frame\": ");
  ASSERT_NE(at, std::string::npos);
  document.replace(at, document.find_first_of(",}", at) - at, "\"frame\": 18446744073709551615");
  const fs::path file = dir_->write("sample/big_frame.json", document);
  const CliRun run = mocapblend("retarget " + quoted(file) + " --out " + quoted(scratch_ / "o.csv"), scratch_);
  expectOneErrorLine(run, "frame 18446744073709551615 is out of range");
}

TEST_F(CliHostile, FolderAndFifoAsProjectAreRefused) {
  fs::create_directories(scratch_ / "project.json");
  expectOneErrorLine(mocapblend("info " + quoted(scratch_ / "project.json"), scratch_), "is a directory");
  ASSERT_EQ(std::system(("mkfifo " + quoted(scratch_ / "fifo.json")).c_str()), 0);
  expectOneErrorLine(mocapblend("info " + quoted(scratch_ / "fifo.json"), scratch_), "not a regular file");
  ASSERT_EQ(std::system(("mkfifo " + quoted(scratch_ / "fifo.trc")).c_str()), 0);
  expectOneErrorLine(mocapblend("info " + quoted(scratch_ / "fifo.trc"), scratch_), "not a regular file");
}

// Three takes, one that throws (the test hook) and one that is not a take: the good one is written, the table
// is printed with both failures, and the run exits 1.
TEST_F(CliHostile, BatchTakeThatFailsFailsAlone) {
  fs::copy_file(sample() / "takes/performance.c3d", scratch_ / "good.c3d");
  fs::copy_file(sample() / "takes/performance.c3d", scratch_ / "throws.c3d");
  scratch_.write("broken.trc", "PathFileType\t4\t(X/Y/Z)\tx\nnot a header\n");
  const fs::path out = scratch_ / "out";
  const CliRun run = mocapblendWith("MOCAPBLEND_TEST_FAULT=batch:throws.c3d",
                                    "batch " + project() + " " + quoted(scratch_ / "good.c3d") + " " +
                                        quoted(scratch_ / "throws.c3d") + " " + quoted(scratch_ / "broken.trc") +
                                        " --out " + quoted(out) + " -j 2 --format csv,json",
                                    scratch_);
  EXPECT_EQ(run.code, 1) << run.err;
  EXPECT_NE(run.err.find("throws.c3d: internal error: test fault at batch:throws.c3d (skipped)"), std::string::npos)
      << run.err;
  EXPECT_NE(run.err.find("broken.trc: "), std::string::npos) << run.err;
  EXPECT_NE(run.out.find("1 of 3 takes written"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("throws.c3d"), std::string::npos) << run.out;
  EXPECT_TRUE(fs::exists(out / "good.csv"));
  EXPECT_TRUE(fs::exists(out / "good.json"));
  EXPECT_FALSE(fs::exists(out / "throws.csv"));
  EXPECT_FALSE(fs::exists(out / "broken.csv"));
}

// A write that fails half-way (here the file size limit, as a full disk would) is the output's problem: the
// message names the output file and the reason, and no partial or temporary file is left.
TEST_F(CliHostile, WriteFailureNamesTheOutputAndTheReason) {
  for (const char* name : {"weights.csv", "weights.json", "weights.anim"}) {
    SCOPED_TRACE(name);
    const fs::path out = scratch_ / name;
    const CliRun run =
        mocapblendWith("trap '' XFSZ; ulimit -f 16;", "retarget " + project() + " --out " + quoted(out), scratch_);
    expectOneErrorLine(run, "mocapblend: error: " + out.string() + ": write failed");
    EXPECT_NE(run.err.find("File too large"), std::string::npos) << run.err;
    EXPECT_FALSE(fs::exists(out));
  }
  for (const auto& entry : fs::directory_iterator(scratch_.path()))
    EXPECT_EQ(entry.path().filename().string().find(".tmp-"), std::string::npos) << entry.path();
  const fs::path nowhere = scratch_ / "no_such_folder" / "weights.csv";
  const CliRun run = mocapblend("retarget " + project() + " --out " + quoted(nowhere), scratch_);
  expectOneErrorLine(run, nowhere.string() + ": cannot open for writing: No such file or directory");
}

TEST_F(CliHostile, ControlCharactersAndInvalidUtf8AreEscapedInMessages) {
  const fs::path take = scratch_.write("bad.csv", "frame,time,\x1B]0;owned\x07\xFF.x,b.y,b.z\n");
  const CliRun run = mocapblend("info " + quoted(take), scratch_);
  expectOneErrorLine(run, "\\x1B]0;owned\\x07\\xFF.y");
  EXPECT_EQ(run.err.find('\x1B'), std::string::npos);
  EXPECT_EQ(run.err.find('\x07'), std::string::npos);
  EXPECT_EQ(run.err.find('\xFF'), std::string::npos);
}

// The sample copied into a folder with a Latin-1 name, its rig folder a symlink: place-markers rewrites the
// project in place keeping "rig/..." as written, and --out elsewhere (where the path would need the Latin-1
// name, which JSON cannot hold) is a clear error, not type_error.316 and an abort.
TEST_F(CliHostile, PlaceMarkersKeepsSymlinkedPathsAndRefusesNonUtf8Ones) {
  const fs::path copy = scratch_.path() / "caf\xE9";
  fs::create_directories(copy);
  fs::copy(sample(), copy, fs::copy_options::recursive);
  fs::rename(copy / "rig", copy / "real_rig");
  fs::create_directory_symlink("real_rig", copy / "rig");
  const CliRun run = mocapblend("place-markers " + quoted(copy / "project.json"), scratch_);
  ASSERT_EQ(run.code, 0) << run.err;
  const std::string text = readText(copy / "project.json");
  EXPECT_NE(text.find("\"rig/neutral.obj\""), std::string::npos);
  EXPECT_EQ(text.find("real_rig"), std::string::npos);
  const fs::path other = scratch_ / "other.json";
  const CliRun moved =
      mocapblend("place-markers " + quoted(copy / "project.json") + " --out " + quoted(other), scratch_);
  expectOneErrorLine(moved, "not valid UTF-8");
  EXPECT_EQ(moved.err.find('\xE9'), std::string::npos) << "the message escapes the Latin-1 byte";
  EXPECT_FALSE(fs::exists(other));
}

} // namespace
