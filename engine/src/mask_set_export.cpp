#include "engine/mask/mask_set_export.h"

#include <cctype>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "engine/io/atomic_file.h"
#include "engine/io/file_transaction.h"
#include "engine/io/input_file.h"
#include "engine/io/mask_png_reader.h"
#include "engine/io/mask_png_writer.h"
#include "engine/mask/region_palette.h"

namespace engine {
namespace {

constexpr const char* kManifest = "masks.json";

// A file name for a region: safe characters only, unique without regard to case (for case-insensitive disks).
std::string imageName(const std::string& region, std::set<std::string>& taken) {
  std::string base;
  for (char c : region)
    base.push_back(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.' ? c : '_');
  if (base.empty() || base[0] == '.') base.insert(base.begin(), '_');
  std::string name = base + ".png";
  for (int n = 2;; ++n) {
    std::string key = name;
    for (auto& c : key)
      c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (key != kManifest && taken.insert(key).second) return name;
    name = base + "-" + std::to_string(n) + ".png";
  }
}

// Stages region number `index`'s PNG (plane `plane` of `image`, 16-bit) under a name of its own, and lists it in
// `result`.
Status stageRegion(FileTransaction& staged, const std::filesystem::path& dir, const std::string& region, int index,
                   const MaskImage& image, int plane, std::set<std::string>& taken, MaskSetManifest& result) {
  MaskSetRegion entry{region, imageName(region, taken), regionPaletteColour(index)};
  if (Status s = writeMaskPng16(staged.stage(dir / entry.image), image, plane); !s) {
    s.file = (dir / entry.image).string();
    return s;
  }
  result.regions.push_back(std::move(entry));
  return Status::success();
}

// Stages `dir`/masks.json describing `result`.
Status writeManifest(FileTransaction& staged, const std::filesystem::path& dir, const MaskSetManifest& result) {
  using nlohmann::json;
  json doc;
  doc["format"] = "mocapblend-masks";
  doc["version"] = 1;
  doc["width"] = result.width;
  doc["height"] = result.height;
  doc["bit_depth"] = 16;
  doc["uv_convention"] = {
      {"origin", "bottom-left"},
      {"v", "up"},
      {"png_row_0", "top (v = 1)"},
      {"texel_center", "texel (x, y), y counted from the top row, has UV ((x + 0.5) / width, 1 - (y + 0.5) / height)"}};
  doc["normalization"] =
      "the PNGs hold each region's raw mask (sample / 65535); a user normalizes per texel, m_k = raw_k / sum_j raw_j, "
      "and a texel where every region is 0 gets 1 / #regions";
  json regions = json::array();
  for (const auto& r : result.regions)
    regions.push_back({{"name", r.name}, {"image", r.image}, {"colour", r.colour}});
  doc["regions"] = std::move(regions);
  if (Status s = writeFileAtomically(staged.stage(dir / kManifest),
                                     [&](std::ostream& stream) -> std::string {
                                       stream << doc.dump(2, ' ', false, json::error_handler_t::replace) << '\n';
                                       return stream ? "" : writeFailure();
                                     });
      !s) {
    s.file = (dir / kManifest).string();
    return s;
  }
  return Status::success();
}

} // namespace

Status exportMaskSet(const std::vector<MaskSource>& masks, const std::filesystem::path& dir,
                     MaskSetManifest* manifest) {
  if (masks.empty()) return Status::failure(dir.string(), "the project has no masks to export");
  FileTransaction staged;
  if (Status s = staged.begin(dir); !s) return s;
  MaskSetManifest result;
  std::set<std::string> taken;
  for (size_t k = 0; k < masks.size(); ++k) {
    MaskPng png;
    if (k > 0) {
      // the header first: a mask of the wrong size is refused before it is decoded
      if (Status s = readMaskPngSize(masks[k].path, png.width, png.height); !s) return s;
      if (png.width != result.width || png.height != result.height)
        return Status::failure(masks[k].path.string(),
                               "is " + std::to_string(png.width) + "x" + std::to_string(png.height) + ", but " +
                                   masks[0].path.string() + " is " + std::to_string(result.width) + "x" +
                                   std::to_string(result.height));
    }
    if (Status s = readMaskPng(masks[k].path, png); !s) return s;
    if (k == 0) {
      result.width = png.width;
      result.height = png.height;
    } else if (png.width != result.width || png.height != result.height) {
      return Status::failure(masks[k].path.string(),
                             "is " + std::to_string(png.width) + "x" + std::to_string(png.height) + ", but " +
                                 masks[0].path.string() + " is " + std::to_string(result.width) + "x" +
                                 std::to_string(result.height));
    }
    // The raw samples as 16-bit values s/65535: an 8-bit v becomes 257 v, the same fraction, so the float a reader
    // gets (v/255 or 257v/65535, both the correctly rounded quotient of the same number) is bit for bit the same.
    const float max_value = png.bit_depth == 16 ? 65535.0f : 255.0f;
    const float scale = png.bit_depth == 16 ? 1.0f : 257.0f;
    MaskImage image(png.width, png.height, 1);
    for (size_t t = 0; t < png.values.size(); ++t) {
      const float sample = std::round(png.values[t] * max_value) * scale;
      image.data[t] = sample / 65535.0f;
    }
    if (Status s = stageRegion(staged, dir, masks[k].region, static_cast<int>(k), image, 0, taken, result); !s)
      return s;
  }

  if (Status s = writeManifest(staged, dir, result); !s) return s;
  if (Status s = staged.commit(); !s) return s;
  if (manifest) *manifest = std::move(result);
  return Status::success();
}

Status readMaskSetManifest(const std::filesystem::path& dir, MaskSetManifest& out) {
  using nlohmann::json;
  const std::string file = (dir / kManifest).string();
  recoverFolder(dir); // a set whose export was killed after its commit point is completed first
  // stat first: a FIFO named masks.json must not block, a folder gets a clear message
  if (const InputFile input = inputFile(dir / kManifest); !input.error.empty())
    return Status::failure(file, input.error + (input.error == "no such file"
                                                    ? " (is this a mask set exported by `mocapblend export-masks`?)"
                                                    : ""));
  std::ifstream in(dir / kManifest, std::ios::binary);
  if (!in) return Status::failure(file, "cannot open for reading: " + systemReason());
  const json doc = json::parse(in, nullptr, false);
  if (doc.is_discarded() || !doc.is_object()) return Status::failure(file, "is not valid JSON");
  if (doc.value("format", json()) != "mocapblend-masks")
    return Status::failure(file, "format: expected \"mocapblend-masks\"");
  if (!doc.contains("version") || !doc["version"].is_number_integer() || doc["version"] != 1)
    return Status::failure(file, "version: expected 1");
  MaskSetManifest result;
  for (const char* key : {"width", "height"}) {
    if (!doc.contains(key) || !doc[key].is_number_integer() || doc[key].get<long long>() < 1 ||
        doc[key].get<long long>() > 65536)
      return Status::failure(file, std::string(key) + ": expected a whole number from 1 to 65536");
  }
  result.width = doc["width"].get<int>();
  result.height = doc["height"].get<int>();
  if (!doc.contains("regions") || !doc["regions"].is_array() || doc["regions"].empty())
    return Status::failure(file, "regions: expected a non-empty array");
  std::set<std::string> names;
  for (size_t k = 0; k < doc["regions"].size(); ++k) {
    const json& r = doc["regions"][k];
    const std::string where = "regions[" + std::to_string(k) + "]";
    if (!r.is_object()) return Status::failure(file, where + ": expected an object");
    if (!r.contains("name") || !r["name"].is_string() || r["name"].get<std::string>().empty())
      return Status::failure(file, where + ".name: expected a non-empty string");
    MaskSetRegion region;
    region.name = r["name"].get<std::string>();
    if (!names.insert(region.name).second)
      return Status::failure(file, where + ".name: \"" + region.name + "\" appears twice");
    if (!r.contains("image") || !r["image"].is_string())
      return Status::failure(file, where + ".image: expected a file name");
    region.image = r["image"].get<std::string>();
    const std::filesystem::path image(region.image);
    if (region.image.empty() || image.has_parent_path() || image.is_absolute() || region.image == "." ||
        region.image == "..")
      return Status::failure(file,
                             where + ".image: \"" + region.image + "\" must be a file name inside the set's folder");
    region.colour = regionPaletteColour(static_cast<int>(k));
    if (r.contains("colour")) {
      const json& c = r["colour"];
      bool ok = c.is_array() && c.size() == 3;
      for (size_t i = 0; ok && i < 3; ++i)
        ok = c[i].is_number() && c[i].get<double>() >= 0.0 && c[i].get<double>() <= 1.0;
      if (!ok) return Status::failure(file, where + ".colour: expected three numbers in [0, 1]");
      for (size_t i = 0; i < 3; ++i)
        region.colour[i] = c[i].get<float>();
    }
    result.regions.push_back(std::move(region));
  }
  out = std::move(result);
  return Status::success();
}

Status exportMaskImage(const MaskImage& masks, const std::vector<std::string>& names, const std::filesystem::path& dir,
                       MaskSetManifest* manifest) {
  if (masks.regions < 1 || names.size() != static_cast<size_t>(masks.regions))
    return Status::failure(dir.string(), "a mask set needs one name per region");
  FileTransaction staged;
  if (Status s = staged.begin(dir); !s) return s;
  MaskSetManifest result;
  result.width = masks.width;
  result.height = masks.height;
  std::set<std::string> taken;
  for (int k = 0; k < masks.regions; ++k) {
    if (Status s = stageRegion(staged, dir, names[static_cast<size_t>(k)], k, masks, k, taken, result); !s) return s;
  }
  if (Status s = writeManifest(staged, dir, result); !s) return s;
  if (Status s = staged.commit(); !s) return s;
  if (manifest) *manifest = std::move(result);
  return Status::success();
}

} // namespace engine
