#include "file_browser.h"

#include <algorithm>
#include <cstdio>
#include <imgui.h>
#include <system_error>
#include <utility>

namespace studio {

const char* FileBrowser::title(Mode mode) {
  switch (mode) {
  case Mode::kOpen:
    return "Open project";
  case Mode::kSave:
    return "Save project as";
  case Mode::kExport:
    return "Export take";
  }
  return "";
}

const std::vector<std::string>& FileBrowser::extensions(Mode mode) {
  // The formats engine::writeTakeOutput writes (docs/EXPORT_FORMATS.md).
  static const std::vector<std::string> kProject = {".json"};
  static const std::vector<std::string> kExport = {".glb", ".gltf", ".anim", ".json", ".csv"};
  return mode == Mode::kExport ? kExport : kProject;
}

engine::Status FileBrowser::list(const std::filesystem::path& folder, std::vector<FileEntry>& out,
                                 const std::vector<std::string>& extensions) {
  out.clear();
  std::error_code ec;
  if (!std::filesystem::exists(folder, ec)) return engine::Status::failure(folder.string(), "no such folder");
  if (!std::filesystem::is_directory(folder, ec)) return engine::Status::failure(folder.string(), "is not a folder");
  std::filesystem::directory_iterator it(folder, std::filesystem::directory_options::skip_permission_denied, ec);
  if (ec) return engine::Status::failure(folder.string(), "cannot list the folder: " + ec.message());
  std::vector<FileEntry> folders, files;
  for (; it != std::filesystem::directory_iterator(); it.increment(ec)) {
    if (ec) return engine::Status::failure(folder.string(), "cannot list the folder: " + ec.message());
    const std::string name = it->path().filename().string();
    if (name.empty() || name[0] == '.') continue;
    std::error_code type_ec;
    if (it->is_directory(type_ec))
      folders.push_back({name, true});
    else if (std::find(extensions.begin(), extensions.end(), it->path().extension().string()) != extensions.end())
      files.push_back({name, false});
  }
  const auto by_name = [](const FileEntry& a, const FileEntry& b) { return a.name < b.name; };
  std::sort(folders.begin(), folders.end(), by_name);
  std::sort(files.begin(), files.end(), by_name);
  out = std::move(folders);
  out.insert(out.end(), files.begin(), files.end());
  return engine::Status::success();
}

void FileBrowser::open(Mode mode, const std::filesystem::path& start_in) {
  mode_ = mode;
  visible_ = true;
  replace_.reset();
  chosen_.reset();
  selected_ = -1;
  std::error_code ec;
  std::filesystem::path start = start_in.empty() ? std::filesystem::current_path(ec) : start_in;
  start = std::filesystem::absolute(start, ec).lexically_normal();
  if (std::filesystem::is_directory(start, ec)) {
    setFolder(start);
    setTypedPath("");
  } else {
    setFolder(start.parent_path());
    setTypedPath(start.filename().string());
  }
}

bool FileBrowser::setFolder(const std::filesystem::path& folder) {
  std::error_code ec;
  const std::filesystem::path normal = std::filesystem::absolute(folder, ec).lexically_normal();
  const engine::Status status = list(normal, entries_, extensions(mode_));
  if (!status) {
    error_ = status.text();
    return false;
  }
  folder_ = normal;
  error_.clear();
  selected_ = -1;
  return true;
}

std::filesystem::path FileBrowser::typedPath() const {
  const std::filesystem::path typed(path_);
  return (typed.is_absolute() ? typed : folder_ / typed).lexically_normal();
}

void FileBrowser::setTypedPath(const std::string& text) {
  std::snprintf(path_, sizeof path_, "%s", text.c_str());
  replace_.reset();
}

std::optional<std::filesystem::path> FileBrowser::submit() {
  replace_.reset();
  if (path_[0] == '\0') {
    error_ = "type a file name or pick a file";
    return std::nullopt;
  }
  std::filesystem::path path = typedPath();
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    if (setFolder(path)) setTypedPath("");
    return std::nullopt;
  }
  if (mode_ == Mode::kOpen) {
    if (!std::filesystem::exists(path, ec)) {
      error_ = path.string() + ": no such file";
      return std::nullopt;
    }
    visible_ = false;
    chosen_ = path;
    return path;
  }
  // Save and Export: the folder must exist (we do not create folders from a typo).
  if (!path.has_extension()) path += mode_ == Mode::kExport ? ".glb" : ".json";
  if (!std::filesystem::is_directory(path.parent_path(), ec)) {
    error_ = path.parent_path().string() + ": no such folder";
    return std::nullopt;
  }
  if (std::filesystem::exists(path, ec)) {
    replace_ = path;
    return std::nullopt;
  }
  visible_ = false;
  chosen_ = path;
  return path;
}

