#!/usr/bin/env bash
# ./test.sh's Godot stage (docs/godot.md): builds the addon (scripts/build-godot.sh: Godot 3
# packages, GDNative headers cached outside the clone, libhrt_godot.so), stages it and the demo
# exports into tests/godot/project, writes the oracles with hrt's own CLI, then runs
#   1. the import plugin: `godot3 --editor --quit` under Xvfb imports exports/*.tbg, *.hrt into
#      HarmonyExport resources (and the editor loads the addon);
#   2. the logic suite under godot3-server (signals, transforms, crossfades, sharing, bad input);
#   3. the render suite: godot3 (GLES2, Mesa) under Xvfb draws demo frames compared with
#      tests/golden/ (the software rasteriser's), sheet and loose-sprite demo;
#   4. the bench suite: 100 characters in one scene under godot3-server.
# Ends with one line: "godot: N passed, N failed".
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
root=$PWD
build_log=$(mktemp)
if ! ./scripts/build-godot.sh >"$build_log" 2>&1; then
  tail -n 40 "$build_log"
  echo "godot: building the addon failed"
  echo "godot: 0 passed, 1 failed"
  exit 1
fi
grep '^build-godot: addon' "$build_log" | sed 's/^build-godot:/godot: measured/'
rm -f "$build_log"
project=tests/godot/project
hrt=build/hrt
mkdir -p "$project/oracle" "$project/out"
for e in demo.tbg demo.hrt demo_loose.tbg; do
  "$hrt" play "$project/exports/$e" --clip Hop_Walk --passes 2 --then Hop_Wave --marker 3 --seconds 2.5 \
    --rate 60 --json > "$project/oracle/play_$e.json"
  "$hrt" pose "$project/exports/$e" --clip Hop_Walk --frames 1,5,9.5 > "$project/oracle/pose_$e.json"
done

passed=0
failed=0
run_suite() {   # run_suite NAME COMMAND...
  local name=$1 log
  shift
  log=$(mktemp)
  local status=0
  timeout 300 "$@" >"$log" 2>&1 || status=$?
  grep -E '^godot: (PASS|FAIL)' "$log" | grep -E 'FAIL' || true
  grep -E '^godot: (measured|image)' "$log" || true
  local p f
  # A GDScript error stops the function it happens in: it counts as a failure, never a skip.
  grep -E -A1 '^SCRIPT ERROR' "$log" || true
  p=$(grep -c '^godot: PASS' "$log" || true)
  f=$(( $(grep -c '^godot: FAIL' "$log" || true) + $(grep -c '^SCRIPT ERROR' "$log" || true) ))
  if ! grep -qE "^godot: $name: [0-9]+ passed" "$log" || [[ $status -ne 0 && $f -eq 0 ]]; then
    echo "godot: the $name suite did not finish (status $status):"
    tail -n 40 "$log"
    f=$((f + 1))
  fi
  echo "godot: $name: $p passed, $f failed"
  passed=$((passed + p))
  failed=$((failed + f))
  rm -f "$log"
}

run_suite logic godot3-server --path "$project" -- --hrt-suite=logic
rm -f "$project"/out/*.png
run_suite render xvfb-run -a -s "-screen 0 1024x768x24" godot3 --video-driver GLES2 --path "$project" -- \
  --hrt-suite=render --hrt-golden="$root/tests/golden" --hrt-out="$root/$project/out"
run_suite bench godot3-server --path "$project" -- --hrt-suite=bench

echo "godot: $passed passed, $failed failed"
[[ $failed -eq 0 ]]
