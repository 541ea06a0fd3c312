#!/usr/bin/env bash
# Installs a build into a temporary prefix and builds the examples against it the way users do:
# examples/cpp_game_loop with CMake (find_package(hrt)) against hrt::hrt_static and against the
# shared hrt::hrt, examples/c_minimal with CMake (hrt::hrt_runtime) and with pkg-config
# (hrt_runtime.pc), and statically, and the CLI from tools/ alone against the shared libraries;
# then runs them and the installed CLI on examples/demo. Checks
# what the shared libraries export (exported_symbols.sh) and that the runtime needs no
# third-party library.
#
#   install_test.sh BUILD_DIR SOURCE_DIR WORK_DIR LIBDIR [SKIP_REASON]
#
# With SKIP_REASON it prints the reason and exits 77, which CTest reports as skipped.
set -euo pipefail
build=$1 src=$2 work=$3 libdir=$4
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
if [[ $# -ge 5 && -n "$5" ]]; then
  echo "install test skipped: $5"
  exit 77
fi
demo=$src/examples/demo
prefix=$work/prefix
rm -rf "$work"
mkdir -p "$work"

step() { printf '== %s\n' "$*"; }
fail() { printf 'install test FAILED: %s\n' "$*" >&2; exit 1; }
# expect FILE PATTERN: the output of a consumer must show what it was asked to do.
expect() { grep -Eq "$2" "$1" || { cat "$1"; fail "$(basename "$1") lacks /$2/"; }; }
# consumer EXAMPLE BUILD_NAME [CMAKE_ARGS...]: configures and builds examples/EXAMPLE in $work/BUILD_NAME
# against the installed package.
consumer() {
  local example=$1 name=$2
  shift 2
  cmake -S "$src/examples/$example" -B "$work/$name" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release \
        -DCMAKE_PREFIX_PATH="$prefix" "$@" >"$work/$name.configure.log" \
    || { cat "$work/$name.configure.log"; fail "configuring $name"; }
  cmake --build "$work/$name" >"$work/$name.build.log" || { cat "$work/$name.build.log"; fail "building $name"; }
}

step "cmake --install into $prefix"
cmake --install "$build" --prefix "$prefix" >"$work/install.log"
for f in include/hrt/hrt.h include/hrt/hrt_import.h include/hrt/playback.hpp include/hrt/load.hpp \
         include/hrt/open.hpp include/hrt/export.hpp bin/hrt \
         "$libdir/libhrt_runtime.a" "$libdir/libhrt_runtime.so" "$libdir/libhrt_runtime.so.0" \
         "$libdir/libhrt_import.a" "$libdir/libhrt_import.so" "$libdir/libhrt_import.so.0" \
         "$libdir/pkgconfig/hrt.pc" "$libdir/pkgconfig/hrt_runtime.pc" \
         "$libdir/cmake/hrt/hrtConfig.cmake" "$libdir/cmake/hrt/hrtConfigVersion.cmake"; do
  [[ -e "$prefix/$f" ]] || fail "$f was not installed"
done
if [[ -e "$build/src/render/gl/libhrt_gl.a" ]]; then
  for f in include/hrt/gl_renderer.hpp "$libdir/libhrt_gl.a" "$libdir/cmake/hrt/hrtGlTargets.cmake"; do
    [[ -e "$prefix/$f" ]] || fail "$f was not installed"
  done
fi
"$prefix/bin/hrt" info "$demo" >"$work/hrt_info.txt" || fail "the installed hrt CLI failed"
expect "$work/hrt_info.txt" "Hop_Walk"
"$prefix/bin/hrt" --version >"$work/hrt_version.txt" || fail "hrt --version failed"
expect "$work/hrt_version.txt" "^hrt [0-9]+\.[0-9]+\.[0-9]+$"
expect "$work/hrt_version.txt" "^\.hrt format [0-9]+\.[0-9]+$"

step "exported symbols and dependencies of the shared libraries"
for lib in libhrt_runtime.so libhrt_import.so; do
  "$here/exported_symbols.sh" "$prefix/$libdir/$lib" || fail "$lib exports more than hrt's API"
done
needed=$(readelf -d "$prefix/$libdir/libhrt_runtime.so" | grep NEEDED || true)
for dep in pugixml zip polyclipping epoxy; do
  [[ "$needed" != *"lib$dep"* ]] || fail "libhrt_runtime.so needs lib$dep"
done
[[ "$(readelf -d "$prefix/$libdir/libhrt_runtime.so")" == *"SONAME"*"libhrt_runtime.so.0]"* ]] \
  || fail "libhrt_runtime.so's SONAME is not libhrt_runtime.so.0"
# c_minimal is a game that ships compiled projects: it opens a .hrt.
"$prefix/bin/hrt" convert "$demo" -o "$work/demo.hrt" >"$work/convert.log" || fail "the installed hrt convert failed"

# The consumers build with the same compilers as hrt; Ninja when there is one.
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)

step "CMake consumer: examples/cpp_game_loop against hrt::hrt_static"
consumer cpp_game_loop cpp_game_loop -DHRT_EXAMPLE_STATIC=ON
"$work/cpp_game_loop/cpp_game_loop" "$demo" Hop_Walk 1 >"$work/cpp_game_loop.txt"
expect "$work/cpp_game_loop.txt" "^0\.1667 s: sound .*audio/hop\.wav at frame 5$"
expect "$work/cpp_game_loop.txt" "^0\.6667 s: clip looped"
expect "$work/cpp_game_loop.txt" "frames drawn, [1-9][0-9]* triangles"
loaded=$(ldd "$work/cpp_game_loop/cpp_game_loop")
[[ "$loaded" != *libhrt_* ]] || fail "cpp_game_loop, linked with hrt::hrt_static, loads a shared hrt library"

step "CMake consumer: examples/cpp_game_loop against the shared hrt::hrt (its C++ API is exported)"
consumer cpp_game_loop cpp_game_loop_shared
"$work/cpp_game_loop_shared/cpp_game_loop" "$demo" Hop_Walk 1 >"$work/cpp_game_loop_shared.txt"
cmp -s "$work/cpp_game_loop.txt" "$work/cpp_game_loop_shared.txt" || fail "the shared cpp_game_loop prints other results"
loaded=$(ldd "$work/cpp_game_loop_shared/cpp_game_loop")
[[ "$loaded" == *"$prefix/$libdir/libhrt_import.so"* && "$loaded" == *"$prefix/$libdir/libhrt_runtime.so"* ]] \
  || fail "the shared cpp_game_loop does not load the installed libraries"

step "CMake consumer: examples/c_minimal against hrt::hrt_runtime"
consumer c_minimal c_minimal
"$work/c_minimal/c_minimal" "$work/demo.hrt" Hop_Walk >"$work/c_minimal.txt"
expect "$work/c_minimal.txt" "^clip Hop_Props: props, 24 frames$"
expect "$work/c_minimal.txt" "^step [0-9]+: sound hop\.wav at frame 5 \(.*audio/hop\.wav\)$"
expect "$work/c_minimal.txt" "^draw: [1-9][0-9]* vertices"
# It must have loaded the installed library, not the build tree's.
# (ldd's output is kept first: grep -q closing the pipe early would fail the pipeline.)
loaded=$(ldd "$work/c_minimal/c_minimal")
[[ "$loaded" == *"$prefix/$libdir/libhrt_runtime.so"* ]] || fail "c_minimal does not load the installed libhrt_runtime.so"
for lib in libhrt_import libzip libpugixml libpolyclipping; do
  [[ "$loaded" != *"$lib"* ]] || fail "c_minimal, a runtime-only program, loads $lib"
done

step "the hrt CLI built from tools/ alone against the installed shared libraries (public API only)"
# -O0: this proves what the tools compile and link against, not their speed.
cmake -S "$src/tools" -B "$work/tools" "${generator[@]}" -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG=-O0 \
      -DCMAKE_PREFIX_PATH="$prefix" >"$work/tools.configure.log" || { cat "$work/tools.configure.log"; fail "configuring tools/"; }
cmake --build "$work/tools" --parallel "${HRT_JOBS:-2}" --target hrt >"$work/tools.build.log" \
  || { cat "$work/tools.build.log"; fail "building the CLI against the installed package"; }
loaded=$(ldd "$work/tools/bin/hrt")
[[ "$loaded" == *"$prefix/$libdir/libhrt_import.so"* && "$loaded" == *"$prefix/$libdir/libhrt_runtime.so"* ]] \
  || fail "the CLI built from tools/ does not load the installed libraries"
"$work/tools/bin/hrt" info "$demo" >"$work/tools_hrt_info.txt" || fail "the CLI built from tools/ failed"
cmp -s "$work/hrt_info.txt" "$work/tools_hrt_info.txt" || fail "the CLI built from tools/ prints another 'hrt info'"

step "pkg-config consumers: examples/c_minimal with hrt_runtime.pc, hrt.pc, and statically"
export PKG_CONFIG_PATH="$prefix/$libdir/pkgconfig"
pkg-config --exists hrt hrt_runtime || fail "pkg-config does not find hrt.pc and hrt_runtime.pc"
[[ "$(pkg-config --modversion hrt_runtime)" == "$(grep -m1 -o 'HRT_VERSION_MAJOR [0-9]*' "$prefix/include/hrt/hrt.h" | cut -d' ' -f2)."* ]] \
  || fail "hrt_runtime.pc's version does not match hrt.h"
# No third-party include path reaches C users.
for pc in hrt hrt_runtime; do
  read -r -a cflags <<<"$(pkg-config --cflags "$pc")"
  [[ ${#cflags[@]} == 1 && "${cflags[0]}" == -I* && "$(realpath "${cflags[0]#-I}")" == "$(realpath "$prefix/include")" ]] \
    || fail "$pc.pc's cflags are not just hrt's include folder: ${cflags[*]}"
done
# shellcheck disable=SC2046  # pkg-config's output is a list of words by design
cc -std=c99 -Wall -Wextra -Werror -pedantic "$src/examples/c_minimal/main.c" -o "$work/c_minimal_pc" \
   $(pkg-config --cflags --libs hrt_runtime) || fail "building c_minimal with pkg-config"
LD_LIBRARY_PATH="$prefix/$libdir" "$work/c_minimal_pc" "$work/demo.hrt" Hop_Walk >"$work/c_minimal_pc.txt"
cmp -s "$work/c_minimal.txt" "$work/c_minimal_pc.txt" || fail "the pkg-config build prints other results"
# shellcheck disable=SC2046
cc -std=c99 -Wall -Wextra -Werror -pedantic "$src/examples/c_minimal/main.c" -o "$work/c_minimal_import" \
   $(pkg-config --cflags --libs hrt) || fail "building c_minimal with hrt.pc"
# A runtime-only game linked statically: libhrt_runtime.a needs nothing but the C++ runtime.
# shellcheck disable=SC2046
cc -std=c99 -O2 $(pkg-config --cflags hrt_runtime) "$src/examples/c_minimal/main.c" -o "$work/c_minimal_static" \
   "$prefix/$libdir/libhrt_runtime.a" -lstdc++ -lm -pthread || fail "linking c_minimal statically with libhrt_runtime.a alone"
"$work/c_minimal_static" "$work/demo.hrt" Hop_Walk >"$work/c_minimal_static.txt"
cmp -s "$work/c_minimal.txt" "$work/c_minimal_static.txt" || fail "the static c_minimal prints other results"
strip -o "$work/c_minimal_static.stripped" "$work/c_minimal_static"
echo "c_minimal linked statically with libhrt_runtime.a: $(stat -c %s "$work/c_minimal_static.stripped") bytes stripped"
for lib in libhrt_runtime.so libhrt_import.so; do
  strip -o "$work/$lib.stripped" "$prefix/$libdir/$lib"
  echo "$lib: $(stat -c %s "$work/$lib.stripped") bytes stripped"
done

rm -rf "$work"
step "ok"
