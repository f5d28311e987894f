#include "engine/project/project.h"

#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "engine/io/atomic_file.h"
#include "engine/io/file_transaction.h"
#include "engine/io/input_file.h"
#include "engine/mask/region_influence.h"

namespace engine {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

// A readable name for a JSON value's type, for messages.
std::string typeName(const json& j) {
  switch (j.type()) {
  case json::value_t::null:
    return "null";
  case json::value_t::object:
    return "an object";
  case json::value_t::array:
    return "an array";
  case json::value_t::string:
    return "a string";
  case json::value_t::boolean:
    return "a boolean";
  case json::value_t::number_float:
    return "a number";
  case json::value_t::number_integer:
  case json::value_t::number_unsigned:
    return "an integer";
  default:
    return "a value";
  }
}

// Parses one field at a time and records the first problem with its key path ("rig.shapes[2].mesh: ...").
class Reader {
public:
  explicit Reader(fs::path dir) : dir_(std::move(dir)) {}
  std::vector<std::string> problems;

  void fail(const std::string& key, const std::string& what) { problems.push_back(key + ": " + what); }

  const json* field(const json& object, const std::string& name, const std::string& key, bool required) {
    if (!object.is_object()) return nullptr;
    auto it = object.find(name);
    if (it == object.end()) {
      if (required) fail(key, "is missing");
      return nullptr;
    }
    return &*it;
  }
  bool string(const json* j, const std::string& key, std::string& out) {
    if (!j) return false;
    if (!j->is_string()) {
      fail(key, "expected a string, got " + typeName(*j));
      return false;
    }
    out = j->get<std::string>();
    return true;
  }
  bool path(const json* j, const std::string& key, fs::path& out) {
    std::string text;
    if (!string(j, key, text)) return false;
    if (text.empty()) {
      fail(key, "is an empty path");
      return false;
    }
    out = (dir_ / fs::path(text)).lexically_normal();
    return true;
  }
  bool integer(const json* j, const std::string& key, int& out) {
    if (!j) return false;
    if (!j->is_number_integer()) {
      fail(key, "expected an integer, got " + typeName(*j));
      return false;
    }
    // an unsigned JSON integer above INT64_MAX (18446744073709551615) must not wrap to a negative frame
    const bool in_range = j->is_number_unsigned() ? j->get<uint64_t>() <= 1'000'000'000u
                                                  : j->get<int64_t>() >= 0 && j->get<int64_t>() <= 1'000'000'000;
    if (!in_range) {
      fail(key, "frame " + j->dump() + " is out of range (frames are 0-based)");
      return false;
    }
    out = static_cast<int>(j->get<int64_t>());
    return true;
  }
  bool number(const json* j, const std::string& key, double& out) {
    if (!j) return false;
    if (!j->is_number()) {
      fail(key, "expected a number, got " + typeName(*j));
      return false;
    }
    out = j->get<double>();
    return true;
  }
  bool stringList(const json* j, const std::string& key, std::vector<std::string>& out) {
    if (!j) return false;
    if (!j->is_array()) {
      fail(key, "expected an array of strings, got " + typeName(*j));
      return false;
    }
    out.clear();
    for (size_t i = 0; i < j->size(); ++i) {
      std::string s;
      if (!string(&(*j)[i], key + "[" + std::to_string(i) + "]", s)) return false;
      out.push_back(s);
    }
    return true;
  }
  void basisFrames(const json* j, const std::string& key, BasisFrames& out) {
    if (!j) return;
    if (!j->is_object()) {
      fail(key, "expected an object {\"take\": ..., \"frame\": N} or {\"take\": ..., \"frames\": [first, last]}" +
                    std::string(key == "basis.neutral" ? "" : ", or \"rig\""));
      return;
    }
    path(field(*j, "take", key + ".take", true), key + ".take", out.take);
    const json* frame = field(*j, "frame", key + ".frame", false);
    const json* frames = field(*j, "frames", key + ".frames", false);
    if (frame && frames) {
      fail(key, "has both \"frame\" and \"frames\"; give one");
    } else if (frame) {
      if (integer(frame, key + ".frame", out.first)) out.last = out.first;
    } else if (frames) {
      if (!frames->is_array() || frames->size() != 2) {
        fail(key + ".frames", "expected [first, last]");
        return;
      }
      if (integer(&(*frames)[0], key + ".frames[0]", out.first) &&
          integer(&(*frames)[1], key + ".frames[1]", out.last) && out.last < out.first)
        fail(key + ".frames",
             "last frame " + std::to_string(out.last) + " is before first frame " + std::to_string(out.first));
    } else {
      fail(key, "needs \"frame\" or \"frames\"");
    }
  }

private:
  fs::path dir_;
};

void checkUnique(Reader& reader, const std::vector<std::string>& names, const std::string& key) {
  std::set<std::string> seen;
  for (size_t i = 0; i < names.size(); ++i) {
    if (names[i].empty()) reader.fail(key + "[" + std::to_string(i) + "]", "is an empty name");
    if (!seen.insert(names[i]).second)
      reader.fail(key + "[" + std::to_string(i) + "]", "\"" + names[i] + "\" is listed twice");
  }
}

void parseDocument(const json& root, Reader& r, Project& p) {
  if (!root.is_object()) {
    r.fail("(top level)", "expected a JSON object, got " + typeName(root));
    return;
  }
  std::string format;
  if (r.string(r.field(root, "format", "format", true), "format", format) && format != "mocapblend-project")
    r.fail("format", "expected \"mocapblend-project\", got \"" + format + "\"");
  if (const json* v = r.field(root, "version", "version", true)) {
    if (!v->is_number_integer())
      r.fail("version", "expected an integer, got " + typeName(*v));
    else if (!(v->is_number_unsigned() ? v->get<uint64_t>() == 1u : v->get<int64_t>() == 1)) // 4294967297 is not 1
      r.fail("version", "version " + v->dump() + " is not supported (this mocapblend reads version 1)");
  }

  // rig
  if (const json* rig = r.field(root, "rig", "rig", true)) {
    r.path(r.field(*rig, "neutral", "rig.neutral", true), "rig.neutral", p.rig.neutral);
    if (const json* shapes = r.field(*rig, "shapes", "rig.shapes", true)) {
      if (!shapes->is_array()) r.fail("rig.shapes", "expected an array, got " + typeName(*shapes));
      for (size_t i = 0; shapes->is_array() && i < shapes->size(); ++i) {
        const std::string key = "rig.shapes[" + std::to_string(i) + "]";
        const json& s = (*shapes)[i];
        RigShapeSource source;
        r.string(r.field(s, "name", key + ".name", true), key + ".name", source.name);
        if (const json* mesh = r.field(s, "mesh", key + ".mesh", true)) {
          if (mesh->is_array()) {
            if (mesh->empty()) r.fail(key + ".mesh", "is an empty list");
            for (size_t m = 0; m < mesh->size(); ++m) {
              fs::path path;
              if (r.path(&(*mesh)[m], key + ".mesh[" + std::to_string(m) + "]", path)) source.meshes.push_back(path);
            }
          } else {
            fs::path path;
            if (r.path(mesh, key + ".mesh", path)) source.meshes.push_back(path);
          }
        }
        p.rig.shapes.push_back(source);
      }
      if (shapes->is_array() && shapes->empty()) r.fail("rig.shapes", "lists no shapes");
    }
    if (const json* materials = r.field(*rig, "mask_materials", "rig.mask_materials", false))
      r.stringList(materials, "rig.mask_materials", p.rig.mask_materials);
  }
  std::vector<std::string> shape_names;
  for (const auto& s : p.rig.shapes)
    shape_names.push_back(s.name);
  checkUnique(r, shape_names, "rig.shapes (names)");

  // markers
  if (const json* markers = r.field(root, "markers", "markers", true)) {
    r.stringList(r.field(*markers, "face", "markers.face", true), "markers.face", p.face_markers);
    if (const json* head = r.field(*markers, "head", "markers.head", false))
      r.stringList(head, "markers.head", p.head_markers);
    if (const json* uv = r.field(*markers, "uv", "markers.uv", false)) {
      if (!uv->is_object()) r.fail("markers.uv", "expected an object of marker: [u, v], got " + typeName(*uv));
      for (auto it = uv->begin(); uv->is_object() && it != uv->end(); ++it) {
        const std::string key = "markers.uv." + it.key();
        const json& value = it.value();
        if (!value.is_array() || value.size() != 2 || !value[0].is_number() || !value[1].is_number()) {
          r.fail(key, "expected [u, v]");
          continue;
        }
        p.marker_uv[it.key()] = Eigen::Vector2d(value[0].get<double>(), value[1].get<double>());
      }
    }
  }

  // basis: "shapes" may be missing or incomplete (the project is then set up with suggest-basis or the studio);
  // "rig" takes a pose from the rig, for one shape or (as the whole value) for every shape
  if (const json* basis = r.field(root, "basis", "basis", true)) {
    r.basisFrames(r.field(*basis, "neutral", "basis.neutral", true), "basis.neutral", p.basis_neutral);
    if (const json* shapes = r.field(*basis, "shapes", "basis.shapes", false)) {
      if (shapes->is_string() && shapes->get<std::string>() == "rig") {
        for (const auto& s : p.rig.shapes)
          p.basis_shapes[s.name] = BasisFrames::rig();
      } else if (!shapes->is_object()) {
        r.fail("basis.shapes",
               "expected \"rig\" or an object of shape: {take, frame} or \"rig\", got " + typeName(*shapes));
      }
      for (auto it = shapes->begin(); shapes->is_object() && it != shapes->end(); ++it) {
        BasisFrames frames;
        if (it.value().is_string() && it.value().get<std::string>() == "rig")
          frames = BasisFrames::rig();
        else
          r.basisFrames(&it.value(), "basis.shapes." + it.key(), frames);
        p.basis_shapes[it.key()] = frames;
      }
    }
  }

  // masks
  if (const json* masks = r.field(root, "masks", "masks", false)) {
    if (!masks->is_array()) r.fail("masks", "expected an array of {name, image}, got " + typeName(*masks));
    for (size_t i = 0; masks->is_array() && i < masks->size(); ++i) {
      const std::string key = "masks[" + std::to_string(i) + "]";
      MaskSource source;
      r.string(r.field((*masks)[i], "name", key + ".name", true), key + ".name", source.region);
      r.path(r.field((*masks)[i], "image", key + ".image", true), key + ".image", source.path);
      if (const json* include = r.field((*masks)[i], "include", key + ".include", false))
        r.stringList(include, key + ".include", source.include_shapes);
      if (const json* exclude = r.field((*masks)[i], "exclude", key + ".exclude", false))
        r.stringList(exclude, key + ".exclude", source.exclude_shapes);
      p.masks.push_back(source);
    }
  }

  // solver
  if (const json* s = r.field(root, "solver", "solver", false)) {
    std::string text;
    if (r.string(r.field(*s, "mode", "solver.mode", false), "solver.mode", text) && !parseSolveMode(text, p.mode))
      r.fail("solver.mode", "expected \"localized\" or \"global\", got \"" + text + "\"");
    if (r.string(r.field(*s, "constraint", "solver.constraint", false), "solver.constraint", text) &&
        !solver::parseConstraint(text, p.solver.constraint))
      r.fail("solver.constraint", "expected \"simplex\" or \"box\", got \"" + text + "\"");
    // Files written before regularization had a scale give damping and smoothing in mm^2: without the key the numbers
    // keep that meaning (and the defaults of that time, 0), so nothing changes silently.
    p.solver.regularization = solver::Regularization::absolute;
    p.solver.damping = 0.0;
    p.solver.smoothing = 0.0;
    if (r.string(r.field(*s, "regularization", "solver.regularization", false), "solver.regularization", text)) {
      if (!solver::parseRegularization(text, p.solver.regularization))
        r.fail("solver.regularization", "expected \"relative\" or \"absolute\", got \"" + text + "\"");
      else if (p.solver.regularization == solver::Regularization::relative) {
        // the relative defaults, overridden below by the numbers given
        p.solver.damping = defaultSolverSettings().damping;
        p.solver.smoothing = defaultSolverSettings().smoothing;
      }
    }
    r.number(r.field(*s, "damping", "solver.damping", false), "solver.damping", p.solver.damping);
    r.number(r.field(*s, "smoothing", "solver.smoothing", false), "solver.smoothing", p.solver.smoothing);
    r.number(r.field(*s, "min_influence", "solver.min_influence", false), "solver.min_influence", p.min_influence);
  } else {
    p.solver.regularization = solver::Regularization::absolute;
    p.solver.damping = 0.0;
    p.solver.smoothing = 0.0;
  }

  // takes
  if (const json* takes = r.field(root, "takes", "takes", false)) {
    if (!takes->is_array()) r.fail("takes", "expected an array of paths, got " + typeName(*takes));
    for (size_t i = 0; takes->is_array() && i < takes->size(); ++i) {
      fs::path path;
      if (r.path(&(*takes)[i], "takes[" + std::to_string(i) + "]", path)) p.takes.push_back(path);
    }
  }
}

// parseDocument, with any json exception a get<> could still raise turned into a problem (the engine never throws).
void parseDocumentSafely(const json& root, Reader& r, Project& p) {
  try {
    parseDocument(root, r, p);
  } catch (const json::exception& e) {
    r.fail("(document)", std::string("unexpected JSON value: ") + e.what());
  }
}

} // namespace

