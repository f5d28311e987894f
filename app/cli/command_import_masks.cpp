// mocapblend import-masks PROJECT DIR
#include <cstdio>

#include "arguments.h"
#include "command.h"
#include "engine/mask/mask_set_import.h"

namespace cli {

int runImportMasks(const Words& words) {
  Arguments args;
  if (!args.parse(words, {}, {})) return fail("import-masks: " + args.error());
  if (args.help()) {
    std::fputs(
        "usage: mocapblend import-masks PROJECT DIR\n"
        "\n"
        "Replaces the project's region masks with the mask set in DIR (written by `mocapblend export-masks`).\n"
        "The PNGs are copied unchanged into the project's masks/ folder (an existing file is never overwritten:\n"
        "a taken name gets -1, -2, ...) and the project's \"masks\" list is rewritten atomically. The set may have\n"
        "another resolution than the old masks; they are all replaced.\n",
        stdout);
    return 0;
  }
  if (args.positionals().size() != 2)
    return fail("import-masks: expected PROJECT and DIR (see mocapblend import-masks --help)");
  engine::MaskSetImport info;
  if (auto s = engine::importMaskSet(args.positionals()[0], args.positionals()[1], &info); !s) return fail(s);
  std::printf("imported %dx%d masks into %s (%zu new files)\n", info.width, info.height, args.positionals()[0].c_str(),
              info.written.size());
  if (info.previous_width > 0 && (info.previous_width != info.width || info.previous_height != info.height))
    std::printf("note: the previous masks were %dx%d\n", info.previous_width, info.previous_height);
  return 0;
}

} // namespace cli