std::optional<std::filesystem::path> FileBrowser::confirmReplace(bool replace) {
  std::optional<std::filesystem::path> out;
  if (replace && replace_) {
    out = replace_;
    chosen_ = replace_;
    visible_ = false;
  }
  replace_.reset();
  return out;
}

std::optional<std::filesystem::path> FileBrowser::draw(float ui_scale) {
  if (!visible_) return std::exchange(chosen_, std::nullopt);
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x * 0.5f, io.DisplaySize.y * 0.45f), ImGuiCond_Appearing,
                          ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSize(ImVec2(560.0f * ui_scale, 420.0f * ui_scale), ImGuiCond_Appearing);
  const std::string title_id = std::string(title(mode_)) + "###file_browser";
  bool open = true;
  if (!ImGui::Begin(title_id.c_str(), &open, ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoCollapse)) {
    ImGui::End();
    if (!open) visible_ = false;
    return std::exchange(chosen_, std::nullopt);
  }
  if (ImGui::ArrowButton("##up", ImGuiDir_Up) && folder_.has_parent_path()) setFolder(folder_.parent_path());
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Parent folder");
  ImGui::SameLine();
  ImGui::TextUnformatted(folder_.string().c_str());
  // The listing, folders first; a click fills the path field, a double click enters or chooses.
  const float footer = ImGui::GetFrameHeightWithSpacing() * (replace_ ? 3.2f : 2.2f) +
                       (error_.empty() ? 0.0f : ImGui::GetTextLineHeightWithSpacing());
  ImGui::BeginChild("##entries", ImVec2(0.0f, -footer), true);
  std::optional<std::filesystem::path> enter_folder;
  for (int i = 0; i < static_cast<int>(entries_.size()); ++i) {
    const FileEntry& entry = entries_[i];
    const std::string label = entry.folder ? "[" + entry.name + "]" : entry.name;
    if (ImGui::Selectable(label.c_str(), selected_ == i, ImGuiSelectableFlags_AllowDoubleClick)) {
      selected_ = i;
      if (entry.folder && ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left))
        enter_folder = folder_ / entry.name;
      else if (!entry.folder) {
        setTypedPath(entry.name);
        if (ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) submit();
      }
    }
  }
  if (entries_.empty())
    ImGui::TextDisabled(mode_ == Mode::kExport ? "no folders or exported files here"
                                               : "no folders or .json files here");
  ImGui::EndChild();
  if (enter_folder) setFolder(*enter_folder);
  ImGui::SetNextItemWidth(-90.0f * ui_scale);
  if (ImGui::InputText("##path", path_, sizeof path_, ImGuiInputTextFlags_EnterReturnsTrue)) submit();
  if (ImGui::IsItemEdited()) replace_.reset();
  ImGui::SameLine();
  const char* action = mode_ == Mode::kOpen ? "Open" : mode_ == Mode::kSave ? "Save" : "Export";
  if (ImGui::Button(action, ImVec2(-1.0f, 0.0f))) submit();
  if (replace_) {
    ImGui::TextColored(ImVec4(1.0f, 0.8f, 0.4f, 1.0f), "%s exists.", replace_->filename().string().c_str());
    ImGui::SameLine();
    if (ImGui::SmallButton("Replace")) confirmReplace(true);
    ImGui::SameLine();
    if (ImGui::SmallButton("Keep it")) confirmReplace(false);
  }
  if (!error_.empty()) ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "%s", error_.c_str());
  ImGui::End();
  if (!open) visible_ = false;
  return std::exchange(chosen_, std::nullopt);
}

} // namespace studio
