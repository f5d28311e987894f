#include "engine/io/file_transaction.h"

#include <atomic>
#include <cassert>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <fcntl.h>
#include <fstream>
#include <iterator>
#include <mutex>
#include <set>
#include <sstream>
#include <sys/stat.h>
#include <thread>
#include <unistd.h>

#include "engine/io/atomic_file.h"
#include "engine/io/input_file.h"

namespace engine {
namespace fs = std::filesystem;
namespace {

constexpr const char* kStagingPrefix = ".mocapblend-staging-";
constexpr const char* kJournal = "JOURNAL";
constexpr const char* kPrimary =
    "PRIMARY"; // in a secondary staging folder: the path of its transaction's journal folder

// staging folders of this process that are in use (a stale one of an earlier process with the same pid is not)
std::mutex& registryMutex() {
  static std::mutex m;
  return m;
}
std::set<std::string>& activeStaging() {
  static std::set<std::string> s;
  return s;
}

bool processAlive(long pid) {
  if (pid <= 0) return false;
  if (pid == ::getpid()) return true;
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

// The pid in ".mocapblend-staging-<pid>-<n>" or "<name>.tmp-<pid>", or -1.
long pidAfter(const std::string& text) {
  if (text.empty() || text.size() > 12) return -1;
  long pid = 0;
  for (char c : text) {
    if (c < '0' || c > '9') return -1;
    pid = pid * 10 + (c - '0');
  }
  return pid;
}

bool stale(const fs::path& staging, long pid) {
  if (pid == ::getpid()) {
    std::lock_guard<std::mutex> lock(registryMutex());
    return !activeStaging().count(staging.string());
  }
  return !processAlive(pid);
}

// Length-prefixed paths, so names with tabs, newlines or bytes that are not UTF-8 survive.
void putPath(std::ostream& out, const fs::path& p) {
  const std::string& s = p.native();
  out << s.size() << ':' << s;
}
bool getPath(std::istream& in, fs::path& p) {
  size_t n = 0;
  char colon = 0;
  if (!(in >> n) || !in.get(colon) || colon != ':' || n > 65536) return false;
  std::string s(n, '\0');
  if (!in.read(s.data(), static_cast<std::streamsize>(n))) return false;
  p = s;
  return true;
}

// Rolls a dead transaction's journal forward: the moves not done yet are done, then its staging folders go.
void rollForward(const fs::path& primary) {
  std::ifstream file(primary / kJournal, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  const std::string head = "mocapblend-journal 1\n", tail = "end\n";
  // cannot happen (the journal is renamed into place whole), but a torn journal must not move anything
  if (text.size() < head.size() + tail.size() || text.compare(0, head.size(), head) != 0 ||
      text.compare(text.size() - tail.size(), tail.size(), tail) != 0)
    return;
  std::istringstream in(text.substr(head.size(), text.size() - head.size() - tail.size()));
  std::vector<std::pair<fs::path, fs::path>> moves;
  std::set<fs::path> folders;
  fs::path staged, target;
  while (getPath(in, staged) && getPath(in, target)) {
    moves.emplace_back(staged, target);
    in.get(); // '\n'
  }
  std::error_code ec;
  for (const auto& [from, to] : moves) {
    if (fs::exists(fs::symlink_status(from, ec))) fs::rename(from, to, ec);
    folders.insert(to.parent_path());
  }
  for (const auto& f : folders)
    (void)syncPath(f);
  for (const auto& [from, to] : moves)
    if (from.parent_path().parent_path() != primary) fs::remove_all(from.parent_path().parent_path(), ec);
  fs::remove_all(primary, ec);
}

void recoverStaging(const fs::path& staging) {
  std::error_code ec;
  if (fs::exists(staging / kJournal, ec)) return rollForward(staging);
  // a secondary: its transaction's primary decides (rolled forward there, or gone and then this one is garbage)
  if (std::ifstream in(staging / kPrimary, std::ios::binary); in) {
    fs::path primary;
    if (getPath(in, primary) && fs::is_directory(primary, ec) && fs::exists(primary / kJournal, ec)) {
      rollForward(primary);
      return;
    }
  }
  fs::remove_all(staging, ec);
}

Status writeSmallFile(const fs::path& path, const std::string& text) {
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out) return Status::failure(path.string(), "cannot open for writing: " + systemReason());
    out << text;
    out.close();
    if (!out) return Status::failure(path.string(), writeFailure());
  }
  return syncPath(path);
}

} // namespace

void testCrashPoint(const char* point) {
  const char* at = std::getenv("MOCAPBLEND_TEST_CRASH");
  if (at && std::string(at) == point) ::raise(SIGKILL);
}

void testWriteDelay() {
  static const long ms = [] {
    const char* v = std::getenv("MOCAPBLEND_TEST_SLOW_WRITE_MS");
    return v ? std::atol(v) : 0L;
  }();
  if (ms > 0) std::this_thread::sleep_for(std::chrono::milliseconds(ms));
}

Status syncPath(const fs::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return Status::failure(path.string(), "cannot open to flush it to disk: " + systemReason());
  const int r = ::fsync(fd);
  const std::string reason = r != 0 ? systemReason() : std::string();
  ::close(fd);
  // EINVAL: a file system that cannot sync folders; the data itself was synced
  if (r != 0 && reason.find("Invalid argument") == std::string::npos)
    return Status::failure(path.string(), "cannot flush to disk: " + reason);
  return Status::success();
}

void recoverFolder(const fs::path& folder_in) {
  const fs::path folder = folder_in.empty() ? fs::path(".") : folder_in;
  std::error_code ec;
  std::vector<fs::path> staging, temporaries;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(kStagingPrefix, 0) == 0) {
      const std::string rest = name.substr(std::string(kStagingPrefix).size());
      const long pid = pidAfter(rest.substr(0, rest.find('-')));
      if (pid > 0 && stale(it->path(), pid)) staging.push_back(it->path());
    } else if (const size_t at = name.rfind(".tmp-"); at != std::string::npos && at > 0) {
      const long pid = pidAfter(name.substr(at + 5));
      if (pid > 0 && pid != ::getpid() && !processAlive(pid)) temporaries.push_back(it->path());
    }
  }
  for (const auto& s : staging)
    recoverStaging(s);
  for (const auto& t : temporaries)
    if (fs::is_regular_file(fs::symlink_status(t, ec))) fs::remove(t, ec);
}

