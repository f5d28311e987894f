#include "engine/paint/project_edit_command.h"

#include <cassert>
#include <utility>

#include "engine/project/project_session.h"

namespace engine {

ProjectEditCommand::ProjectEditCommand(ProjectSession* session, ProjectPoses before, std::string label)
    : session_(session), other_(std::move(before)), label_(std::move(label)) {
  assert(session != nullptr && "the session is required");
  const Project& project = session_->project;
  if (project.basis_neutral != other_.basis_neutral || project.basis_shapes != other_.basis_shapes)
    parts_ |= kPartBasis;
  if (project.marker_uv != other_.marker_uv) parts_ |= kPartMarkers;
}

void ProjectEditCommand::swap() {
  Project& project = session_->project;
  std::swap(project.basis_neutral, other_.basis_neutral);
  std::swap(project.basis_shapes, other_.basis_shapes);
  std::swap(project.marker_uv, other_.marker_uv);
  session_->notePending(parts_);
}

std::size_t ProjectEditCommand::bytes() const {
  // Map nodes dominate: a name, a value and the tree links per entry.
  std::size_t total = sizeof(*this) + label_.capacity();
  for (const auto& [name, frames] : other_.basis_shapes)
    total += name.capacity() + sizeof(frames) + frames.take.native().capacity() + 48;
  for (const auto& [name, uv] : other_.marker_uv)
    total += name.capacity() + sizeof(uv) + 48;
  return total;
}

} // namespace engine
