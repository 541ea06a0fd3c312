#!/usr/bin/env bash
# ./test.sh's web stage (docs/web.md): builds the WebAssembly modules, the CLI and the unit tests
# for node (scripts/build-web.sh), then runs
#   1. the unit tests under node (tests that start processes or need a real, permission-checking
#      file system are left out: WASM_SKIPPED below and web/CMakeLists.txt say which and why);
#   2. `hrt pose` of the demo, native against wasm, compared as text;
#   3. the JavaScript API tests under node (tests/web/api.test.mjs);
#   4. the player page in headless Debian chromium through puppeteer-core (browser.test.mjs).
# Installs what it needs (emscripten, chromium, puppeteer-core from package-lock.json). Ends with
# one line: "web: N passed, N failed".
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
root=$PWD
SUDO=()
[[ $(id -u) -eq 0 ]] || SUDO=(sudo)
need=()
for pkg in emscripten chromium zip python3; do
  dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q 'install ok installed' || need+=("$pkg")
done
if [[ ${#need[@]} -gt 0 ]]; then
  "${SUDO[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -q
  "${SUDO[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${need[@]}"
fi
if [[ ! -d tests/web/node_modules/puppeteer-core ]] ||
   ! cmp -s tests/web/package-lock.json tests/web/node_modules/.package-lock.json 2>/dev/null; then
  # --ignore-scripts: puppeteer-core downloads nothing, and no install script runs.
  (cd tests/web && npm ci --no-audit --no-fund --ignore-scripts)
fi

./scripts/build-web.sh

passed=0
failed=0
count() {   # count NAME PASSED FAILED
  echo "web: $1: $2 passed, $3 failed"
  passed=$((passed + $2))
  failed=$((failed + $3))
}

# 1. Unit tests under node. Left out, besides the files web/CMakeLists.txt does not build:
#    *RenderGolden*   runs `hrt render` as a process (the browser tests compare the page's frames
#                     with the same images instead);
#    *Thread*         starts std::thread itself, or asks the pool for several threads: the web
#                     build has none (every other test runs on the single-threaded pool);
#    IoDirectorySource.ReadingAFolderOrFifoIsAnError and
#    BinaryFileReader.MissingFilesFoldersAndFifosAreErrors   make a FIFO, which node's file system
#                     emulation cannot open as the tests expect.
WASM_SKIPPED='*RenderGolden*:*Thread*:IoDirectorySource.ReadingAFolderOrFifoIsAnError:BinaryFileReader.MissingFilesFoldersAndFifosAreErrors'
log=$(mktemp)
if node build-web/hrt_tests.js --gtest_filter="-$WASM_SKIPPED" >"$log" 2>&1; then :; fi
tail -n 25 "$log" | grep -E '^\[  (PASSED|FAILED)  \]|^\[  FAILED  \] [A-Za-z]' || true
wp=$(grep -Eo '^\[  PASSED  \] [0-9]+' "$log" | grep -Eo '[0-9]+' || echo 0)
wf=$(grep -Eo '^\[  FAILED  \] [0-9]+ test' "$log" | grep -Eo '[0-9]+' || echo 0)
[[ -n $wp ]] || wp=0
if ! grep -q '^\[  PASSED  \]' "$log"; then
  echo "web: the wasm unit tests did not finish:"; tail -n 30 "$log"; wf=$((wf + 1))
fi
count "unit tests under node (hrt_tests.js)" "$wp" "$wf"
rm -f "$log"

# 2. hrt pose, native against wasm. Text equality: both evaluate in IEEE double with the same
# code; a difference would be libm's last bits (emscripten's musl against glibc), printed here.
native=${HRT_NATIVE_CLI:-build/hrt}
pp=0
pf=0
if [[ -x $native ]]; then
  for clip in Hop_Idle Hop_Walk Hop_Wave Hop_Props; do
    a=$("$native" pose examples/demo --clip "$clip" --frames 1..24,5.5,12.25)
    b=$(node build-web/hrt-cli.js pose examples/demo --clip "$clip" --frames 1..24,5.5,12.25)
    if [[ "$a" == "$b" ]]; then
      pp=$((pp + 1))
    else
      pf=$((pf + 1))
      echo "web: hrt pose --clip $clip differs between native and wasm:"
      diff <(echo "$a" | tr ',' '\n') <(echo "$b" | tr ',' '\n') | head -20
    fi
  done
else
  echo "web: no native $native: pose comparison not run"; pf=1
fi
count "hrt pose native = wasm (demo, 4 clips)" "$pp" "$pf"

# 3 + 4. The JavaScript API under node and the page in chromium (node's test runner).
log=$(mktemp)
(cd tests/web && node --test --test-reporter=spec api.test.mjs browser.test.mjs) 2>&1 | tee "$log" || true
np=$(grep -Eo '^ℹ pass [0-9]+' "$log" | grep -Eo '[0-9]+' || echo 0)
nf=$(grep -Eo '^ℹ fail [0-9]+' "$log" | grep -Eo '[0-9]+' || echo 1)
count "JavaScript API and browser tests (node --test)" "${np:-0}" "${nf:-1}"
rm -f "$log"

echo "web: $passed passed, $failed failed"
[[ $failed -eq 0 ]]
