#!/bin/sh
# The glTF export checked in Blender (tests/blender), for ctest:
#   run_blender_check.sh export MOCAPBLEND DIR   write the bundled sample into DIR and retarget it to take.glb,
#                                                take.csv and take.anim (no Blender needed)
#   run_blender_check.sh check DIR               import DIR/take.glb into Blender and check it against the CSV
#   run_blender_check.sh detects-mismatch DIR    the same check on a CSV with one weight off by 1e-5 and on a curve
#                                                list without one pair: both must fail, naming the problem
# Blender is `blender` on PATH (or $BLENDER). Without it the check skips visibly (exit 77, ctest's
# SKIP_RETURN_CODE), except under CI=true or MOCAPBLEND_REQUIRE_DATA, where it fails.
set -u
case "$0" in */*) here="${0%/*}" ;; *) here=. ;; esac
here="$(cd "$here" && pwd)"
blender="${BLENDER:-blender}"

skip() {
  if [ "${CI:-}" = "true" ] || { [ -n "${MOCAPBLEND_REQUIRE_DATA:-}" ] && [ "${MOCAPBLEND_REQUIRE_DATA}" != "0" ]; }; then
    echo "FAILED: $1 (CI=true or MOCAPBLEND_REQUIRE_DATA is set)"
    exit 1
  fi
  echo "SKIPPED: $1"
  exit 77
}

# check_glb GLB CSV ANIM LOG: runs the checker in a factory-settings Blender; its exit code, its output in LOG
check_glb() {
  "$blender" -b --factory-startup --python-exit-code 1 --python "$here/check_glb.py" -- "$1" "$2" "$3" >"$4" 2>&1
}

mode="$1"
if [ "$mode" = "export" ]; then
  cli="$2" dir="$3"
  rm -rf "$dir" && mkdir -p "$dir" || exit 1
  "$cli" make-sample "$dir/sample" >/dev/null || exit 1
  for format in glb csv anim; do
    "$cli" retarget "$dir/sample/project.json" --out "$dir/take.$format" >"$dir/retarget_$format.log" 2>&1 ||
      { cat "$dir/retarget_$format.log"; exit 1; }
  done
  exit 0
fi

dir="$2"
command -v "$blender" >/dev/null 2>&1 ||
  skip "blender not found: install Debian's blender and python3-numpy (scripts/test does it as root)"

case "$mode" in
check)
  check_glb "$dir/take.glb" "$dir/take.csv" "$dir/take.anim" "$dir/check.log"
  code=$?
  grep '^check_glb' "$dir/check.log" || cat "$dir/check.log"
  [ $code -eq 77 ] && skip "$(sed -n 's/^check_glb: SKIPPED: //p' "$dir/check.log")"
  exit $code
  ;;
detects-mismatch)
  status=0
  # every weight of the CSV at frame 300 moved by 1e-5 (exported pairs or not)
  awk -F, -v OFS=, '$1 == "300" { for (i = 3; i <= NF; i++) $i = sprintf("%.17g", $i + 1e-5) } { print }' \
    "$dir/take.csv" >"$dir/perturbed.csv"
  check_glb "$dir/take.glb" "$dir/perturbed.csv" "$dir/take.anim" "$dir/perturbed.log"
  code=$?
  if [ $code -eq 1 ] && grep -q '^check_glb: MISMATCH: fcurve .* at frame 300 ' "$dir/perturbed.log"; then
    echo "ok: a CSV weight off by 1e-5 is reported:"
    grep -m 1 '^check_glb: MISMATCH' "$dir/perturbed.log"
  else
    echo "FAILED: the checker passed a CSV weight off by 1e-5 (exit $code):"
    cat "$dir/perturbed.log"
    status=1
  fi
  # the curve list without its first pair: the glTF then has a shape key too many
  awk '/^anim weight\./ && !dropped { dropped = 1; next } { print }' "$dir/take.anim" >"$dir/missing_pair.anim"
  check_glb "$dir/take.glb" "$dir/take.csv" "$dir/missing_pair.anim" "$dir/missing_pair.log"
  code=$?
  if [ $code -eq 1 ] && grep -q "^check_glb: MISMATCH: shape keys are not the .* extra \['" "$dir/missing_pair.log"; then
    echo "ok: a shape key that is not an exported pair is reported:"
    grep -m 1 '^check_glb: MISMATCH' "$dir/missing_pair.log"
  else
    echo "FAILED: the checker passed a shape key that is not an exported pair (exit $code):"
    cat "$dir/missing_pair.log"
    status=1
  fi
  exit $status
  ;;
*)
  echo "usage: run_blender_check.sh export MOCAPBLEND DIR | check DIR | detects-mismatch DIR"
  exit 2
  ;;
esac
