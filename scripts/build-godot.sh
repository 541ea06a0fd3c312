#!/usr/bin/env bash
# Builds the Godot 3 addon (docs/godot.md) from a fresh machine:
#   1. scripts/godot-deps.sh: Godot 3 packages, GDNative headers (cached outside the clone);
#   2. hrt's static libraries (libhrt_import.a, libhrt_runtime.a) and the CLI in the Release tree
#      build/ (scripts/build.sh release hrt_import_static hrt_runtime_static hrt);
#   3. godot/native into build-godot/: libhrt_godot.so, both hrt libraries linked in, copied (stripped) to
#      godot/addons/hrt/bin/x11/ (not committed);
#   4. the example project examples/godot/ gets a copy of the addon and the demo exports
#      (exports/demo.tbg zipped from examples/demo, exports/demo.hrt converted from it with the
#      textures embedded, exports/demo_loose.tbg): none of these copies is committed.
# `scripts/build-godot.sh --stage DIR` stages the addon and the exports into project folder DIR
# instead of examples/godot (tests/godot/run.sh does so for its copy of the test project).
# HRT_JOBS sets the parallelism (default 2). Prints the library's path on its last line.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
root=$PWD
jobs=${HRT_JOBS:-2}
log() { echo "build-godot: $*" >&2; }

headers=$(./scripts/godot-deps.sh | tail -1)
./scripts/build.sh release hrt_import_static hrt_runtime_static hrt >&2
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S godot/native -B build-godot -G Ninja -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" \
  -DGODOT_HEADERS="$headers" -DHRT_BUILD_DIR="$root/build" >&2
cmake --build build-godot --parallel "$jobs" >&2
bin=godot/addons/hrt/bin/x11
mkdir -p "$bin"
strip --strip-unneeded -o "$bin/libhrt_godot.so.tmp" build-godot/libhrt_godot.so
mv "$bin/libhrt_godot.so.tmp" "$bin/libhrt_godot.so"

# Copies of the addon and exports for a Godot project folder (examples/godot, the test project).
stage_project() {   # stage_project PROJECT_DIR
  local dir=$1
  rm -rf "$dir/addons/hrt"
  mkdir -p "$dir/addons" "$dir/exports"
  cp -r godot/addons/hrt "$dir/addons/hrt"
  rm -f "$dir/exports/demo.tbg"
  (cd examples/demo && zip -q -X -r "$(cd "$root" && realpath "$dir")/exports/demo.tbg" .)
  build/hrt convert examples/demo --embed-textures -o "$dir/exports/demo.hrt" >&2
  cp examples/demo_loose.tbg "$dir/exports/demo_loose.tbg"
}
if [[ ${1:-} == --stage ]]; then
  [[ -n ${2:-} && -f $2/project.godot ]] || { log "--stage needs a Godot project folder"; exit 2; }
  stage_project "$2"
else
  stage_project examples/godot
fi
log "addon: $root/$bin/libhrt_godot.so ($(stat -c %s "$bin/libhrt_godot.so") bytes)"
echo "$root/$bin/libhrt_godot.so"
