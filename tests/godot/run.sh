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
# A fresh copy of the test project each run: the editor rewrites project.godot and imports into
# .import/, none of which belongs in the source tree.
project=build-godot/test-project
rm -rf "$project"
mkdir -p "$project"
cp -r tests/godot/project/. "$project/"
build_log=$(mktemp)
if ! ./scripts/build-godot.sh --stage "$project" >"$build_log" 2>&1; then
  tail -n 40 "$build_log"
  echo "godot: building the addon failed"
  echo "godot: 0 passed, 1 failed"
  exit 1
fi
grep '^build-godot: addon' "$build_log" | sed 's/^build-godot:/godot: measured/'
rm -f "$build_log"
hrt=build/hrt
passed=0
failed=0
mkdir -p "$project/oracle" "$project/out"
# Not part of the project as the editor sees it (no imports of the rendered PNGs).
touch "$project/oracle/.gdignore" "$project/out/.gdignore"
for e in demo.tbg demo.hrt demo_loose.tbg; do
  "$hrt" play "$project/exports/$e" --clip Hop_Walk --passes 2 --then Hop_Wave --marker 3 --seconds 2.5 \
    --rate 60 --json > "$project/oracle/play_$e.json"
  "$hrt" pose "$project/exports/$e" --clip Hop_Walk --frames 1,5,9.5 > "$project/oracle/pose_$e.json"
done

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

# The editor, headless under Xvfb, loads the addon and imports the exports with its import plugin;
# a broken .tbg must fail its import with hrt's message, and nothing else may fail.
printf 'not a zip archive' > "$project/exports/broken.tbg"
editor_log=$(mktemp)
# `--quit` ends the editor after its first iteration; on a loaded machine that can come before the
# import scan is done ("Scan thread aborted"), with nothing imported yet. The editor is then
# started again, at most twice: imports already made are kept, the rest are made then. The logs
# of every attempt are checked together.
for attempt in 1 2 3; do
  status=0
  timeout 300 xvfb-run -a -s "-screen 0 1024x768x24" godot3 --editor --quit --path "$project" >>"$editor_log" 2>&1 ||
    status=$?
  [[ $status -eq 0 ]] && grep -q 'Scan thread aborted' "$editor_log" || break
  echo "godot: editor: the editor quit before its import scan ended (attempt $attempt); starting it again"
  sed -i 's/Scan thread aborted/scan thread aborted (retried)/' "$editor_log"
done
imported=0
for e in demo.tbg demo.hrt demo_loose.tbg; do
  ls "$project"/.import/"$e"-*.res >/dev/null 2>&1 && imported=$((imported + 1))
done
broken_ok=0
grep -qE 'hrt import: broken.tbg: .*ZIP' "$editor_log" && ! ls "$project"/.import/broken.tbg-*.res >/dev/null 2>&1 &&
  broken_ok=1
other_errors=$(grep -E '^SCRIPT ERROR|hrt import:' "$editor_log" | grep -vc 'broken.tbg' || true)
rm -f "$project/exports/broken.tbg" "$project/exports/broken.tbg.import"
if [[ $status -eq 0 && $imported -eq 3 && $broken_ok -eq 1 && $other_errors -eq 0 ]]; then
  echo "godot: editor: 1 passed, 0 failed (3 exports imported as HarmonyExport resources, a broken one refused)"
  passed=$((passed + 1))
else
  echo "godot: editor: the headless editor run failed (status $status, $imported of 3 exports imported," \
    "broken export refused: $broken_ok, other errors: $other_errors):"
  grep -v ALSA "$editor_log" | tail -n 30
  echo "godot: editor: 0 passed, 1 failed"
  failed=$((failed + 1))
fi
rm -f "$editor_log"

run_suite logic godot3-server --path "$project" -- --hrt-suite=logic --hrt-imported
rm -f "$project"/out/*.png
run_suite render xvfb-run -a -s "-screen 0 1024x768x24" godot3 --video-driver GLES2 --path "$project" -- \
  --hrt-suite=render --hrt-golden="$root/tests/golden" --hrt-out="$root/$project/out"
run_suite bench godot3-server --path "$project" -- --hrt-suite=bench

echo "godot: $passed passed, $failed failed"
[[ $failed -eq 0 ]]
