// mocapblend marker-weights PROJECT --out FILE.csv
#include <charconv>
#include <cstdio>

#include "arguments.h"
#include "command.h"
#include "engine/io/atomic_file.h"
#include "engine/project/project.h"
#include "engine/solve/retarget.h"

namespace cli {

int runMarkerWeights(const Words& words) {
  Arguments args;
  if (!args.parse(words, {"--out"}, {})) return fail("marker-weights: " + args.error());
  if (args.help()) {
    std::fputs("usage: mocapblend marker-weights PROJECT --out FILE.csv\n"
               "\n"
               "Writes m_k(q), the mean of each region mask over each face marker's UV Voronoi cell:\n"
               "header marker,u,v,<region>..., one row per face marker in project order.\n",
               stdout);
    return 0;
  }
  if (args.positionals().size() != 1) return fail("marker-weights: expected one PROJECT");
  const auto out = args.value("--out");
  if (!out) return fail("marker-weights: --out FILE.csv is required");
  engine::Project project;
  if (auto s = engine::readProject(args.positionals()[0], project); !s) return fail(s);
  Eigen::MatrixXd weights;
  if (auto s = engine::projectMarkerWeights(project, weights); !s) return fail(s);
  std::vector<Eigen::Vector2d> uvs;
  project.faceMarkerUvs(uvs);
  auto status = engine::writeFileAtomically(*out, [&](std::ostream& stream) {
    stream << "marker,u,v";
    for (const auto& m : project.masks)
      stream << ',' << m.region;
    stream << '\n';
    char buffer[64];
    auto number = [&](double value) {
      const auto r = std::to_chars(buffer, buffer + sizeof(buffer), value);
      stream << ',' << std::string_view(buffer, static_cast<size_t>(r.ptr - buffer));
    };
    for (size_t q = 0; q < project.face_markers.size(); ++q) {
      stream << project.face_markers[q];
      number(uvs[q].x());
      number(uvs[q].y());
      for (Eigen::Index k = 0; k < weights.cols(); ++k)
        number(weights(static_cast<Eigen::Index>(q), k));
      stream << '\n';
    }
    return std::string();
  });
  return status ? 0 : fail(status);
}

} // namespace cli