solver::Settings defaultSolverSettings() {
  solver::Settings settings;
  settings.regularization = solver::Regularization::relative;
  // On the AnimFace takes (docs/RESULTS.md): smoothing 1 (each frame moves halfway from the previous weights to the
  // data's) takes a quarter to a third off the localized curves' jitter with a lag of about a frame and lowers no held
  // pose by more than 1%; damping lowers every weight by 1/(1 + damping), so it stays 0.
  settings.damping = 0.0;
  settings.smoothing = 1.0;
  return settings;
}

namespace {

// The rules that relate fields to each other.
void checkRules(const Project& p, std::vector<std::string>& problems) {
  auto fail = [&](const std::string& key, const std::string& what) { problems.push_back(key + ": " + what); };
  std::set<std::string> face(p.face_markers.begin(), p.face_markers.end());
  if (p.face_markers.empty()) fail("markers.face", "lists no face markers");
  {
    Reader unique_check{fs::path()};
    checkUnique(unique_check, p.face_markers, "markers.face");
    checkUnique(unique_check, p.head_markers, "markers.head");
    for (auto& problem : unique_check.problems)
      problems.push_back(problem);
  }
  if (!p.head_markers.empty() && p.head_markers.size() < 3)
    fail("markers.head",
         "lists " + std::to_string(p.head_markers.size()) + " head markers; stabilization needs none or at least 3");
  for (const auto& h : p.head_markers)
    if (face.count(h)) fail("markers.head", "\"" + h + "\" is also a face marker");
  for (const auto& [name, uv] : p.marker_uv) {
    if (!face.count(name)) fail("markers.uv." + name, "is not a face marker");
    if (!(uv.x() >= 0.0 && uv.x() <= 1.0 && uv.y() >= 0.0 && uv.y() <= 1.0))
      fail("markers.uv." + name,
           "UV (" + std::to_string(uv.x()) + ", " + std::to_string(uv.y()) + ") is outside [0,1]^2");
  }
  for (const auto& [name, frames] : p.basis_shapes) {
    bool known = false;
    for (const auto& s : p.rig.shapes)
      known = known || s.name == name;
    if (!known) fail("basis.shapes." + name, "is not a rig shape");
  }
  std::vector<std::string> regions;
  for (const auto& m : p.masks)
    regions.push_back(m.region);
  {
    Reader unique_check{fs::path()};
    checkUnique(unique_check, regions, "masks (names)");
    for (auto& problem : unique_check.problems)
      problems.push_back(problem);
  }
  if (p.mode == SolveMode::localized && p.masks.empty()) fail("masks", "mode \"localized\" needs at least one mask");
  for (const auto& problem : solver::validateSettings(p.solver))
    fail("solver", problem);
  if (!(p.min_influence >= 0.0 && p.min_influence <= 1.0))
    fail("solver.min_influence", "must be in [0, 1], got " + std::to_string(p.min_influence));
  std::vector<std::string> shape_names;
  for (const auto& s : p.rig.shapes)
    shape_names.push_back(s.name);
  if (Status s = checkRegionShapeLists(p.masks, shape_names, ""); !s) problems.push_back(s.message);
}

// Where writeProject writes: the project's folder, and the paths the document as read spelled absolute.
struct ProjectFolder {
  fs::path dir;
  std::set<fs::path> absolute; // lexically normal
};

// Every absolute path among the document's strings (any key: what is not a path never matches a project path).
void collectAbsolutePaths(const json& j, std::set<fs::path>& out) {
  if (j.is_string()) {
    const fs::path path(j.get<std::string>());
    if (path.is_absolute()) out.insert(path.lexically_normal());
  }
  if (j.is_structured())
    for (const auto& child : j)
      collectAbsolutePaths(child, out);
}

// The path as written: absolute if the document as read had it absolute, else relative to the project's folder,
// lexically: a symlinked rig or take path stays the link's path, not its target's (fs::relative would resolve
// symlinks). `dir.dir` is absolute and normalized (writeProject); a relative `path` (one the studio added) is taken
// relative to the working folder, as fs::relative did.
std::string relativePath(const fs::path& path, const ProjectFolder& dir) {
  if (dir.absolute.count(path.lexically_normal())) return path.generic_string();
  std::error_code ec;
  const fs::path absolute = fs::absolute(path, ec);
  const fs::path rel = (ec ? path : absolute).lexically_normal().lexically_relative(dir.dir);
  if (rel.empty()) return path.generic_string();
  return rel.generic_string();
}
constexpr uintmax_t kMaxProjectBytes = uintmax_t(64) << 20;
constexpr int kMaxJsonDepth = 64;

// The nesting depth of `text`'s arrays and objects, scanned without parsing; the line where it first passes
// `limit`, or 0 when it stays within it. Bounds the recursion of json::dump when unknown keys are saved back.
int64_t lineBeyondDepth(const std::string& text, int limit) {
  int depth = 0;
  int64_t line = 1;
  bool in_string = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') ++line;
    if (in_string) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > limit) return line;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return 0;
}

