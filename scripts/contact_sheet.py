#!/usr/bin/env python3
"""Look at what hrt draws: one labelled contact sheet of a mid frame of every clip of every export.

    scripts/contact_sheet.py -o sheets.png EXPORT...          # folders, .tbg or .hrt
    scripts/contact_sheet.py -o sly.png ../shared/samples/tbg_sly_character --size 320

Each cell is `hrt render EXPORT --clip CLIP --frame MID` (MID = the clip's middle frame, its
automatic view), with export, clip and frame written under it; a clip that fails to render gets a
grey cell with the error's first line. The cells are joined with ImageMagick's `montage`
(Debian packages imagemagick and fonts-dejavu-core, installed on first use when missing). A character with a part in the
wrong place is a bug whether or not reference data exists: open the sheet and look.
"""

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import textwrap

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_HRT = os.path.normpath(os.path.join(HERE, "..", "build", "hrt"))


FONT = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"  # ImageMagick has no usable default font


def ensure_montage():
    if shutil.which("montage") and os.path.exists(FONT):
        return
    sudo = [] if os.geteuid() == 0 else ["sudo"]
    print("contact_sheet: installing imagemagick and fonts-dejavu-core", file=sys.stderr)
    env = dict(os.environ, DEBIAN_FRONTEND="noninteractive")
    subprocess.run(sudo + ["apt-get", "install", "-y", "--no-install-recommends", "imagemagick",
                           "fonts-dejavu-core"], check=True, env=env)


def run(args):
    return subprocess.run(args, capture_output=True, text=True)


def clips_of(hrt, export):
    r = run([hrt, "info", export, "--clips"])
    if r.returncode != 0:
        raise RuntimeError(first_line(r.stderr) or "hrt info failed")
    return [c for c in r.stdout.split("\n") if c]


def length_of(hrt, export, clip):
    r = run([hrt, "pose", export, "--clip", clip, "--frames", "1"])
    if r.returncode != 0:
        raise RuntimeError(first_line(r.stderr) or "hrt pose failed")
    return float(json.loads(r.stdout)["length"])


def first_line(text):
    lines = [l for l in text.strip().split("\n") if l.strip()]
    return lines[0][:120] if lines else ""


def error_cell(path, size, message):
    subprocess.run(["convert", "-size", "%dx%d" % (size, size), "xc:#bbbbbb", "-fill", "#600000",
                    "-font", FONT, "-pointsize", "11", "-gravity", "center", "-annotate", "0",
                    ("failed:\n" + textwrap.fill(message, 36)).replace("%", "%%"),
                    path], check=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("exports", nargs="+", metavar="EXPORT")
    ap.add_argument("-o", "--output", required=True, help="the contact sheet (.png)")
    ap.add_argument("--hrt", default=DEFAULT_HRT, help="the hrt binary (default: build/hrt)")
    ap.add_argument("--size", type=int, default=256, help="cell side in pixels (default 256)")
    ap.add_argument("--columns", type=int, default=6, help="cells per row (default 6)")
    ap.add_argument("--background", default="#f4f1ea")
    a = ap.parse_args()
    if not os.access(a.hrt, os.X_OK):
        sys.exit("contact_sheet: %s is not an executable; build it with ./scripts/build.sh release hrt" % a.hrt)
    ensure_montage()

    cells = []  # (label, png)
    failures = 0
    with tempfile.TemporaryDirectory() as tmp:
        for export in a.exports:
            name = os.path.basename(os.path.normpath(export))
            try:
                clips = clips_of(a.hrt, export)
            except RuntimeError as e:
                png = os.path.join(tmp, "%d.png" % len(cells))
                error_cell(png, a.size, str(e))
                cells.append(("%s\n(not loaded)" % name, png))
                failures += 1
                continue
            for clip in clips:
                png = os.path.join(tmp, "%d.png" % len(cells))
                label = "%s\n%s" % (name, clip)
                try:
                    length = length_of(a.hrt, export, clip)
                    frame = max(1, int((length + 1) // 2))
                    label += "\nframe %d of %g" % (frame, length)
                    r = run([a.hrt, "render", export, "--clip", clip, "--frame", str(frame), "--size",
                             "%dx%d" % (a.size, a.size), "--background", a.background, "-o", png])
                    if r.returncode != 0:
                        raise RuntimeError(first_line(r.stderr) or "hrt render failed")
                except RuntimeError as e:
                    error_cell(png, a.size, str(e))
                    failures += 1
                cells.append((label, png))
                print("  %s" % label.replace("\n", " / "))
        args = ["montage", "-background", "white", "-font", FONT, "-pointsize", "11"]
        for label, png in cells:
            args += ["-label", label.replace("%", "%%"), png]
        args += ["-tile", "%dx" % a.columns, "-geometry", "+6+6", a.output]
        subprocess.run(args, check=True)
    print("contact_sheet: %d cells, %d failed, written to %s" % (len(cells), failures, a.output))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
