#pragma once
// Mask recovery files: the studio autosaves unsaved mask edits so a crash loses at most a few seconds of painting.
// A recovery file holds the region names and the float masks bit for bit (PNG export would round them to 16 bits),
// plus the project it belongs to:
//   "MBMASKR1", u32 path bytes + path, i32 width, height, regions, per region u32 name bytes + name,
//   regions * height * width float32 (MaskImage::data order), all in the host's byte order (little-endian on x86-64
//   and arm64; a file from a big-endian host is rejected by its sizes).
#include <filesystem>

#include "engine/core/status.h"
#include "engine/mask/mask_set.h"

namespace engine {

// Where the recovery file of `project` lives: <config_dir>/recovery/<16 hex digits>.masks, the digits being the
// 64-bit FNV-1a hash of the project's absolute, normal path (so two projects never share one file).
// @param[in] config_dir  configDirectory(); empty gives an empty path (no recovery)
std::filesystem::path maskRecoveryPath(const std::filesystem::path& config_dir, const std::filesystem::path& project);

// Writes `masks` to `file` atomically, creating its folder.
// @param[in] project  the project file the masks belong to (stored, checked on reading)
// @param[in] masks    #regions names and a width x height x #regions image (all >= 1)
// @return ok, or the write failure naming `file`
Status writeMaskRecovery(const std::filesystem::path& file, const std::filesystem::path& project, const MaskSet& masks);

// Reads a recovery file.
// @param[out] project  the project file it was written for
// @param[out] out      the masks, exactly as written
// @return ok, or a failure naming `file`: cannot open, not a recovery file, truncated, implausible sizes
//         (width or height outside [1, 16384], regions outside [1, 64]), bytes after the masks
Status readMaskRecovery(const std::filesystem::path& file, std::filesystem::path& project, MaskSet& out);

} // namespace engine
