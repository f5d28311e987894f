#pragma once
// Private: the parameter section of a C3D file, walked defensively (see parse()).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/io/c3d_processor.h"

namespace engine::detail {

struct C3dParameter {
  std::string group;      // upper-case name of the group with this parameter's id ("" when no group has it)
  std::string name;       // upper-case parameter name
  int type = 0;           // -1 char, 1 byte, 2 int16, 4 float
  std::vector<int> dims;  // dimensions as stored (for strings dims[0] is the string length)
  size_t file_offset = 0; // byte offset of the entry in the file, for messages
  size_t data_begin = 0;  // offset of the data inside the parsed section bytes
  size_t data_size = 0;   // bytes of data (= product(dims) * |type|)
  bool complete = false;  // the data lies inside the parsed bytes (false: the section ends inside it)
};

class C3dParameters {
public:
  // Walks the entries of the parameter section `bytes`, whose byte 0 is file offset `file_offset` (the section's
  // 4-byte header included). Never fails: the walk stops, with a warning, at an entry that points backwards, past
  // the end of `bytes` or is cut off by it; entries read until then are kept. Repeated group:name pairs keep the
  // first entry. Entries whose group id matches no group keep an empty group name.
  static C3dParameters parse(std::vector<unsigned char> bytes, size_t file_offset, C3dProcessor processor,
                             std::vector<std::string>& warnings);

  // The parameter group:name (upper case), or nullptr when it is absent or its data is cut off.
  const C3dParameter* find(std::string_view group, std::string_view name) const;
  bool hasGroup(std::string_view group) const;

  // Element `index` of a numeric parameter as a double (int16 read as unsigned when `unsigned_int16`), or nullopt
  // when it is absent, not numeric or too short.
  std::optional<double> number(std::string_view group, std::string_view name, size_t index = 0,
                               bool unsigned_int16 = true) const;
  // The strings of a char parameter (see C3dParameter::dims), each cut at its first NUL and trimmed of spaces.
  std::vector<std::string> strings(const C3dParameter& parameter) const;

  size_t entryCount() const { return parameters_.size(); }

private:
  std::vector<unsigned char> bytes_;
  C3dProcessor processor_ = C3dProcessor::kIntel;
  std::vector<C3dParameter> parameters_;
  std::vector<std::string> groups_;
};

} // namespace engine::detail
