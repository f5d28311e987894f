// mocapblend export-rig PROJECT --out DIR [--mode localized|global]
#include <cstdio>
#include <vector>

#include "arguments.h"
#include "command.h"
#include "engine/export/region_rig_obj_export.h"
#include "engine/project/project.h"
#include "engine/solve/region_rig.h"

namespace cli {
namespace {

constexpr const char* kHelp =
    "usage: mocapblend export-rig PROJECT --out DIR [--mode localized|global]\n"
    "\n"
    "Writes the rig split by region as OBJ meshes, the targets of a Maya or Blender blendShape node:\n"
    "  DIR/neutral.obj            the neutral mesh with its UVs\n"
    "  DIR/<shape>_<region>.obj   neutral + r_k(v) * (shape - neutral) for each region k and shape, with the same\n"
    "                             topology and UVs (global mode: DIR/<shape>.obj); all-zero targets are skipped\n"
    "The names match the curves of `mocapblend retarget --out FILE.anim`, so the .anim drives a blendShape node\n"
    "built from these targets (see the README).\n"
    "  --mode M   localized (default: the project's mode) or global\n";

} // namespace

int runExportRig(const Words& words) {
  Arguments args;
  if (!args.parse(words, {"--out", "--mode"}, {})) return fail("export-rig: " + args.error());
  if (args.help()) {
    std::fputs(kHelp, stdout);
    return 0;
  }
  if (args.positionals().size() != 1)
    return fail("export-rig: expected one PROJECT (see mocapblend export-rig --help)");
  const auto out = args.value("--out");
  if (!out) return fail("export-rig: --out DIR is required");
  engine::Project project;
  if (auto s = engine::readProject(args.positionals()[0], project); !s) return fail(s);
  engine::SolveMode mode = project.mode;
  if (const auto text = args.value("--mode"); text && !engine::parseSolveMode(*text, mode))
    return fail("export-rig: --mode expects localized or global, got \"" + *text + "\"");

  engine::RegionRig rig;
  if (auto s = engine::loadRegionRig(project, mode, rig); !s) return fail(s);
  std::vector<engine::RegionShapeTarget> written;
  if (auto s = engine::exportRegionRigObj(rig, mode == engine::SolveMode::global, *out, &written); !s) return fail(s);
  const int pairs = rig.regionCount() * rig.rig.shapeCount();
  std::printf("wrote neutral.obj and %zu targets to %s (%d region/shape pairs, %d all-zero skipped)\n", written.size(),
              out->c_str(), pairs, pairs - static_cast<int>(written.size()));
  return 0;
}

} // namespace cli
