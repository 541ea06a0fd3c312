#!/usr/bin/env bash
# Makes docs/images/godot-editor.png: the example scene (examples/godot) open in the Godot 3 editor
# under Xvfb, its characters previewed. Not part of ./test.sh (a picture for the README).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
./scripts/build-godot.sh >/dev/null
shot=build-godot/example-shot
rm -rf "$shot"
mkdir -p "$shot/addons"
cp -r examples/godot/. "$shot/"
cp -r tests/godot/editor_screenshot "$shot/addons/hrt_screenshot"
sed -i 's/^enabled=PoolStringArray( "hrt" )/enabled=PoolStringArray( "hrt", "hrt_screenshot" )/' "$shot/project.godot"
# The first run imports the exports; the second opens the scene and takes the picture.
xvfb-run -a -s "-screen 0 1280x800x24" godot3 --editor --quit --path "$shot" >/dev/null 2>&1 || true
HRT_SCREENSHOT=$PWD/docs/images/godot-editor.png timeout 120 \
  xvfb-run -a -s "-screen 0 1280x800x24" godot3 --editor --resolution 1280x800 --path "$shot" >/dev/null 2>&1 || true
ls -l docs/images/godot-editor.png
