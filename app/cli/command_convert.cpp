// mocapblend convert TAKE --out FILE.csv|FILE.trc
#include <cstdio>

#include "arguments.h"
#include "command.h"
#include "engine/export/take_output.h"
#include "engine/io/take_io.h"

namespace cli {

int runConvert(const Words& words) {
  Arguments args;
  if (!args.parse(words, {"--out"}, {})) return fail("convert: " + args.error());
  if (args.help()) {
    std::fputs("usage: mocapblend convert TAKE --out FILE.csv|FILE.trc\n"
               "\n"
               "Writes the take's marker trajectories (C3D, TRC or CSV in): every marker of the file, in file order,\n"
               "in millimetres; missing samples are empty fields. CSV columns: "
               "frame,time,<marker>.x,<marker>.y,<marker>.z,...\n",
               stdout);
    return 0;
  }
  if (args.positionals().size() != 1) return fail("convert: expected one TAKE");
  const auto out = args.value("--out");
  if (!out) return fail("convert: --out FILE.csv|FILE.trc is required");
  const std::string ext = engine::lowerExtension(*out);
  if (ext != ".csv" && ext != ".trc")
    return fail(*out + ": unsupported output format \"" + ext + "\" (expected .csv or .trc)");
  engine::Take take;
  if (auto s = engine::readTake(args.positionals()[0], take); !s) return fail(s);
  if (auto s = engine::writeTake(*out, take); !s) return fail(s);
  return 0;
}

} // namespace cli
