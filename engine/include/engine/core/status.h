#pragma once
// Status: how an engine call that reads user data went. The engine never throws and never shows UI; it returns
// a Status and the app decides how to present it ("mocapblend: error: <file>: <message>").
#include <string>
#include <utility>

namespace engine {

struct Status {
  std::string file;    // the file the problem is in (may be empty for non-file input)
  std::string message; // what is wrong, naming the object, the index and the values; empty when ok

  bool ok() const { return message.empty(); }
  explicit operator bool() const { return ok(); }

  // "file: message", or just "message" when no file is involved.
  std::string text() const { return file.empty() ? message : file + ": " + message; }

  static Status success() { return {}; }
  static Status failure(std::string file_name, std::string what) { return {std::move(file_name), std::move(what)}; }
};

} // namespace engine
