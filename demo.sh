#!/usr/bin/env bash
# Builds the hrt command-line tool (Release, build/) and shows it working on the project's own demo
# export, examples/demo: what is in it, whether it is valid, and a pose evaluated at two frames.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"

EXPORT=examples/demo
CLIP=Hop_Idle
FRAMES=1,12
HRT=build/hrt

section() { printf '\n==== %s ====\n' "$*"; }

section "Dependencies"
./scripts/install-deps.sh

section "Building hrt (Release, build/)"
./scripts/build.sh release hrt

section "hrt info $EXPORT"
"$HRT" info "$EXPORT"

section "hrt validate $EXPORT"
# Exit status 0: valid (warnings allowed); 1: errors found; 2: could not be loaded.
status=0
"$HRT" validate "$EXPORT" || status=$?
echo "(hrt validate exit status: $status)"
if [[ $status -ne 0 ]]; then
  echo "demo.sh: the demo export did not validate" >&2
  exit 1
fi

section "hrt pose $EXPORT --clip $CLIP --frames $FRAMES  (summary of the JSON)"
"$HRT" pose "$EXPORT" --clip "$CLIP" --frames "$FRAMES" | python3 scripts/pose_summary.py

section "Done"
echo "Run ./test.sh to build everything and run the full test suite."
