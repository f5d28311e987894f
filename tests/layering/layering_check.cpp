#include "layering_check.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <set>
#include <system_error>

namespace fs = std::filesystem;

namespace layering {
namespace {

constexpr const char* kHeadlessReason = "is headless: no window, GL, ImGui or render header (only app/ sees them)";
constexpr const char* kEngineAppReason =
    "engine/ must not include app/ (dependencies point down: app -> engine -> solver)";
constexpr const char* kSolverUpReason = "solver/ must not include engine/ or app/ (it links Eigen only)";

bool isSourceFile(const fs::path& path) {
  static const std::set<std::string> kExtensions = {".h", ".hpp", ".hh", ".inl", ".ipp", ".c", ".cc", ".cpp", ".cxx"};
  return kExtensions.count(path.extension().string()) > 0;
}

std::string lowerCase(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return text;
}

// The root-relative path with '/' separators, or "" when PATH lies outside ROOT.
std::string relativeTo(const fs::path& root, const fs::path& path) {
  const fs::path relative = path.lexically_normal().lexically_relative(root.lexically_normal());
  const std::string text = relative.generic_string();
  if (text.empty() || text == "." || text.rfind("..", 0) == 0) return "";
  return text;
}

// File names of the headers under FOLDER (recursively); empty when FOLDER is missing.
std::set<std::string> headerNames(const fs::path& folder) {
  std::set<std::string> names;
  std::error_code error;
  if (!fs::is_directory(folder, error)) return names;
  for (auto it = fs::recursive_directory_iterator(folder, error); !error && it != fs::recursive_directory_iterator();
       it.increment(error)) {
    const std::string extension = it->path().extension().string();
    if (it->is_regular_file(error) && (extension == ".h" || extension == ".hpp")) {
      names.insert(it->path().filename().string());
    }
  }
  return names;
}

// Removes comments from LINE (string and character literals are kept), carrying an open /* across lines.
std::string withoutComments(const std::string& line, bool& in_block_comment) {
  std::string code;
  for (size_t i = 0; i < line.size(); ++i) {
    if (in_block_comment) {
      if (line.compare(i, 2, "*/") == 0) {
        in_block_comment = false;
        ++i;
      }
      continue;
    }
    if (line.compare(i, 2, "//") == 0) break;
    if (line.compare(i, 2, "/*") == 0) {
      in_block_comment = true;
      ++i;
      code += ' ';
      continue;
    }
    const char c = line[i];
    code += c;
    if (c == '"' || c == '\'') {
      // copy the literal through its closing quote, so a "*/" or "//" inside it is not taken for a comment
      for (++i; i < line.size(); ++i) {
        code += line[i];
        if (line[i] == '\\' && i + 1 < line.size()) {
          code += line[++i];
        } else if (line[i] == c) {
          break;
        }
      }
    }
  }
  return code;
}

// The include at POS (at '<' or '"'), with its delimiters; "" if it does not close on this line.
std::string delimitedInclude(const std::string& code, size_t pos) {
  if (pos >= code.size() || (code[pos] != '<' && code[pos] != '"')) return "";
  const char close = code[pos] == '<' ? '>' : '"';
  const size_t end = code.find(close, pos + 1);
  if (end == std::string::npos) return "";
  return code.substr(pos, end - pos + 1);
}

// Every include named on one comment-free line: `#include X`, `#include_next X`, `__has_include(X)`.
std::vector<std::string> includesOnLine(const std::string& code) {
  std::vector<std::string> found;
  size_t i = code.find_first_not_of(" \t");
  if (i != std::string::npos && code[i] == '#') {
    i = code.find_first_not_of(" \t", i + 1);
    if (i != std::string::npos && code.compare(i, 7, "include") == 0) {
      i += 7;
      if (code.compare(i, 5, "_next") == 0) i += 5;
      i = code.find_first_not_of(" \t", i);
      const std::string include = i == std::string::npos ? "" : delimitedInclude(code, i);
      if (!include.empty()) found.push_back(include);
    }
  }
  for (size_t at = code.find("__has_include"); at != std::string::npos; at = code.find("__has_include", at + 1)) {
    size_t j = code.find_first_not_of(" \t", at + 13);
    if (j == std::string::npos || code[j] != '(') continue;
    j = code.find_first_not_of(" \t", j + 1);
    const std::string include = j == std::string::npos ? "" : delimitedInclude(code, j);
    if (!include.empty()) found.push_back(include);
  }
  return found;
}

bool isWindowOrGpuHeader(const std::string& path) {
  static const std::set<std::string> kFolders = {"gl",   "gles", "gles2", "gles3", "opengl", "glfw",
                                                 "glad", "glew", "epoxy", "glm",   "imgui",  "backends"};
  static const std::set<std::string> kFiles = {"glew.h", "glad.h", "glfw3.h", "glfw3native.h", "glcorearb.h"};
  const std::string lower = lowerCase(path);
  const size_t slash = lower.find('/');
  const std::string first = slash == std::string::npos ? "" : lower.substr(0, slash);
  const std::string base = lower.substr(lower.rfind('/') == std::string::npos ? 0 : lower.rfind('/') + 1);
  return kFolders.count(first) > 0 || kFiles.count(base) > 0 || base.rfind("imgui", 0) == 0;
}

std::string firstFolder(const std::string& path) {
  const size_t slash = path.find('/');
  return slash == std::string::npos ? "" : path.substr(0, slash);
}

struct Scan {
  fs::path root;
  std::set<std::string> app_headers;    // file names of the headers under app/
  std::set<std::string> engine_headers; // file names of the headers under engine/
  std::vector<Violation> violations;

