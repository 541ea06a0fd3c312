#!/usr/bin/env bash
# Configures and builds one of hrt's two standard build trees with Ninja.
#
#   scripts/build.sh release [TARGET...]   build/       Release, warnings are errors, tests + benchmarks
#   scripts/build.sh asan    [TARGET...]   build-asan/  -O1 -g with AddressSanitizer + UBSan, tests
#   scripts/build.sh tsan    [TARGET...]   build-tsan/  -O1 -g with ThreadSanitizer, tests
#
# With no TARGET everything is built. HRT_JOBS sets the parallelism (default 2).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

usage() { echo "usage: scripts/build.sh release|asan|tsan [TARGET...]" >&2; exit 2; }
[[ $# -ge 1 ]] || usage
kind=$1
shift
jobs=${HRT_JOBS:-2}

case "$kind" in
  release)
    dir=build
    args=(-DCMAKE_BUILD_TYPE=Release -DHRT_WERROR=ON -DHRT_SANITIZE=OFF
          -DHRT_BUILD_TESTS=ON -DHRT_BUILD_BENCH=ON)
    ;;
  asan)
    # Debug keeps assertions on; -O1 keeps the sanitized suite reasonably fast.
    dir=build-asan
    args=(-DCMAKE_BUILD_TYPE=Debug "-DCMAKE_C_FLAGS_DEBUG=-g -O1" "-DCMAKE_CXX_FLAGS_DEBUG=-g -O1"
          -DHRT_WERROR=OFF -DHRT_SANITIZE=ON -DHRT_BUILD_TESTS=ON -DHRT_BUILD_BENCH=OFF)
    ;;
  tsan)
    dir=build-tsan
    args=(-DCMAKE_BUILD_TYPE=Debug "-DCMAKE_C_FLAGS_DEBUG=-g -O1" "-DCMAKE_CXX_FLAGS_DEBUG=-g -O1"
          -DHRT_WERROR=OFF -DHRT_SANITIZE_THREAD=ON -DHRT_BUILD_TESTS=ON -DHRT_BUILD_BENCH=OFF
          -DHRT_BUILD_VIEWER=OFF)   # only Thread tests run here, and the viewer has none
    ;;
  *) usage ;;
esac

# A tree configured earlier with another generator cannot be reconfigured for Ninja: drop its cache.
if [[ -f "$dir/CMakeCache.txt" ]] && ! grep -qx 'CMAKE_GENERATOR:INTERNAL=Ninja' "$dir/CMakeCache.txt"; then
  echo "build.sh: $dir/ was configured with another generator; reconfiguring it for Ninja"
  rm -rf "$dir/CMakeCache.txt" "$dir/CMakeFiles"
fi

# ccache, when installed, makes rebuilds cheap across trees and clones; CCACHE_BASEDIR makes its
# keys independent of where the clone is.
if command -v ccache >/dev/null 2>&1; then
  export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$PWD}
  args+=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi

cmake -S . -B "$dir" -G Ninja "${args[@]}"
if [[ $# -gt 0 ]]; then
  cmake --build "$dir" --parallel "$jobs" --target "$@"
else
  cmake --build "$dir" --parallel "$jobs"
fi
