// mocapblend export-masks PROJECT --out DIR
#include <cstdio>

#include "command.h"
#include "command_spec.h"
#include "engine/mask/mask_set_export.h"
#include "engine/project/project.h"

namespace cli {
namespace {

int runExportMasks(const Arguments& args) {
  engine::Project project;
  if (auto s = engine::readProject(args.positionals()[0], project); !s) return fail(s);
  if (project.masks.empty()) return fail(project.file.string() + ": masks: the project has no masks to export");
  const auto out = args.value("--out"); // required by the spec
  engine::MaskSetManifest manifest;
  if (auto s = engine::exportMaskSet(project.masks, *out, &manifest); !s) return fail(s);
  std::printf("wrote %zu masks (%dx%d) and masks.json to %s\n", manifest.regions.size(), manifest.width,
              manifest.height, out->c_str());
  return 0;
}

} // namespace

const CommandSpec kExportMasks{
    .name = "export-masks",
    .synopsis = "export-masks PROJECT --out DIR",
    .summary = "the region masks as 16-bit PNGs plus masks.json",
    .usage = "usage: mocapblend export-masks PROJECT --out DIR",
    .help =
        R"(Writes the project's region masks as a mask set: DIR/<region>.png (16-bit grayscale, the raw mask exactly)
and DIR/masks.json (names, colours, resolution, UV convention, normalization; docs/EXPORT_FORMATS.md).
`mocapblend import-masks` brings the set into another project.
)",
    .positionals = {.label = "one PROJECT", .points_to_help = true},
    .required = {"--out DIR"},
    .run = runExportMasks,
};

} // namespace cli
