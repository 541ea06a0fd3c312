#!/usr/bin/env bash
# The release packages: runs CPack (.deb and .tar.gz) on a built tree, unpacks the .deb with
# dpkg-deb -x and the .tar.gz with tar, and builds examples/c_minimal against each unpacked tree
# with its pkg-config file, then runs it on the demo converted by the packaged CLI.
#
#   package_test.sh BUILD_DIR SOURCE_DIR WORK_DIR [SKIP_REASON]
set -euo pipefail
build=$1 src=$2 work=$3
if [[ $# -ge 4 && -n "$4" ]]; then
  echo "package test skipped: $4"
  exit 77
fi
for tool in cpack dpkg-deb tar pkg-config cc; do
  command -v "$tool" >/dev/null || { echo "package test skipped: no $tool"; exit 77; }
done
fail() { printf 'package test FAILED: %s\n' "$*" >&2; exit 1; }
rm -rf "$work"
mkdir -p "$work"

echo "== cpack -G DEB;TGZ"
(cd "$work" && cpack --config "$build/CPackConfig.cmake" -G "DEB;TGZ" -B "$work/out" >"$work/cpack.log" 2>&1) \
  || { cat "$work/cpack.log"; fail "cpack"; }
deb=$(ls "$work"/out/*.deb) tgz=$(ls "$work"/out/*.tar.gz)
echo "$(basename "$deb"): $(stat -c %s "$deb") bytes; $(basename "$tgz"): $(stat -c %s "$tgz") bytes"

# consume TREE: c_minimal built and run against an unpacked package.
consume() {
  local tree=$1 name=$2
  local pcdir
  pcdir=$(dirname "$(find "$tree" -name hrt_runtime.pc | head -1)")
  [[ -d "$pcdir" ]] || fail "$name holds no hrt_runtime.pc"
  local libdir hrt
  libdir=$(cd "$pcdir/.." && pwd)
  hrt=$(find "$tree" -path '*/bin/hrt' | head -1)
  [[ -x "$hrt" ]] || fail "$name holds no bin/hrt"
  # shellcheck disable=SC2046  # pkg-config's output is a list of words by design
  cc -std=c99 -Wall -Wextra -Werror -pedantic "$src/examples/c_minimal/main.c" -o "$work/c_minimal_$name" \
     $(PKG_CONFIG_PATH="$pcdir" pkg-config --cflags --libs hrt_runtime) || fail "building c_minimal against $name"
  LD_LIBRARY_PATH="$libdir" "$hrt" convert "$src/examples/demo" -o "$work/demo_$name.hrt" >/dev/null \
    || fail "the hrt CLI of $name"
  LD_LIBRARY_PATH="$libdir" "$work/c_minimal_$name" "$work/demo_$name.hrt" Hop_Walk >"$work/c_minimal_$name.txt" \
    || fail "c_minimal against $name"
  grep -Eq "^draw: [1-9][0-9]* vertices" "$work/c_minimal_$name.txt" || { cat "$work/c_minimal_$name.txt"; fail "c_minimal against $name drew nothing"; }
  local loaded
  loaded=$(LD_LIBRARY_PATH="$libdir" ldd "$work/c_minimal_$name")
  [[ "$loaded" == *"$libdir/libhrt_runtime.so.0"* ]] || fail "c_minimal does not load $name's libhrt_runtime.so.0"
  echo "$name: c_minimal built, linked and run against it"
}

echo "== dpkg-deb -x"
dpkg-deb -x "$deb" "$work/deb"
dpkg-deb -f "$deb" Package Version Depends | sed 's/^/   /'
consume "$work/deb" deb
echo "== tar -xzf"
mkdir -p "$work/tgz"
tar -xzf "$tgz" -C "$work/tgz"
consume "$work/tgz" tgz
rm -rf "$work"
echo "== ok"
