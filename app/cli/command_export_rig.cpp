// mocapblend export-rig PROJECT --out DIR [--mode localized|global]
#include <cstdio>
#include <vector>

#include "command.h"
#include "command_spec.h"
#include "engine/export/region_rig_obj_export.h"
#include "engine/project/project.h"
#include "engine/solve/region_rig.h"

namespace cli {
namespace {

int runExportRig(const Arguments& args) {
  engine::Project project;
  if (auto s = engine::readProject(args.positionals()[0], project); !s) return fail(s);
  engine::SolveMode mode = project.mode;
  if (const auto text = args.value("--mode"); text && !engine::parseSolveMode(*text, mode))
    return fail("export-rig: --mode expects localized or global, got \"" + *text + "\"");

  engine::RegionRig rig;
  if (auto s = engine::loadRegionRig(project, mode, rig); !s) return fail(s);
  std::vector<engine::RegionShapeTarget> written;
  const auto out = args.value("--out"); // required by the spec
  if (auto s = engine::exportRegionRigObj(rig, mode == engine::SolveMode::global, *out, &written); !s) return fail(s);
  const int pairs = rig.regionCount() * rig.rig.shapeCount();
  std::printf("wrote neutral.obj and %zu targets to %s (%d region/shape pairs, %d all-zero skipped)\n", written.size(),
              out->c_str(), pairs, pairs - static_cast<int>(written.size()));
  return 0;
}

} // namespace

const CommandSpec kExportRig{
    .name = "export-rig",
    .synopsis = "export-rig PROJECT --out DIR",
    .summary = "the region-split shapes as OBJ targets for a blendShape node",
    .usage = "usage: mocapblend export-rig PROJECT --out DIR [--mode localized|global]",
    .help = R"(Writes the rig split by region as OBJ meshes, the targets of a Maya or Blender blendShape node:
  DIR/neutral.obj            the neutral mesh with its UVs
  DIR/<shape>_<region>.obj   neutral + r_k(v) * (shape - neutral) for each region k and shape, with the same
                             topology and UVs (global mode: DIR/<shape>.obj); all-zero targets are skipped
The names match the curves of `mocapblend retarget --out FILE.anim`, so the .anim drives a blendShape node
built from these targets (see the README).
  --mode M   localized (default: the project's mode) or global
)",
    .positionals = {.label = "one PROJECT", .points_to_help = true},
    .with_value = {"--mode"},
    .required = {"--out DIR"},
    .run = runExportRig,
};

} // namespace cli
