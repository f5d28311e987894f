#pragma once
// C3dProcessor: the byte order and float format of a C3D file (byte 4 of its parameter section).
#include <cstdint>
#include <string_view>

namespace engine {

// The three C3D "processor types". The value is the byte the parameter section stores (83 + type).
//   kIntel: little-endian 16-bit integers, IEEE-754 little-endian floats (PC files)
//   kDec:   little-endian 16-bit integers, DEC VAX F-floating floats (VAX files)
//   kMips:  big-endian 16-bit integers, IEEE-754 big-endian floats (SGI/MIPS files)
enum class C3dProcessor : uint8_t { kIntel = 84, kDec = 85, kMips = 86 };

// Human-readable name of `processor` ("Intel", "DEC", "MIPS"), for messages.
inline std::string_view c3dProcessorName(C3dProcessor processor) {
  switch (processor) {
  case C3dProcessor::kIntel:
    return "Intel";
  case C3dProcessor::kDec:
    return "DEC";
  case C3dProcessor::kMips:
    return "MIPS";
  }
  return "unknown";
}

} // namespace engine
