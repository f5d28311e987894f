#include "project_edit_command.h"

#include <cassert>
#include <utility>

namespace studio {

ProjectEditCommand::ProjectEditCommand(Document* document, ProjectPoses before, std::string label)
    : document_(document), other_(std::move(before)), label_(std::move(label)) {
  assert(document != nullptr && "the document is required");
  ++document_->project_revision;
}

void ProjectEditCommand::swap() {
  engine::Project& project = document_->project;
  std::swap(project.basis_neutral, other_.basis_neutral);
  std::swap(project.basis_shapes, other_.basis_shapes);
  std::swap(project.marker_uv, other_.marker_uv);
  ++document_->project_revision;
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

} // namespace studio
