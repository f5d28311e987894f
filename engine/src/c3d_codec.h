#pragma once
// Private: byte-order and float-format codecs for the three C3D processor types.
#include <bit>
#include <cstdint>

#include "engine/io/c3d_processor.h"

namespace engine::detail {

constexpr int kC3dBlockBytes = 512;

inline uint16_t c3dLoadU16(const unsigned char* p, C3dProcessor processor) {
  if (processor == C3dProcessor::kMips) return static_cast<uint16_t>(p[0] << 8 | p[1]);
  return static_cast<uint16_t>(p[1] << 8 | p[0]);
}

inline int16_t c3dLoadI16(const unsigned char* p, C3dProcessor processor) {
  return static_cast<int16_t>(c3dLoadU16(p, processor));
}

// DEC (VAX F-floating) stores the two 16-bit halves of the word swapped relative to little-endian IEEE, with an
// exponent bias of 129 instead of 127 and the hidden bit at 0.5: read as IEEE, the value is 4 times too large.
inline float c3dLoadFloat(const unsigned char* p, C3dProcessor processor) {
  uint32_t bits = 0;
  switch (processor) {
  case C3dProcessor::kIntel:
    bits = uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
    return std::bit_cast<float>(bits);
  case C3dProcessor::kMips:
    bits = uint32_t(p[3]) | uint32_t(p[2]) << 8 | uint32_t(p[1]) << 16 | uint32_t(p[0]) << 24;
    return std::bit_cast<float>(bits);
  case C3dProcessor::kDec:
    bits = uint32_t(p[2]) | uint32_t(p[3]) << 8 | uint32_t(p[0]) << 16 | uint32_t(p[1]) << 24;
    return std::bit_cast<float>(bits) * 0.25f; // exact: a power-of-two scale
  }
  return 0.0f;
}

inline void c3dStoreU16(unsigned char* p, uint16_t value, C3dProcessor processor) {
  if (processor == C3dProcessor::kMips) {
    p[0] = static_cast<unsigned char>(value >> 8);
    p[1] = static_cast<unsigned char>(value & 0xFF);
  } else {
    p[0] = static_cast<unsigned char>(value & 0xFF);
    p[1] = static_cast<unsigned char>(value >> 8);
  }
}

inline void c3dStoreI16(unsigned char* p, int16_t value, C3dProcessor processor) {
  c3dStoreU16(p, static_cast<uint16_t>(value), processor);
}

// Largest magnitude a DEC float can hold: IEEE values at or above 2^126 would need an exponent VAX lacks.
constexpr float kC3dDecFloatMax = 8.5070586e37f; // just below 2^126

// Precondition for kDec: |value| < kC3dDecFloatMax (the writer checks this and reports the value).
inline void c3dStoreFloat(unsigned char* p, float value, C3dProcessor processor) {
  if (processor == C3dProcessor::kDec) {
    // -0 has no VAX encoding (sign bit with a zero exponent is the "reserved operand"): store +0.
    const float scaled = value == 0.0f ? 0.0f : value * 4.0f;
    const uint32_t bits = std::bit_cast<uint32_t>(scaled);
    p[0] = static_cast<unsigned char>(bits >> 16);
    p[1] = static_cast<unsigned char>(bits >> 24);
    p[2] = static_cast<unsigned char>(bits);
    p[3] = static_cast<unsigned char>(bits >> 8);
    return;
  }
  const uint32_t bits = std::bit_cast<uint32_t>(value);
  if (processor == C3dProcessor::kMips) {
    p[0] = static_cast<unsigned char>(bits >> 24);
    p[1] = static_cast<unsigned char>(bits >> 16);
    p[2] = static_cast<unsigned char>(bits >> 8);
    p[3] = static_cast<unsigned char>(bits);
  } else {
    p[0] = static_cast<unsigned char>(bits);
    p[1] = static_cast<unsigned char>(bits >> 8);
    p[2] = static_cast<unsigned char>(bits >> 16);
    p[3] = static_cast<unsigned char>(bits >> 24);
  }
}

} // namespace engine::detail
