// libFuzzer target: the obj reader (scripts/fuzz builds and runs it; see docs/RELIABILITY.md).
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return fuzz::readOne("obj", data, size);
}
