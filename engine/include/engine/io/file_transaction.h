#pragma once
// FileTransaction: writing a set of files (a mask set, a rig export, a project and its masks, a batch's outputs)
// all or nothing, even across kill -9. The protocol (docs/RELIABILITY.md, "Multi-file writes"):
//   1. every file is written into a hidden staging folder `.mocapblend-staging-<pid>-<n>` (in the root folder, or
//      in the target's own folder when that is on another file system), then fsynced;
//   2. commit() checks every target (a target that is a folder fails here, before anything changed), writes the
//      list of moves to `JOURNAL` in the root's staging folder and renames it into place: that rename is the
//      commit point;
//   3. the staged files are renamed over their targets, the folders fsynced and the staging folders removed.
// A process killed before the commit point leaves only a staging folder, which the next run removes (roll back);
// killed after it, the journal is complete and the next run finishes the renames (roll forward). Every mocapblend
// reader and writer of a folder calls recoverFolder() first, so what it reads is the old set or the new one.
#include <filesystem>
#include <string>
#include <vector>

#include "engine/core/status.h"

namespace engine {

class FileTransaction {
public:
  FileTransaction() = default;
  // Without a successful commit(): removes the staging folders and the folders begin()/stage() created.
  ~FileTransaction();
  FileTransaction(const FileTransaction&) = delete;
  FileTransaction& operator=(const FileTransaction&) = delete;

  // Starts a transaction whose journal lives in `root` (created with its parents if missing; removed again if the
  // transaction does not commit). Recovers what earlier killed runs left in `root` first.
  // @return ok, or a failure naming `root` (cannot create it, it is a file, no staging folder).
  Status begin(const std::filesystem::path& root);

  // Where to write the new content of `target` (any path; its folder is created if missing). Files written beside
  // the returned path (a .gltf's .bin) are moved beside `target` too. Call only after a successful begin().
  // @return the staging path, or an empty path if the target's folder cannot be created or staged in
  //         (then commit() fails naming it).
  std::filesystem::path stage(const std::filesystem::path& target);

  // Makes every staged file durable and moves them over their targets at once (see the protocol above).
  // @return ok, or a failure naming the file; before the commit point nothing changed, after it (a rename failing
  //         on a target that passed the checks) the journal stays for the next run to finish.
  Status commit();

private:
  struct Entry {
    std::filesystem::path target, slot; // slot: a folder of its own in a staging folder
  };
  std::filesystem::path root_, primary_;
  std::vector<std::filesystem::path> secondaries_, created_;
  std::vector<Entry> entries_;
  std::string stage_error_;
  bool committed_ = false;
  void rollBack();
};

// Finishes or undoes what killed mocapblend runs left in `folder`: a staging folder of a dead process is rolled
// forward if its journal is complete, removed otherwise, and `*.tmp-<pid>` files of dead processes are removed.
// Staging folders and files of live processes are left alone. Never fails (a read-only folder is left as it is).
void recoverFolder(const std::filesystem::path& folder);

// Flushes `path` (a file or a folder) to disk. @return ok, or a failure naming it.
Status syncPath(const std::filesystem::path& path);

// Test hook for the kill tests: sleeps MOCAPBLEND_TEST_SLOW_WRITE_MS milliseconds (if set) at each step of a write.
void testWriteDelay();

// Test hook: SIGKILLs the process at commit step `point` ("before-journal", "after-journal", "after-first-rename")
// when MOCAPBLEND_TEST_CRASH names it.
void testCrashPoint(const char* point);

} // namespace engine