// Reads the project file into `text` after checking it is a regular file (not a folder, not a FIFO) within the
// size limit and nested at most kMaxJsonDepth deep, then parses it. Any nlohmann exception (parse_error, and
// out_of_range for a number like 1e400 or a 400-digit integer) becomes the returned message.
std::string loadJson(const fs::path& path, std::string& text, json& root) {
  const InputFile input = inputFile(path);
  if (!input.error.empty()) return input.error;
  if (input.size > kMaxProjectBytes)
    return "the file is " + std::to_string(input.size) + " bytes; a project file is at most " +
           std::to_string(kMaxProjectBytes) + " bytes (64 MiB)";
  std::ifstream in(path, std::ios::binary);
  if (!in) return "cannot open for reading: " + systemReason();
  std::stringstream buffer;
  buffer << in.rdbuf();
  text = buffer.str();
  if (text.size() > kMaxProjectBytes) return "the file grew past 64 MiB while it was read";
  if (const int64_t line = lineBeyondDepth(text, kMaxJsonDepth))
    return "line " + std::to_string(line) + ": arrays and objects nest more than " + std::to_string(kMaxJsonDepth) +
           " levels deep (the most a project file may nest)";
  try {
    root = json::parse(text);
  } catch (const json::exception& e) {
    // nlohmann's message names the line and column ("parse error at line 3, column 7: ...")
    std::string what = e.what();
    const auto pos = what.find("parse error");
    if (pos != std::string::npos) return "not valid JSON: " + what.substr(pos);
    const auto number = what.find("number overflow");
    if (number != std::string::npos) return "not a usable JSON number: " + what.substr(number) + " (out of range)";
    return "not valid JSON: " + what;
  }
  return "";
}

