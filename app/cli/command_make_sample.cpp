// mocapblend make-sample DIR
#include <cstdio>

#include "arguments.h"
#include "command.h"
#include "engine/sample/sample_project.h"

namespace cli {

int runMakeSample(const Words& words) {
  Arguments args;
  if (!args.parse(words, {}, {})) return fail("make-sample: " + args.error());
  if (args.help()) {
    std::fputs(
        "usage: mocapblend make-sample DIR\n"
        "\n"
        "Writes the bundled sample into DIR: a procedural head with symmetric blendshapes (OBJ), a training take\n"
        "(one frame per pose) and a 10 s, 60 fps performance take with asymmetric expressions, head motion, noise\n"
        "and occlusions (C3D and TRC), left/right and upper/lower masks (PNG), and project.json.\n",
        stdout);
    return 0;
  }
  if (args.positionals().size() != 1) return fail("make-sample: expected one DIR");
  engine::SampleProjectSummary summary;
  if (auto s = engine::writeSampleProject(args.positionals()[0], &summary); !s) return fail(s);
  std::printf("wrote %s: %d vertices, %d shapes, %d face + %d head markers, %d performance frames\n",
              summary.project.c_str(), summary.vertices, summary.shapes, summary.face_markers, summary.head_markers,
              summary.performance_frames);
  return 0;
}

} // namespace cli
