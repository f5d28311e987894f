#pragma once
// StudioActions: what the panels ask the studio to do (and the few answers about the project they need from it). A
// panel (panels/*.h) is a free function over a context that hands it what it reads, the UI state it edits and these
// actions; everything that changes the project, starts work or opens another window goes through them. studio::Studio
// implements them (studio.h documents each one).
#include <filesystem>
#include <string>

#include "engine/project/project.h"
#include "unsaved_changes_guard.h"

namespace studio {

// Basis poses: kNeutralPose, or the index of a rig shape (as Studio::kNeutralPose).
inline constexpr int kNeutralPose = -1;

class StudioActions {
public:
  virtual ~StudioActions() = default;

  // [SECTION] Project files: the File menu, the Project section and the project dialogs
  virtual void requestOpen(const std::filesystem::path& path) = 0;
  virtual void showOpenDialog() = 0;
  virtual bool save() = 0;
  virtual bool saveAs(const std::filesystem::path& path) = 0;
  virtual void showSaveAsDialog() = 0;
  virtual void showExportDialog() = 0;
  virtual bool exportTake(const std::filesystem::path& out) = 0;
  // Drops the recent projects whose file is gone (File > Open Recent > Remove missing).
  virtual void removeMissingRecent() = 0;
  virtual void requestQuit() = 0;
  virtual std::string guardQuestion() const = 0; // what the unsaved-changes guard asks ("" when none waits)
  virtual void resolveGuard(GuardChoice choice) = 0;
  virtual bool recoverMasks() = 0;
  virtual void discardRecovery() = 0;

  // [SECTION] Edit: the newest step of the document's undo stack (not while a stroke is open)
  virtual void undo() = 0;
  virtual void redo() = 0;

  // [SECTION] Views and timeline
  virtual void fitUvView() = 0;
  virtual void selectTake(int index) = 0;

  // [SECTION] Regions
  virtual bool addRegion(const std::string& name) = 0; // "" = "region N"
  virtual bool removeRegion(int region) = 0;
  virtual bool renameRegion(int region, const std::string& name) = 0;
  virtual void showSuggestRegions() = 0;

  // [SECTION] Basis and markers
  // The pose's take and frames (an empty take if the project has none for it). @param[in] pose  kNeutralPose or a
  // rig shape's index
  virtual engine::BasisFrames basisPose(int pose) const = 0;
  virtual void selectBasisPose(int pose) = 0;
  virtual bool setBasisPose(int pose, const engine::BasisFrames& frames, const std::string& label) = 0;
  virtual bool useCurrentFrame(int pose) = 0;
  virtual bool usePoseFromRig(int pose) = 0;
  virtual bool suggestBasis(bool all_takes) = 0;
  virtual bool suggestionAccepted(int row) const = 0;
  virtual bool suggestionRejected(int row) const = 0;
  virtual bool acceptSuggestion(int row) = 0;
  virtual void rejectSuggestion(int row) = 0;
  virtual int acceptConfidentSuggestions() = 0;
  virtual bool jumpToSuggestion(int row, int runner_up) = 0; // runner_up -1: the row's best hold
  virtual bool placeMarkers() = 0;
};

} // namespace studio