json basisJson(const BasisFrames& frames, const ProjectFolder& dir) {
  if (frames.from_rig) return "rig";
  json j = {{"take", relativePath(frames.take, dir)}};
  if (frames.first == frames.last)
    j["frame"] = frames.first;
  else
    j["frames"] = {frames.first, frames.last};
  return j;
}

} // namespace

const char* solveModeName(SolveMode mode) {
  return mode == SolveMode::localized ? "localized" : "global";
}

bool parseSolveMode(const std::string& text, SolveMode& out) {
  if (text == "localized")
    out = SolveMode::localized;
  else if (text == "global")
    out = SolveMode::global;
  else
    return false;
  return true;
}

std::vector<std::string> Project::shapesWithoutPose() const {
  std::vector<std::string> missing;
  for (const auto& s : rig.shapes)
    if (!basis_shapes.count(s.name)) missing.push_back(s.name);
  return missing;
}

bool Project::anyPoseFromRig() const {
  for (const auto& [name, frames] : basis_shapes)
    if (frames.from_rig) return true;
  return false;
}

bool Project::faceMarkerUvs(std::vector<Eigen::Vector2d>& out, std::string* missing) const {
  out.clear();
  for (const auto& name : face_markers) {
    auto it = marker_uv.find(name);
    if (it == marker_uv.end()) {
      if (missing) *missing = name;
      return false;
    }
    out.push_back(it->second);
  }
  return true;
}

