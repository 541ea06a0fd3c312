#!/usr/bin/env bash
# Installs every Debian package that hrt's build, tests and benchmarks need (Debian 12 "bookworm").
# Idempotent: when everything is already installed it only asks dpkg and returns at once.
set -euo pipefail

PACKAGES=(
  build-essential      # gcc, g++, make, libc headers
  cmake
  ninja-build
  ccache               # compiler cache: rebuilds of the three trees and of other clones
  pkg-config
  clang                # second compiler; libFuzzer targets
  libclang-rt-14-dev   # clang's sanitizer and libFuzzer runtimes
  afl++                # second fuzzing engine for the .hrt and ZIP readers (scripts/fuzz-afl.sh)
  libpugixml-dev       # XML
  libzip-dev           # .tbg archives
  libpolyclipping-dev  # Clipper: outline polygons of a frame
  zip                  # tests build .tbg archives from folders
  libstb-dev           # PNG decode/encode, rectangle packing
  nlohmann-json3-dev   # JSON output, test oracles
  libcli11-dev         # command line
  libgtest-dev         # GoogleTest
  libgmock-dev         # GoogleMock
  libbenchmark-dev     # Google Benchmark
  python3              # demo.sh pretty-printing, helper scripts
  libepoxy-dev         # OpenGL loader of the GL backend (hrt_gl)
  libsdl2-dev          # hrt-viewer and examples/sdl2: window, input, audio
  libimgui-dev         # hrt-viewer's UI (Dear ImGui 1.86 with its SDL2 and OpenGL3 backends)
  libgl1-mesa-dri      # Mesa's software OpenGL (llvmpipe) for the viewer tests
  xvfb                 # virtual X server: the viewer tests run under xvfb-run
  xauth                # xvfb-run needs it
)

missing=()
for pkg in "${PACKAGES[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null || true)
  if [[ "$status" != "install ok installed" ]]; then
    missing+=("$pkg")
  fi
done

if [[ ${#missing[@]} -eq 0 ]]; then
  echo "install-deps: all ${#PACKAGES[@]} packages already installed"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=()
if [[ $(id -u) -ne 0 ]]; then
  if ! command -v sudo >/dev/null 2>&1; then
    echo "install-deps: not root and sudo is not available; install as root: apt-get install ${missing[*]}" >&2
    exit 1
  fi
  SUDO=(sudo)
fi

export DEBIAN_FRONTEND=noninteractive
"${SUDO[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update
"${SUDO[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "${missing[@]}"
echo "install-deps: done"
