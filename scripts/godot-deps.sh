#!/usr/bin/env bash
# Installs Godot 3 (Debian's godot3, godot3-server, godot3-runner) and prepares the GDNative C
# headers the addon (godot/native) builds against, outside the clone:
#
#   ${HRT_GODOT_DEPS:-${XDG_CACHE_HOME:-$HOME/.cache}/hrt/godot-deps}/<stamp>/include/
#
# The headers come from Debian's godot3 source package at the installed engine's version
# (scripts/apt-source.sh: a private APT configuration, deb-src lines derived from the machine's
# sources). gdnative_api_struct.gen.h is not in the source tree: Godot's build generates it from
# modules/gdnative/gdnative_api.json with modules/gdnative/gdnative_builders.py, and so does this
# script (scripts/godot_api_header.py drives that builder outside SCons). Nothing of it is
# committed. <stamp> names the source version, so a new engine build gets new headers.
#
# Prints the include directory on its last line of standard output.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
log() { echo "godot-deps: $*" >&2; }

need=()
for pkg in godot3 godot3-server xvfb xauth libgl1-mesa-dri python3 dpkg-dev; do
  dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q 'install ok installed' || need+=("$pkg")
done
if [[ ${#need[@]} -gt 0 ]]; then
  SUDO=()
  if [[ $(id -u) -ne 0 ]]; then
    command -v sudo >/dev/null || { log "not root and no sudo; as root: apt-get install ${need[*]}"; exit 1; }
    SUDO=(sudo)
  fi
  log "installing ${need[*]}"
  "${SUDO[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -q >&2
  "${SUDO[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${need[@]}" >&2
fi

src=$(dpkg-query -W -f='${source:Package}=${source:Version}' godot3-server)
stamp_text="$src recipe-1"
stamp=$(printf '%s' "$stamp_text" | sha256sum | cut -c1-16)
root=${HRT_GODOT_DEPS:-${XDG_CACHE_HOME:-$HOME/.cache}/hrt/godot-deps}
prefix=$root/$stamp
if [[ -f $prefix/.complete ]]; then
  log "cached: $prefix ($stamp_text)"
  echo "$prefix/include"
  exit 0
fi
log "preparing $prefix ($stamp_text)"
rm -rf "$prefix"
mkdir -p "$prefix"/{src,include}
./scripts/apt-source.sh "$prefix/apt" "$prefix/src" "$src"
tree=$(find "$prefix/src" -maxdepth 1 -mindepth 1 -type d | head -1)
[[ -n $tree && -d $tree/modules/gdnative/include ]] || { log "the godot3 source has no modules/gdnative/include"; exit 1; }
cp -r "$tree/modules/gdnative/include/." "$prefix/include/"
python3 scripts/godot_api_header.py "$tree/modules/gdnative" "$prefix/include/gdnative_api_struct.gen.h"
[[ -s $prefix/include/gdnative_api_struct.gen.h ]] || { log "gdnative_api_struct.gen.h was not generated"; exit 1; }
rm -rf "$prefix/src" "$prefix/apt"
printf '%s\n' "$stamp_text" > "$prefix/.complete"
log "done: $prefix"
echo "$prefix/include"
