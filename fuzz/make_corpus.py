#!/usr/bin/env python3
"""Writes the seed corpora of the fuzz targets to fuzz/corpus/<target>/ (see fuzz/README.md).

Every seed comes from the project itself: the demo export examples/demo (its XML files, a ZIP of
it, the .hrt `hrt convert` makes of it), a tiny export written here by hand ("mini", which has
what the demo lacks: skins, groups, props, stage nodes, every curve kind, constant channels, a
version attribute), small PNGs encoded here with zlib, and hand-written edge cases. Nothing comes
from /work/shared/samples or any other export without a licence.

  fuzz/make_corpus.py --hrt build/hrt      # the CLI makes the .hrt seeds; without it they are skipped

The output is deterministic (fixed ZIP timestamps), so re-running it changes no file.
"""

import argparse
import io
import os
import shutil
import struct
import subprocess
import sys
import tempfile
import zipfile
import zlib

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEMO = os.path.join(ROOT, "examples", "demo")
CORPUS = os.path.join(ROOT, "fuzz", "corpus")
XML_FILES = ["stage.xml", "skeleton.xml", "animation.xml", "drawingAnimation.xml", "spriteSheets.xml"]
SEPARATOR = b"--8<--"


def read(path):
    with open(path, "rb") as f:
        return f.read()


# ---- PNG ------------------------------------------------------------------------------------

def chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)


