#!/usr/bin/env bash
# Builds hrt and runs:
#   1. the whole test suite in a Release build in build/ with warnings as errors, the viewer tests
#      (tests/viewer: hrt-viewer under xvfb-run with Mesa's software GL) included;
#   2. the whole suite again in build-asan/ under AddressSanitizer + UBSan (leak checking on). The
#      viewer tests run here too, with leak checking off for the viewer process only: Mesa, X and
#      SDL keep allocations until exit that LeakSanitizer would blame on the viewer, while ASan's
#      and UBSan's other checks stay meaningful (tests/viewer/viewer_process.hpp);
#   3. the multi-threaded tests (CTest label `thread`, tests/CMakeLists.txt) in build-tsan/ under
#      ThreadSanitizer;
#   4. every libFuzzer target (fuzz/README.md) for HRT_FUZZ_SECONDS under ASan + UBSan, after
#      replaying its regression inputs, then the .hrt and ZIP readers under AFL++ (the second
#      engine, scripts/fuzz-afl.sh) for HRT_FUZZ_SECONDS / 2 each; a crash fails the run and
#      prints the reproducer's path;
#   5. the web stage (tests/web/run.sh, docs/web.md): the WebAssembly build, its unit tests under
#      node, `hrt pose` native against wasm, the JavaScript API, and the player page in headless
#      chromium. Its dependency build is cached outside the clone (scripts/web-deps.sh);
#   6. the Godot stage (tests/godot/run.sh, docs/godot.md): the Godot 3 GDNative addon built from
#      Debian's godot3 source headers (cached outside the clone, scripts/godot-deps.sh), the
#      headless editor's import, the logic suite under godot3-server against `hrt play` and
#      `hrt pose`, GLES2 frames under Xvfb against the golden images, and 100 characters' frame cost.
# Tests that need ../shared (real exports, reference conformance data) skip themselves, with a
# message, when it is absent.
#
# Environment (the HRT_SKIP_* switches are for quick local runs; CI always runs everything):
#   HRT_SKIP_ASAN=1       skip stage 2
#   HRT_SKIP_TSAN=1       skip stage 3
#   HRT_SKIP_FUZZ=1       skip stage 4
#   HRT_SKIP_WEB=1        skip stage 5
#   HRT_SKIP_GODOT=1      skip stage 6
#   HRT_FUZZ_SECONDS=N    fuzzing time per target (default 20; scripts/fuzz.sh for long runs)
#   HRT_JOBS=N            build and test parallelism (default 2)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"

jobs=${HRT_JOBS:-2}
logdir=$(mktemp -d)
trap 'rm -rf "$logdir"' EXIT

# Each section's wall time, printed at the end (and on failure) so a slow stage shows in CI's log.
stage_name=
stage_start=$SECONDS
stage_times=()
end_stage() {
  [[ -n $stage_name ]] && stage_times+=("$(printf '%6d s  %s' $((SECONDS - stage_start)) "$stage_name")")
  stage_name=
}
print_stage_times() {
  end_stage
  echo "Stage times (total $((SECONDS / 60)) min $((SECONDS % 60)) s):"
  printf '  %s\n' "${stage_times[@]}"
}
section() {
  end_stage
  stage_name=$*
  stage_start=$SECONDS
  printf '\n==== %s ====\n' "$*"
}
fail() {
  print_stage_times >&2
  printf '\n==== FAILED: %s ====\n' "$*" >&2
  exit 1
}

# run_suite NAME BUILD_DIR: runs ctest on BUILD_DIR, keeping its output in $logdir/NAME.log.
# An empty suite is a failure, not a pass.
run_suite() {
  local name=$1 dir=$2
  if ! ctest --test-dir "$dir" --output-on-failure --no-tests=error -j "$jobs" 2>&1 | tee "$logdir/$name.log"; then
    fail "$name tests"
  fi
}

# Prints the closing block of a ctest log: tests that did not run (if any), then the summary line
# and the total time, so that the summary is what the output ends with.
print_summary() {
  local log=$1
  if grep -q '^The following tests did not run:' "$log"; then
    sed -n '/^The following tests did not run:/,$p' "$log"
    echo
  fi
  grep -E '^[0-9]+% tests passed, [0-9]+ tests? failed out of [0-9]+' "$log"
  echo
  grep -E '^Total Test time' "$log" || true
}

section "Dependencies"
./scripts/install-deps.sh || fail "installing dependencies"
if [[ -d ../shared ]]; then
  echo "Reference data: $(cd ../shared && pwd)"
else
  echo "Reference data: ../shared is absent; tests that need it will report themselves as skipped"
fi

section "Release build (build/, -Werror)"
./scripts/build.sh release || fail "Release build"
# The viewer tests skip themselves without a viewer or a display; here, after install-deps.sh,
# both must be there, or issue 6's "viewer tests included" would pass by skipping.
[[ -x build/hrt-viewer ]] || fail "build/hrt-viewer was not built (SDL2, Dear ImGui or libepoxy not found by CMake)"
[[ -n "${DISPLAY:-}" ]] || command -v xvfb-run >/dev/null || fail "no X display and no xvfb-run for the viewer tests"

section "Release tests"
run_suite release build

