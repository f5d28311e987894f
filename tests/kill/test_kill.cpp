// Kill tests: each command is SIGKILLed at random moments (at least 50 tries, kMinTries) while it replaces a set of
// files, alternating between two versions A and B of its output. After every kill the folder is recovered the way
// the next mocapblend run would do it (the readers call engine::recoverFolder), then every file must parse and the
// whole set must be byte for byte version A or version B (never a mix), with no staging folder or temporary left.
// The writes are slowed down (MOCAPBLEND_TEST_SLOW_WRITE_MS) so that kills land inside the commit too. The
// assertions are on the files only, never on timing.
//   test_kill --studio-save PROJECT VARIANT   (the studio's save, run as a child: loads, repaints, saves)
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "document.h"
#include "engine/io/file_transaction.h"
#include "engine/mask/mask_set_export.h"
#include "engine/project/project.h"
#include "temp_dir.h"

extern char** environ;

namespace {

namespace fs = std::filesystem;
using test_support::TempDir;
using Snapshot = std::map<std::string, std::string>; // relative path -> bytes

constexpr int kMinTries = 50;
const char* const kSlowWrite = "MOCAPBLEND_TEST_SLOW_WRITE_MS=15";
std::string self_exe;

int tries() {
  const char* v = std::getenv("MOCAPBLEND_KILL_TRIES");
  return v ? std::max(kMinTries, std::atoi(v)) : kMinTries;
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Every file under `dir` whose relative path passes `keep`; staging folders and temporaries are reported as such.
Snapshot snapshot(const fs::path& dir, std::vector<std::string>& leftovers) {
  Snapshot s;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string rel = fs::relative(e.path(), dir).string();
    if (rel.find(".mocapblend-staging-") != std::string::npos || rel.find(".tmp-") != std::string::npos) {
      leftovers.push_back(rel);
      continue;
    }
    if (e.is_regular_file()) s[rel] = read(e.path());
  }
  return s;
}

struct Child {
  pid_t pid = -1;
  int ready_fd = -1; // read end of the child's stdout (the studio child writes one byte before it saves)
};

// Starts argv with the extra environment; stdout goes to a pipe when `pipe_stdout`, else to /dev/null.
Child spawn(const std::vector<std::string>& argv, bool pipe_stdout) {
  std::vector<std::string> env_strings;
  for (char** e = environ; *e; ++e)
    env_strings.push_back(*e);
  env_strings.push_back(kSlowWrite);
  std::vector<char*> env, args;
  for (auto& s : env_strings)
    env.push_back(s.data());
  env.push_back(nullptr);
  std::vector<std::string> argv_copy = argv;
  for (auto& a : argv_copy)
    args.push_back(a.data());
  args.push_back(nullptr);
  int fds[2] = {-1, -1};
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  if (pipe_stdout && ::pipe(fds) == 0) {
    posix_spawn_file_actions_adddup2(&actions, fds[1], 1);
    posix_spawn_file_actions_addclose(&actions, fds[0]);
  } else {
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  }
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  Child c;
  if (::posix_spawn(&c.pid, args[0], &actions, nullptr, args.data(), env.data()) != 0) c.pid = -1;
  posix_spawn_file_actions_destroy(&actions);
  if (fds[1] >= 0) ::close(fds[1]);
  c.ready_fd = fds[0];
  return c;
}

// Waits for the child's "ready" byte (if it has a pipe); returns false if it exited first.
bool waitReady(const Child& c) {
  if (c.ready_fd < 0) return true;
  char byte = 0;
  return ::read(c.ready_fd, &byte, 1) == 1;
}

int finish(Child& c) {
  int status = 0;
  ::waitpid(c.pid, &status, 0);
  if (c.ready_fd >= 0) ::close(c.ready_fd);
  c.ready_fd = -1;
  return status;
}

using Clock = std::chrono::steady_clock;

// One command under test: how to run version A or B, which folder holds its output, how to recover and parse it.
struct Scenario {
  std::function<std::vector<std::string>(int variant)> command;
  fs::path output;                    // the folder compared against the two versions
  std::function<void()> recover;      // what the next run does first
  std::function<std::string()> parse; // "" when every file of the set parses
  bool ready_signal = false;          // the child says when it starts writing
};

void runKills(const Scenario& sc) {
  // the two versions, from uninterrupted runs; the time a run takes (from the ready signal) sets the kill window
  // A, B, then A again: the states the alternation moves between (files of B that A does not write stay)
  Snapshot version[2];
  double seconds[2] = {0, 0};
  for (int v : {0, 1, 0}) {
    Child c = spawn(sc.command(v), sc.ready_signal);
    ASSERT_GT(c.pid, 0);
    ASSERT_TRUE(waitReady(c));
    const auto start = Clock::now();
    const int status = finish(c);
    seconds[v] = std::max(seconds[v], std::chrono::duration<double>(Clock::now() - start).count());
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "version " << v << " did not run";
    std::vector<std::string> left;
    version[v] = snapshot(sc.output, left);
    EXPECT_TRUE(left.empty());
    ASSERT_EQ(sc.parse(), "") << "version " << v;
  }
  ASSERT_NE(version[0], version[1]) << "the two versions must differ to tell a mix";
  const double window = 1.2 * std::max(seconds[0], seconds[1]);
  std::mt19937 random(20261217u);
  std::uniform_real_distribution<double> when(0.0, window);
  int current = 0, killed = 0, interrupted = 0, became_new = 0;
  const int n = tries();
  for (int t = 0; t < n; ++t) {
    const int next = 1 - current;
    Child c = spawn(sc.command(next), sc.ready_signal);
    ASSERT_GT(c.pid, 0);
    const bool ready = waitReady(c);
    std::this_thread::sleep_for(std::chrono::duration<double>(when(random)));
    if (ready) ::kill(c.pid, SIGKILL);
    const int status = finish(c);
    if (WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) ++killed;
    std::vector<std::string> left;
    snapshot(sc.output, left);
    if (!left.empty()) ++interrupted; // killed inside a write: a staging folder or a temporary is on disk
    // what the next run does first (the readers recover their folder), then every file must parse
    sc.recover();
    EXPECT_EQ(sc.parse(), "") << "try " << t;
    left.clear();
    const Snapshot now = snapshot(sc.output, left);
    EXPECT_TRUE(left.empty()) << "try " << t << ": left " << left.front();
    if (now == version[next]) {
      current = next;
      ++became_new;
    } else {
      ASSERT_EQ(now == version[current], true) << "try " << t << ": neither the old nor the new version";
    }
  }
  std::printf("[          ] %d tries: %d killed (%d inside a write, recovered), %d ended as the new version, %d as "
              "the old; kill window %.3f s\n",
              n, killed, interrupted, became_new, n - became_new, window);
  ::testing::Test::RecordProperty("killed", killed);
  ::testing::Test::RecordProperty("interrupted", interrupted);
  ::testing::Test::RecordProperty("tries", n);
  ::testing::Test::RecordProperty("new_version", became_new);
}

class Kill : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    sample_ = new TempDir;
    const std::string cmd =
        std::string("'") + MOCAPBLEND_CLI + "' make-sample '" + (*sample_ / "p").string() + "' >/dev/null 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0);
  }
  static void TearDownTestSuite() {
    delete sample_;
    sample_ = nullptr;
  }
  // A fresh copy of the sample project in this test's folder.
  fs::path project() {
    fs::copy(*sample_ / "p", dir_ / "p", fs::copy_options::recursive);
    return dir_ / "p" / "project.json";
  }
  static TempDir* sample_;
  TempDir dir_;
};
TempDir* Kill::sample_ = nullptr;

