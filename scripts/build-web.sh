#!/usr/bin/env bash
# Builds hrt for the web from a fresh machine (docs/web.md): installs Debian's emscripten, builds
# the libraries hrt links from Debian's source packages into a cache outside the clone
# (scripts/web-deps.sh), then hrt itself with emcmake in build-web/.
#
#   scripts/build-web.sh [TARGET...]    default: every target of web/CMakeLists.txt
#
# Outputs: build-web/dist/hrt.mjs + hrt.wasm (runtime and importer), hrt-runtime.mjs + .wasm
# (reads .hrt only), build-web/hrt-cli.js and build-web/hrt_tests.js (node). HRT_JOBS sets the
# parallelism (default 2).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
jobs=${HRT_JOBS:-2}

./scripts/install-deps.sh >&2
if ! command -v emcc >/dev/null 2>&1; then
  SUDO=()
  [[ $(id -u) -eq 0 ]] || SUDO=(sudo)
  "${SUDO[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends emscripten
fi
# Debian's emscripten runs its JS optimiser with node and Debian's node-acorn, installed under
# /usr/share/nodejs; a node that is not Debian's (e.g. NodeSource's) does not look there itself.
export NODE_PATH=/usr/share/nodejs${NODE_PATH:+:$NODE_PATH}
deps=$(./scripts/web-deps.sh | tail -1)

# ccache speeds up rebuilds here too (emcc is a clang driver; ccache keys on its arguments).
launcher=()
if command -v ccache >/dev/null 2>&1; then
  export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$PWD}
  launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
emcmake cmake -S web -B build-web -G Ninja -DCMAKE_BUILD_TYPE=Release -DHRT_WEB_DEPS="$deps" "${launcher[@]}"
if [[ $# -gt 0 ]]; then
  cmake --build build-web --parallel "$jobs" --target "$@"
else
  cmake --build build-web --parallel "$jobs"
fi
