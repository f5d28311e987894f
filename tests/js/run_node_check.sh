#!/bin/sh
# Runs one of the JS checks (validate.mjs, three_playback.mjs) for ctest:  run_node_check.sh SCRIPT ARGS...
# Without node or without tests/js/node_modules (scripts/setup.sh installs it with `npm ci` when npm exists) the check
# skips visibly (exit 77, ctest's SKIP_RETURN_CODE), except under CI=true or MOCAPBLEND_REQUIRE_DATA, where it fails.
case "$0" in */*) here="${0%/*}" ;; *) here=. ;; esac
here="$(cd "$here" && pwd)"
skip() {
  if [ "${CI:-}" = "true" ] || { [ -n "${MOCAPBLEND_REQUIRE_DATA:-}" ] && [ "${MOCAPBLEND_REQUIRE_DATA}" != "0" ]; }; then
    echo "FAILED: $1 (CI=true or MOCAPBLEND_REQUIRE_DATA is set)"
    exit 1
  fi
  echo "SKIPPED: $1"
  exit 77
}
command -v node >/dev/null 2>&1 || skip "node not found: install Node.js >= 18 and npm, then run scripts/setup.sh's npm step"
for package in three gltf-validator; do
  [ -f "$here/node_modules/$package/package.json" ] ||
    skip "tests/js/node_modules/$package missing: run \`npm ci\` in tests/js (scripts/test does it when npm exists)"
done
script="$1"
shift
exec node "$here/$script" "$@"
