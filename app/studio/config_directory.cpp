#include "config_directory.h"

#include <cstdlib>

namespace studio {

std::filesystem::path configDirectory() {
  // The XDG spec says a relative XDG_CONFIG_HOME is invalid and must be ignored.
  const char* xdg = std::getenv("XDG_CONFIG_HOME");
  if (xdg != nullptr && xdg[0] != '\0' && std::filesystem::path(xdg).is_absolute())
    return std::filesystem::path(xdg) / "mocapblend";
  const char* home = std::getenv("HOME");
  if (home != nullptr && home[0] != '\0') return std::filesystem::path(home) / ".config" / "mocapblend";
  return {};
}

} // namespace studio
