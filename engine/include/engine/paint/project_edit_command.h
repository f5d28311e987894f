#pragma once
// ProjectEditCommand: one undo step for an edit of the project itself rather than the masks - a basis pose moved to
// another take frame, a marker moved, or marker UVs from "Place markers". It swaps the edited parts of the project
// and tells its ProjectSession which parts changed (basis, markers), so the session bumps their revisions and
// refreshes what derives from them (the marker cells, m_k(q)).
#include <Eigen/Core>
#include <map>
#include <string>

#include "engine/paint/undo_command.h"
#include "engine/project/project.h"

namespace engine {

class ProjectSession;

// The parts of a project that a session edits besides the masks.
struct ProjectPoses {
  BasisFrames basis_neutral;
  std::map<std::string, BasisFrames> basis_shapes;
  std::map<std::string, Eigen::Vector2d> marker_uv;

  static ProjectPoses of(const Project& project) {
    return {project.basis_neutral, project.basis_shapes, project.marker_uv};
  }
};

class ProjectEditCommand final : public UndoCommand {
public:
  // Records an edit already applied to session->project.
  // @param[in] session  must outlive the command (the undo stack lives in it)
  // @param[in] before   the edited parts as they were before the edit
  // @param[in] label    menu text, e.g. "Basis blink"
  ProjectEditCommand(ProjectSession* session, ProjectPoses before, std::string label);

  void undo() override { swap(); }
  void redo() override { swap(); }
  std::size_t bytes() const override;
  std::string label() const override { return label_; }
  // The SessionPart flags the edit changes (kPartBasis, kPartMarkers); 0 when before and after are equal.
  unsigned parts() const { return parts_; }

private:
  void swap();

  ProjectSession* session_;
  ProjectPoses other_; // the state not currently applied
  std::string label_;
  unsigned parts_ = 0;
};

} // namespace engine
