// Event-driven frames, measured: the real mocapblend-studio on the bundled sample under Xvfb, left alone once its
// start-up work (the take's solve) is done, uses under 5% of a core over 10 s. Before, it drew continuously (about
// 50% of a core with software GL).
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <spawn.h>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

#include "gl_test_context.h"
#include "studio_test_support.h"

extern char** environ;

namespace {

// utime + stime of a process (all its threads), seconds; < 0 when it cannot be read.
double cpuSeconds(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t close = text.rfind(')'); // the command name may hold spaces
  if (close == std::string::npos) return -1.0;
  std::istringstream fields(text.substr(close + 2));
  std::string field;
  unsigned long long utime = 0, stime = 0;
  for (int i = 3; i <= 15 && fields >> field; ++i) {
    if (i == 14) utime = std::stoull(field);
    if (i == 15) stime = std::stoull(field);
  }
  return static_cast<double>(utime + stime) / static_cast<double>(sysconf(_SC_CLK_TCK));
}

TEST(StudioIdleGl, IdleStudioUsesUnderFivePercentOfACoreOverTenSeconds) {
  MOCAPBLEND_REQUIRE_GL();
  test_support::TempDir dir;
  const std::filesystem::path project = test_support::writeSample(dir);
  // Its own config folder: no recent list or settings of the user's are read or written.
  const std::string config = "XDG_CONFIG_HOME=" + (dir / "config").string();
  std::vector<std::string> env_strings{config};
  for (char** e = environ; *e != nullptr; ++e)
    if (std::string(*e).rfind("XDG_CONFIG_HOME=", 0) != 0) env_strings.push_back(*e);
  std::vector<char*> env;
  for (std::string& s : env_strings)
    env.push_back(s.data());
  env.push_back(nullptr);
  std::string exe = MOCAPBLEND_STUDIO_EXE, project_arg = project.string(), size = "--size", size_arg = "960x600";
  char* argv[] = {exe.data(), project_arg.data(), size.data(), size_arg.data(), nullptr};
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, exe.c_str(), nullptr, nullptr, argv, env.data()), 0) << exe;

  // Start-up: the window, the first frames and the take's solve. Settled once a second passes with < 2% CPU.
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(180);
  double last = cpuSeconds(pid);
  bool settled = false;
  while (std::chrono::steady_clock::now() < give_up) {
    std::this_thread::sleep_for(std::chrono::seconds(1));
    const double now = cpuSeconds(pid);
    ASSERT_GE(now, 0.0) << "the studio exited during start-up";
    if (now - last < 0.02) {
      settled = true;
      break;
    }
    last = now;
  }
  EXPECT_TRUE(settled) << "the studio kept using CPU for 180 s after start";
  const double before = cpuSeconds(pid);
  std::this_thread::sleep_for(std::chrono::seconds(10));
  const double after = cpuSeconds(pid);
  kill(pid, SIGTERM);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_GE(before, 0.0);
  ASSERT_GE(after, 0.0) << "the studio exited while idle";
  const double share = (after - before) / 10.0;
  std::printf("idle CPU of mocapblend-studio over 10 s: %.2f s = %.1f%% of a core\n", after - before, 100.0 * share);
  RecordProperty("idle_cpu_percent", std::to_string(100.0 * share));
  EXPECT_LT(share, 0.05) << "idle studio used " << 100.0 * share << "% of a core";
}

} // namespace