  // Does the bare name NAME exist as a file of LAYER (beside FILE, in LAYER/src or in LAYER/include)?
  bool layerHasFile(const std::string& layer, const fs::path& file, const std::string& name) const {
    std::error_code error;
    for (const fs::path& folder : {file.parent_path(), root / layer / "src", root / layer / "include"}) {
      if (fs::exists(folder / name, error)) return true;
    }
    return false;
  }

  // The reason INCLUDE (with delimiters) breaks the rules of LAYER ("solver" or "engine"), or "" if it does not.
  std::string reasonFor(const std::string& layer, const fs::path& file, const std::string& include) const {
    const std::string path = include.substr(1, include.size() - 2);
    const bool quoted = include.front() == '"';
    if (isWindowOrGpuHeader(path)) return layer + "/ " + kHeadlessReason;
    const std::string up_reason = layer == "solver" ? kSolverUpReason : kEngineAppReason;
    const std::string first = lowerCase(firstFolder(path));
    if (first == "render") return layer + "/ " + kHeadlessReason;
    if (first == "studio" || first == "cli" || first == "app") return up_reason;
    if (layer == "solver" && first == "engine") return up_reason;
    // a quoted path may climb out of the layer ("../../app/render/renderer.h")
    if (quoted) {
      const std::string resolved = relativeTo(root, file.parent_path() / path);
      if (resolved.rfind("app/render/", 0) == 0) return layer + "/ " + kHeadlessReason;
      if (resolved.rfind("app/", 0) == 0) return up_reason;
      if (layer == "solver" && resolved.rfind("engine/", 0) == 0) return up_reason;
    }
    // a bare name that only a higher layer has ("renderer.h" with app/render on the include path)
    if (path.find('/') == std::string::npos && !layerHasFile(layer, file, path)) {
      if (app_headers.count(path) > 0) return up_reason;
      if (layer == "solver" && engine_headers.count(path) > 0) return up_reason;
    }
    return "";
  }

  void scanFile(const std::string& layer, const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::string line;
    bool in_block_comment = false;
    for (int number = 1; std::getline(in, line); ++number) {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      const std::string code = withoutComments(line, in_block_comment);
      for (const std::string& include : includesOnLine(code)) {
        std::string reason = reasonFor(layer, file, include);
        if (!reason.empty()) violations.push_back({relativeTo(root, file), number, include, std::move(reason)});
      }
    }
  }

  void scanLayer(const std::string& layer) {
    std::error_code error;
    if (!fs::is_directory(root / layer, error)) return;
    std::vector<fs::path> files;
    for (auto it = fs::recursive_directory_iterator(root / layer, error);
         !error && it != fs::recursive_directory_iterator(); it.increment(error)) {
      if (it->is_regular_file(error) && isSourceFile(it->path())) files.push_back(it->path());
    }
    std::sort(files.begin(), files.end());
    for (const fs::path& file : files)
      scanFile(layer, file);
  }
};

} // namespace

std::vector<Violation> layeringViolations(const fs::path& root) {
  Scan scan;
  scan.root = root;
  scan.app_headers = headerNames(root / "app");
  scan.engine_headers = headerNames(root / "engine");
  scan.scanLayer("solver");
  scan.scanLayer("engine");
  std::stable_sort(scan.violations.begin(), scan.violations.end(), [](const Violation& a, const Violation& b) {
    return a.file != b.file ? a.file < b.file : a.line < b.line;
  });
  return scan.violations;
}

std::string describe(const Violation& violation) {
  return violation.file + ":" + std::to_string(violation.line) + ": #include " + violation.include + ": " +
         violation.reason;
}

} // namespace layering
