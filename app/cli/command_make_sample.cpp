// mocapblend make-sample DIR
#include <cstdio>

#include "command.h"
#include "command_spec.h"
#include "engine/sample/sample_project.h"

namespace cli {
namespace {

int runMakeSample(const Arguments& args) {
  engine::SampleProjectSummary summary;
  if (auto s = engine::writeSampleProject(args.positionals()[0], &summary); !s) return fail(s);
  std::printf("wrote %s: %d vertices, %d shapes, %d face + %d head markers, %d performance frames\n",
              summary.project.c_str(), summary.vertices, summary.shapes, summary.face_markers, summary.head_markers,
              summary.performance_frames);
  return 0;
}

} // namespace

const CommandSpec kMakeSample{
    .name = "make-sample",
    .synopsis = "make-sample DIR",
    .summary = "write the bundled sample project",
    .usage = "usage: mocapblend make-sample DIR",
    .help = R"(Writes the bundled sample into DIR: a procedural head with symmetric blendshapes (OBJ), a training take
(one frame per pose) and a 10 s, 60 fps performance take with asymmetric expressions, head motion, noise
and occlusions (C3D and TRC), left/right and upper/lower masks (PNG), and project.json.
)",
    .positionals = {.label = "one DIR"},
    .run = runMakeSample,
};

} // namespace cli