TEST_F(Kill, RetargetGltfIsTheOldOrTheNewPair) {
  const fs::path p = project();
  fs::create_directories(dir_ / "out");
  Scenario sc;
  sc.command = [&](int v) {
    return std::vector<std::string>{
        MOCAPBLEND_CLI, "retarget",          p.string(), "--out", (dir_ / "out" / "w.gltf").string(),
        "--damping",    v ? "0.05" : "0.001"};
  };
  sc.output = dir_ / "out";
  sc.recover = [&] { engine::recoverFolder(dir_ / "out"); };
  sc.parse = [&]() -> std::string {
    const auto doc = nlohmann::json::parse(read(dir_ / "out" / "w.gltf"), nullptr, false);
    if (doc.is_discarded()) return "w.gltf does not parse";
    const auto size = doc["buffers"][0]["byteLength"].get<size_t>();
    return size == fs::file_size(dir_ / "out" / "w.bin") ? "" : "w.bin does not have the size w.gltf says";
  };
  runKills(sc);
}

TEST_F(Kill, ExportMasksIsTheOldOrTheNewSet) {
  const fs::path p = project();
  // version B: the same regions (so the same file names) with their images rotated: every PNG changes
  engine::Project b;
  ASSERT_TRUE(engine::readProject(p, b).ok());
  std::vector<std::string> names;
  for (const auto& m : b.masks)
    names.push_back(m.region);
  std::rotate(b.masks.begin(), b.masks.begin() + 1, b.masks.end());
  for (size_t k = 0; k < b.masks.size(); ++k)
    b.masks[k].region = names[k];
  ASSERT_TRUE(engine::writeProject(dir_ / "p" / "b.json", b).ok());
  Scenario sc;
  sc.command = [&](int v) {
    return std::vector<std::string>{MOCAPBLEND_CLI, "export-masks", (v ? dir_ / "p" / "b.json" : p).string(), "--out",
                                    (dir_ / "set").string()};
  };
  sc.output = dir_ / "set";
  sc.recover = [] {}; // readMaskSetManifest recovers the folder itself
  sc.parse = [&]() -> std::string {
    engine::MaskSetManifest m;
    engine::Status s = engine::readMaskSetManifest(dir_ / "set", m);
    return s ? "" : s.text();
  };
  runKills(sc);
}

