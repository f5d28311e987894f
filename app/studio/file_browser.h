#pragma once
// FileBrowser: a small Dear ImGui file dialog - a path field, the folder's subfolders and the files it is for, a
// parent button, and Open, Save or Export. Open and Save (as) are for project files and list *.json (which covers
// *.mocapblend.json); Export lists the export formats (.glb, .gltf, .anim, .json, .csv). Save and Export ask before
// replacing a file.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/status.h"

namespace studio {

struct FileEntry {
  std::string name;
  bool folder = false;
};

class FileBrowser {
public:
  enum class Mode { kOpen, kSave, kExport };

  // Shows the dialog at `start`: a folder, or a file (its folder is listed and its name goes into the path field).
  void open(Mode mode, const std::filesystem::path& start);
  void close() { visible_ = false; }
  bool visible() const { return visible_; }
  Mode mode() const { return mode_; }
  const std::filesystem::path& folder() const { return folder_; }
  const std::vector<FileEntry>& entries() const { return entries_; }
  // The listing's problem ("" if the folder was listed).
  const std::string& error() const { return error_; }

  // Lists `folder` (showing it from now on). @return false (error() says why) if it cannot be read
  bool setFolder(const std::filesystem::path& folder);
  // What the path field holds, resolved against folder() when relative.
  std::filesystem::path typedPath() const;
  // Puts `text` into the path field (what typing does).
  void setTypedPath(const std::string& text);
  // Confirms the path field: a folder is entered; a file is chosen (a name without an extension gets ".json" in
  // save mode and ".glb" in export mode, and an existing file needs confirmReplace()). A chosen file closes the
  // dialog and is also what the next draw() returns. @return the chosen file, if one was chosen
  std::optional<std::filesystem::path> submit();
  // The existing file that Save is waiting to replace, if any.
  const std::optional<std::filesystem::path>& replacePending() const { return replace_; }
  // Answers the replace question. @return the file when `replace`, else nothing (the dialog stays open)
  std::optional<std::filesystem::path> confirmReplace(bool replace);

  // Draws the dialog window when visible. @return the chosen file (once) after the user confirmed one
  std::optional<std::filesystem::path> draw(float ui_scale);

  // The window title of a mode ("Open project", "Save project as", "Export take").
  static const char* title(Mode mode);
  // The file extensions a mode lists (".json"; in export mode the export formats).
  static const std::vector<std::string>& extensions(Mode mode);

  // The subfolders, then the files of `folder` with one of `extensions`, each sorted by name; hidden entries are
  // skipped. @return ok, or a failure naming the folder (missing, not a folder, unreadable)
  static engine::Status list(const std::filesystem::path& folder, std::vector<FileEntry>& out,
                             const std::vector<std::string>& extensions = {".json"});

private:
  bool visible_ = false;
  Mode mode_ = Mode::kOpen;
  std::filesystem::path folder_;
  std::vector<FileEntry> entries_;
  std::string error_;
  char path_[1024] = {};
  std::optional<std::filesystem::path> replace_;
  std::optional<std::filesystem::path> chosen_; // confirmed, not yet returned by draw()
  int selected_ = -1;
};

} // namespace studio
