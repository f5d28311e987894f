// mocapblend convert TAKE --out FILE.csv|FILE.trc
#include "command.h"
#include "command_spec.h"
#include "engine/export/take_output.h"
#include "engine/io/take_io.h"

namespace cli {
namespace {

int runConvert(const Arguments& args) {
  const auto out = args.value("--out"); // required by the spec
  const std::string ext = engine::lowerExtension(*out);
  if (ext != ".csv" && ext != ".trc")
    return fail(*out + ": unsupported output format \"" + ext + "\" (expected .csv or .trc)");
  engine::Take take;
  if (auto s = engine::readTake(args.positionals()[0], take); !s) return fail(s);
  if (auto s = engine::writeTake(*out, take); !s) return fail(s);
  return 0;
}

} // namespace

const CommandSpec kConvert{
    .name = "convert",
    .synopsis = "convert TAKE --out FILE.csv|.trc",
    .summary = "marker trajectories of a C3D/TRC/CSV take",
    .usage = "usage: mocapblend convert TAKE --out FILE.csv|FILE.trc",
    .help = R"(Writes the take's marker trajectories (C3D, TRC or CSV in): every marker of the file, in file order,
in millimetres; missing samples are empty fields. CSV columns: frame,time,<marker>.x,<marker>.y,<marker>.z,...
)",
    .positionals = {.label = "one TAKE"},
    .required = {"--out FILE.csv|FILE.trc"},
    .run = runConvert,
};

} // namespace cli
