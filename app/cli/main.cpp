// mocapblend: the command line. Every subcommand has --help; bad input exits 1 with one error line on stderr.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

#include "command.h"
#include "engine/core/printable.h"

namespace cli {

int fail(const std::string& text) {
  // control characters and invalid UTF-8 from a bad file are spelled out, so the message stays one readable line
  std::fprintf(stderr, "mocapblend: error: %s\n", engine::printable(text).c_str());
  return 1;
}
int fail(const engine::Status& status) {
  return fail(status.text());
}
void warn(const std::string& text) {
  std::fprintf(stderr, "mocapblend: warning: %s\n", engine::printable(text).c_str());
}

void testFault(const std::string& where) {
  const char* fault = std::getenv("MOCAPBLEND_TEST_FAULT");
  if (fault != nullptr && where == fault) throw std::runtime_error("test fault at " + where);
}

} // namespace cli

namespace {

// Every subcommand, found by its spec's name, in the order `mocapblend --help` lists them.
const std::vector<const cli::CommandSpec*> kCommands = {
    &cli::kRetarget,     &cli::kBatch,         &cli::kExportRig, &cli::kExportMasks,
    &cli::kImportMasks,  &cli::kMarkerWeights, &cli::kConvert,   &cli::kPlaceMarkers,
    &cli::kSuggestBasis, &cli::kSuggestMasks,  &cli::kInfo,      &cli::kMakeSample,
};

int runCommand(int argc, char** argv);

} // namespace

// No exception leaves main: whatever a command lets through (an allocation failure, a library's exception) ends as
// one `mocapblend: error:` line and exit 1, never std::terminate.
int main(int argc, char** argv) {
  try {
    return runCommand(argc, argv);
  } catch (const std::bad_alloc&) {
    return cli::fail("out of memory");
  } catch (const std::exception& e) {
    return cli::fail(std::string("internal error: ") + e.what());
  } catch (...) {
    return cli::fail("internal error: unknown exception");
  }
}

namespace {

int runCommand(int argc, char** argv) {
  if (argc < 2) {
    std::fputs(cli::toolUsage(kCommands).c_str(), stderr);
    return 1;
  }
  const std::string command = argv[1];
  if (command == "--version") {
    std::printf("mocapblend %s\n", MOCAPBLEND_VERSION);
    return 0;
  }
  if (command == "--help" || command == "-h" || command == "help") {
    std::fputs(cli::toolUsage(kCommands).c_str(), stdout);
    return 0;
  }
  const cli::Words args(argv + 2, argv + argc);
  cli::testFault("main");
  for (const cli::CommandSpec* spec : kCommands)
    if (command == spec->name) {
      const cli::ParsedCommand parsed = cli::parseCommand(*spec, args);
      return parsed.args ? spec->run(*parsed.args) : parsed.exit_code;
    }
  return cli::fail("unknown command \"" + command + "\" (see mocapblend --help)");
}

} // namespace
