#!/usr/bin/env bash
# Builds the C/C++ libraries the WebAssembly build of hrt links (zlib, libzip, pugixml,
# polyclipping, GoogleTest) with Debian's emscripten, from Debian's own source packages, into a
# prefix outside the clone:
#
#   ${HRT_WEB_DEPS:-${XDG_CACHE_HOME:-$HOME/.cache}/hrt/web-deps}/<stamp>/
#
# <stamp> names the emscripten version and the source package versions, so a new toolchain or a
# new Debian point release builds a new prefix and an old one is never half-reused. Emscripten's
# "ports" would download their sources from elsewhere; this machine reaches Debian's archive only,
# so the sources come through `apt-get source` with a private APT configuration under the prefix
# (scripts/apt-source.sh) whose deb-src lines are derived from the machine's existing /etc/apt
# sources: no other host is named anywhere.
#
# Header-only libraries (stb, CLI11, nlohmann-json) are copied from the Debian -dev packages
# install-deps.sh installs: they contain no compiled code, so the host's headers are the sources.
#
# Prints the prefix on its last line of standard output. HRT_JOBS sets the parallelism (default 2).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

jobs=${HRT_JOBS:-2}
log() { echo "web-deps: $*" >&2; }

command -v emcc >/dev/null || { log "emcc not found (apt-get install emscripten)"; exit 1; }
emver=$(emcc -dumpversion 2>/dev/null || emcc --version | head -1)
# The source packages of the host's own -dev packages, at the same versions (same archive).
binaries=(zlib1g-dev libzip-dev libpugixml-dev libpolyclipping-dev)
sources=()
stamp_text="emcc-$emver"
for b in "${binaries[@]}"; do
  src=$(dpkg-query -W -f='${source:Package}=${source:Version}' "$b" 2>/dev/null) ||
    { log "$b is not installed (scripts/install-deps.sh installs it)"; exit 1; }
  sources+=("$src")
  stamp_text+=" $src"
done
pkgver() { dpkg-query -W -f='${source:Version}' "$1" 2>/dev/null || echo unknown; }
stamp_text+=" googletest-$(pkgver googletest) recipe-4"
stamp=$(printf '%s' "$stamp_text" | sha256sum | cut -c1-16)
root=${HRT_WEB_DEPS:-${XDG_CACHE_HOME:-$HOME/.cache}/hrt/web-deps}
prefix=$root/$stamp
if [[ -f $prefix/.complete ]]; then
  log "cached: $prefix ($stamp_text)"
  echo "$prefix"
  exit 0
fi
# An interrupted build resumes: each step below is skipped when what it installs is there.
log "building into $prefix ($stamp_text)"
mkdir -p "$prefix"/{src,build}

srcdir() { find "$prefix/src" -maxdepth 1 -mindepth 1 -type d -name "$1-*" | head -1; }
if [[ ! -f $prefix/src/.fetched ]]; then
  ./scripts/apt-source.sh "$prefix/apt" "$prefix/src" "${sources[@]}"
  touch "$prefix/src/.fetched"
fi
[[ -n $(srcdir zlib) && -n $(srcdir libzip) && -n $(srcdir pugixml) && -n $(srcdir libpolyclipping) ]] ||
  { log "apt-get source did not unpack every source package"; exit 1; }
cm() {   # cm NAME SOURCE_DIR [cmake args…]
  local name=$1 src=$2
  shift 2
  [[ -f $prefix/build/$name.done ]] && return 0
  log "building $name"
  emcmake cmake -S "$src" -B "$prefix/build/$name" -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_INSTALL_PREFIX="$prefix" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_FIND_ROOT_PATH="$prefix" \
    -DBUILD_SHARED_LIBS=OFF -DCMAKE_POLICY_DEFAULT_CMP0077=NEW "$@" >&2
  cmake --build "$prefix/build/$name" --parallel "$jobs" >&2
  cmake --install "$prefix/build/$name" >&2
  touch "$prefix/build/$name.done"
}

# zlib's own CMake build makes a shared library too, which emscripten cannot; its configure
# script builds the static one alone.
z=$(srcdir zlib)
[[ -f $prefix/lib/libz.a ]] || (log "building zlib"; cd "$z" && CHOST= emconfigure ./configure --static --prefix="$prefix" >&2 && emmake make -j"$jobs" libz.a >&2 &&
  mkdir -p "$prefix/lib" "$prefix/include" && cp zlib.h zconf.h "$prefix/include/" && cp libz.a "$prefix/lib/")
[[ -f $prefix/lib/libz.a && -f $prefix/include/zlib.h ]] || { log "zlib did not install"; exit 1; }

cm libzip "$(srcdir libzip)" -DENABLE_BZIP2=OFF -DENABLE_LZMA=OFF -DENABLE_ZSTD=OFF -DENABLE_OPENSSL=OFF \
  -DENABLE_GNUTLS=OFF -DENABLE_MBEDTLS=OFF -DENABLE_COMMONCRYPTO=OFF -DENABLE_WINDOWS_CRYPTO=OFF \
  -DBUILD_TOOLS=OFF -DBUILD_REGRESS=OFF -DBUILD_EXAMPLES=OFF -DBUILD_DOC=OFF \
  -DZLIB_LIBRARY="$prefix/lib/libz.a" -DZLIB_INCLUDE_DIR="$prefix/include" \
  `# CMake's check_type_size misreads emscripten's objects (it finds 9): wasm32 sizes stated` \
  -DHAVE_SIZEOF_OFF_T=TRUE -DSIZEOF_OFF_T=8 -DHAVE_SIZEOF_SIZE_T=TRUE -DSIZEOF_SIZE_T=4
# C++ libraries use WebAssembly exceptions, as hrt does (web/CMakeLists.txt): the two exception
# models cannot be linked together.
cm pugixml "$(srcdir pugixml)" -DPUGIXML_BUILD_TESTS=OFF -DCMAKE_CXX_FLAGS=-fwasm-exceptions
cm polyclipping "$(srcdir libpolyclipping)/cpp" -DCMAKE_CXX_FLAGS=-fwasm-exceptions
cm googletest /usr/src/googletest -DBUILD_GMOCK=ON -DINSTALL_GTEST=ON -Dgtest_disable_pthreads=ON \
  -DCMAKE_CXX_FLAGS=-fwasm-exceptions

log "header-only libraries from the host's -dev packages"
mkdir -p "$prefix/include"
cp -r /usr/include/stb /usr/include/CLI /usr/include/nlohmann "$prefix/include/"

rm -rf "$prefix/build" "$prefix/src" "$prefix/apt"
printf '%s\n' "$stamp_text" > "$prefix/.complete"
log "done: $prefix"
echo "$prefix"
