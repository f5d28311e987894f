# The one sanitizer build both scripts/test-asan and scripts/fuzz use (sourced): clang 14 (libFuzzer needs it),
# ASan + UBSan with UBSan findings fatal, libFuzzer's coverage instrumentation everywhere (-DFUZZ=ON), -O1 with
# line tables for readable stacks. One build serves the ASan test suite and the fuzz targets: CI compiles the
# engine once for both.
SANITIZE_BUILD_DIR="${SANITIZE_BUILD_DIR:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/build-sanitize}"
SANITIZE_CMAKE_ARGS=(-DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only" -DASAN=ON -DFUZZ=ON -DWERROR=OFF
  -DBUILD_TESTS=ON -DBUILD_BENCH=OFF)
