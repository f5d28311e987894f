#pragma once
// ProjectEditCommand: one undo step for an edit of the project itself rather than the masks - a basis pose moved to
// another take frame, or marker UVs from place-markers. It swaps the edited parts of the project and bumps
// Document::project_revision, so the studio rebuilds what depends on them (marker cells, the retarget setup).
#include <Eigen/Core>
#include <map>
#include <string>

#include "document.h"
#include "engine/paint/undo_command.h"

namespace studio {

// The parts of a project that the studio edits besides the masks.
struct ProjectPoses {
  engine::BasisFrames basis_neutral;
  std::map<std::string, engine::BasisFrames> basis_shapes;
  std::map<std::string, Eigen::Vector2d> marker_uv;

  static ProjectPoses of(const engine::Project& project) {
    return {project.basis_neutral, project.basis_shapes, project.marker_uv};
  }
};

class ProjectEditCommand final : public engine::UndoCommand {
public:
  // Records an edit already applied to document->project (and bumps the revision for it).
  // @param[in] document  must outlive the command (the undo stack lives in it)
  // @param[in] before    the edited parts as they were before the edit
  // @param[in] label     menu text, e.g. "Basis blink"
  ProjectEditCommand(Document* document, ProjectPoses before, std::string label);

  void undo() override { swap(); }
  void redo() override { swap(); }
  std::size_t bytes() const override;
  std::string label() const override { return label_; }

private:
  void swap();

  Document* document_;
  ProjectPoses other_; // the state not currently applied
  std::string label_;
};

} // namespace studio
