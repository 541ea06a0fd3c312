#!/usr/bin/env bash
# Installs a build into a temporary prefix and builds the examples against it the way users do:
# examples/cpp_game_loop with CMake (find_package(hrt), hrt::hrt_static), examples/c_minimal with
# CMake (hrt::hrt) and with pkg-config (hrt.pc, the shared library); then runs all three and the
# installed CLI on examples/demo.
#
#   install_test.sh BUILD_DIR SOURCE_DIR WORK_DIR LIBDIR [SKIP_REASON]
#
# With SKIP_REASON it prints the reason and exits 77, which CTest reports as skipped.
set -euo pipefail
build=$1 src=$2 work=$3 libdir=$4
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

step "cmake --install into $prefix"
cmake --install "$build" --prefix "$prefix" >"$work/install.log"
for f in include/hrt/hrt.h include/hrt/playback.hpp include/hrt/load.hpp bin/hrt \
         "$libdir/libhrt.a" "$libdir/libhrt.so" "$libdir/pkgconfig/hrt.pc" \
         "$libdir/cmake/hrt/hrtConfig.cmake" "$libdir/cmake/hrt/hrtConfigVersion.cmake"; do
  [[ -e "$prefix/$f" ]] || fail "$f was not installed"
done
"$prefix/bin/hrt" info "$demo" >"$work/hrt_info.txt" || fail "the installed hrt CLI failed"
expect "$work/hrt_info.txt" "Hop_Walk"
# c_minimal is a game that ships compiled projects: it opens a .hrt.
"$prefix/bin/hrt" convert "$demo" -o "$work/demo.hrt" >"$work/convert.log" || fail "the installed hrt convert failed"

# The consumers build with the same compilers as hrt; Ninja when there is one.
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)

step "CMake consumer: examples/cpp_game_loop against hrt::hrt_static"
cmake -S "$src/examples/cpp_game_loop" -B "$work/cpp_game_loop" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$prefix" -DHRT_EXAMPLE_STATIC=ON >"$work/cpp_game_loop.configure.log" \
  || { cat "$work/cpp_game_loop.configure.log"; fail "configuring cpp_game_loop"; }
cmake --build "$work/cpp_game_loop" >"$work/cpp_game_loop.build.log" \
  || { cat "$work/cpp_game_loop.build.log"; fail "building cpp_game_loop"; }
"$work/cpp_game_loop/cpp_game_loop" "$demo" Hop_Walk 1 >"$work/cpp_game_loop.txt"
expect "$work/cpp_game_loop.txt" "^0\.1667 s: sound .*audio/hop\.wav at frame 5$"
expect "$work/cpp_game_loop.txt" "^0\.6667 s: clip looped"
expect "$work/cpp_game_loop.txt" "frames drawn, [1-9][0-9]* triangles"
loaded=$(ldd "$work/cpp_game_loop/cpp_game_loop")
[[ "$loaded" != *libhrt.so* ]] || fail "cpp_game_loop, linked with hrt::hrt_static, loads libhrt.so"

step "CMake consumer: examples/c_minimal against hrt::hrt"
cmake -S "$src/examples/c_minimal" -B "$work/c_minimal" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$prefix" >"$work/c_minimal.configure.log" \
  || { cat "$work/c_minimal.configure.log"; fail "configuring c_minimal"; }
cmake --build "$work/c_minimal" >"$work/c_minimal.build.log" \
  || { cat "$work/c_minimal.build.log"; fail "building c_minimal"; }
"$work/c_minimal/c_minimal" "$work/demo.hrt" Hop_Walk >"$work/c_minimal.txt"
expect "$work/c_minimal.txt" "^clip Hop_Props: props, 24 frames$"
expect "$work/c_minimal.txt" "^step [0-9]+: sound hop\.wav at frame 5 \(.*audio/hop\.wav\)$"
expect "$work/c_minimal.txt" "^draw: [1-9][0-9]* vertices"
# It must have loaded the installed library, not the build tree's.
# (ldd's output is kept first: grep -q closing the pipe early would fail the pipeline.)
loaded=$(ldd "$work/c_minimal/c_minimal")
[[ "$loaded" == *"$prefix/$libdir/libhrt.so"* ]] || fail "c_minimal does not load the installed libhrt.so"

step "pkg-config consumer: examples/c_minimal with hrt.pc"
export PKG_CONFIG_PATH="$prefix/$libdir/pkgconfig"
pkg-config --exists hrt || fail "pkg-config does not find hrt.pc"
[[ "$(pkg-config --modversion hrt)" == "$(grep -m1 -o 'HRT_VERSION_MAJOR [0-9]*' "$prefix/include/hrt/hrt.h" | cut -d' ' -f2)."* ]] \
  || fail "hrt.pc's version does not match hrt.h"
# shellcheck disable=SC2046  # pkg-config's output is a list of words by design
cc -std=c99 -Wall -Wextra -Werror -pedantic "$src/examples/c_minimal/main.c" -o "$work/c_minimal_pc" \
   $(pkg-config --cflags --libs hrt) || fail "building c_minimal with pkg-config"
LD_LIBRARY_PATH="$prefix/$libdir" "$work/c_minimal_pc" "$work/demo.hrt" Hop_Walk >"$work/c_minimal_pc.txt"
cmp -s "$work/c_minimal.txt" "$work/c_minimal_pc.txt" || fail "the pkg-config build prints other results"

rm -rf "$work"
step "ok"