TEST_F(Kill, PlaceMarkersIsTheOldOrTheNewProject) {
  const fs::path p = project();
  // version B differs by a key the writer keeps
  nlohmann::json doc = nlohmann::json::parse(read(p));
  doc["note"] = "version B";
  std::ofstream(dir_ / "p" / "b.json") << doc.dump(2);
  fs::create_directories(dir_ / "placed");
  Scenario sc;
  sc.command = [&](int v) {
    return std::vector<std::string>{MOCAPBLEND_CLI, "place-markers", (v ? dir_ / "p" / "b.json" : p).string(), "--out",
                                    (dir_ / "placed" / "project.json").string()};
  };
  sc.output = dir_ / "placed";
  sc.recover = [] {};
  sc.parse = [&]() -> std::string {
    engine::Project out;
    engine::Status s = engine::readProject(dir_ / "placed" / "project.json", out);
    return s ? "" : s.text();
  };
  runKills(sc);
}

TEST_F(Kill, StudioSaveIsTheOldOrTheNewProjectAndMasks) {
  const fs::path p = project();
  Scenario sc;
  sc.command = [&](int v) {
    return std::vector<std::string>{self_exe, "--studio-save", p.string(), std::to_string(v)};
  };
  sc.output = dir_ / "p";
  sc.ready_signal = true;
  sc.recover = [] {};
  sc.parse = [&]() -> std::string {
    engine::Project out;
    engine::Status s = engine::readProject(p, out); // recovers the folder first, as the studio's open does
    if (!s) return s.text();
    std::unique_ptr<studio::Document> doc;
    s = studio::loadDocument(p, doc);
    return s ? "" : s.text();
  };
  runKills(sc);
}

// The child of StudioSaveIsTheOldOrTheNewProjectAndMasks: loads the project, paints every region with a level that
// depends on VARIANT (and names region 0 after it, so project.json changes too), says "ready", then saves.
int studioSave(const char* project, int variant) {
  std::unique_ptr<studio::Document> doc;
  if (!studio::loadDocument(project, doc)) return 2;
  auto& data = doc->masks.image.data;
  const size_t per_region = data.size() / static_cast<size_t>(doc->regionCount());
  for (size_t i = 0; i < data.size(); ++i)
    data[i] = (i / per_region == static_cast<size_t>(variant)) ? 1.0f : 0.0f;
  doc->masks.region_names[0] = variant ? "first_b" : "first_a";
  if (::write(1, "r", 1) != 1) return 3;
  return studio::saveDocument(*doc, project) ? 0 : 1;
}

} // namespace

int main(int argc, char** argv) {
  self_exe = fs::canonical("/proc/self/exe").string();
  if (argc == 4 && std::string(argv[1]) == "--studio-save") return studioSave(argv[2], std::atoi(argv[3]));
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