def png(width, height, colour_type, bit_depth, rows, palette=None, trns=None, interlace=0, idat_split=1):
    """rows: the filtered scanlines (filter byte included), already in pass order when interlaced."""
    ihdr = struct.pack(">IIBBBBB", width, height, bit_depth, colour_type, 0, 0, interlace)
    out = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr)
    if palette is not None:
        out += chunk(b"PLTE", palette)
    if trns is not None:
        out += chunk(b"tRNS", trns)
    data = zlib.compress(rows, 9)
    step = max(1, (len(data) + idat_split - 1) // idat_split)
    for i in range(0, len(data), step):
        out += chunk(b"IDAT", data[i:i + step])
    return out + chunk(b"IEND", b"")


def channels(colour_type):
    return {0: 1, 2: 3, 3: 1, 4: 2, 6: 4}[colour_type]


def scanline(width, colour_type, bit_depth, y, filter_type=0):
    """One row of a simple pattern, packed at bit_depth, with filter byte `filter_type` (the
    pattern is arbitrary data, so any filter byte decodes; the pixels just differ)."""
    n = channels(colour_type)
    if bit_depth < 8:
        bits = []
        for x in range(width):
            bits.append(((x + y) * 3) % (1 << bit_depth))
        per = 8 // bit_depth
        row = bytearray()
        for i in range(0, len(bits), per):
            v = 0
            for k, b in enumerate(bits[i:i + per]):
                v |= b << (8 - bit_depth * (k + 1))
            row.append(v)
        return bytes([filter_type]) + bytes(row)
    row = bytearray()
    for x in range(width):
        for c in range(n):
            v = (x * 37 + y * 11 + c * 80) & 0xFF
            if colour_type in (4, 6) and c == n - 1:
                v = (x * 64 + y * 32) & 0xFF   # alpha: transparent to opaque
            if colour_type == 3:
                v = (x + y) % 4
            row.append(v)
            if bit_depth == 16:
                row.append(v ^ 0x5A)
    return bytes([filter_type]) + bytes(row)


def image_rows(width, height, colour_type, bit_depth, filters=(0,)):
    return b"".join(scanline(width, colour_type, bit_depth, y, filters[y % len(filters)]) for y in range(height))


def adam7_rows(width, height, colour_type, bit_depth):
    passes = [(0, 0, 8, 8), (4, 0, 8, 8), (0, 4, 4, 8), (2, 0, 4, 4), (0, 2, 2, 4), (1, 0, 2, 2), (0, 1, 1, 2)]
    out = b""
    for x0, y0, dx, dy in passes:
        w = (width - x0 + dx - 1) // dx if width > x0 else 0
        h = (height - y0 + dy - 1) // dy if height > y0 else 0
        if w == 0 or h == 0:
            continue
        out += image_rows(w, h, colour_type, bit_depth)
    return out


def rgba_png(width, height, fill):
    row = b"\x00" + bytes(fill) * width
    return png(width, height, 6, 8, row * height)


def png_seeds():
    palette = bytes([255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255])
    seeds = {
        "gray1_8x3.png": png(8, 3, 0, 1, image_rows(8, 3, 0, 1)),
        "gray2_5x2.png": png(5, 2, 0, 2, image_rows(5, 2, 0, 2)),
        "gray4_3x3.png": png(3, 3, 0, 4, image_rows(3, 3, 0, 4)),
        "gray8_4x4_trns.png": png(4, 4, 0, 8, image_rows(4, 4, 0, 8), trns=b"\x00\x25"),
        "gray16_2x2.png": png(2, 2, 0, 16, image_rows(2, 2, 0, 16)),
        "rgb8_4x4_filters.png": png(4, 4, 2, 8, image_rows(4, 4, 2, 8, filters=(0, 1, 2, 3, 4))),
        "rgb16_3x2_trns.png": png(3, 2, 2, 16, image_rows(3, 2, 2, 16), trns=b"\x00\x25\x00\x25\x00\xA0"),
        "palette2_6x2_trns.png": png(6, 2, 3, 2, image_rows(6, 2, 3, 2), palette=palette, trns=b"\x00\x80"),
        "palette8_4x4.png": png(4, 4, 3, 8, image_rows(4, 4, 3, 8), palette=palette),
        "graya8_4x2.png": png(4, 2, 4, 8, image_rows(4, 2, 4, 8)),
        "graya16_2x2.png": png(2, 2, 4, 16, image_rows(2, 2, 4, 16)),
        "rgba8_8x8_split_idat.png": png(8, 8, 6, 8, image_rows(8, 8, 6, 8, filters=(1, 2, 3, 4)), idat_split=3),
        "rgba16_2x2.png": png(2, 2, 6, 16, image_rows(2, 2, 6, 16)),
        "rgba8_9x9_adam7.png": png(9, 9, 6, 8, adam7_rows(9, 9, 6, 8), interlace=1),
        "rgba8_1x1.png": rgba_png(1, 1, (10, 20, 30, 128)),
    }
    full = seeds["rgba8_8x8_split_idat.png"]
    seeds["truncated_header.png"] = full[:20]
    seeds["truncated_idat.png"] = full[:len(full) - 30]
    seeds["signature_only.png"] = full[:8]
    # Declares 2048x2048 (the target's limit) but holds one short row: must fail, not allocate.
    seeds["short_idat_2048.png"] = png(2048, 2048, 6, 8, b"\x00" + b"\x00" * 64)
    # Declares one pixel more than the limit.
    seeds["too_wide_2049.png"] = png(2049, 1, 0, 8, b"\x00" * 2050)
    return seeds


# ---- the hand-written mini export -----------------------------------------------------------

MINI = {
    "stage.xml": b"""<stages version="1">
 <stage name="Mini" unitWidth="1" unitHeight="1" resolutionWidth="64" resolutionHeight="64">
  <play name="p" skeleton="S" animation="A" drawingAnimation="D" framerate="24" markerLength="12"/>
  <sound name="beep.wav" time="2"/>
  <anchor node="R1" play="p"/>
  <meta name="loop" value="true"/>
  <meta name="box" value="0,0,1,1" node="R2" play="p"/>
  <skin skinId="1" name="Blue"/>
  <skin skinId="2" name="Red"/>
  <group groupId="1" name="Body"/>
  <node groupId="1" skinId="1,2" name="R1" drwId="0"/>
 </stage>
 <props name="Props">
  <prop name="q" skeleton="S" animation="A" drawingAnimation="D"/>
 </props>
</stages>
""",
    "skeleton.xml": b"""<skeletons version="1" tgspath="mini.tgs">
 <skeleton name="S">
  <nodes>
   <peg id="0" name="P"/>
   <read id="1" name="R1" visible="true"/>
   <cutter id="2" name="C"/>
   <matte id="3" name="M"/>
   <read id="4" name="RM"/>
   <read id="5" name="R2"/>
   <deform id="6" name="Def"/>
   <deformRoot id="7" name="DefRoot"/>
   <bone id="8" name="B1"/>
   <bone id="9" name="B2"/>
   <read id="10" name="R3"/>
   <inverseCutter id="11" name="IC"/>
   <matte id="12" name="IM"/>
   <read id="13" name="IRM"/>
   <read id="14" name="R4"/>
  </nodes>
  <links>
   <link in="S" out="0"/>
   <link in="0" out="1"/>
   <link in="0" out="2"/>
   <link in="2" out="3" port="1"/>
   <link in="3" out="4"/>
   <link in="2" out="5"/>
   <link in="0" out="6"/>
   <link in="6" out="7"/>
   <link in="7" out="8"/>
   <link in="8" out="9"/>
   <link in="6" out="10"/>
   <link in="0" out="11"/>
   <link in="11" out="12"/>
   <link in="12" out="13"/>
   <link in="11" out="14"/>
  </links>
 </skeleton>
</skeletons>
""",
    "animation.xml": b"""<animations version="1">
 <animation name="A">
  <attrlinks>
   <attrlink node="P" attr="position.x" timedvalue="bx"/>
   <attrlink node="P" attr="position.y" timedvalue="ly"/>
   <attrlink node="P" attr="position.z" value="0.5"/>
   <attrlink node="P" attr="rotation.anglez" value="10"/>
   <attrlink node="P" attr="scale.xy" value="1.5"/>
   <attrlink node="P" attr="skew" value="5"/>
   <attrlink node="P" attr="pivot" timedvalue="pv"/>
   <attrlink node="R1" attr="offset" timedvalue="cm"/>
   <attrlink node="R1" attr="velocity" timedvalue="vel"/>
   <attrlink node="R1" attr="opacity" value="50"/>
   <attrlink node="R2" attr="scale.x" value="2"/>
   <attrlink node="R2" attr="scale.y" timedvalue="ly"/>
   <attrlink node="B1" attr="rest.offset.x" value="0"/>
   <attrlink node="B1" attr="rest.offset.y" value="-4"/>
   <attrlink node="B1" attr="rest.length" value="4"/>
   <attrlink node="B1" attr="rest.rotation.anglez" value="90"/>
   <attrlink node="B1" attr="deform.offset.x" value="0"/>
   <attrlink node="B1" attr="deform.offset.y" value="-4"/>
   <attrlink node="B1" attr="deform.length" value="4"/>
   <attrlink node="B1" attr="deform.rotation.anglez" timedvalue="bend"/>
   <attrlink node="B2" attr="rest.length" value="4"/>
   <attrlink node="B2" attr="deform.length" timedvalue="ly"/>
   <attrlink node="B2" attr="deform.rotation.z" value="-20"/>
  </attrlinks>
  <timedvalues>
   <bezier name="bx">
    <pt x="1" y="0" lx="0" ly="0" rx="3" ry="5" constSeg="false"/>
    <pt x="6" y="20" lx="4" ly="20" rx="7" ry="20" constSeg="true"/>
    <pt x="12" y="0" lx="10" ly="0" rx="13" ry="0" constSeg="false"/>
   </bezier>
   <linear name="ly">
    <pt x="1" y="0"/>
    <pt x="12" y="-5"/>
   </linear>
   <pivot name="pv">
    <pt x="1" y="2" z="0" start="1"/>
    <pt x="3" y="4" z="0" start="5"/>
   </pivot>
   <catmull name="cm" scaleX="2" scaleY="3" scaleZ="1">
    <pt x="0" y="0" z="0" lockedInTime="1" tension="0" continuity="0" bias="0"/>
    <pt x="1" y="1" z="0" tension="0.5" continuity="-0.5" bias="0.25"/>
    <pt x="2" y="0" z="0.5" lockedInTime="12"/>
   </catmull>
   <linear name="vel">
    <pt x="1" y="0"/>
    <pt x="12" y="1"/>
   </linear>
   <bezier name="bend">
    <pt x="1" y="0" lx="1" ly="0" rx="4" ry="0"/>
    <pt x="12" y="30" lx="9" ly="30" rx="12" ry="30"/>
   </bezier>
  </timedvalues>
 </animation>
</animations>
""",
    "drawingAnimation.xml": b"""<drawingAnimations version="1">
 <drawingAnimation name="D" spritesheet="sheet">
  <drawing node="R1" name="d1" drwId="0">
   <drw name="a" frame="1" repeat="6" skinId="1"/>
   <drw name="b" frame="1" repeat="6" skinId="2"/>
   <drw name="a" frame="7" repeat="6"/>
  </drawing>
  <drawing node="RM" name="dm"><drw name="b" frame="1" repeat="12"/></drawing>
  <drawing node="R2" name="d2"><drw name="a" frame="1" repeat="12"/></drawing>
  <drawing node="R3" name="d3"><drw name="c" frame="1" repeat="12"/></drawing>
  <drawing node="IRM" name="dim"><drw name="a" frame="4" repeat="3"/></drawing>
  <drawing node="R4" name="d4"><drw name="b" frame="1.5" repeat="10.5"/></drawing>
 </drawingAnimation>
</drawingAnimations>
""",
    "spriteSheets.xml": b"""<spritesheets>
 <spritesheet name="sheet" resolution="hd" filename="sheet-hd.png" width="16" height="16">
  <sprite name="a" rect="0,0,8,8" offsetX="1" offsetY="-1" scaleX="1" scaleY="1" angleDegrees="0"/>
  <sprite name="b" rect="8,0,8,8" offsetX="0" offsetY="0" scaleX="1" scaleY="1" angleDegrees="30"/>
  <sprite name="c" rect="0,8,16,8" offsetX="0" offsetY="2" scaleX="1" scaleY="1" angleDegrees="0"/>
 </spritesheet>
 <spritesheet name="sheet" resolution="sd" filename="sheet-sd.png">
  <sprite name="a" rect="0,0,4,4" scaleX="2" scaleY="2"/>
  <sprite name="b" rect="4,0,4,4" scaleX="2" scaleY="2"/>
  <sprite name="c" rect="0,4,8,4" scaleX="2" scaleY="2"/>
 </spritesheet>
</spritesheets>
""",
}
MINI_IMAGES = {
    "sheet-hd.png": rgba_png(16, 16, (200, 40, 40, 255)),
    "sheet-sd.png": rgba_png(8, 8, (40, 200, 40, 160)),
}
# The loose sprites/ layout of the same sheet (no spriteSheets.xml).
MINI_LOOSE = {
    "sprites/sheet/hd/a.png": rgba_png(8, 8, (255, 0, 0, 255)),
    "sprites/sheet/hd/a.png.sprite": b'<crop centreX="1" centreY="-1" pivotX="1" pivotY="-1" scaleX="1" scaleY="1" angleDegrees="0" rectX="0" rectY="0" rectWidth="8" rectHeight="8"/>',
    "sprites/sheet/hd/b.png": rgba_png(6, 4, (0, 255, 0, 128)),
    "sprites/sheet/hd/b.png.sprite": b'<crop centreX="0" centreY="0" pivotX="0" pivotY="0" scaleX="1" scaleY="1" angleDegrees="30" rectX="1" rectY="1" rectWidth="4" rectHeight="2"/>',
    "sprites/sheet/hd/c.png": rgba_png(5, 3, (0, 0, 255, 255)),
    "sprites/sheet/hd/c.png.sprite": b'<crop centreX="0" centreY="2" scaleX="1" scaleY="1" angleDegrees="0"/>',
    "sprites/sheet/sd/a.png": rgba_png(4, 4, (255, 0, 0, 255)),
    "sprites/sheet/sd/a.png.sprite": b'<crop centreX="0" centreY="0" scaleX="2" scaleY="2" angleDegrees="0" rectX="0" rectY="0" rectWidth="4" rectHeight="4"/>',
    "sprites/sheet/sd/bake_x.png": rgba_png(2, 2, (1, 2, 3, 4)),
}


# ---- hand-written edge cases per reader -------------------------------------------------------

EDGE = {
    "stage_xml": {
        "empty_root.xml": b"<stages/>",
        "bom_decl.xml": b'\xef\xbb\xbf<?xml version="1.0" encoding="UTF-8"?>\n<stages version="2"><stage name="s"><play skeleton="k"/></stage></stages>',
        "nodes_skins.xml": b'<stages><stage name="s"><skin skinId="0" name="a"/><group groupId="0" name="g"/><node name="n" groupId="0" skinId=" 0, 1 ,2" drwId="3"/><node name="m" skinId=""/></stage></stages>',
        "bad_numbers.xml": b'<stages><stage name="s"><sound name="x" time="nan"/><play framerate="1e999" markerLength="-0"/></stage></stages>',
        "unknown.xml": b'<stages><stage name="s" extra="1"><unknown/>text<!-- c --><![CDATA[x]]><play name="&amp;&lt;"/></stage><props/></stages>',
    },
    "skeleton_xml": {
        "names_generation.xml": b'<skeletons><skeleton name="K"><nodes><peg name="a"/><read name="b"/><kinematic name="k"/></nodes><links><link in="K" out="a"/><link in="a" out="b" port="0"/><link in="a" out="ghost"/></links></skeleton></skeletons>',
        "cycle.xml": b'<skeletons><skeleton name="K"><nodes><peg id="1" name="a"/><peg id="2" name="b"/></nodes><links><link in="1" out="2"/><link in="2" out="1"/></links></skeleton></skeletons>',
        "duplicate_ids.xml": b'<skeletons><skeleton name="K"><nodes><peg id="1" name="a"/><read id="1" name="b"/><matte id="3" name="m"/><cutterInverse id="4" name="c"/><matte id="5" name="m2"/></nodes><links><link in="4" out="3"/><link in="4" out="5"/><link in="K" out="4"/></links></skeleton></skeletons>',
        "empty.xml": b"<skeletons><skeleton/></skeletons>",
    },
    "animation_xml": {
        "order.xml": b'<animations><animation name="a"><timedvalues><linear name="t"><pt x="1" y="1"/></linear></timedvalues><attrlinks><attrlink node="n" attr="position.x" timedvalue="t"/><attrlink node="n" attr="bogus" value="1"/></attrlinks><timedvalues><linear name="t"><pt x="1" y="2"/></linear></timedvalues></animation></animations>',
        "curves.xml": b'<animations><animation name="a"><attrlinks/><timedvalues><bezier name="b"><pt x="1" y="0" lx="1" ly="0" rx="1" ry="0" constSeg="true"/></bezier><catmull name="c"><pt x="0" y="0" z="0"/></catmull><pivot name="p"><pt x="0" y="0" z="0"/></pivot><linear name="e"/></timedvalues></animation></animations>',
        "bad_numbers.xml": b'<animations><animation name="a"><timedvalues><linear name="t"><pt x="inf" y="1"/><pt x="0x10" y=" 2 "/></linear></timedvalues></animation></animations>',
    },
    "drawing_animation_xml": {
        "skins.xml": b'<drawingAnimations><drawingAnimation name="d" spritesheet="s"><drawing node="n" name="x" drwId="1"><drw name="a" frame="1" repeat="2" skinId="3" offsetX="1" offsetY="2"/><drw frame="3"/></drawing><drawing node="m"/></drawingAnimation><drawingAnimation name="nosheet"/></drawingAnimations>',
        "frames.xml": b'<drawingAnimations><drawingAnimation name="d" spritesheet="s"><drawing node="n"><drw name="a" frame="-5" repeat="0"/><drw name="b" frame="1e6" repeat="1e6"/><drw name="c" frame="2.5" repeat="0.25"/></drawing></drawingAnimation></drawingAnimations>',
    },
    "sprite_sheets_xml": {
        "rects.xml": b'<spritesheets><spritesheet name="s" resolution="r" filename="s.png"><sprite name="a" rect="1,2,3"/><sprite name="b" rect="0,0,-1,4"/><sprite name="c" rect=" 0 , 0 , 2 , 2 "/><sprite name="d"/></spritesheet></spritesheets>',
        "sizes.xml": b'<!DOCTYPE spritesheets>\n<spritesheets version="1"><spritesheet name="s" resolution="r" filename="s.png" width="0" height="-3"/><spritesheet name="s" resolution="r" filename="../up.png" width="16384" height="16385"/></spritesheets>',
    },
    "sprite_crop": {
        "full.sprite": b'<crop centreX="12" centreY="-3.5" pivotX="12" pivotY="-3.5" scaleX="1" scaleY="1" angleDegrees="0" rectX="2" rectY="3" rectWidth="40" rectHeight="30"/>',
        "no_rect.sprite": b'<crop centreX="0" centreY="0" pivotX="0" pivotY="0" scaleX="2" scaleY="2" angleDegrees="90"/>',
        "partial_rect.sprite": b'<crop centreX="0" centreY="0" rectX="2" rectWidth="4"/>',
        "negative.sprite": b'<crop rectX="-1" rectY="0" rectWidth="-4" rectHeight="4"/>',
        "child.sprite": b'<crop centreX="1e308" centreY="-1e-308"><extra/></crop>',
    },
}


def container(files):
    """fuzz_project_xml's format: the five files in order, then named extra files."""
    parts = []
    for name in XML_FILES:
        if name in files:
            parts.append(files[name])
    out = (b"\n" + SEPARATOR + b"\n").join(parts)
    for name, data in files.items():
        if name not in XML_FILES:
            out += b"\n" + SEPARATOR + b" " + name.encode() + b"\n" + data
    return out


def make_zip(files, prefix="", compression=zipfile.ZIP_DEFLATED):
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", compression) as z:
        if prefix:
            info = zipfile.ZipInfo(prefix, date_time=(2024, 1, 1, 0, 0, 0))
            z.writestr(info, b"")
        for name in sorted(files):
            info = zipfile.ZipInfo(prefix + name, date_time=(2024, 1, 1, 0, 0, 0))
            info.compress_type = compression
            z.writestr(info, files[name])
    return buf.getvalue()


def demo_files(with_images=True, with_audio=True):
    files = {name: read(os.path.join(DEMO, name)) for name in XML_FILES}
    if with_images:
        for name in ("demo-hd.png", "demo-sd.png"):
            files["spriteSheets/" + name] = read(os.path.join(DEMO, "spriteSheets", name))
    if with_audio:
        files["audio/hop.wav"] = read(os.path.join(DEMO, "audio", "hop.wav"))
    return files


def first_animation(text):
    """The demo animation.xml with only its first <animation> (a smaller seed)."""
    end = text.index(b"</animation>") + len(b"</animation>")
    return text[:end] + b"\n</animations>\n"


def convert(cli, files, embed=False):
    with tempfile.TemporaryDirectory() as tmp:
        export = os.path.join(tmp, "export")
        for name, data in files.items():
            path = os.path.join(export, name)
            os.makedirs(os.path.dirname(path), exist_ok=True)
            with open(path, "wb") as f:
                f.write(data)
        out = os.path.join(tmp, "x.hrt")
        cmd = [cli, "convert", export, "-o", out] + (["--embed-textures"] if embed else [])
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
        return read(out)


def write_target(target, seeds):
    folder = os.path.join(CORPUS, target)
    shutil.rmtree(folder, ignore_errors=True)
    os.makedirs(folder)
    total = 0
    for name, data in seeds.items():
        with open(os.path.join(folder, name), "wb") as f:
            f.write(data)
        total += len(data)
    if total >= 1 << 20:
        sys.exit(f"corpus of {target} is {total} bytes, over the 1 MB budget")
    print(f"{target:24} {len(seeds):3} seeds {total:8} bytes")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--hrt", help="the hrt CLI (build/hrt), to make the .hrt seeds")
    args = parser.parse_args()

    demo = demo_files()
    mini = dict(MINI, **MINI_IMAGES)
    # Loose sprites are named after their PNG file, as drw@name spells them.
    mini_loose = {k: v for k, v in MINI.items() if k != "spriteSheets.xml"}
    mini_loose["drawingAnimation.xml"] = (MINI["drawingAnimation.xml"].replace(b'name="a"', b'name="a.png"')
                                          .replace(b'name="b"', b'name="b.png"').replace(b'name="c"', b'name="c.png"'))
    mini_loose.update(MINI_LOOSE)
    per_reader = {"stage_xml": "stage.xml", "skeleton_xml": "skeleton.xml", "animation_xml": "animation.xml",
                  "drawing_animation_xml": "drawingAnimation.xml", "sprite_sheets_xml": "spriteSheets.xml"}
    for target, name in per_reader.items():
        seeds = {"demo_" + name: demo[name], "mini_" + name: MINI[name]}
        if name == "animation.xml":
            seeds["demo_first_animation.xml"] = first_animation(demo[name])
        seeds.update(EDGE[target])
        write_target(target, seeds)
    crops = {"mini_" + os.path.basename(k): v for k, v in MINI_LOOSE.items() if k.endswith(".sprite") and "/hd/" in k}
    crops.update(EDGE["sprite_crop"])
    write_target("sprite_crop", crops)

    demo_xml_only = {k: v for k, v in demo.items() if k in XML_FILES}
    small_demo = dict(demo_xml_only, **{"animation.xml": first_animation(demo["animation.xml"])})
    write_target("project_xml", {
        "demo.txt": container(demo_xml_only),
        "demo_first_animation.txt": container(small_demo),
        "mini.txt": container(mini),
        "mini_no_sizes.txt": container(dict(mini, **{"spriteSheets.xml": MINI["spriteSheets.xml"].replace(b' width="16" height="16"', b"")})),
        "mini_loose_sprites.txt": container(mini_loose),
        "mini_no_sheets.txt": container({k: v for k, v in MINI.items() if k != "spriteSheets.xml"}),
    })

    write_target("tbg_zip", {
        "demo.tbg": make_zip(demo),
        "demo_in_folder_stored.tbg": make_zip(demo_xml_only, prefix="Demo/", compression=zipfile.ZIP_STORED),
        "mini.tbg": make_zip(mini),
        "mini_loose_sprites.tbg": make_zip(mini_loose, prefix="Mini/"),
        "empty.tbg": make_zip({}),
    })

    write_target("png", png_seeds())

    if args.hrt:
        write_target("hrt_file", {
            "demo.hrt": convert(args.hrt, demo),
            "mini.hrt": convert(args.hrt, mini),
            "mini_loose_embedded.hrt": convert(args.hrt, mini_loose, embed=True),
            "mini_props_only.hrt": convert(args.hrt, dict(mini, **{"stage.xml": b'<stages><props name="P"><prop name="q" skeleton="S" animation="A" drawingAnimation="D"/></props></stages>'})),
        })
    else:
        print("hrt_file: skipped (no --hrt)")


if __name__ == "__main__":
    main()
