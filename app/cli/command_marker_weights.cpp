// mocapblend marker-weights PROJECT --out FILE.csv
#include <charconv>

#include "command.h"
#include "command_spec.h"
#include "engine/io/atomic_file.h"
#include "engine/project/project.h"
#include "engine/solve/retarget.h"

namespace cli {
namespace {

int runMarkerWeights(const Arguments& args) {
  engine::Project project;
  if (auto s = engine::readProject(args.positionals()[0], project); !s) return fail(s);
  Eigen::MatrixXd weights;
  if (auto s = engine::projectMarkerWeights(project, weights); !s) return fail(s);
  std::vector<Eigen::Vector2d> uvs;
  project.faceMarkerUvs(uvs);
  const auto out = args.value("--out"); // required by the spec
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

} // namespace

const CommandSpec kMarkerWeights{
    .name = "marker-weights",
    .synopsis = "marker-weights PROJECT --out FILE",
    .summary = "per-marker region weights m_k(q) from the masks",
    .usage = "usage: mocapblend marker-weights PROJECT --out FILE.csv",
    .help = R"(Writes m_k(q), the mean of each region mask over each face marker's UV Voronoi cell:
header marker,u,v,<region>..., one row per face marker in project order.
)",
    .positionals = {.label = "one PROJECT"},
    .required = {"--out FILE.csv"},
    .run = runMarkerWeights,
};

} // namespace cli
