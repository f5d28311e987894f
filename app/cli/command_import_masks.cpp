// mocapblend import-masks PROJECT DIR
#include <cstdio>

#include "command.h"
#include "command_spec.h"
#include "engine/mask/mask_set_import.h"

namespace cli {
namespace {

int runImportMasks(const Arguments& args) {
  engine::MaskSetImport info;
  if (auto s = engine::importMaskSet(args.positionals()[0], args.positionals()[1], &info); !s) return fail(s);
  std::printf("imported %dx%d masks into %s (%zu new files)\n", info.width, info.height, args.positionals()[0].c_str(),
              info.written.size());
  if (info.previous_width > 0 && (info.previous_width != info.width || info.previous_height != info.height))
    std::printf("note: the previous masks were %dx%d\n", info.previous_width, info.previous_height);
  return 0;
}

} // namespace

const CommandSpec kImportMasks{
    .name = "import-masks",
    .synopsis = "import-masks PROJECT DIR",
    .summary = "replace the project's masks with an exported mask set",
    .usage = "usage: mocapblend import-masks PROJECT DIR",
    .help = R"(Replaces the project's region masks with the mask set in DIR (written by `mocapblend export-masks`).
The PNGs are copied unchanged into the project's masks/ folder (an existing file is never overwritten:
a taken name gets -1, -2, ...) and the project's "masks" list is rewritten atomically. The set may have
another resolution than the old masks; they are all replaced.
)",
    .positionals = {.min = 2, .max = 2, .label = "PROJECT and DIR", .points_to_help = true},
    .run = runImportMasks,
};

} // namespace cli