std::vector<std::string> projectProblems(const std::filesystem::path& path) {
  std::string text;
  json root;
  if (std::string problem = loadJson(path, text, root); !problem.empty()) return {problem};
  Project scratch;
  scratch.file = fs::absolute(path).lexically_normal();
  Reader reader(scratch.file.parent_path());
  parseDocumentSafely(root, reader, scratch);
  std::vector<std::string> problems = reader.problems;
  checkRules(scratch, problems);
  for (const auto& name : scratch.shapesWithoutPose())
    problems.push_back("basis.shapes: rig shape \"" + name +
                       "\" has no pose (find one with `mocapblend suggest-basis`, or give it \"rig\")");
  return problems;
}

Status readProject(const std::filesystem::path& path, Project& out) {
  // a save that was killed after its commit point (project and masks, FileTransaction) is completed first
  {
    std::error_code ec;
    const fs::path folder = fs::absolute(path, ec).parent_path();
    if (!ec) recoverFolder(folder);
  }
  Project p;
  json root;
  if (std::string problem = loadJson(path, p.document, root); !problem.empty())
    return Status::failure(path.string(), problem);
  p.file = fs::absolute(path).lexically_normal();
  Reader reader(p.file.parent_path());
  parseDocumentSafely(root, reader, p);
  if (!reader.problems.empty()) return Status::failure(path.string(), reader.problems.front());
  std::vector<std::string> problems;
  checkRules(p, problems);
  if (!problems.empty()) return Status::failure(path.string(), problems.front());
  out = std::move(p);
  return Status::success();
}

