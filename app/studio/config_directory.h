#pragma once
// The folder where mocapblend keeps per-user state (the recent projects list, mask recovery files), following the
// XDG base directory specification.
#include <filesystem>

namespace studio {

// $XDG_CONFIG_HOME/mocapblend when XDG_CONFIG_HOME is set to an absolute path, else $HOME/.config/mocapblend.
// The folder is not created here.
// @return the folder, or an empty path when neither variable gives one (per-user state is then not kept)
std::filesystem::path configDirectory();

} // namespace studio
