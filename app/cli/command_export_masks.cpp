// mocapblend export-masks PROJECT --out DIR
#include <cstdio>

#include "arguments.h"
#include "command.h"
#include "engine/mask/mask_set_export.h"
#include "engine/project/project.h"

namespace cli {

int runExportMasks(const Words& words) {
  Arguments args;
  if (!args.parse(words, {"--out"}, {})) return fail("export-masks: " + args.error());
  if (args.help()) {
    std::fputs(
        "usage: mocapblend export-masks PROJECT --out DIR\n"
        "\n"
        "Writes the project's region masks as a mask set: DIR/<region>.png (16-bit grayscale, the raw mask exactly)\n"
        "and DIR/masks.json (names, colours, resolution, UV convention, normalization; docs/EXPORT_FORMATS.md).\n"
        "`mocapblend import-masks` brings the set into another project.\n",
        stdout);
    return 0;
  }
  if (args.positionals().size() != 1)
    return fail("export-masks: expected one PROJECT (see mocapblend export-masks --help)");
  const auto out = args.value("--out");
  if (!out) return fail("export-masks: --out DIR is required");
  engine::Project project;
  if (auto s = engine::readProject(args.positionals()[0], project); !s) return fail(s);
  if (project.masks.empty()) return fail(project.file.string() + ": masks: the project has no masks to export");
  engine::MaskSetManifest manifest;
  if (auto s = engine::exportMaskSet(project.masks, *out, &manifest); !s) return fail(s);
  std::printf("wrote %zu masks (%dx%d) and masks.json to %s\n", manifest.regions.size(), manifest.width,
              manifest.height, out->c_str());
  return 0;
}

} // namespace cli
