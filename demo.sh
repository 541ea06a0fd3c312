#!/usr/bin/env bash
# Builds the hrt command-line tool (Release, build/) and shows it working on the project's own demo
# export, examples/demo: what is in it, whether it is valid, a pose evaluated at two frames, its
# events, renders; then the same export in the loose-sprite .tbg layout, examples/demo_loose.tbg.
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

section "hrt play: wave once, then walk; the events a game would get"
"$HRT" play "$EXPORT" --clip Hop_Wave --mode once --then Hop_Walk --seconds 1.6

section "hrt render: an animated GIF and a contact sheet"
mkdir -p out
"$HRT" render "$EXPORT" --clip Hop_Walk --size 320x400 --background '#f4f1ea' -o out/hop_walk.gif
"$HRT" render "$EXPORT" --clip Hop_Idle --frames 1..24 --size 160x200 --background '#f4f1ea' \
  --contact-sheet 6x4 -o out/hop_idle_contact_sheet.png

section "The same robot as a Harmony 22+ .tbg archive (loose PNG sprites, no spriteSheets.xml)"
"$HRT" validate examples/demo_loose.tbg
"$HRT" render examples/demo_loose.tbg --clip Hop_Wave --frame 10 --size 320x400 --background '#f4f1ea' \
  -o out/hop_wave_loose.png
echo
echo "Animated GIF:  $(pwd)/out/hop_walk.gif"
echo "Contact sheet: $(pwd)/out/hop_idle_contact_sheet.png"
echo "From the .tbg: $(pwd)/out/hop_wave_loose.png"

section "Done"
echo "Run ./test.sh to build everything and run the full test suite."
