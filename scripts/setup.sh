# Shared set-up for scripts/studio and scripts/test: install missing Debian packages, configure, build.
# Sourced, not run. Sets BUILD_DIR.
set -euo pipefail
ROOT_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD_DIR="${BUILD_DIR:-$ROOT_DIR/build}"

missing_packages() {
  local pkg
  while read -r pkg; do
    [[ -z "$pkg" || "$pkg" == \#* ]] && continue
    dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || echo "$pkg"
  done <"$ROOT_DIR/scripts/debian-packages.txt"
}

install_missing_packages() {
  local missing
  missing=$(missing_packages | tr '\n' ' ')
  [[ -z "${missing// /}" ]] && return 0
  if [[ $(id -u) -eq 0 ]]; then
    echo "mocapblend: installing Debian packages: $missing"
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $missing
  else
    echo "mocapblend: missing Debian packages. Run this, then try again:"
    echo "  sudo apt-get install -y $missing"
    exit 1
  fi
}

configure_and_build() {
  local werror=OFF
  [[ "${CI:-}" == "true" ]] && werror=ON
  # ccache, when installed, makes rebuilds and second checkouts cheap; paths are rewritten relative to the checkout.
  local launcher=()
  if command -v ccache >/dev/null 2>&1; then
    export CCACHE_BASEDIR="$ROOT_DIR"
    launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  fi
  cmake -S "$ROOT_DIR" -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release -DWERROR=$werror "${launcher[@]}" "$@" >/dev/null
  cmake --build "$BUILD_DIR" --parallel "$(nproc)"
}

# The JS checks of the glTF export (tests/js: the Khronos glTF-Validator and three.js) need their npm packages,
# pinned by tests/js/package-lock.json. Node.js and npm are not in debian-packages.txt (Debian's npm conflicts with
# the NodeSource nodejs that bundles it): without npm this step says so and those checks skip (they fail under CI).
install_js_packages() {
  local js="$ROOT_DIR/tests/js"
  if ! command -v npm >/dev/null 2>&1; then
    echo "mocapblend: npm not found: the glTF checks in tests/js will skip (install Node.js >= 18 with npm)"
    return 0
  fi
  # npm ci wipes and reinstalls node_modules: skip it when the lock file is unchanged since the last install
  if [[ -f "$js/node_modules/.package-lock.json" && "$js/node_modules/.package-lock.json" -nt "$js/package-lock.json" ]]; then
    return 0
  fi
  echo "mocapblend: installing the JS test packages (npm ci in tests/js)"
  (cd "$js" && npm ci --no-audit --no-fund --loglevel=error)
}
