#!/usr/bin/env bash
# Fetches and unpacks Debian source packages without touching the machine's APT state:
#
#   scripts/apt-source.sh WORK_DIR DEST_DIR PACKAGE[=VERSION]...
#
# WORK_DIR gets a private APT configuration (its own sources list, state and cache); DEST_DIR gets
# the unpacked sources (apt-get source --only-source). The deb-src lines are derived from the
# machine's existing /etc/apt sources (deb822 files get "Types: deb-src", one-line files have
# their "deb " lines turned into "deb-src "), so no other host is named anywhere. Used by
# web-deps.sh (the web build's libraries) and godot-deps.sh (Godot's GDNative headers).
set -euo pipefail
[[ $# -ge 3 ]] || { echo "usage: scripts/apt-source.sh WORK_DIR DEST_DIR PACKAGE..." >&2; exit 2; }
work=$1
dest=$2
shift 2
mkdir -p "$work"/{lists/partial,cache/archives/partial,sources.list.d} "$dest"
for f in /etc/apt/sources.list.d/*.sources; do
  [[ -f $f ]] || continue
  sed -E 's/^Types:.*/Types: deb-src/' "$f" > "$work/sources.list.d/$(basename "$f")"
done
for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.list; do
  [[ -f $f ]] || continue
  grep -E '^[[:space:]]*deb[[:space:]]' "$f" | sed -E 's/^[[:space:]]*deb[[:space:]]/deb-src /' \
    > "$work/sources.list.d/$(basename "$f" .list)-src.list" || true
done
apt_opts=(-o "Dir::Etc::SourceList=/dev/null" -o "Dir::Etc::SourceParts=$work/sources.list.d"
          -o "Dir::State=$work" -o "Dir::State::Lists=$work/lists"
          -o "Dir::State::status=/var/lib/dpkg/status" -o "Dir::Cache=$work/cache"
          -o "Debug::NoLocking=1" -o "APT::Sandbox::User=$(id -un)")
echo "apt-source: apt-get update (private deb-src lists) and apt-get source $*" >&2
apt-get "${apt_opts[@]}" -q update >&2
(cd "$dest" && apt-get "${apt_opts[@]}" -q source --only-source "$@" >&2)
