#include "c3d_parameters.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>

#include "c3d_codec.h"

namespace engine::detail {

namespace {

std::string upper(std::string_view text) {
  std::string out(text);
  for (char& c : out)
    c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

// Entry names are ASCII in valid files; escape anything else so warnings stay printable.
std::string printable(std::string_view text) {
  std::string out;
  for (unsigned char c : text) {
    if (c >= 32 && c < 127) {
      out += static_cast<char>(c);
    } else {
      static const char* kHex = "0123456789ABCDEF";
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 15];
    }
  }
  return out;
}

} // namespace

C3dParameters C3dParameters::parse(std::vector<unsigned char> bytes, size_t file_offset, C3dProcessor processor,
                                   std::vector<std::string>& warnings) {
  C3dParameters result;
  result.bytes_ = std::move(bytes);
  result.processor_ = processor;
  const std::vector<unsigned char>& b = result.bytes_;
  const size_t size = b.size();
  auto at = [&](size_t pos) { return std::to_string(file_offset + pos); };

  std::map<int, std::string> group_names;
  struct Pending {
    int group_id;
    C3dParameter parameter;
  };
  std::vector<Pending> pending;

  // Entries: int8 name length (negative = locked, 0 = end), int8 id (< 0 group, > 0 parameter of group -id), name,
  // int16 offset from the offset word to the next entry (0 = last entry), then the entry's content.
  size_t pos = 4;
  while (true) {
    if (pos + 2 > size) {
      warnings.push_back("the parameter section ends at byte " + at(size) + " without an end marker");
      break;
    }
    const int name_length = std::abs(static_cast<int>(static_cast<int8_t>(b[pos])));
    const int id = static_cast<int8_t>(b[pos + 1]);
    if (name_length == 0) break; // the regular end of the section
    const size_t offset_pos = pos + 2 + static_cast<size_t>(name_length);
    if (offset_pos + 2 > size) {
      warnings.push_back("the parameter entry at byte " + at(pos) + " is cut off by the end of the parameter section");
      break;
    }
    const std::string name = upper(std::string_view(reinterpret_cast<const char*>(&b[pos + 2]), name_length));
    if (id == 0) {
      warnings.push_back("the parameter entry '" + printable(name) + "' at byte " + at(pos) +
                         " has group id 0; stopped reading parameters there");
      break;
    }
    const int offset = c3dLoadI16(&b[offset_pos], processor);
    const size_t content = offset_pos + 2;
    if (id < 0) {
      group_names.emplace(-id, name); // the first group with an id wins
    } else if (content + 2 <= size) {
      C3dParameter parameter;
      parameter.name = name;
      parameter.file_offset = file_offset + pos;
      parameter.type = static_cast<int8_t>(b[content]);
      const int dim_count = static_cast<int8_t>(b[content + 1]);
      const int element = std::abs(parameter.type);
      const bool known_type = element == 1 || element == 2 || element == 4;
      if (!known_type || dim_count < 0 || dim_count > 7 || content + 2 + dim_count > size) {
        warnings.push_back("parameter '" + printable(name) + "' at byte " + at(pos) + " has type " +
                           std::to_string(parameter.type) + " and " + std::to_string(dim_count) +
                           " dimensions; ignored");
      } else {
        size_t count = 1;
        for (int d = 0; d < dim_count; ++d) {
          parameter.dims.push_back(b[content + 2 + d]);
          count *= b[content + 2 + d];
        }
        parameter.data_begin = content + 2 + static_cast<size_t>(dim_count);
        parameter.data_size = count * static_cast<size_t>(element);
        parameter.complete = parameter.data_begin + parameter.data_size <= size;
        pending.push_back({id, std::move(parameter)});
      }
    }
    if (offset == 0) break; // the last entry
    if (offset < 0) {
      warnings.push_back("the parameter entry '" + printable(name) + "' at byte " + at(pos) + " has offset " +
                         std::to_string(offset) + " (pointing backwards); stopped reading parameters there");
      break;
    }
    const size_t next = offset_pos + static_cast<size_t>(offset);
    if (next > size) {
      warnings.push_back("the parameter entry '" + printable(name) + "' at byte " + at(pos) + " points to byte " +
                         at(next) + ", past the end of the parameter section (byte " + at(size) +
                         "); stopped reading parameters there");
      break;
    }
    pos = next; // strictly increasing, so the walk always ends
  }

  // Groups may follow their parameters (Qualisys files do), so ids are resolved after the walk.
  for (const auto& [id, group] : group_names)
    result.groups_.push_back(group);
  for (Pending& p : pending) {
    auto it = group_names.find(p.group_id);
    p.parameter.group = it == group_names.end() ? std::string() : it->second;
    const bool repeated = std::any_of(result.parameters_.begin(), result.parameters_.end(), [&](const C3dParameter& q) {
      return q.group == p.parameter.group && q.name == p.parameter.name;
    });
    if (!repeated) result.parameters_.push_back(std::move(p.parameter));
  }
  return result;
}

const C3dParameter* C3dParameters::find(std::string_view group, std::string_view name) const {
  for (const C3dParameter& p : parameters_)
    if (p.complete && p.group == group && p.name == name) return &p;
  return nullptr;
}

bool C3dParameters::hasGroup(std::string_view group) const {
  return std::find(groups_.begin(), groups_.end(), group) != groups_.end();
}

std::optional<double> C3dParameters::number(std::string_view group, std::string_view name, size_t index,
                                            bool unsigned_int16) const {
  const C3dParameter* p = find(group, name);
  if (p == nullptr || p->type == -1) return std::nullopt;
  const size_t element = static_cast<size_t>(std::abs(p->type));
  if ((index + 1) * element > p->data_size) return std::nullopt;
  const unsigned char* data = &bytes_[p->data_begin + index * element];
  switch (p->type) {
  case 1:
    return static_cast<double>(data[0]);
  case 2:
    return unsigned_int16 ? static_cast<double>(c3dLoadU16(data, processor_))
                          : static_cast<double>(c3dLoadI16(data, processor_));
  case 4:
    return static_cast<double>(c3dLoadFloat(data, processor_));
  default:
    return std::nullopt;
  }
}

std::vector<std::string> C3dParameters::strings(const C3dParameter& parameter) const {
  std::vector<std::string> out;
  if (parameter.type != -1 || !parameter.complete) return out;
  size_t length = parameter.dims.empty() ? 1 : static_cast<size_t>(parameter.dims[0]);
  size_t count = 1;
  for (size_t d = 1; d < parameter.dims.size(); ++d)
    count *= static_cast<size_t>(parameter.dims[d]);
  if (length == 0) return out;
  for (size_t i = 0; i < count; ++i) {
    std::string_view s(reinterpret_cast<const char*>(&bytes_[parameter.data_begin + i * length]), length);
    s = s.substr(0, s.find('\0')); // MotionMonitor pads labels with NUL bytes
    const size_t first = s.find_first_not_of(" \t");
    if (first == std::string_view::npos) {
      out.emplace_back();
      continue;
    }
    s = s.substr(first, s.find_last_not_of(" \t") - first + 1);
    out.emplace_back(s);
  }
  return out;
}

} // namespace engine::detail