FileTransaction::~FileTransaction() {
  if (!committed_) rollBack();
}

void FileTransaction::rollBack() {
  std::error_code ec;
  for (const auto& s : secondaries_)
    fs::remove_all(s, ec);
  if (!primary_.empty()) fs::remove_all(primary_, ec);
  {
    std::lock_guard<std::mutex> lock(registryMutex());
    for (const auto& s : secondaries_)
      activeStaging().erase(s.string());
    activeStaging().erase(primary_.string());
  }
  // folders this transaction made, innermost first, and only while empty: a failed export leaves no empty folder
  for (auto it = created_.rbegin(); it != created_.rend(); ++it)
    fs::remove(*it, ec);
  secondaries_.clear();
  primary_.clear();
  created_.clear();
  entries_.clear();
}

namespace {

// Creates `dir` and its missing parents, remembering each folder it made (outermost first) in `created`.
Status makeFolders(const fs::path& dir, std::vector<fs::path>& created) {
  std::error_code ec;
  if (dir.empty() || fs::is_directory(dir, ec)) return Status::success();
  if (fs::exists(dir, ec)) return Status::failure(dir.string(), "is not a folder");
  if (Status s = makeFolders(dir.parent_path(), created); !s) return s;
  if (!fs::create_directory(dir, ec) && !fs::is_directory(dir))
    return Status::failure(dir.string(), "cannot create the folder: " + (ec ? ec.message() : "exists"));
  created.push_back(dir);
  return Status::success();
}

Status makeStaging(const fs::path& folder, fs::path& staging) {
  static std::atomic<int> counter{0};
  std::error_code ec;
  for (int attempt = 0; attempt < 100; ++attempt) {
    staging = folder / (std::string(kStagingPrefix) + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    {
      std::lock_guard<std::mutex> lock(registryMutex());
      activeStaging().insert(staging.string());
    }
    if (fs::create_directory(staging, ec)) return Status::success();
    std::lock_guard<std::mutex> lock(registryMutex());
    activeStaging().erase(staging.string());
    if (ec) break;
  }
  return Status::failure(folder.string(), "cannot create a staging folder: " + (ec ? ec.message() : "exists"));
}

dev_t deviceOf(const fs::path& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0 ? st.st_dev : 0;
}

} // namespace

Status FileTransaction::begin(const fs::path& root_in) {
  assert(primary_.empty() && "begin() once per transaction");
  std::error_code ec;
  const fs::path root = fs::absolute(root_in.empty() ? fs::path(".") : root_in, ec).lexically_normal();
  if (ec) return Status::failure(root_in.string(), "cannot resolve the folder: " + ec.message());
  if (fs::exists(root, ec) && !fs::is_directory(root, ec)) return Status::failure(root_in.string(), "is not a folder");
  if (Status s = makeFolders(root, created_); !s) {
    s.file = root_in.string();
    rollBack();
    return s;
  }
  recoverFolder(root);
  if (Status s = makeStaging(root, primary_); !s) {
    primary_.clear();
    rollBack();
    return s;
  }
  root_ = root;
  return Status::success();
}

fs::path FileTransaction::stage(const fs::path& target_in) {
  assert(!primary_.empty() && "stage() after a successful begin()");
  std::error_code ec;
  fs::path target = fs::absolute(target_in, ec).lexically_normal();
  const fs::path folder = target.parent_path();
  if (Status s = makeFolders(folder, created_); !s) {
    if (stage_error_.empty()) stage_error_ = s.text();
    return {};
  }
  // a target on another file system (a mask on another disk) is staged beside it, so the rename stays atomic
  fs::path staging = primary_;
  if (deviceOf(folder) != deviceOf(root_)) {
    recoverFolder(folder);
    if (Status s = makeStaging(folder, staging); !s) {
      if (stage_error_.empty()) stage_error_ = s.text();
      return {};
    }
    std::ostringstream pointer;
    putPath(pointer, primary_);
    if (Status s = writeSmallFile(staging / kPrimary, pointer.str()); !s) {
      fs::remove_all(staging, ec);
      if (stage_error_.empty()) stage_error_ = s.text();
      return {};
    }
    secondaries_.push_back(staging);
  }
  const fs::path slot = staging / std::to_string(entries_.size());
  if (!fs::create_directory(slot, ec)) {
    if (stage_error_.empty()) stage_error_ = staging.string() + ": cannot create a staging folder: " + ec.message();
    return {};
  }
  entries_.push_back({target, slot});
  return slot / target.filename();
}

Status FileTransaction::commit() {
  assert(!primary_.empty() && !committed_ && "commit() once, after begin()");
  std::error_code ec;
  if (!stage_error_.empty()) {
    rollBack();
    return Status::failure("", stage_error_);
  }
  // 1. the moves: every file written into a slot goes beside its target; each is made durable
  std::vector<std::pair<fs::path, fs::path>> moves;
  std::set<fs::path> folders, staging_folders{primary_};
  for (const auto& e : entries_) {
    for (fs::directory_iterator it(e.slot, ec), end; !ec && it != end; it.increment(ec)) {
      const fs::path to = e.target.parent_path() / it->path().filename();
      // a target that is a folder (or a link to one) would fail half-way: refuse it before anything moves
      if (fs::is_directory(to, ec)) {
        const std::string name = to.string();
        rollBack();
        return Status::failure(name, "is a folder, not a file: nothing was replaced");
      }
      if (Status s = syncPath(it->path()); !s) {
        rollBack();
        return s;
      }
      moves.emplace_back(it->path(), to);
      folders.insert(to.parent_path());
      testWriteDelay();
    }
    staging_folders.insert(e.slot.parent_path());
  }
  for (const auto& s : staging_folders)
    for (fs::directory_iterator it(s, ec), end; !ec && it != end; it.increment(ec))
      if (it->is_directory()) (void)syncPath(it->path());
  for (const auto& s : staging_folders)
    if (Status st = syncPath(s); !st) {
      rollBack();
      return st;
    }
  // 2. the journal, written whole and renamed into place: the commit point
  std::ostringstream journal;
  journal << "mocapblend-journal 1\n";
  for (const auto& [from, to] : moves) {
    putPath(journal, from);
    putPath(journal, to);
    journal << '\n';
  }
  journal << "end\n";
  testCrashPoint("before-journal");
  if (Status s = writeSmallFile(primary_ / "JOURNAL.new", journal.str()); !s) {
    rollBack();
    return s;
  }
  testWriteDelay();
  fs::rename(primary_ / "JOURNAL.new", primary_ / kJournal, ec);
  if (ec) {
    const std::string where = primary_.string();
    rollBack();
    return Status::failure(where, "cannot commit the journal: " + ec.message());
  }
  if (Status s = syncPath(primary_); !s) {
    // the journal may or may not be on disk: either way the next run rolls forward or back consistently
    committed_ = true;
    return s;
  }
  committed_ = true;
  testCrashPoint("after-journal");
  // 3. the renames, then the staging folders go (the journal last)
  for (const auto& [from, to] : moves) {
    testWriteDelay();
    fs::rename(from, to, ec);
    testCrashPoint("after-first-rename");
    if (ec)
      return Status::failure(to.string(), "cannot move the file into place: " + ec.message() +
                                              " (the next run finishes the move from " + primary_.string() + ")");
  }
  for (const auto& f : folders)
    (void)syncPath(f);
  for (const auto& s : secondaries_)
    fs::remove_all(s, ec);
  fs::remove_all(primary_, ec);
  {
    std::lock_guard<std::mutex> lock(registryMutex());
    for (const auto& s : secondaries_)
      activeStaging().erase(s.string());
    activeStaging().erase(primary_.string());
  }
  return Status::success();
}

} // namespace engine