if [[ "${HRT_SKIP_ASAN:-0}" == 1 ]]; then
  section "Sanitizer pass SKIPPED (HRT_SKIP_ASAN=1)"
  asan_ran=0
else
  # Set for the build too: gtest_discover_tests runs the test binary at build time.
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1

  section "ASan+UBSan build (build-asan/)"
  ./scripts/build.sh asan || fail "ASan+UBSan build"

  section "ASan+UBSan tests"
  run_suite asan build-asan
  asan_ran=1
fi

if [[ "${HRT_SKIP_TSAN:-0}" == 1 ]]; then
  section "ThreadSanitizer pass SKIPPED (HRT_SKIP_TSAN=1)"
  tsan_ran=0
else
  export TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1
  section "ThreadSanitizer build (build-tsan/)"
  ./scripts/build.sh tsan hrt_tests || fail "ThreadSanitizer build"

  section "ThreadSanitizer tests (ctest -L thread)"
  # --no-tests=error: a label that matches nothing (no test carries it) fails instead of passing.
  if ! ctest --test-dir build-tsan -L thread --output-on-failure --no-tests=error -j "$jobs" 2>&1 |
       tee "$logdir/tsan.log"; then
    fail "ThreadSanitizer tests"
  fi
  tsan_ran=1
fi

if [[ "${HRT_SKIP_FUZZ:-0}" == 1 ]]; then
  section "Fuzzing SKIPPED (HRT_SKIP_FUZZ=1)"
  fuzz_ran=0
else
  section "Fuzzing (build-fuzz/, ${HRT_FUZZ_SECONDS:-20} s per target)"
  # Leak checking as in the ASan pass; a crash stops that target and fails the stage.
  if ! ASAN_OPTIONS=detect_leaks=1 ./scripts/fuzz.sh "${HRT_FUZZ_SECONDS:-20}" 2>&1 | tee "$logdir/fuzz.log"; then
    fail "fuzzing (reproducers: the 'fuzz.sh: reproducer' / 'regression still fails' lines above; fuzz/README.md)"
  fi
  afl_seconds=$(( ${HRT_FUZZ_SECONDS:-20} / 2 > 0 ? ${HRT_FUZZ_SECONDS:-20} / 2 : 1 ))
  if ! ASAN_OPTIONS=detect_leaks=1 ./scripts/fuzz-afl.sh "$afl_seconds" 2>&1 | tee "$logdir/afl.log"; then
    fail "AFL++ fuzzing (reproducers: the 'fuzz-afl.sh: reproducer' lines above; fuzz/README.md)"
  fi
  fuzz_ran=1
fi

if [[ "${HRT_SKIP_WEB:-0}" == 1 ]]; then
  section "Web SKIPPED (HRT_SKIP_WEB=1)"
  web_ran=0
else
  section "Web (build-web/, tests/web/run.sh)"
  # The sanitizer options above are for the native trees; node and chromium run without them.
  if ! env -u ASAN_OPTIONS -u UBSAN_OPTIONS -u TSAN_OPTIONS HRT_JOBS="$jobs" ./tests/web/run.sh 2>&1 |
       tee "$logdir/web.log"; then
    fail "web tests"
  fi
  web_ran=1
fi

if [[ "${HRT_SKIP_GODOT:-0}" == 1 ]]; then
  section "Godot SKIPPED (HRT_SKIP_GODOT=1)"
  godot_ran=0
else
  section "Godot (build-godot/, tests/godot/run.sh)"
  if ! env -u ASAN_OPTIONS -u UBSAN_OPTIONS -u TSAN_OPTIONS HRT_JOBS="$jobs" ./tests/godot/run.sh 2>&1 |
       tee "$logdir/godot.log"; then
    fail "Godot tests"
  fi
  godot_ran=1
fi

print_stage_times
section "Summary"
if [[ $asan_ran == 1 ]]; then
  echo "ASan+UBSan: $(grep -E '^[0-9]+% tests passed' "$logdir/asan.log")"
else
  echo "ASan+UBSan: skipped (HRT_SKIP_ASAN=1)"
fi
if [[ $tsan_ran == 1 ]]; then
  echo "TSan (thread tests): $(grep -E '^[0-9]+% tests passed' "$logdir/tsan.log")"
else
  echo "TSan: skipped (HRT_SKIP_TSAN=1)"
fi
if [[ $fuzz_ran == 1 ]]; then
  echo "Fuzzing:"
  sed -n '/^target  *seconds/,$p' "$logdir/fuzz.log"
  sed -n '/^target  *seconds/,$p' "$logdir/afl.log" | tail -n +2
else
  echo "Fuzzing: skipped (HRT_SKIP_FUZZ=1)"
fi
if [[ $web_ran == 1 ]]; then
  echo "Web: $(grep -E '^web: [0-9]+ passed, [0-9]+ failed' "$logdir/web.log" | tail -1 | sed 's/^web: //')"
else
  echo "Web: skipped (HRT_SKIP_WEB=1)"
fi
if [[ $godot_ran == 1 ]]; then
  echo "Godot: $(grep -E '^godot: [0-9]+ passed, [0-9]+ failed' "$logdir/godot.log" | tail -1 | sed 's/^godot: //')"
else
  echo "Godot: skipped (HRT_SKIP_GODOT=1)"
fi
echo "Release:"
print_summary "$logdir/release.log"
