// mocapblend: the command line. Every subcommand has --help; bad input exits 1 with one error line on stderr.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <new>
#include <stdexcept>
#include <string>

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

constexpr const char* kUsage =
    "usage: mocapblend <command> [options]\n"
    "\n"
    "Turns facial mocap takes into localized blendshape weights.\n"
    "\n"
    "commands:\n"
    "  retarget PROJECT --out FILE         solve a take's blendshape weights per region\n"
    "                                      (.csv .anim .json .glb .gltf)\n"
    "  batch PROJECT [TAKE...] --out DIR   retarget many takes in parallel, in several formats\n"
    "  export-rig PROJECT --out DIR        the region-split shapes as OBJ targets for a blendShape node\n"
    "  export-masks PROJECT --out DIR      the region masks as 16-bit PNGs plus masks.json\n"
    "  import-masks PROJECT DIR            replace the project's masks with an exported mask set\n"
    "  marker-weights PROJECT --out FILE   per-marker region weights m_k(q) from the masks\n"
    "  convert TAKE --out FILE.csv|.trc    marker trajectories of a C3D/TRC/CSV take\n"
    "  place-markers PROJECT               project marker positions onto the mesh and write their UVs\n"
    "  suggest-basis PROJECT --take TAKE   find each rig shape's pose in a range-of-motion take\n"
    "  suggest-masks PROJECT --regions K  suggest region masks from the rig's deformation\n"
    "  info PROJECT|TAKE                   a readable summary and every validation problem\n"
    "  make-sample DIR                     write the bundled sample project\n"
    "\n"
    "  mocapblend <command> --help         options of one command\n"
    "  mocapblend --version\n";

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
    std::fputs(kUsage, stderr);
    return 1;
  }
  const std::string command = argv[1];
  if (command == "--version") {
    std::printf("mocapblend %s\n", MOCAPBLEND_VERSION);
    return 0;
  }
  if (command == "--help" || command == "-h" || command == "help") {
    std::fputs(kUsage, stdout);
    return 0;
  }
  const cli::Words args(argv + 2, argv + argc);
  cli::testFault("main");
  if (command == "retarget") return cli::runRetarget(args);
  if (command == "marker-weights") return cli::runMarkerWeights(args);
  if (command == "convert") return cli::runConvert(args);
  if (command == "place-markers") return cli::runPlaceMarkers(args);
  if (command == "info") return cli::runInfo(args);
  if (command == "make-sample") return cli::runMakeSample(args);
  if (command == "export-rig") return cli::runExportRig(args);
  if (command == "export-masks") return cli::runExportMasks(args);
  if (command == "import-masks") return cli::runImportMasks(args);
  if (command == "batch") return cli::runBatch(args);
  if (command == "suggest-basis") return cli::runSuggestBasis(args);
  if (command == "suggest-masks") return cli::runSuggestMasks(args);

  return cli::fail("unknown command \"" + command + "\" (see mocapblend --help)");
}

} // namespace