Status writeProject(const std::filesystem::path& path, Project& project, const std::filesystem::path& write_to) {
  const fs::path target = fs::absolute(path).lexically_normal();
  json root = json::object();
  if (!project.document.empty()) {
    try {
      root = json::parse(project.document);
    } catch (const json::exception&) {
      root = json::object();
    }
    if (!root.is_object()) root = json::object();
  }
  ProjectFolder dir{target.parent_path(), {}};
  collectAbsolutePaths(root, dir.absolute);
  root["format"] = "mocapblend-project";
  root["version"] = 1;

  // rig, keeping unknown keys inside each object
  json& rig = root["rig"];
  if (!rig.is_object()) rig = json::object();
  rig["neutral"] = relativePath(project.rig.neutral, dir);
  json shapes = json::array();
  for (const auto& s : project.rig.shapes) {
    json shape = {{"name", s.name}};
    if (s.meshes.size() == 1) {
      shape["mesh"] = relativePath(s.meshes[0], dir);
    } else {
      shape["mesh"] = json::array();
      for (const auto& m : s.meshes)
        shape["mesh"].push_back(relativePath(m, dir));
    }
    shapes.push_back(shape);
  }
  rig["shapes"] = shapes;
  if (!project.rig.mask_materials.empty())
    rig["mask_materials"] = project.rig.mask_materials;
  else
    rig.erase("mask_materials");

  json& markers = root["markers"];
  if (!markers.is_object()) markers = json::object();
  markers["face"] = project.face_markers;
  markers["head"] = project.head_markers;
  json uv = json::object();
  for (const auto& name : project.face_markers) {
    auto it = project.marker_uv.find(name);
    if (it != project.marker_uv.end()) uv[name] = {it->second.x(), it->second.y()};
  }
  markers["uv"] = uv;

  json& basis = root["basis"];
  if (!basis.is_object()) basis = json::object();
  basis["neutral"] = basisJson(project.basis_neutral, dir);
  json basis_shapes = json::object();
  bool all_rig = !project.rig.shapes.empty();
  for (const auto& s : project.rig.shapes) {
    auto it = project.basis_shapes.find(s.name);
    all_rig = all_rig && it != project.basis_shapes.end() && it->second.from_rig;
    if (it != project.basis_shapes.end()) basis_shapes[s.name] = basisJson(it->second, dir);
  }
  basis["shapes"] = all_rig ? json("rig") : basis_shapes;

  json masks = json::array();
  for (const auto& m : project.masks) {
    json entry = {{"name", m.region}, {"image", relativePath(m.path, dir)}};
    if (!m.include_shapes.empty()) entry["include"] = m.include_shapes;
    if (!m.exclude_shapes.empty()) entry["exclude"] = m.exclude_shapes;
    masks.push_back(std::move(entry));
  }
  root["masks"] = masks;

  json& s = root["solver"];
  if (!s.is_object()) s = json::object();
  s["mode"] = solveModeName(project.mode);
  s["constraint"] = solver::constraintName(project.solver.constraint);
  s["regularization"] = solver::regularizationName(project.solver.regularization);
  s["damping"] = project.solver.damping;
  s["smoothing"] = project.solver.smoothing;
  s["min_influence"] = project.min_influence;

  json takes = json::array();
  for (const auto& t : project.takes)
    takes.push_back(relativePath(t, dir));
  root["takes"] = takes;

  std::string text;
  try {
    text = root.dump(2) + "\n";
  } catch (const json::exception& e) {
    // type_error.316: a path or name that is not UTF-8 (a folder with a Latin-1 name, reached from --out elsewhere)
    return Status::failure(target.string(), std::string("cannot save: a path or name is not valid UTF-8, and JSON "
                                                        "holds UTF-8 only (") +
                                                e.what() + ")");
  }
  Status status = writeFileAtomically(write_to.empty() ? target : write_to, [&](std::ostream& out) {
    out << text;
    return std::string();
  });
  if (!status) {
    status.file = target.string();
    return status;
  }
  project.file = target;
  project.document = text;
  return Status::success();
}

} // namespace engine
