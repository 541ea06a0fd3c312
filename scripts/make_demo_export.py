#!/usr/bin/env python3
"""Generate hrt's own demo export, "Hop" (examples/demo/).

Hop is a small robot drawn procedurally by this script and written out as a
Toon Boom Harmony game export (the SDK 14 "ids" generation: nodes carry ids,
links use ids, the root link uses the skeleton name).  Everything here is
authored by the hrt project (MIT licence); nothing is copied from any sample.

Python 3 standard library only (PNG written with zlib + struct).

    python3 scripts/make_demo_export.py            # (re)generate examples/demo and demo_loose.tbg
    python3 scripts/make_demo_export.py --loose-only   # only examples/demo_loose.tbg, from examples/demo
    python3 scripts/make_demo_export.py --check    # validate examples/demo
    python3 scripts/make_demo_export.py --preview /tmp/demo_preview.png
    python3 scripts/make_demo_export.py --dump Hop_Idle 1

--preview and --dump use a small pure-Python evaluator written from the
behaviour spec (reference-behaviour.md): curves, transforms, bones (weights
cached at a sprite's first drawn frame), cutters, draw order and props.  It is
a sanity tool, not the runtime (it agrees with `hrt pose` to ~3e-5).

World space is y-up; one unit is one pixel of the "hd" (scale 1) sheet.
Hop is about 240 x 420 units, feet on y = -200.
"""

import argparse
import math
import os
import struct
import sys
import wave
import xml.etree.ElementTree as ET
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_OUT = os.path.normpath(os.path.join(HERE, "..", "examples", "demo"))
DEFAULT_LOOSE = os.path.normpath(os.path.join(HERE, "..", "examples", "demo_loose.tbg"))

SHEET = "demo"
# resolution name -> sheet pixels per world unit
RESOLUTIONS = [("hd", 1.0), ("sd", 0.5)]
SKELETON = "Hop"
PROP_SKELETON = "Hop_Balloon"
PLAY = "play_Hop"

# --------------------------------------------------------------------------
# number formatting (Harmony writes up to 16 significant digits, ints bare)


def fmt(v):
    if isinstance(v, int):
        return str(v)
    v = float(v)
    if v == int(v) and abs(v) < 1e15:
        return str(int(v))
    return repr(v)


# --------------------------------------------------------------------------
# PNG


def _png_chunk(tag, data):
    c = struct.pack(">I", len(data)) + tag + data
    return c + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF)


def write_png(path, w, h, rgba):
    """rgba: bytes/bytearray, w*h*4, straight alpha."""
    stride = w * 4
    raw = bytearray()
    prev = bytes(stride)
    for y in range(h):
        row = rgba[y * stride:(y + 1) * stride]
        sub = bytes((row[i] - (row[i - 4] if i >= 4 else 0)) & 255 for i in range(stride))
        up = bytes((row[i] - prev[i]) & 255 for i in range(stride))

        def cost(b):
            return sum(v if v < 128 else 256 - v for v in b)
        best = min(((cost(row), 0, row), (cost(sub), 1, sub), (cost(up), 2, up)),
                   key=lambda t: t[0])
        raw.append(best[1])
        raw += best[2]
        prev = row
    ihdr = struct.pack(">IIBBBBB", w, h, 8, 6, 0, 0, 0)
    data = b"\x89PNG\r\n\x1a\n" + _png_chunk(b"IHDR", ihdr) + \
        _png_chunk(b"IDAT", zlib.compress(bytes(raw), 9)) + _png_chunk(b"IEND", b"")
    with open(path, "wb") as f:
        f.write(data)


def read_png(path):
    """Minimal reader for 8-bit RGBA / RGB non-interlaced PNGs. Returns (w, h, bytearray RGBA)."""
    with open(path, "rb") as f:
        data = f.read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", path
    pos = 8
    idat = bytearray()
    w = h = ctype = None
    while pos < len(data):
        n, = struct.unpack(">I", data[pos:pos + 4])
        tag = data[pos + 4:pos + 8]
        body = data[pos + 8:pos + 8 + n]
        pos += 12 + n
        if tag == b"IHDR":
            w, h, depth, ctype, _, _, inter = struct.unpack(">IIBBBBB", body)
            assert depth == 8 and ctype in (2, 6) and inter == 0, "unsupported PNG"
        elif tag == b"IDAT":
            idat += body
        elif tag == b"IEND":
            break
    bpp = 4 if ctype == 6 else 3
    raw = zlib.decompress(bytes(idat))
    stride = w * bpp
    out = bytearray(w * h * 4)
    prev = bytearray(stride)
    p = 0
    for y in range(h):
        ft = raw[p]
        cur = bytearray(raw[p + 1:p + 1 + stride])
        p += 1 + stride
        for i in range(stride):
            a = cur[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            if ft == 1:
                cur[i] = (cur[i] + a) & 255
            elif ft == 2:
                cur[i] = (cur[i] + b) & 255
            elif ft == 3:
                cur[i] = (cur[i] + ((a + b) >> 1)) & 255
            elif ft == 4:
                pa, pb, pc = abs(b - c), abs(a - c), abs(a + b - 2 * c)
                pr = a if (pa <= pb and pa <= pc) else (b if pb <= pc else c)
                cur[i] = (cur[i] + pr) & 255
        if bpp == 4:
            out[y * w * 4:(y + 1) * w * 4] = cur
        else:
            for x in range(w):
                out[(y * w + x) * 4:(y * w + x) * 4 + 4] = bytes((cur[x * 3], cur[x * 3 + 1], cur[x * 3 + 2], 255))
        prev = cur
    return w, h, out


# --------------------------------------------------------------------------
# signed distance shapes (world units, y-up)


class Shape:
    bb = (0, 0, 0, 0)  # x0, y0, x1, y1

    def d(self, x, y):
        raise NotImplementedError


class Circle(Shape):
    def __init__(self, cx, cy, r):
        self.cx, self.cy, self.r = cx, cy, r
        self.bb = (cx - r, cy - r, cx + r, cy + r)

    def d(self, x, y):
        return math.hypot(x - self.cx, y - self.cy) - self.r


class Ellipse(Shape):
    def __init__(self, cx, cy, rx, ry):
        self.cx, self.cy, self.rx, self.ry = cx, cy, rx, ry
        self.bb = (cx - rx, cy - ry, cx + rx, cy + ry)

    def d(self, x, y):
        px, py = x - self.cx, y - self.cy
        k0 = math.hypot(px / self.rx, py / self.ry)
        k1 = math.hypot(px / (self.rx * self.rx), py / (self.ry * self.ry))
        if k1 == 0:
            return -min(self.rx, self.ry)
        return k0 * (k0 - 1.0) / k1


class RRect(Shape):
    def __init__(self, cx, cy, hw, hh, r):
        self.cx, self.cy, self.hw, self.hh, self.r = cx, cy, hw, hh, r
        self.bb = (cx - hw, cy - hh, cx + hw, cy + hh)

    def d(self, x, y):
        qx = abs(x - self.cx) - self.hw + self.r
        qy = abs(y - self.cy) - self.hh + self.r
        return math.hypot(max(qx, 0), max(qy, 0)) + min(max(qx, qy), 0) - self.r


class Capsule(Shape):
    def __init__(self, ax, ay, bx, by, r):
        self.a, self.b, self.r = (ax, ay), (bx, by), r
        self.bb = (min(ax, bx) - r, min(ay, by) - r, max(ax, bx) + r, max(ay, by) + r)

    def d(self, x, y):
        ax, ay = self.a
        bx, by = self.b
        px, py, ex, ey = x - ax, y - ay, bx - ax, by - ay
        ee = ex * ex + ey * ey
        t = 0.0 if ee == 0 else max(0.0, min(1.0, (px * ex + py * ey) / ee))
        return math.hypot(px - ex * t, py - ey * t) - self.r


class Polyline(Shape):
    def __init__(self, pts, r):
        self.caps = [Capsule(pts[i][0], pts[i][1], pts[i + 1][0], pts[i + 1][1], r)
                     for i in range(len(pts) - 1)]
        self.bb = bb_union([c.bb for c in self.caps])

    def d(self, x, y):
        return min(c.d(x, y) for c in self.caps)


class Polygon(Shape):
    def __init__(self, pts):
        self.v = pts
        xs, ys = [p[0] for p in pts], [p[1] for p in pts]
        self.bb = (min(xs), min(ys), max(xs), max(ys))

    def d(self, x, y):
        v = self.v
        dx, dy = x - v[0][0], y - v[0][1]
        d = dx * dx + dy * dy
        s = 1.0
        j = len(v) - 1
        for i in range(len(v)):
            ex, ey = v[j][0] - v[i][0], v[j][1] - v[i][1]
            wx, wy = x - v[i][0], y - v[i][1]
            ee = ex * ex + ey * ey
            t = max(0.0, min(1.0, (wx * ex + wy * ey) / ee))
            bx, by = wx - ex * t, wy - ey * t
            d = min(d, bx * bx + by * by)
            c1, c2, c3 = y >= v[i][1], y < v[j][1], ex * wy > ey * wx
            if (c1 and c2 and c3) or not (c1 or c2 or c3):
                s = -s
            j = i
        return s * math.sqrt(d)


class Union(Shape):
    def __init__(self, *shapes):
        self.s = shapes
        self.bb = bb_union([s.bb for s in shapes])

    def d(self, x, y):
        return min(s.d(x, y) for s in self.s)


class Inter(Shape):
    def __init__(self, a, b):
        self.a, self.b = a, b
        self.bb = (max(a.bb[0], b.bb[0]), max(a.bb[1], b.bb[1]), min(a.bb[2], b.bb[2]), min(a.bb[3], b.bb[3]))

    def d(self, x, y):
        return max(self.a.d(x, y), self.b.d(x, y))


class Minus(Shape):
    def __init__(self, a, b):
        self.a, self.b = a, b
        self.bb = a.bb

    def d(self, x, y):
        return max(self.a.d(x, y), -self.b.d(x, y))


class Grow(Shape):
    """shape dilated by r (an outline when drawn under the shape)."""

    def __init__(self, s, r):
        self.s, self.r = s, r
        self.bb = (s.bb[0] - r, s.bb[1] - r, s.bb[2] + r, s.bb[3] + r)

    def d(self, x, y):
        return self.s.d(x, y) - self.r


class Ring(Shape):
    def __init__(self, s, t):
        self.s, self.t = s, t
        self.bb = (s.bb[0] - t, s.bb[1] - t, s.bb[2] + t, s.bb[3] + t)

    def d(self, x, y):
        return abs(self.s.d(x, y)) - self.t


def bb_union(bbs):
    return (min(b[0] for b in bbs), min(b[1] for b in bbs), max(b[2] for b in bbs), max(b[3] for b in bbs))


def heart(cx, cy, s):
    """a small heart about 2s wide."""
    r = 0.52 * s
    return Union(Circle(cx - 0.48 * s, cy + 0.25 * s, r), Circle(cx + 0.48 * s, cy + 0.25 * s, r),
                 Polygon([(cx - 0.97 * s, cy + 0.12 * s), (cx, cy - 0.95 * s), (cx + 0.97 * s, cy + 0.12 * s),
                          (cx, cy + 0.3 * s)]))


# --------------------------------------------------------------------------
# palette and painting

OUTLINE = (43, 45, 66)
CORAL, CORAL_D, CORAL_L = (255, 140, 97), (226, 98, 66), (255, 190, 155)
CREAM, CREAM_D = (248, 239, 220), (222, 205, 176)
NAVY, NAVY_D, NAVY_L = (35, 57, 91), (22, 34, 58), (62, 92, 136)
CYAN, CYAN_D, CYAN_L = (111, 243, 255), (36, 170, 196), (220, 255, 255)
STEEL, STEEL_D, STEEL_L = (163, 182, 204), (104, 124, 152), (212, 224, 236)
PINK, PINK_DIM = (255, 93, 115), (160, 72, 92)
YELLOW, ROSE = (255, 209, 102), (255, 122, 162)
BALLOON, BALLOON_D, BALLOON_L = (239, 71, 111), (196, 40, 82), (255, 150, 175)
WHITE = (255, 255, 255)
OW = 4.0  # outline width in world units


def vgrad(y0, c0, y1, c1):
    def f(x, y):
        t = max(0.0, min(1.0, (y - y0) / (y1 - y0)))
        return tuple(c0[i] + (c1[i] - c0[i]) * t for i in range(3))
    return f


class Layer:
    def __init__(self, shape, color, alpha=1.0, soft=1.0):
        self.shape, self.color, self.alpha, self.soft = shape, color, alpha, soft


def outlined(shape, fill, ow=OW, oc=OUTLINE):
    return [Layer(Grow(shape, ow), oc), Layer(shape, fill)]


def outlined_group(shapes_fills, ow=OW, oc=OUTLINE):
    """outline every shape first, then fill them all (so outlines never cross fills)."""
    return [Layer(Grow(s, ow), oc) for s, _ in shapes_fills] + [Layer(s, f) for s, f in shapes_fills]


# --------------------------------------------------------------------------
# Hop's geometry (world units).  Pivots used by animation.xml live here too.

PIV = {
    "Hop_MASTER": (0, -200),
    "Hop_Body-P": (0, -115),
    "Hop_Head-P": (0, 30),
    "Hop_Antenna-P": (0, 150),
    "Hop_Face-P": (0, 88),
    "Hop_Mouth_Mask-P": (0, 80),
    "Hop_Belly_Pattern-P": (0, -48),
    "Hop_Arm_L-P": (96, 12),
    "Hop_Hand_L-P": (100, -60),
    "Hop_Arm_R-P": (-96, 12),
    "Hop_Hand_R-P": (-100, -60),
    "Hop_Leg_L-P": (38, -105),
    "Hop_Leg_R-P": (-38, -105),
    "Hop_Shadow": (0, -200),
    "Balloon-P": (-101, -76),
}
HAND_L_PALM = (101, -78)
# antenna bones: (rest offset x, y, rest rotation (rad), rest length); offsets are relative to
# the parent bone's end frame (bone 1: relative to Hop_Antenna-P's frame = world at rest)
BONES = [("Hop_Antenna_Bone", 0.0, 150.0, math.pi / 2, 18.0),
         ("Hop_Antenna_Bone_1", 0.0, 0.0, 0.0, 18.0),
         ("Hop_Antenna_Bone_2", 0.0, 0.0, 0.0, 20.0)]


def arm_layers(sx):
    """sx = +1 for Hop_Arm_L (screen right), -1 for Hop_Arm_R (screen left)."""
    tube = Capsule(100 * sx, 6, 100 * sx, -60, 11)
    shoulder = Circle(96 * sx, 12, 15)
    layers = outlined_group([(tube, vgrad(-60, STEEL_D, 10, STEEL)), (shoulder, vgrad(-2, STEEL, 26, STEEL_L))])
    for yy in (-22, -38):  # segment grooves
        layers.append(Layer(Capsule(91 * sx, yy, 109 * sx, yy, 1.4), STEEL_D))
    layers.append(Layer(Capsule(104 * sx, 0, 104 * sx, -50, 2.2), STEEL_L, 0.8))
    layers.append(Layer(Circle(91 * sx, 18, 4), WHITE, 0.7))
    return layers


def hand_mitten(sx, cx, cy):
    palm = Circle(cx, cy, 18)
    thumb = Capsule(cx - 12 * sx, cy + 2, cx - 20 * sx, cy - 8, 6)
    layers = outlined_group([(thumb, STEEL_D), (palm, vgrad(cy - 18, STEEL_D, cy + 18, STEEL))])
    layers.append(Layer(Capsule(cx - 8 * sx, cy - 9, cx + 8 * sx, cy - 9, 1.5), OUTLINE, 0.6))
    layers.append(Layer(Circle(cx + 6 * sx, cy + 7, 4), STEEL_L, 0.9))
    return layers


def hand_open(sx, cx, cy):
    palm = Circle(cx, cy, 16)
    fingers = [Capsule(cx + dx * sx, cy - 6, cx + fx * sx, cy + fy, 5.5)
               for dx, fx, fy in ((-8, -14, -30), (0, 1, -34), (8, 15, -29))]
    thumb = Capsule(cx - 12 * sx, cy + 2, cx - 26 * sx, cy - 6, 5.5)
    sf = [(f, STEEL) for f in fingers] + [(thumb, STEEL), (palm, vgrad(cy - 16, STEEL_D, cy + 16, STEEL))]
    layers = outlined_group(sf)
    layers.append(Layer(Circle(cx + 5 * sx, cy + 6, 4), STEEL_L, 0.9))
    return layers


def eyes_layers(kind):
    layers = []
    for ex in (-32, 32):
        ey = 98
        if kind == "open":
            layers += [Layer(Ellipse(ex, ey, 18, 22), CYAN, 0.25, soft=3.0),
                       Layer(Ellipse(ex, ey, 12, 16), vgrad(ey - 16, CYAN_D, ey + 16, CYAN)),
                       Layer(Circle(ex + 4, ey + 7, 4.5), CYAN_L)]
        elif kind == "half":
            layers += [Layer(Ellipse(ex, ey - 5, 17, 12), CYAN, 0.25, soft=3.0),
                       Layer(Ellipse(ex, ey - 5, 12, 7), vgrad(ey - 12, CYAN_D, ey + 2, CYAN)),
                       Layer(Circle(ex + 4, ey - 2, 2.5), CYAN_L)]
        elif kind == "closed":
            layers += [Layer(Capsule(ex - 12, ey - 6, ex + 12, ey - 6, 7), CYAN, 0.25, soft=3.0),
                       Layer(Capsule(ex - 11, ey - 6, ex + 11, ey - 6, 3.2), CYAN)]
        elif kind == "happy":
            arc = [(ex - 13, ey - 8), (ex - 7, ey + 3), (ex, ey + 7), (ex + 7, ey + 3), (ex + 13, ey - 8)]
            layers += [Layer(Polyline(arc, 8), CYAN, 0.25, soft=3.0), Layer(Polyline(arc, 4), CYAN)]
    return layers


def antenna_layers(lit):
    stalk = Capsule(0, 138, 0, 196, 3.5)
    ball = Circle(0, 205, 11)
    layers = []
    if lit:
        layers.append(Layer(Circle(0, 205, 19), PINK, 0.35, soft=4.0))
    layers += outlined_group([(stalk, STEEL_D), (ball, vgrad(194, PINK if lit else PINK_DIM, 216,
                                                               (255, 170, 180) if lit else (190, 110, 125)))], ow=3.5)
    layers.append(Layer(Circle(-3.5, 209, 3), WHITE, 0.9 if lit else 0.45))
    return layers


def body_layers():
    body = RRect(0, -40, 88, 78, 34)
    layers = outlined(body, vgrad(-118, CORAL_D, 38, CORAL))
    layers.append(Layer(Inter(RRect(0, -40, 80, 70, 28), Minus(Circle(-30, 10, 60), Circle(-18, -2, 58))),
                        CORAL_L, 0.8))
    for rx, ry in ((-66, 18), (66, 18), (-66, -98), (66, -98)):
        layers += [Layer(Circle(rx, ry, 4.5), CORAL_D), Layer(Circle(rx - 1, ry + 1, 2), CORAL_L)]
    # a little vent under the belly
    for vx in (-14, 0, 14):
        layers.append(Layer(Capsule(vx, -100, vx, -108, 2.2), CORAL_D))
    return layers


def head_layers():
    head = RRect(0, 92, 100, 64, 30)
    dome = Ellipse(0, 156, 16, 9)
    layers = outlined_group([(dome, STEEL), (head, vgrad(28, CREAM_D, 156, CREAM))])
    layers.append(Layer(Inter(RRect(0, 92, 92, 56, 24), Minus(Circle(-40, 150, 70), Circle(-30, 138, 68))),
                        WHITE, 0.8))
    return layers


def face_screen_layers():
    scr = RRect(0, 88, 74, 44, 20)
    layers = outlined(scr, vgrad(44, NAVY_D, 132, NAVY), ow=3.0)
    layers.append(Layer(Inter(RRect(0, 88, 68, 38, 16), Polygon([(-68, 126), (-20, 126), (-60, 50), (-68, 50)])),
                        NAVY_L, 0.5))
    return layers


def ears_layers():
    layers = []
    for sx in (-1, 1):
        layers += outlined_group([(Circle(116 * sx, 92, 7), STEEL_D), (RRect(106 * sx, 92, 11, 22, 6), STEEL)], ow=3.5)
    return layers


def mouth_layers():
    m = Ellipse(0, 68, 21, 14)
    return [Layer(Ellipse(0, 68, 25, 18), CYAN, 0.22, soft=3.0), Layer(m, vgrad(54, CYAN, 82, CYAN_D)),
            Layer(Ellipse(0, 60, 10, 5), (255, 160, 200), 0.9)]


def mouth_mask_layers():
    return [Layer(Ellipse(0, 80, 30, 16), WHITE)]


def belly_rim_layers():
    ring = Ring(Circle(0, -48, 44), 4.5)
    layers = [Layer(Grow(ring, 3.0), OUTLINE), Layer(ring, vgrad(-96, STEEL_D, 0, STEEL_L))]
    for a in range(0, 360, 45):
        t = math.radians(a + 22.5)
        layers.append(Layer(Circle(44 * math.cos(t), -48 + 44 * math.sin(t), 1.8), STEEL_D))
    return layers


def belly_screen_layers():
    return [Layer(Circle(0, -48, 42), vgrad(-90, NAVY_D, -6, NAVY))]


def belly_window_layers():
    return [Layer(Circle(0, -48, 38), WHITE)]


def belly_pattern_layers():
    layers = []
    for row in range(-5, 6):
        cy = -48 + row * 16
        shift = 8 if row % 2 else 0
        col = YELLOW if row % 2 == 0 else ROSE
        for c in range(-5, 6):
            cx = c * 16 + shift
            if abs(cx) > 82:
                continue
            layers.append(Layer(heart(cx, cy, 5.0), col))
    return layers


def leg_layers(sx):
    leg = Capsule(38 * sx, -100, 38 * sx, -172, 14)
    foot = RRect(44 * sx, -186, 31, 14, 12)
    layers = outlined_group([(leg, vgrad(-172, STEEL_D, -100, STEEL)), (foot, vgrad(-200, CORAL_D, -172, CORAL))])
    layers.append(Layer(Circle(38 * sx, -138, 5), STEEL_D))
    layers.append(Layer(Capsule((44 - 22) * sx, -180, (44 + 18) * sx, -180, 2.5), CORAL_L, 0.8))
    return layers


def shadow_layers():
    return [Layer(Ellipse(0, -200, 104, 15), OUTLINE, 0.32, soft=8.0)]


def balloon_layers():
    hx, hy = PIV["Balloon-P"]
    pts = []
    knot = (-152, 143)
    for i in range(25):
        t = i / 24.0
        x = hx + (knot[0] - hx) * t + 9 * math.sin(t * math.pi * 2.0)
        y = hy + (knot[1] - hy) * t
        pts.append((x, y))
    string = Polyline(pts, 1.3)
    body = Ellipse(-158, 196, 44, 52)
    knot_s = Polygon([(-160, 140), (-144, 140), (-152, 148)])
    layers = [Layer(string, (92, 103, 125))]
    layers += outlined_group([(knot_s, BALLOON_D), (body, vgrad(146, BALLOON_D, 246, BALLOON))], ow=3.5)
    layers.append(Layer(Ellipse(-176, 214, 9, 16), BALLOON_L, 0.85))
    layers.append(Layer(Circle(-170, 236, 3.5), WHITE, 0.8))
    return layers


# element id, node (layer) name, [(drawing name, layers)]
DRAWINGS = [
    (1, "Hop_Hand_L", [("1", lambda: hand_mitten(1, 101, -78)), ("2", lambda: hand_open(1, 101, -78))]),
    (2, "Hop_Arm_L", [("1", lambda: arm_layers(1))]),
    (3, "Hop_Antenna", [("1", lambda: antenna_layers(True)), ("2", lambda: antenna_layers(False))]),
    (4, "Hop_Eyes", [("1", lambda: eyes_layers("open")), ("2", lambda: eyes_layers("half")),
                     ("3", lambda: eyes_layers("closed")), ("4", lambda: eyes_layers("happy"))]),
    (5, "Hop_Mouth_Mask", [("1", mouth_mask_layers)]),
    (6, "Hop_Mouth", [("1", mouth_layers)]),
    (7, "Hop_Face_Screen", [("1", face_screen_layers)]),
    (8, "Hop_Head", [("1", head_layers)]),
    (9, "Hop_Ears", [("1", ears_layers)]),
    (10, "Hop_Belly_Rim", [("1", belly_rim_layers)]),
    (11, "Hop_Belly_Window", [("1", belly_window_layers)]),
    (12, "Hop_Belly_Pattern", [("1", belly_pattern_layers)]),
    (13, "Hop_Belly_Screen", [("1", belly_screen_layers)]),
    (14, "Hop_Body", [("1", body_layers)]),
    (15, "Hop_Hand_R", [("1", lambda: hand_mitten(-1, -101, -78))]),
    (16, "Hop_Arm_R", [("1", lambda: arm_layers(-1))]),
    (17, "Hop_Leg_L", [("1", lambda: leg_layers(1))]),
    (18, "Hop_Leg_R", [("1", lambda: leg_layers(-1))]),
    (19, "Hop_Shadow", [("1", shadow_layers)]),
    (20, "Balloon", [("1", balloon_layers)]),
]


def sprite_name(node, drawing):
    for eid, n, ds in DRAWINGS:
        if n == node:
            return "%d-%s-%s.png" % (eid, n, drawing)
    raise KeyError(node)


def element_name(node):
    for eid, n, ds in DRAWINGS:
        if n == node:
            return "%d-%s" % (eid, n)
    raise KeyError(node)


# --------------------------------------------------------------------------
# rasterising sprites


def sprite_box(layers):
    """world box snapped to multiples of 4 units with a >= 3 unit transparent margin."""
    x0, y0, x1, y1 = bb_union([l.shape.bb for l in layers])
    m = 3 + max(l.soft for l in layers)
    x0, y0 = 4 * math.floor((x0 - m) / 4), 4 * math.floor((y0 - m) / 4)
    x1, y1 = 4 * math.ceil((x1 + m) / 4), 4 * math.ceil((y1 + m) / 4)
    return x0, y0, x1, y1


def rasterise(layers, box, r):
    x0, y0, x1, y1 = box
    w, h = int(round((x1 - x0) * r)), int(round((y1 - y0) * r))
    buf = [0.0] * (w * h * 4)  # premultiplied float
    for L in layers:
        bx0, by0, bx1, by1 = L.shape.bb
        pad = 2 + L.soft
        i0 = max(0, int(math.floor((bx0 - pad - x0) * r)))
        i1 = min(w, int(math.ceil((bx1 + pad - x0) * r)) + 1)
        j0 = max(0, int(math.floor((y1 - by1 - pad) * r)))
        j1 = min(h, int(math.ceil((y1 - by0 + pad) * r)) + 1)
        const = not callable(L.color)
        for j in range(j0, j1):
            wy = y1 - (j + 0.5) / r
            for i in range(i0, i1):
                wx = x0 + (i + 0.5) / r
                dpx = L.shape.d(wx, wy) * r / L.soft
                if dpx >= 0.5:
                    continue
                cov = 1.0 if dpx <= -0.5 else 0.5 - dpx
                a = cov * L.alpha
                c = L.color if const else L.color(wx, wy)
                k = (j * w + i) * 4
                inv = 1.0 - a
                buf[k] = c[0] / 255.0 * a + buf[k] * inv
                buf[k + 1] = c[1] / 255.0 * a + buf[k + 1] * inv
                buf[k + 2] = c[2] / 255.0 * a + buf[k + 2] * inv
                buf[k + 3] = a + buf[k + 3] * inv
    out = bytearray(w * h * 4)
    for k in range(0, len(buf), 4):
        a = buf[k + 3]
        if a <= 1e-6:
            continue
        out[k] = min(255, int(buf[k] / a * 255 + 0.5))
        out[k + 1] = min(255, int(buf[k + 1] / a * 255 + 0.5))
        out[k + 2] = min(255, int(buf[k + 2] / a * 255 + 0.5))
        out[k + 3] = min(255, int(a * 255 + 0.5))
    return w, h, out


def pack(sizes, width, gap=4):
    """skyline (bottom-left) packing in hd units: {name: (w,h)} -> ({name: (x,y)}, used height).
    y grows downwards (image rows).  Sizes and gap are multiples of 4, so every rect halves exactly."""
    order = sorted(sizes, key=lambda n: (-sizes[n][1], -sizes[n][0], n))
    sky = [(0, 0, width + gap)]  # (x, y, w) segments; the trailing gap may overhang
    pos = {}
    for n in order:
        w, h = sizes[n][0] + gap, sizes[n][1] + gap
        best = None
        for i in range(len(sky)):
            x = sky[i][0]
            if x + w > width + gap:
                break
            y, span, j = 0, 0, i
            while span < w:
                y = max(y, sky[j][1])
                span += sky[j][2]
                j += 1
            if best is None or (y + h, x) < (best[0] + h, best[1]):
                best = (y, x)
        y, x = best
        pos[n] = (x, y)
        new = []
        for sx, sy, sw in sky:  # cut [x, x+w) out of the skyline and insert the new segment
            if sx + sw <= x or sx >= x + w:
                new.append((sx, sy, sw))
                continue
            if sx < x:
                new.append((sx, sy, x - sx))
            if sx + sw > x + w:
                new.append((x + w, sy, sx + sw - x - w))
        new.append((x, y + h, w))
        sky = sorted(new)
    return pos, max(pos[n][1] + sizes[n][1] for n in pos)


def build_sheets(out):
    sprites = []  # (name, box, layers)
    for eid, node, ds in DRAWINGS:
        for dname, fn in ds:
            layers = fn()
            sprites.append((sprite_name(node, dname), sprite_box(layers), layers))
    sizes = {n: (b[2] - b[0], b[3] - b[1]) for n, b, _ in sprites}
    width = 1024
    pos, height = pack(sizes, width)
    H = 1 << max(0, (height - 1).bit_length())
    os.makedirs(os.path.join(out, "spriteSheets"), exist_ok=True)
    sheets = []
    for res, r in RESOLUTIONS:
        W, Hh = int(width * r), int(H * r)
        img = bytearray(W * Hh * 4)
        entries = []
        for name, box, layers in sprites:
            w, h, px = rasterise(layers, box, r)
            sx, sy = pos[name][0] * r, pos[name][1] * r
            sx, sy = int(sx), int(sy)
            for j in range(h):
                d0 = ((sy + j) * W + sx) * 4
                img[d0:d0 + w * 4] = px[j * w * 4:(j + 1) * w * 4]
            cx, cy = (box[0] + box[2]) / 2.0, (box[1] + box[3]) / 2.0
            entries.append((name, (sx, sy, w, h), cx * r, cy * r, 1.0 / r))
        fn = "spriteSheets/%s-%s.png" % (SHEET, res)
        write_png(os.path.join(out, fn), W, Hh, img)
        sheets.append((res, fn, W, Hh, entries))
        print("  wrote %s (%dx%d, %d sprites)" % (fn, W, Hh, len(entries)))
    lines = ["<!DOCTYPE spritesheets>", "<spritesheets>"]
    for res, fn, W, Hh, entries in sheets:
        lines.append(' <spritesheet resolution="%s" width="%d" height="%d" name="%s" filename="%s">'
                     % (res, W, Hh, SHEET, fn))
        for name, (x, y, w, h), ox, oy, sc in entries:
            lines.append('  <sprite scaleY="%s" angleDegrees="0" rect="%d,%d,%d,%d" offsetX="%s" offsetY="%s" '
                         'name="%s" scaleX="%s"/>' % (fmt(sc), x, y, w, h, fmt(ox), fmt(oy), name, fmt(sc)))
        lines.append(" </spritesheet>")
    lines.append("</spritesheets>")
    write_text(os.path.join(out, "spriteSheets.xml"), lines)


def write_text(path, lines):
    with open(path, "w", newline="\n") as f:
        f.write("\n".join(lines) + "\n")


# --------------------------------------------------------------------------
# skeleton


def T(tag, name, *children):
    return (tag, name, list(children))


HOP_TREE = [
    T("peg", "Hop_MASTER",
      T("peg", "Hop_Body-P",
        T("peg", "Hop_Arm_L-P",
          T("peg", "Hop_Hand_L-P", T("read", "Hop_Hand_L")),
          T("read", "Hop_Arm_L")),
        T("peg", "Hop_Head-P",
          T("peg", "Hop_Antenna-P",
            T("deform", "Hop_Antenna_Deformation",
              T("deformRoot", "Hop_Antenna_Deformation-Root",
                T("bone", "Hop_Antenna_Bone",
                  T("bone", "Hop_Antenna_Bone_1",
                    T("bone", "Hop_Antenna_Bone_2")))),
              T("read", "Hop_Antenna"))),
          T("peg", "Hop_Face-P",
            T("read", "Hop_Eyes"),
            T("cutter", "Hop_Mouth_Cutter",
              T("matte", "Hop_Mouth_Matte",
                T("peg", "Hop_Mouth_Mask-P", T("read", "Hop_Mouth_Mask"))),
              T("read", "Hop_Mouth")),
            T("read", "Hop_Face_Screen")),
          T("read", "Hop_Head"),
          T("read", "Hop_Ears")),
        T("read", "Hop_Belly_Rim"),
        T("inverseCutter", "Hop_Belly_Cutter",
          T("matte", "Hop_Belly_Matte", T("read", "Hop_Belly_Window")),
          T("peg", "Hop_Belly_Pattern-P", T("read", "Hop_Belly_Pattern"))),
        T("read", "Hop_Belly_Screen"),
        T("read", "Hop_Body"),
        T("peg", "Hop_Arm_R-P",
          T("peg", "Hop_Hand_R-P", T("read", "Hop_Hand_R")),
          T("read", "Hop_Arm_R"))),
      T("peg", "Hop_Leg_L-P", T("read", "Hop_Leg_L")),
      T("peg", "Hop_Leg_R-P", T("read", "Hop_Leg_R"))),
    T("read", "Hop_Shadow"),
]

BALLOON_TREE = [T("peg", "Balloon-P", T("read", "Balloon"))]


def flatten(tree):
    """pre-order list of (tag, name, parent_index or None)."""
    out = []

    def rec(n, parent):
        idx = len(out)
        out.append((n[0], n[1], parent))
        for c in n[2]:
            rec(c, idx)
    for n in tree:
        rec(n, None)
    return out


def skeleton_xml(skels):
    lines = ["<skeletons>"]
    next_id = 0
    for name, tree in skels:
        flat = flatten(tree)
        lines.append(' <skeleton name="%s">' % name)
        lines.append("  <nodes>")
        ids = []
        for tag, n, p in flat:
            ids.append(next_id)
            lines.append('   <%s id="%d" name="%s"/>' % (tag, next_id, n))
            next_id += 1
        lines.append("  </nodes>")
        lines.append("  <links>")
        for i, (tag, n, p) in enumerate(flat):
            lines.append('   <link in="%s" out="%d"/>' % (name if p is None else ids[p], ids[i]))
        lines.append("  </links>")
        lines.append(" </skeleton>")
    lines.append("</skeletons>")
    return lines


# --------------------------------------------------------------------------
# animation curves


class Bezier:
    def __init__(self, keys):
        """keys: (frame, value[, constSeg]) ; handles are flat (ease in/out) at 1/3 of each segment,
        collapsed onto the key at the two ends, as Harmony writes them."""
        self.keys = [(k[0], k[1], k[2] if len(k) > 2 else False) for k in keys]

    def xml(self, name):
        ks = self.keys
        out = ['   <bezier name="%s">' % name]
        for i, (x, y, cs) in enumerate(ks):
            lx = x if i == 0 else x - (x - ks[i - 1][0]) / 3.0
            rx = x if i == len(ks) - 1 else x + (ks[i + 1][0] - x) / 3.0
            out.append('    <pt x="%s" y="%s" rx="%s" ry="%s" lx="%s" ly="%s" constSeg="%s"/>'
                       % (fmt(x), fmt(y), fmt(rx), fmt(y), fmt(lx), fmt(y), "true" if cs else "false"))
        out.append("   </bezier>")
        return out


class BezierLine(Bezier):
    """a bezier whose handles lie on the straight line between keys (constant speed)."""

    def xml(self, name):
        ks = self.keys
        out = ['   <bezier name="%s">' % name]
        for i, (x, y, cs) in enumerate(ks):
            if i == 0:
                lx, ly = x, y
            else:
                px, py = ks[i - 1][0], ks[i - 1][1]
                lx, ly = x - (x - px) / 3.0, y - (y - py) / 3.0
            if i == len(ks) - 1:
                rx, ry = x, y
            else:
                nx, ny = ks[i + 1][0], ks[i + 1][1]
                rx, ry = x + (nx - x) / 3.0, y + (ny - y) / 3.0
            out.append('    <pt x="%s" y="%s" rx="%s" ry="%s" lx="%s" ly="%s" constSeg="%s"/>'
                       % (fmt(x), fmt(y), fmt(rx), fmt(ry), fmt(lx), fmt(ly), "true" if cs else "false"))
        out.append("   </bezier>")
        return out


class Linear:
    def __init__(self, pts):
        self.pts = pts

    def xml(self, name):
        return (['   <linear name="%s">' % name] +
                ['    <pt x="%s" y="%s"/>' % (fmt(x), fmt(y)) for x, y in self.pts] + ["   </linear>"])


class Catmull:
    def __init__(self, sx, sy, sz, pts):
        self.s, self.pts = (sx, sy, sz), pts

    def xml(self, name):
        out = ['   <catmull scaleY="%s" scaleZ="%s" name="%s" scaleX="%s">'
               % (fmt(self.s[1]), fmt(self.s[2]), name, fmt(self.s[0]))]
        for p in self.pts:
            lk = ' lockedInTime="%s"' % fmt(p[3]) if len(p) > 3 and p[3] is not None else ""
            out.append('    <pt x="%s" y="%s" z="%s"%s/>' % (fmt(p[0]), fmt(p[1]), fmt(p[2]), lk))
        out.append("   </catmull>")
        return out


class Pivot:
    def __init__(self, pts):
        self.pts = pts  # (x, y, start)

    def xml(self, name):
        return (['   <pivot name="%s">' % name] +
                ['    <pt x="%s" y="%s" z="0" start="%s"/>' % (fmt(x), fmt(y), fmt(s)) for x, y, s in self.pts] +
                ["   </pivot>"])


def flat(v, n):
    return Bezier([(1, v), (n + 1, v)])


def per_frame(fn, n):
    return Linear([(f, round(fn(f), 10)) for f in range(1, n + 1)])


class AnimBuilder:
    def __init__(self, name, n, seed):
        self.name, self.n = name, n
        self.links = []
        self.tvs = []
        self.counter = seed

    def atv(self):
        self.counter += 1
        return "ATV-0D0E%012X" % self.counter

    def tv(self, node, attr, curve, name=None):
        name = name or self.atv()
        self.links.append((attr, node, "timedvalue", name))
        self.tvs.append((name, curve))
        return name

    def value(self, node, attr, v):
        self.links.append((attr, node, "value", v))

    def peg(self, node, rot=None, x=None, y=None, z=None, sx=None, sy=None, skew=None, pivot=None,
            path=None, velocity=None, sxy=None):
        n = self.n
        self.tv(node, "rotation.anglez", rot or flat(0, n))
        if path is not None:
            nm = self.tv(node, "offset", path)
            self.tv(node, "velocity", velocity, name=nm + "_velocity")
        else:
            self.tv(node, "position.x", x or flat(0, n))
            self.tv(node, "position.y", y or flat(0, n))
            self.tv(node, "position.z", z or flat(0, n))
        if sxy is not None:
            self.tv(node, "scale.xy", sxy)
        else:
            self.tv(node, "scale.x", sx or flat(1, n))
            self.tv(node, "scale.y", sy or flat(1, n))
        self.tv(node, "skew", skew or flat(0, n))
        px, py = PIV[node]
        self.tv(node, "pivot", pivot or Pivot([(px, py, 1)]), name="PIVOT-TV-" + node)

    def read(self, node, opacity=1, pivot_of=None, **channels):
        for attr, c in channels.items():
            self.tv(node, attr.replace("_", "."), c)
        if pivot_of:
            px, py = PIV[pivot_of]
            self.tv(node, "pivot", Pivot([(px, py, 1)]), name="PIVOT-TV-" + node)
        if isinstance(opacity, (int, float)):
            self.value(node, "opacity", opacity)
        else:
            self.tv(node, "opacity", opacity)

    def bone(self, name, rot_fn, len_fn=None):
        n = self.n
        rest = [b for b in BONES if b[0] == name][0]
        _, rx, ry, rr, rl = rest
        self.tv(name, "deform.offset.x", Linear([(1, rx), (n, rx)]), name="DEFORM-OFFSET-X-" + name)
        self.tv(name, "deform.offset.y", Linear([(1, ry), (n, ry)]), name="DEFORM-OFFSET-Y-" + name)
        self.tv(name, "deform.length", per_frame(len_fn, n) if len_fn else Linear([(1, rl), (n, rl)]),
                name="DEFORM-LENGTH-" + name)
        self.tv(name, "deform.rotation.z", per_frame(rot_fn, n), name="DEFORM-ROTATION-" + name)
        self.value(name, "rest.offset.x", rx)
        self.value(name, "rest.offset.y", ry)
        self.value(name, "rest.length", rl)
        self.value(name, "rest.rotation.z", rr)

    def xml(self):
        out = [' <animation name="%s">' % self.name, "  <attrlinks>"]
        for attr, node, kind, v in self.links:
            out.append('   <attrlink attr="%s" node="%s" %s="%s"/>'
                       % (attr, node, kind, v if kind == "timedvalue" else fmt(v)))
        out.append("  </attrlinks>")
        if self.tvs:
            out.append("  <timedvalues>")
            for name, c in self.tvs:
                out += c.xml(name)
            out.append("  </timedvalues>")
        else:
            out.append("  <timedvalues/>")
        out.append(" </animation>")
        return out


def reads_common(a, skip=()):
    """the static read nodes: pivot + constant opacity (as Harmony exports them)."""
    for node, piv in (("Hop_Hand_L", "Hop_Hand_L-P"), ("Hop_Arm_L", "Hop_Arm_L-P"),
                      ("Hop_Antenna", "Hop_Antenna-P"), ("Hop_Eyes", "Hop_Face-P"),
                      ("Hop_Mouth_Mask", "Hop_Mouth_Mask-P"), ("Hop_Mouth", "Hop_Face-P"),
                      ("Hop_Face_Screen", "Hop_Face-P"), ("Hop_Head", "Hop_Head-P"), ("Hop_Ears", "Hop_Head-P"),
                      ("Hop_Belly_Rim", "Hop_Belly_Pattern-P"), ("Hop_Belly_Window", "Hop_Belly_Pattern-P"),
                      ("Hop_Belly_Screen", "Hop_Belly_Pattern-P"),
                      ("Hop_Body", "Hop_Body-P"), ("Hop_Hand_R", "Hop_Hand_R-P"), ("Hop_Arm_R", "Hop_Arm_R-P"),
                      ("Hop_Leg_L", "Hop_Leg_L-P"), ("Hop_Leg_R", "Hop_Leg_R-P")):
        if node not in skip:
            a.read(node, pivot_of=piv)
    a.read("Hop_Belly_Pattern", pivot_of="Hop_Belly_Pattern-P", opacity=0.9)  # a constant opacity below 1


TAU = 2 * math.pi


def anim_idle():
    n = 24
    a = AnimBuilder("Idle_Hop", n, 0x5A1D00)
    a.peg("Hop_MASTER")
    a.peg("Hop_Body-P", sx=Bezier([(1, 1), (13, 0.99), (25, 1)]), sy=Bezier([(1, 1), (13, 1.03), (25, 1)]))
    a.peg("Hop_Arm_L-P", rot=Bezier([(1, 0.05), (13, 0.1), (25, 0.05)]))
    a.peg("Hop_Hand_L-P")
    a.peg("Hop_Head-P", rot=Bezier([(1, 0), (7, 0.04), (19, -0.04), (25, 0)]))
    a.peg("Hop_Antenna-P", z=flat(-1, n))
    a.peg("Hop_Face-P")
    a.peg("Hop_Mouth_Mask-P")
    a.peg("Hop_Belly_Pattern-P", x=Linear([(1, 0), (25, -32)]))
    a.peg("Hop_Arm_R-P", rot=Bezier([(1, -0.05), (13, -0.1), (25, -0.05)]), z=flat(1, n))
    a.peg("Hop_Hand_R-P")
    a.peg("Hop_Leg_L-P")
    a.peg("Hop_Leg_R-P")
    a.bone("Hop_Antenna_Bone", lambda f: math.pi / 2 + 0.10 * math.sin(TAU * (f - 1) / n))
    a.bone("Hop_Antenna_Bone_1", lambda f: 0.14 * math.sin(TAU * (f - 1) / n - 0.8))
    a.bone("Hop_Antenna_Bone_2", lambda f: 0.18 * math.sin(TAU * (f - 1) / n - 1.6))
    reads_common(a)
    a.read("Hop_Shadow", opacity=1, pivot_of="Hop_Shadow", scale_x=Bezier([(1, 1), (13, 0.97), (25, 1)]))
    return a


WALK_PATH = Catmull(40, 30, 0.1111111111111111,
                    [(-0.2, 0, 0, 1), (0, 0.5, 0), (0.2, 0, 0), (0, 0.5, 0), (-0.2, 0, 0, 17)])


def anim_walk():
    n = 16
    a = AnimBuilder("Walk_Hop", n, 0x3A1C00)
    a.peg("Hop_MASTER", path=WALK_PATH, velocity=BezierLine([(1, 0), (17, 1)]))
    a.peg("Hop_Body-P", skew=Bezier([(1, 0), (5, 5), (9, 0), (13, -5), (17, 0)]))
    a.peg("Hop_Arm_L-P", rot=Bezier([(1, 0.05), (5, -0.3), (9, 0.05), (13, 0.35), (17, 0.05)]))
    a.peg("Hop_Hand_L-P")
    a.peg("Hop_Head-P", rot=Bezier([(1, 0), (5, -0.06), (9, 0), (13, 0.06), (17, 0)]))
    a.peg("Hop_Antenna-P", z=flat(-1, n))
    a.peg("Hop_Face-P")
    a.peg("Hop_Mouth_Mask-P")
    a.peg("Hop_Belly_Pattern-P", x=Linear([(1, 0), (17, -32)]))
    a.peg("Hop_Arm_R-P", rot=Bezier([(1, -0.05), (5, -0.2), (9, -0.05), (13, 0.1), (17, -0.05)]), z=flat(1, n))
    a.peg("Hop_Hand_R-P")
    a.peg("Hop_Leg_L-P", rot=Bezier([(1, 0), (5, 0.12), (9, 0), (17, 0)]),
          y=Bezier([(1, 0), (5, 18), (9, 0), (17, 0)]))
    a.peg("Hop_Leg_R-P", rot=Bezier([(1, 0), (9, 0), (13, -0.12), (17, 0)]),
          y=Bezier([(1, 0), (9, 0), (13, 18), (17, 0)]))
    a.bone("Hop_Antenna_Bone", lambda f: math.pi / 2 + 0.07 * math.sin(2 * TAU * (f - 1) / n))
    a.bone("Hop_Antenna_Bone_1", lambda f: -0.16 * math.sin(2 * TAU * (f - 1) / n - 0.7),
           len_fn=lambda f: 18 - 2.5 * (0.5 + 0.5 * math.cos(2 * TAU * (f - 1) / n)))
    a.bone("Hop_Antenna_Bone_2", lambda f: -0.22 * math.sin(2 * TAU * (f - 1) / n - 1.4))
    reads_common(a)
    a.read("Hop_Shadow", pivot_of="Hop_Shadow",
           opacity=Bezier([(1, 1), (5, 0.55), (9, 1), (13, 0.55), (17, 1)]),
           scale_x=Bezier([(1, 1), (5, 0.85), (9, 1), (13, 0.85), (17, 1)]))
    return a


WAVE_HAND_PIVOT = Pivot([(100, -60, 1), (101, -78, 6), (100, -60, 11), (101, -78, 16)])


def anim_wave():
    n = 20
    a = AnimBuilder("Wave_Hop", n, 0x7A1E00)
    a.peg("Hop_MASTER")
    a.peg("Hop_Body-P", sy=Bezier([(1, 1), (11, 1.02), (21, 1)]))
    a.peg("Hop_Arm_L-P", rot=Bezier([(1, 2.35), (6, 2.75), (11, 2.35), (16, 2.75), (21, 2.35)]))
    a.peg("Hop_Hand_L-P", rot=Bezier([(1, 0), (3, 0.4), (6, 0), (8, -0.4), (11, 0), (13, 0.4), (16, 0),
                                      (18, -0.4), (21, 0)]), pivot=WAVE_HAND_PIVOT)
    a.peg("Hop_Head-P", rot=Bezier([(1, 0.05), (11, 0.09), (21, 0.05)]))
    a.peg("Hop_Antenna-P", z=flat(-1, n))
    a.peg("Hop_Face-P")
    a.peg("Hop_Mouth_Mask-P", y=Bezier([(1, 0, True), (4, 10, True), (8, 4, True), (11, 10, True), (15, 0),
                                        (21, 0)]))
    a.peg("Hop_Belly_Pattern-P", y=Linear([(1, 0), (21, 32)]))
    a.peg("Hop_Arm_R-P", rot=flat(-0.05, n), z=flat(1, n))
    a.peg("Hop_Hand_R-P")
    a.peg("Hop_Leg_L-P")
    a.peg("Hop_Leg_R-P")
    a.bone("Hop_Antenna_Bone", lambda f: math.pi / 2 + 0.12 * math.sin(2 * TAU * (f - 1) / n))
    a.bone("Hop_Antenna_Bone_1", lambda f: 0.2 * math.sin(2 * TAU * (f - 1) / n - 0.8))
    a.bone("Hop_Antenna_Bone_2", lambda f: 0.26 * math.sin(2 * TAU * (f - 1) / n - 1.6))
    reads_common(a)
    a.read("Hop_Shadow", opacity=1, pivot_of="Hop_Shadow")
    a.value("Hop_Shadow", "scale.x", 1.1)  # constant scale links (the arm is out: a wider shadow)
    a.value("Hop_Shadow", "scale.y", 1)
    return a


def anim_balloon():
    n = 24
    a = AnimBuilder("Float_Balloon", n, 0xBA1100)
    a.peg("Balloon-P", rot=Bezier([(1, 0.06), (13, -0.06), (25, 0.06)]),
          sxy=Bezier([(1, 1), (7, 1.02), (13, 1), (19, 1.02), (25, 1)]))
    a.read("Balloon", pivot_of="Balloon-P")
    return a


# --------------------------------------------------------------------------
# drawing animation


def seq(*parts):
    """parts: (drawing, nframes) ... -> [(frame, repeat, drawing)]"""
    out, f = [], 1
    for d, k in parts:
        out.append((f, k, d))
        f += k
    return out


def drawings_for(n, eyes, antenna, hand_l):
    d = {
        "Hop_Hand_L": hand_l, "Hop_Arm_L": seq(("1", n)), "Hop_Antenna": antenna, "Hop_Eyes": eyes,
        "Hop_Mouth_Mask": seq(("1", n)), "Hop_Mouth": seq(("1", n)), "Hop_Face_Screen": seq(("1", n)),
        "Hop_Head": seq(("1", n)), "Hop_Ears": seq(("1", n)), "Hop_Belly_Rim": seq(("1", n)),
        "Hop_Belly_Window": seq(("1", n)), "Hop_Belly_Pattern": seq(("1", n)),
        "Hop_Belly_Screen": seq(("1", n)), "Hop_Body": seq(("1", n)), "Hop_Hand_R": seq(("1", n)),
        "Hop_Arm_R": seq(("1", n)), "Hop_Leg_L": seq(("1", n)), "Hop_Leg_R": seq(("1", n)),
        "Hop_Shadow": seq(("1", n)),
    }
    return d


DRAWING_ANIMS = [
    ("Idle_Hop", drawings_for(24, eyes=seq(("1", 15), ("2", 1), ("3", 2), ("2", 1), ("1", 5)),
                              antenna=seq(("1", 6), ("2", 6), ("1", 6), ("2", 6)), hand_l=seq(("1", 24)))),
    ("Walk_Hop", drawings_for(16, eyes=seq(("1", 16)), antenna=seq(("1", 16)), hand_l=seq(("1", 16)))),
    ("Wave_Hop", drawings_for(20, eyes=seq(("1", 3), ("4", 17)),
                              antenna=seq(("1", 5), ("2", 5), ("1", 5), ("2", 5)),
                              hand_l=seq(("1", 2), ("2", 18)))),
    ("Float_Balloon", {"Balloon": seq(("1", 24))}),
]


def drawing_xml():
    lines = ["<drawingAnimations>"]
    for name, d in DRAWING_ANIMS:
        lines.append(' <drawingAnimation spritesheet="%s" name="%s">' % (SHEET, name))
        for node in [n for _, n, _ in DRAWINGS if n in d]:
            lines.append('  <drawing node="%s" name="%s">' % (node, element_name(node)))
            for f, r, dn in d[node]:
                lines.append('   <drw frame="%d" repeat="%d" name="%s"/>' % (f, r, sprite_name(node, dn)))
            lines.append("  </drawing>")
        lines.append(" </drawingAnimation>")
    lines.append("</drawingAnimations>")
    return lines


# --------------------------------------------------------------------------
# stage


def stage_xml():
    def play(anim):
        return '  <play drawingAnimation="%s" name="%s" skeleton="%s" animation="%s"/>' % (anim, PLAY, SKELETON, anim)
    anchor = '  <anchor node="Hop_Hand_R" play="%s"/>' % PLAY
    return [
        "<stages>",
        ' <stage name="Hop_Idle">', play("Idle_Hop"), anchor,
        '  <meta name="loop" value="true"/>',
        '  <meta name="hitbox" value="-120,-200,120,220" node="Hop_Body"/>',
        " </stage>",
        ' <stage name="Hop_Walk">', play("Walk_Hop"), anchor,
        '  <sound name="hop.wav" time="5"/>',
        '  <meta name="loop" value="true"/>',
        '  <meta name="footstep" value="1,9" node="Hop_Leg_L" play="%s"/>' % PLAY,
        " </stage>",
        ' <stage name="Hop_Wave">', play("Wave_Hop"), anchor,
        '  <meta name="loop" value="false"/>',
        '  <meta name="greeting" value="Hi!" node="Hop_Hand_L"/>',
        " </stage>",
        ' <props name="Hop_Props">',
        '  <prop drawingAnimation="Float_Balloon" name="Hop_Balloon" skeleton="%s" animation="Float_Balloon"/>'
        % PROP_SKELETON,
        " </props>",
        "</stages>",
    ]


# --------------------------------------------------------------------------
# sound


def write_wav(path):
    rate, dur = 22050, 0.12
    n = int(rate * dur)
    frames = bytearray()
    ph = 0.0
    for i in range(n):
        t = i / float(n)
        f = 380 + 640 * t  # rising "hop" chirp
        ph += TAU * f / rate
        env = min(1.0, i / 60.0) * (1 - t) ** 1.5
        s = 0.6 * env * (math.sin(ph) + 0.25 * math.sin(2 * ph))
        frames += struct.pack("<h", int(max(-1, min(1, s)) * 32000))
    with wave.open(path, "wb") as w:
        w.setnchannels(1)
        w.setsampwidth(2)
        w.setframerate(rate)
        w.writeframes(bytes(frames))


# --------------------------------------------------------------------------


def generate(out):
    os.makedirs(out, exist_ok=True)
    os.makedirs(os.path.join(out, "audio"), exist_ok=True)
    write_text(os.path.join(out, "skeleton.xml"),
               skeleton_xml([(SKELETON, HOP_TREE), (PROP_SKELETON, BALLOON_TREE)]))
    anims = [anim_idle(), anim_walk(), anim_wave(), anim_balloon()]
    lines = ["<animations>"]
    for a in anims:
        lines += a.xml()
    lines.append("</animations>")
    write_text(os.path.join(out, "animation.xml"), lines)
    write_text(os.path.join(out, "drawingAnimation.xml"), drawing_xml())
    write_text(os.path.join(out, "stage.xml"), stage_xml())
    write_wav(os.path.join(out, "audio", "hop.wav"))
    print("  wrote xml + audio/hop.wav")
    build_sheets(out)


# ==========================================================================
# the same export in the loose-sprite layout of Harmony 22+ .tbg archives


def loose_padding(i):
    """Transparent margins (left, top, right, bottom) around sprite i's rect in its own PNG: every
    rect lies away from its PNG's corner, differently on each side, so the pivot and the rect's shift
    from the PNG's centre (reference-behaviour.md section 8.1) are both exercised."""
    return 3 + (i * 7) % 11, 2 + (i * 5) % 9, 4 + (i * 3) % 7, 1 + (i * 11) % 6


def write_loose_tbg(folder, tbg):
    """Writes the export in `folder` (spriteSheets.xml layout) as a .tbg archive whose drawings are
    loose PNGs with .png.sprite crops: sprites/<sheet>/<resolution>/<sprite>.png and no
    spriteSheets.xml (the demo's sprite names already end in ".png", as Harmony 22+ writes them). Each PNG is larger than its rect; the pivot is
    chosen so that every pixel lands where the sheet sprite puts it:
        offsetX = -pivotX + (rectX + rectWidth/2 - W/2)
        offsetY = -pivotY + (H/2 - rectY - rectHeight/2)
    so hrt must draw the archive exactly as it draws the folder (tests/render/golden_test.cpp)."""
    import zipfile
    entries = {}
    for fn in ("stage.xml", "skeleton.xml", "animation.xml"):
        with open(os.path.join(folder, fn), "rb") as f:
            entries[fn] = f.read()
    with open(os.path.join(folder, "drawingAnimation.xml"), "rb") as f:
        entries["drawingAnimation.xml"] = f.read()  # its drw names already end in ".png"
    for fn in sorted(os.listdir(os.path.join(folder, "audio"))):
        with open(os.path.join(folder, "audio", fn), "rb") as f:
            entries["audio/" + fn] = f.read()

    ss = ET.parse(os.path.join(folder, "spriteSheets.xml")).getroot()
    tmp = tbg + ".png-tmp"
    for sheet in ss.iter("spritesheet"):
        W0, H0, img = read_png(os.path.join(folder, sheet.get("filename")))
        base = "sprites/%s/%s/" % (sheet.get("name"), sheet.get("resolution"))
        for i, sp in enumerate(sheet.iter("sprite")):
            x, y, w, h = (int(v) for v in sp.get("rect").split(","))
            left, top, right, bottom = loose_padding(i)
            W, H = w + left + right, h + top + bottom
            px = bytearray(W * H * 4)
            for j in range(h):
                src = ((y + j) * W0 + x) * 4
                dst = ((top + j) * W + left) * 4
                px[dst:dst + w * 4] = img[src:src + w * 4]
            ox, oy = float(sp.get("offsetX")), float(sp.get("offsetY"))
            pivot_x = -ox + (left + w / 2.0 - W / 2.0)
            pivot_y = -oy + (H / 2.0 - top - h / 2.0)
            write_png(tmp, W, H, px)
            with open(tmp, "rb") as f:
                entries[base + sp.get("name")] = f.read()  # the name is the PNG's file name
            entries[base + sp.get("name") + ".sprite"] = (
                '<crop centreX="%s" centreY="%s" pivotX="%s" pivotY="%s" scaleX="%s" scaleY="%s" '
                'rectX="%d" rectY="%d" rectWidth="%d" rectHeight="%d"/>\n'
                % (fmt(pivot_x), fmt(pivot_y), fmt(pivot_x), fmt(pivot_y), sp.get("scaleX"), sp.get("scaleY"),
                   left, top, w, h)).encode()
    os.remove(tmp)
    with zipfile.ZipFile(tbg + ".tmp", "w", zipfile.ZIP_DEFLATED) as z:
        for name in sorted(entries):  # fixed order and dates: the archive is reproducible
            info = zipfile.ZipInfo(name, date_time=(2026, 1, 1, 0, 0, 0))
            info.compress_type = zipfile.ZIP_DEFLATED
            z.writestr(info, entries[name])
    os.replace(tbg + ".tmp", tbg)
    print("  wrote %s (%d files)" % (tbg, len(entries)))


# ==========================================================================
# --check: consistency of an export folder


ANIM_ATTRS = {"position.x", "position.y", "position.z", "offset.x", "offset.y", "offset.z", "offset",
              "position.attr3dpath", "offset.attr3dpath", "velocity", "scale.x", "scale.y", "scale.xy",
              "rotation.anglez", "rotation.z", "skew", "pivot", "opacity",
              "rest.offset.x", "rest.offset.y", "rest.length", "rest.rotation.z", "rest.rotation.anglez",
              "deform.offset.x", "deform.offset.y", "deform.length", "deform.rotation.z", "deform.rotation.anglez"}
NODE_TAGS = {"peg", "read", "bone", "cutter", "inverseCutter", "matte", "deform", "deformRoot"}


def check(out):
    errors, notes = [], []

    def err(msg):
        errors.append(msg)

    roots = {}
    for f in ("stage.xml", "skeleton.xml", "animation.xml", "drawingAnimation.xml", "spriteSheets.xml"):
        try:
            roots[f] = ET.parse(os.path.join(out, f)).getroot()
        except (ET.ParseError, OSError) as e:
            err("%s: not well-formed: %s" % (f, e))
    if errors:
        return errors, notes

    # sprite sheets
    sheets = {}
    for ss in roots["spriteSheets.xml"].iter("spritesheet"):
        key = (ss.get("name"), ss.get("resolution"))
        path = os.path.join(out, ss.get("filename"))
        if not os.path.exists(path):
            err("sheet %s: missing %s" % (key, ss.get("filename")))
            continue
        with open(path, "rb") as fh:
            head = fh.read(24)
        W, H = struct.unpack(">II", head[16:24])
        if ss.get("width") and (int(ss.get("width")), int(ss.get("height"))) != (W, H):
            err("sheet %s: width/height %sx%s but PNG is %dx%d" % (key, ss.get("width"), ss.get("height"), W, H))
        sprites = {}
        for sp in ss.iter("sprite"):
            rect = sp.get("rect").split(",")
            if len(rect) != 4 or not all(r.strip().lstrip("-").isdigit() for r in rect):
                err("sprite %s: bad rect %s" % (sp.get("name"), sp.get("rect")))
                continue
            x, y, w, h = map(int, rect)
            if x < 0 or y < 0 or x + w > W or y + h > H:
                err("sprite %s: rect outside %dx%d" % (sp.get("name"), W, H))
            sprites[sp.get("name")] = (x, y, w, h, float(sp.get("offsetX", 0)), float(sp.get("offsetY", 0)),
                                       float(sp.get("scaleX", 1)), float(sp.get("scaleY", 1)))
        sheets[key] = sprites
    by_name = {}
    for (n, r), sp in sheets.items():
        by_name.setdefault(n, []).append((r, sp))
    for n, lst in by_name.items():
        r0, s0 = lst[0]
        for r, s in lst[1:]:
            if set(s) != set(s0):
                err("sheet %s: resolutions %s and %s list different sprites" % (n, r0, r))
                continue
            for k in s:  # world-space size and centre must agree between resolutions
                a, b = s0[k], s[k]
                if abs(a[4] * a[6] - b[4] * b[6]) > 0.01 or abs(a[5] * a[7] - b[5] * b[7]) > 0.01 or \
                        abs(a[2] * a[6] - b[2] * b[6]) > 1.01 or abs(a[3] * a[7] - b[3] * b[7]) > 1.01:
                    err("sprite %s: %s and %s do not place it at the same world box" % (k, r0, r))

    # skeletons
    skels = {}
    for sk in roots["skeleton.xml"].iter("skeleton"):
        name = sk.get("name")
        nodes = {}
        for nd in sk.find("nodes"):
            if nd.tag not in NODE_TAGS:
                err("skeleton %s: unknown node tag %s" % (name, nd.tag))
            if nd.get("id") in nodes:
                err("skeleton %s: duplicate id %s" % (name, nd.get("id")))
            nodes[nd.get("id")] = (nd.tag, nd.get("name"))
        parent = {}
        children = {}
        for ln in sk.find("links"):
            i, o = ln.get("in"), ln.get("out")
            if i != name and i not in nodes:
                err("skeleton %s: link in=%s is neither a node id nor the skeleton name" % (name, i))
            if o not in nodes:
                err("skeleton %s: link out=%s is not a node id" % (name, o))
            if o in parent:
                err("skeleton %s: node %s linked twice" % (name, o))
            parent[o] = i
            children.setdefault(i, []).append(o)
        for nid, (tag, nn) in nodes.items():
            if nid not in parent:
                err("skeleton %s: node %s (%s) is never linked" % (name, nid, nn))
                continue
            p = parent[nid]
            ptag = nodes[p][0] if p in nodes else None
            if tag == "matte" and ptag not in ("cutter", "inverseCutter"):
                err("skeleton %s: matte %s is not a child of a cutter" % (name, nn))
            if tag == "deformRoot" and ptag != "deform":
                err("skeleton %s: deformRoot %s is not a child of a deform" % (name, nn))
            seen, q = set(), nid  # cycles
            while q in parent:
                if q in seen:
                    err("skeleton %s: cycle at %s" % (name, nn))
                    break
                seen.add(q)
                q = parent[q]
        for nid, (tag, nn) in nodes.items():
            kids = [nodes[c][0] for c in children.get(nid, [])]
            if tag in ("cutter", "inverseCutter", "deform"):
                want = "deformRoot" if tag == "deform" else "matte"
                if kids.count(want) != 1:
                    err("skeleton %s: %s %s has %d %s children" % (name, tag, nn, kids.count(want), want))
                if len(kids) < 2:
                    err("skeleton %s: %s %s has nothing to affect" % (name, tag, nn))
        skels[name] = nodes

    # animations
    anims = {}
    for an in roots["animation.xml"].iter("animation"):
        tags = [c.tag for c in an]
        if "attrlinks" in tags and "timedvalues" in tags and tags.index("attrlinks") > tags.index("timedvalues"):
            err("animation %s: <attrlinks> after <timedvalues>" % an.get("name"))
        tvs = {}
        tvnode = an.find("timedvalues")
        for tv in (tvnode if tvnode is not None else []):
            tvs[tv.get("name")] = tv
        links = []
        for al in an.find("attrlinks"):
            attr, node = al.get("attr"), al.get("node")
            if attr not in ANIM_ATTRS:
                err("animation %s: unknown attr %s" % (an.get("name"), attr))
            if (al.get("value") is None) == (al.get("timedvalue") is None):
                err("animation %s: %s.%s needs exactly one of value/timedvalue" % (an.get("name"), node, attr))
            t = al.get("timedvalue")
            if t is not None:
                if t not in tvs:
                    err("animation %s: %s.%s -> missing timedvalue %s" % (an.get("name"), node, attr, t))
                else:
                    kind = tvs[t].tag
                    if attr == "pivot" and kind != "pivot":
                        err("animation %s: %s pivot is a %s" % (an.get("name"), node, kind))
                    if attr in ("offset", "position.attr3dpath", "offset.attr3dpath") and kind != "catmull":
                        err("animation %s: %s 3D path is a %s" % (an.get("name"), node, kind))
                    if kind == "catmull":
                        pts = list(tvs[t])
                        if pts[0].get("lockedInTime") is None or pts[-1].get("lockedInTime") is None:
                            err("animation %s: catmull %s lacks lockedInTime on an end point" % (an.get("name"), t))
                    if kind in ("bezier", "linear"):
                        xs = [float(p.get("x")) for p in tvs[t]]
                        if xs != sorted(xs):
                            err("animation %s: curve %s keys out of order" % (an.get("name"), t))
            links.append((node, attr))
        has3d = {n for n, a in links if a in ("offset", "position.attr3dpath", "offset.attr3dpath")}
        for n in has3d:
            if (n, "velocity") not in links:
                notes.append("animation %s: %s has a 3D path without velocity" % (an.get("name"), n))
        anims[an.get("name")] = links

    # drawing animations
    dras = {}
    for da in roots["drawingAnimation.xml"].iter("drawingAnimation"):
        sheet = da.get("spritesheet")
        if sheet not in by_name:
            err("drawingAnimation %s: unknown spritesheet %s" % (da.get("name"), sheet))
        length = 0
        nodes = {}
        for dr in da.iter("drawing"):
            spans = []
            for d in dr.iter("drw"):
                f, r = float(d.get("frame", 1)), float(d.get("repeat", 1))
                spans.append((f, r))
                length = max(length, f + r - 1)
                for res, sp in by_name.get(sheet, []):
                    if d.get("name") not in sp:
                        err("drawingAnimation %s: drw %s not in sheet %s/%s" % (da.get("name"), d.get("name"),
                                                                                sheet, res))
            nodes[dr.get("node")] = spans
        for node, spans in nodes.items():
            spans.sort()
            end = 1
            for f, r in spans:
                if f != end:
                    notes.append("drawingAnimation %s: %s has a gap/overlap at frame %g" % (da.get("name"), node, f))
                end = f + r
            if end - 1 != length:
                notes.append("drawingAnimation %s: %s ends at %g, clip at %g" % (da.get("name"), node, end - 1, length))
        dras[da.get("name")] = (nodes, length)

    # stages
    seen_props = False
    clips = []
    for el in roots["stage.xml"]:
        if el.tag == "props":
            seen_props = True
        elif el.tag == "stage" and seen_props:
            notes.append("stage %s follows a <props> block (the 14.0 native parser mishandles that)" % el.get("name"))
        plays = {}
        for p in list(el.iter("play")) + list(el.iter("prop")):
            sk, an, da = p.get("skeleton"), p.get("animation"), p.get("drawingAnimation")
            if sk not in skels:
                err("%s %s: unknown skeleton %s" % (el.tag, el.get("name"), sk))
                continue
            if an not in anims:
                err("%s %s: unknown animation %s" % (el.tag, el.get("name"), an))
            if da not in dras:
                err("%s %s: unknown drawingAnimation %s" % (el.tag, el.get("name"), da))
            names = {nn: tag for tag, nn in skels[sk].values()}
            for node, attr in anims.get(an, []):
                if node not in names:
                    err("animation %s: attrlink node %s not in skeleton %s" % (an, node, sk))
                elif attr.startswith(("rest.", "deform.")) and names[node] != "bone":
                    notes.append("animation %s: bone channel on non-bone %s" % (an, node))
            for node in dras.get(da, ({}, 0))[0]:
                if node not in names:
                    err("drawingAnimation %s: node %s not in skeleton %s" % (da, node, sk))
                elif names[node] != "read":
                    err("drawingAnimation %s: node %s is a %s, not a read" % (da, node, names[node]))
            plays[p.get("name", "")] = (sk, da)
            clips.append((el.get("name"), p.get("name"), dras.get(da, ({}, 0))[1]))
        for a in el.iter("anchor"):
            if a.get("play") not in plays:
                err("stage %s: anchor play %s is not a play of the stage" % (el.get("name"), a.get("play")))
                continue
            sk, da = plays[a.get("play")]
            if a.get("node") not in dras[da][0]:
                err("stage %s: anchor node %s has no drawings (props need a drawn anchor)"
                    % (el.get("name"), a.get("node")))
        for m in el.iter("meta"):
            if m.get("node") is not None:
                if not any(m.get("node") in {nn for _, nn in skels[sk].values()} for sk, _ in plays.values()):
                    err("stage %s: meta node %s not in any play" % (el.get("name"), m.get("node")))
            if m.get("play") is not None and m.get("play") not in plays:
                err("stage %s: meta play %s unknown" % (el.get("name"), m.get("play")))
        for s in el.iter("sound"):
            if not os.path.exists(os.path.join(out, "audio", s.get("name"))):
                err("stage %s: audio/%s missing" % (el.get("name"), s.get("name")))
    for c in clips:
        notes.append("clip %s / %s: %g frames" % c)
    return errors, notes


# ==========================================================================
# preview evaluator (reference-behaviour.md, written from the spec)


def m_mul(A, B):
    return (A[0] * B[0] + A[1] * B[3], A[0] * B[1] + A[1] * B[4], A[0] * B[2] + A[1] * B[5] + A[2],
            A[3] * B[0] + A[4] * B[3], A[3] * B[1] + A[4] * B[4], A[3] * B[2] + A[4] * B[5] + A[5])


def m_t(x, y):
    return (1.0, 0.0, x, 0.0, 1.0, y)


def m_r(t):
    c, s = math.cos(t), math.sin(t)
    return (c, -s, 0.0, s, c, 0.0)


def m_s(a, b):
    return (a, 0.0, 0.0, 0.0, b, 0.0)


def m_k(deg):
    s = math.radians(deg)
    return (1.0, math.sin(s), 0.0, 0.0, math.cos(s), 0.0)


def m_inv(M):
    a, b, c, d, e, f = M
    det = a * e - b * d
    ia, ib, id_, ie = e / det, -b / det, -d / det, a / det
    return (ia, ib, -(ia * c + ib * f), id_, ie, -(id_ * c + ie * f))


def m_ap(M, x, y):
    return (M[0] * x + M[1] * y + M[2], M[3] * x + M[4] * y + M[5])


I3 = (1.0, 0.0, 0.0, 0.0, 1.0, 0.0)


def _cubic(p0, p1, p2, p3, u):
    a = p0 + (p1 - p0) * u
    b = p1 + (p2 - p1) * u
    c = p2 + (p3 - p2) * u
    d = a + (b - a) * u
    e = b + (c - b) * u
    return d + (e - d) * u


def _segment(pts, f):
    if f < pts[0]["x"]:
        return pts[0], pts[0]
    L = None
    for i, p in enumerate(pts):
        if p["x"] <= f:
            L = i
    R = L + 1 if L + 1 < len(pts) else L
    return pts[L], pts[R]


class Curve:
    def __init__(self, el):
        self.kind = el.tag
        g = lambda p, k, d=0.0: float(p.get(k, d))  # noqa: E731
        if self.kind == "bezier":
            self.pts = [dict(x=g(p, "x"), y=g(p, "y"), lx=g(p, "lx"), ly=g(p, "ly"), rx=g(p, "rx"), ry=g(p, "ry"),
                             c=p.get("constSeg") == "true") for p in el]
        elif self.kind == "linear":
            self.pts = [dict(x=g(p, "x"), y=g(p, "y")) for p in el]
        elif self.kind == "pivot":
            self.pts = [(g(p, "x"), g(p, "y"), g(p, "z"), g(p, "start", -1)) for p in el]
        elif self.kind == "catmull":
            self.scale = (g(el, "scaleX", 1), g(el, "scaleY", 1), g(el, "scaleZ", 1))
            self.pts = [dict(p=(g(p, "x"), g(p, "y"), g(p, "z")), t=g(p, "tension"), c=g(p, "continuity"),
                             b=g(p, "bias"), lk=g(p, "lockedInTime", -1)) for p in el]
            self._prep()
        self.velocity = None

    def value(self, f):
        if self.kind == "pivot":
            pts = self.pts
            if f < pts[0][3]:
                return pts[0][:3]
            best = pts[0]
            for p in pts:
                if p[3] <= f:
                    best = p
            return best[:3]
        if self.kind == "catmull":
            return self._cat(f)
        pts = self.pts
        if not pts:
            return None
        if len(pts) == 1 or f < pts[0]["x"]:
            return pts[0]["y"]
        if f > pts[-1]["x"]:
            return pts[-1]["y"]
        L, R = _segment(pts, f)
        if L is R:
            return R["y"]
        if self.kind == "linear":
            return L["y"] + (f - L["x"]) / (R["x"] - L["x"]) * (R["y"] - L["y"])
        if L["c"]:
            return L["y"]
        if f == L["x"]:
            u = 0.0
        elif f == R["x"]:
            u = 1.0
        else:
            lo, hi = 0.0, 1.0
            for _ in range(52):
                u = 0.5 * (lo + hi)
                xv = _cubic(L["x"], L["rx"], R["lx"], R["x"], u)
                if abs(xv - f) <= 5e-10:
                    break
                if xv < f:
                    lo = u
                else:
                    hi = u
        return _cubic(L["y"], L["ry"], R["ly"], R["y"], u)

    # catmull (Kochanek-Bartels with Harmony's metric and end rules, §3.4)
    def _prep(self):
        P = [p["p"] for p in self.pts]
        n = len(P)
        W = (1.0, 0.75, 2.0)
        din = [(0.0, 0.0, 0.0)] * n
        dout = [(0.0, 0.0, 0.0)] * n
        for i in range(1, n - 1):
            d1 = tuple((P[i][k] - P[i - 1][k]) * W[k] for k in range(3))
            d2 = tuple((P[i + 1][k] - P[i][k]) * W[k] for k in range(3))
            a1, a2 = math.sqrt(sum(v * v for v in d1)), math.sqrt(sum(v * v for v in d2))
            if a1 + a2 == 0:
                continue
            t, c, b = self.pts[i]["t"], self.pts[i]["c"], self.pts[i]["b"]
            din[i] = tuple((1 - t) * ((1 - c) * (1 + b) * d1[k] * a2 + (1 + c) * (1 - b) * d2[k] * a1) /
                           (a1 + a2) / W[k] for k in range(3))
            dout[i] = tuple((1 - t) * ((1 + c) * (1 + b) * d1[k] * a2 + (1 - c) * (1 - b) * d2[k] * a1) /
                            (a1 + a2) / W[k] for k in range(3))
        if n >= 2:
            din[0] = (0.0, 0.0, 0.0)
            dout[0] = tuple(2 * (P[1][k] - P[0][k]) - din[1][k] for k in range(3))
            din[n - 1] = tuple(2 * (P[n - 1][k] - P[n - 2][k]) - dout[n - 2][k] for k in range(3))
            dout[n - 1] = (0.0, 0.0, 0.0)
        self.P, self.din, self.dout = P, din, dout
        self.s = [0.0]
        for j in range(1, n):
            prev = P[j - 1]
            acc = self.s[-1]
            for k in range(1, 51):
                q = self._herm(j - 1, k / 50.0)
                acc += self._dist(prev, q)
                prev = q
            self.s.append(acc)

    @staticmethod
    def _dist(a, b):
        d = math.sqrt((b[0] - a[0]) ** 2 + (0.75 * (b[1] - a[1])) ** 2 + (2 * (b[2] - a[2])) ** 2)
        return d if d != 0 else 1e-7

    def _herm(self, i, u):
        P1, P2, D1, D2 = self.P[i], self.P[i + 1], self.dout[i], self.din[i + 1]
        return tuple((2 * P1[k] - 2 * P2[k] + D1[k] + D2[k]) * u ** 3 +
                     (-3 * P1[k] + 3 * P2[k] - 2 * D1[k] - D2[k]) * u ** 2 + D1[k] * u + P1[k] for k in range(3))

    def _cat(self, f):
        sc = self.scale
        first, last = self.pts[0]["lk"], self.pts[-1]["lk"]
        scl = lambda p: tuple(p[k] * sc[k] for k in range(3))  # noqa: E731
        if f < first:
            return scl(self.P[0])
        if f > last:
            return scl(self.P[-1])
        if self.velocity is not None:
            fr = self.velocity.value(f)
        else:
            fr = (f - 1) / (last - 1) if last > 1 else 0.0
        d = fr * self.s[-1]
        if d >= self.s[-1]:
            return scl(self.P[-1])
        j = next((j for j in range(1, len(self.s)) if self.s[j] > d), 1)
        prev, acc = self.P[j - 1], self.s[j - 1]
        for k in range(1, 51):
            q = self._herm(j - 1, k / 50.0)
            step = self._dist(prev, q)
            if acc + step >= d:
                t = (d - acc) / step
                return scl(tuple(prev[m] + (q[m] - prev[m]) * t for m in range(3)))
            acc += step
            prev = q
        return scl(self.P[j])


CH = {"position.x": "X", "offset.x": "X", "position.y": "Y", "offset.y": "Y", "position.z": "Z", "offset.z": "Z",
      "position.attr3dpath": "XYZ", "offset.attr3dpath": "XYZ", "offset": "XYZ", "velocity": "velocity",
      "scale.x": "sx", "scale.y": "sy", "scale.xy": "sxy", "rotation.anglez": "rot", "rotation.z": "rot",
      "skew": "skew", "pivot": "pivot", "opacity": "opacity",
      "rest.offset.x": "rx", "rest.offset.y": "ry", "rest.length": "rl", "rest.rotation.z": "rr",
      "rest.rotation.anglez": "rr", "deform.offset.x": "dx", "deform.offset.y": "dy", "deform.length": "dl",
      "deform.rotation.z": "dr", "deform.rotation.anglez": "dr"}
ANIMATED = {"X", "Y", "Z", "XYZ", "velocity", "sx", "sy", "sxy", "rot", "skew", "pivot"}
BONE_CH = {"rx", "ry", "rl", "rr", "dx", "dy", "dl", "dr"}


class Node:
    def __init__(self, tag, name):
        self.tag, self.name = tag, name
        self.children = []   # normal children, in link order
        self.matte = None    # matte / deformRoot node of this effect node
        self.parent = None   # model parent
        self.ch = {}
        self.drawings = None


class Export:
    def __init__(self, d):
        self.dir = d
        r = lambda f: ET.parse(os.path.join(d, f)).getroot()  # noqa: E731
        self.stage, self.skel, self.anim = r("stage.xml"), r("skeleton.xml"), r("animation.xml")
        self.dra, self.ss = r("drawingAnimation.xml"), r("spriteSheets.xml")
        self.images = {}

    def sheet(self, name, res):
        el = None
        for s in self.ss.iter("spritesheet"):
            if s.get("name") == name and s.get("resolution") == res:
                el = s
        if el is None:
            el = [s for s in self.ss.iter("spritesheet") if s.get("name") == name][0]
        fn = el.get("filename")
        if fn not in self.images:
            self.images[fn] = read_png(os.path.join(self.dir, fn))
        sprites = {}
        for sp in el.iter("sprite"):
            x, y, w, h = map(int, sp.get("rect").split(","))
            g = lambda k, dflt: float(sp.get(k, dflt))  # noqa: E731
            local = m_mul(m_r(-math.radians(g("angleDegrees", 0))),
                          m_mul(m_s(g("scaleX", 1), g("scaleY", 1)), m_t(g("offsetX", 0), g("offsetY", 0))))
            sprites[sp.get("name")] = ((x, y, w, h), local)
        return self.images[fn], sprites

    def build(self, skeleton, animation, drawing):
        sk = [s for s in self.skel.iter("skeleton") if s.get("name") == skeleton][0]
        decl = {}
        temp = Node("root", "")
        order = []
        for nd in sk.find("nodes"):
            key = nd.get("id", nd.get("name"))
            if key in decl:
                continue
            n = Node(nd.tag, nd.get("name"))
            decl[key] = n
            order.append(n)
        tparent = {n: temp for n in order}
        kids = {temp: list(order)}
        for ln in sk.find("links"):
            i, o = ln.get("in"), ln.get("out")
            if i not in decl:
                decl[i] = Node("peg", i)
                tparent[decl[i]] = temp
                kids[temp].append(decl[i])
            if o not in decl:
                decl[o] = Node("peg", o)
            pi, po = decl[i], decl[o]
            if po in tparent:
                kids[tparent[po]].remove(po)
            kids.setdefault(pi, []).append(po)
            tparent[po] = pi
        roots = kids[temp]
        build_order = []

        def conv(n, parent):
            build_order.append(n)
            if n.tag in ("peg", "bone"):
                n.drawings = []
            for c in kids.get(n, []):
                if c.tag in ("matte", "deformRoot"):
                    if n.matte is None:
                        n.matte = c
                        c.parent = parent  # the matte hangs off the effect node's parent
                        conv(c, parent)
                    continue
                n.children.append(c)
                c.parent = n
                conv(c, n)
        top = Node("root", "")
        for rn in roots:
            top.children.append(rn)
            rn.parent = top
            conv(rn, top)
        self._bind(build_order, animation, drawing)
        return top, build_order

    def _bind(self, nodes, animation, drawing):
        first = {}
        for n in nodes:
            first.setdefault(n.name, n)
        an = [a for a in self.anim.iter("animation") if a.get("name") == animation][0]
        pending = {}
        for el in an:
            if el.tag == "attrlinks":
                pending = {}
                for al in el:
                    n = first.get(al.get("node"))
                    c = CH.get(al.get("attr"))
                    if n is None or c is None:
                        continue
                    if al.get("value") is not None:
                        n.ch.setdefault(c, float(al.get("value")))
                    elif al.get("timedvalue"):
                        pending.setdefault(al.get("timedvalue"), []).append((n, c))
            elif el.tag == "timedvalues":
                for tv in el:
                    for n, c in pending.get(tv.get("name"), []):
                        n.ch.setdefault(c, Curve(tv))
        for n in nodes:
            if isinstance(n.ch.get("XYZ"), Curve) and "velocity" in n.ch:
                n.ch["XYZ"].velocity = n.ch["velocity"]
        for n in nodes:  # same-named nodes share the first one's channels
            if first[n.name] is not n:
                n.ch = first[n.name].ch
        da = [d for d in self.dra.iter("drawingAnimation") if d.get("name") == drawing][0]
        self.sheet_name = da.get("spritesheet")
        for dr in da.iter("drawing"):
            seqs = [(float(d.get("frame", 1)), float(d.get("repeat", 1)), d.get("name")) for d in dr.iter("drw")]
            cands = [n for n in nodes if n.name == dr.get("node")]
            tgt = next((n for n in cands if n.drawings is None), None)
            if tgt is None:
                continue
            for n in cands:
                if n.drawings is None:
                    n.drawings = seqs


def ch_val(n, c, f, default):
    v = n.ch.get(c)
    if v is None:
        return default
    if isinstance(v, Curve):
        r = v.value(f)
        return default if r is None else r
    return v if c != "pivot" else default  # a constant pivot is ignored


def local(n, f):
    M, z = I3, 0.0
    if any(c in n.ch for c in ANIMATED):
        if "XYZ" in n.ch:
            ox, oy, oz = ch_val(n, "XYZ", f, (0.0, 0.0, 0.0))
        else:
            ox, oy, oz = ch_val(n, "X", f, 0.0), ch_val(n, "Y", f, 0.0), ch_val(n, "Z", f, 0.0)
        if "sxy" in n.ch:
            sx = sy = ch_val(n, "sxy", f, 1.0)
        else:
            sx, sy = ch_val(n, "sx", f, 1.0), ch_val(n, "sy", f, 1.0)
        px, py, pz = ch_val(n, "pivot", f, (0.0, 0.0, 0.0))
        z = math.floor(oz * 65536 + 0.5) / 65536
        M = m_mul(m_t(px + ox, py + oy), m_mul(m_r(ch_val(n, "rot", f, 0.0)), m_mul(
            m_k(ch_val(n, "skew", f, 0.0)), m_mul(m_s(sx, sy), m_t(-px, -py)))))
    if any(c in n.ch for c in BONE_CH):
        g = lambda m, c: ch_val(m, c, f, 0.0)  # noqa: E731
        M = m_mul(M, m_mul(m_t(g(n, "dx"), g(n, "dy")), m_mul(m_r(g(n, "dr")), m_mul(
            m_t(g(n, "dl") - g(n, "rl"), 0), m_mul(m_r(-g(n, "rr")), m_t(-g(n, "rx"), -g(n, "ry")))))))
        a = n.parent
        while a is not None and any(c in a.ch for c in BONE_CH):
            P = m_mul(m_t(g(a, "rx"), g(a, "ry")), m_mul(m_r(g(a, "rr")), m_t(g(a, "rl"), 0)))
            M = m_mul(P, m_mul(M, m_inv(P)))
            a = a.parent
    return M, z


def model(n, f, cache):
    if n in cache:
        return cache[n]
    if n.parent is None:
        r = (I3, 0.0)
    else:
        PM, pz = model(n.parent, f, cache)
        L, z = local(n, f)
        r = (m_mul(PM, L), pz + z)
    cache[n] = r
    return r


def drawing_at(n, f):
    for fr, rep, name in n.drawings or []:
        if fr <= f < fr + rep:
            return name
    return None


class Composition:
    """one tree (play or prop) at one frame: sorted draw list with effects resolved."""

    def __init__(self, ex, top, nodes, res, f, pre=I3):
        self.img, self.sprites = ex.sheet(ex.sheet_name, res)
        self.f = f
        cache = {}
        items = []
        idx = [0]

        def walk(n, effects):
            eff = list(effects)
            if n.tag in ("cutter", "inverseCutter", "deform") and n.matte is not None:
                eff.insert(0, (n.tag, n.matte))
            if n.drawings:
                idx[0] += 1
                name = drawing_at(n, f)
                if name in self.sprites:
                    M, z = model(n, f, cache)
                    rect, sl = self.sprites[name]
                    items.append(dict(node=n, name=name, M=m_mul(pre, m_mul(M, sl)), z=z, order=idx[0],
                                      rect=rect, eff=eff, op=ch_val(n, "opacity", f, 1.0)))
            for c in n.children:
                walk(c, eff)
        walk(top, [])
        items.sort(key=lambda it: (it["z"], -it["order"]))
        # effects
        for it in items:
            cut = [e for e in it["eff"] if e[0] in ("cutter", "inverseCutter")]
            entries = []
            for tag, matte in cut:
                stack = [matte]
                while stack:
                    m = stack.pop()
                    if m.drawings:
                        entries.append((tag, m))
                    stack.extend(m.children)
            it["cut"] = None
            if len(entries) == 1:
                tag, m = entries[0]
                nm = drawing_at(m, f)
                if nm in self.sprites:
                    MM, _ = model(m, f, cache)
                    rect, sl = self.sprites[nm]
                    it["cut"] = (tag, m_inv(m_mul(pre, m_mul(MM, sl))), rect)
            it["bones"] = None
            dfm = [e for e in it["eff"] if e[0] == "deform"]
            if dfm:
                it["bones"] = bones_of(dfm[0][1], f, cache, pre)
                # the SDK computes skinning weights once per sprite, from the first frame it is drawn
                # (clip played from its start), and reuses them: do the same
                f0 = min(fr for fr, rep, nm in it["node"].drawings if nm == it["name"])
                c0 = {}
                M0, _ = model(it["node"], f0, c0)
                it["weights_from"] = (m_mul(pre, m_mul(M0, self.sprites[it["name"]][1])),
                                      bones_of(dfm[0][1], f0, c0, pre))
        self.items = items


def bones_of(root, f, cache, pre):
    """bones of a deformation matte tree: list of dict(rs, re, pre, mid, post, parent, kids)."""
    out = []
    info = {}

    def frames(n):
        if n in info:
            return info[n]
        has = any(c in n.ch for c in BONE_CH)
        M, _ = model(n, f, cache)
        M = m_mul(pre, M)
        if not has or n is root:
            r = (M, M, M, M)
        else:
            pRS, pRE, pDS, pDE = frames(n.parent)
            g = lambda c: ch_val(n, c, f, 0.0)  # noqa: E731
            RS = m_mul(pRE, m_mul(m_t(g("rx"), g("ry")), m_r(g("rr"))))
            RE = m_mul(RS, m_t(g("rl"), 0))
            DS = m_mul(pDE, m_mul(m_t(g("dx"), g("dy")), m_r(g("dr"))))
            DE = m_mul(DS, m_t(g("dl"), 0))
            r = (RS, RE, DS, DE)
        info[n] = r
        return r

    def rec(n, parent_bone):
        me = parent_bone
        if n is not root and any(c in n.ch for c in BONE_CH):
            RS, RE, DS, DE = frames(n)
            rl, dl = ch_val(n, "rl", f, 0.0), ch_val(n, "dl", f, 0.0)
            mid = m_mul(DS, m_mul(m_s(dl / rl, 1), m_inv(RS))) if rl != 0 else m_mul(DS, m_inv(RS))
            b = dict(s=(RS[2], RS[5]), e=(RE[2], RE[5]), pre=m_mul(DS, m_inv(RS)), mid=mid,
                     post=m_mul(DE, m_inv(RE)), parent=parent_bone, kids=[])
            if parent_bone is not None:
                parent_bone["kids"].append(b)
            out.append(b)
            me = b
        for c in n.children:
            rec(c, me)
    rec(root, None)
    return out


def _region(b, v):
    sx, sy = b["s"]
    ex, ey = b["e"]
    ax, ay, bx, by = v[0] - sx, v[1] - sy, ex - sx, ey - sy
    bb = bx * bx + by * by
    t = ax * bx + ay * by
    if t <= 0:
        return ax * ax + ay * ay, t * t / bb, "pre"
    if t >= bb:
        qx, qy = v[0] - ex, v[1] - ey
        return qx * qx + qy * qy, (qx * bx + qy * by) ** 2 / bb, "post"
    cr = ax * by - ay * bx
    return cr * cr / bb, cr * cr / bb, "mid"


def skin_weights(bones, v):
    """[(bone index, 'pre'|'mid'|'post', weight)] for a world-space vertex v (reference-behaviour §10)."""
    best = None
    for i, b in enumerate(bones):
        ds, w, reg = _region(b, v)
        if best is None or ds < best[0]:
            best = (ds, w, reg, i)
    ds, w, reg, i = best
    b = bones[i]
    if reg == "pre" and b["parent"] is not None:
        P = b["parent"]
        _, wp, rp = _region(P, v)
        k = wp / (w + wp) if w + wp else 1.0
        return [(i, "pre", k), (bones.index(P), rp, 1 - k)]
    if reg == "post" and b["kids"]:
        C = min(b["kids"], key=lambda c: _region(c, v)[0])
        _, wc, rc = _region(C, v)
        k = wc / (w + wc) if w + wc else 1.0
        return [(i, "post", k), (bones.index(C), rc, 1 - k)]
    return [(i, reg, 1.0)]


def skin(bones, v, weights=None):
    x = y = 0.0
    for i, reg, wt in weights or skin_weights(bones, v):
        q = m_ap(bones[i][reg], *v)
        x += wt * q[0]
        y += wt * q[1]
    return (x, y)


class Canvas:
    def __init__(self, w, h, view, scale):
        self.w, self.h = w, h
        self.view = view  # world x0, y1 (top-left corner)
        self.k = scale    # pixels per world unit
        self.px = [0.0] * (w * h * 4)

    def to_world(self, i, j):
        return self.view[0] + (i + 0.5) / self.k, self.view[1] - (j + 0.5) / self.k

    def to_px(self, x, y):
        return (x - self.view[0]) * self.k, (self.view[1] - y) * self.k


def _sample(img, rect, u, v, clamp_rect):
    """bilinear sample (premultiplied RGBA floats) at texel coords u,v (pixel centres at +0.5)."""
    W, H, data = img
    x, y, w, h = rect
    if clamp_rect:
        u = min(max(u, x + 0.5), x + w - 0.5)
        v = min(max(v, y + 0.5), y + h - 0.5)
    u -= 0.5
    v -= 0.5
    i0, j0 = int(math.floor(u)), int(math.floor(v))
    fu, fv = u - i0, v - j0
    acc = [0.0, 0.0, 0.0, 0.0]
    for dj, wy in ((0, 1 - fv), (1, fv)):
        for di, wx in ((0, 1 - fu), (1, fu)):
            wt = wx * wy
            if wt == 0:
                continue
            ii = min(max(i0 + di, 0), W - 1)
            jj = min(max(j0 + dj, 0), H - 1)
            k = (jj * W + ii) * 4
            a = data[k + 3] / 255.0
            acc[0] += data[k] / 255.0 * a * wt
            acc[1] += data[k + 1] / 255.0 * a * wt
            acc[2] += data[k + 2] / 255.0 * a * wt
            acc[3] += a * wt
    return acc


def draw_item(cv, comp, it):
    rect = it["rect"]
    x, y, w, h = rect
    hw, hh = w * 0.5, h * 0.5
    img = comp.img
    W, H, _ = img

    def shade(wx, wy, su, sv):
        c = _sample(img, rect, su, sv, False)
        if c[3] <= 0:
            return None
        a = it["op"]
        if it["cut"]:
            tag, inv, mrect = it["cut"]
            mx, my = m_ap(inv, wx, wy)
            mr = mrect
            mu = mr[0] + mr[2] * 0.5 + mx
            mv = mr[1] + mr[3] * 0.5 - my
            ma = _sample(img, mr, mu, mv, True)[3]
            a *= (1 - ma) if tag == "cutter" else ma
        return [v * a for v in c]

    def blend(i, j, c):
        k = (j * cv.w + i) * 4
        inv = 1 - c[3]
        for q in range(4):
            cv.px[k + q] = c[q] + cv.px[k + q] * inv

    if it["bones"]:
        N = 20
        if w > h:
            xs, ys = max(1, int(N * w / h)), N
        else:
            xs, ys = N, max(1, int(N * h / w))
        grid = []
        for b in range(ys + 1):
            row = []
            for a_ in range(xs + 1):
                lx, ly = -hw + w * a_ / xs, hh - h * b / ys
                wp = m_ap(it["M"], lx, ly)
                M0, bones0 = it["weights_from"]
                sp = skin(it["bones"], wp, skin_weights(bones0, m_ap(M0, lx, ly)))
                row.append((cv.to_px(*sp), wp, (x + w * a_ / xs, y + h * b / ys)))
            grid.append(row)
        for b in range(ys):
            for a_ in range(xs):
                p00, p10, p01, p11 = grid[b][a_], grid[b][a_ + 1], grid[b + 1][a_], grid[b + 1][a_ + 1]
                for tri in ((p00, p10, p11), (p00, p11, p01)):
                    raster_tri(cv, tri, shade, blend)
        return
    inv = m_inv(it["M"])
    corners = [m_ap(it["M"], sx, sy) for sx, sy in ((-hw, -hh), (hw, -hh), (hw, hh), (-hw, hh))]
    pcs = [cv.to_px(*c) for c in corners]
    i0 = max(0, int(math.floor(min(p[0] for p in pcs))))
    i1 = min(cv.w, int(math.ceil(max(p[0] for p in pcs))) + 1)
    j0 = max(0, int(math.floor(min(p[1] for p in pcs))))
    j1 = min(cv.h, int(math.ceil(max(p[1] for p in pcs))) + 1)
    for j in range(j0, j1):
        for i in range(i0, i1):
            wx, wy = cv.to_world(i, j)
            lx, ly = m_ap(inv, wx, wy)
            if abs(lx) > hw or abs(ly) > hh:
                continue
            c = shade(wx, wy, x + hw + lx, y + hh - ly)
            if c:
                blend(i, j, c)


def raster_tri(cv, tri, shade, blend):
    (a, wa, ta), (b, wb, tb), (c, wc, tc) = tri
    den = (b[1] - c[1]) * (a[0] - c[0]) + (c[0] - b[0]) * (a[1] - c[1])
    if abs(den) < 1e-12:
        return
    i0 = max(0, int(math.floor(min(a[0], b[0], c[0]))))
    i1 = min(cv.w - 1, int(math.ceil(max(a[0], b[0], c[0]))))
    j0 = max(0, int(math.floor(min(a[1], b[1], c[1]))))
    j1 = min(cv.h - 1, int(math.ceil(max(a[1], b[1], c[1]))))
    for j in range(j0, j1 + 1):
        for i in range(i0, i1 + 1):
            px, py = i + 0.5, j + 0.5
            l1 = ((b[1] - c[1]) * (px - c[0]) + (c[0] - b[0]) * (py - c[1])) / den
            l2 = ((c[1] - a[1]) * (px - c[0]) + (a[0] - c[0]) * (py - c[1])) / den
            l3 = 1 - l1 - l2
            if l1 < -1e-9 or l2 < -1e-9 or l3 < -1e-9:
                continue
            wx = l1 * wa[0] + l2 * wb[0] + l3 * wc[0]
            wy = l1 * wa[1] + l2 * wb[1] + l3 * wc[1]
            u = l1 * ta[0] + l2 * tb[0] + l3 * tc[0]
            v = l1 * ta[1] + l2 * tb[1] + l3 * tc[1]
            col = shade(wx, wy, u, v)
            if col:
                blend(i, j, col)


def clip_info(ex, clip):
    for el in ex.stage:
        if el.tag == "stage" and el.get("name") == clip:
            return el
    raise SystemExit("no stage clip %s" % clip)


def compose_clip(ex, clip, f, res, prop_frame=None, with_prop=True):
    """list of (Composition, item) in draw order (back to front) for a stage clip, with the prop anchored."""
    st = clip_info(ex, clip)
    out = []
    for p in reversed(list(st.iter("play"))):
        top, nodes = ex.build(p.get("skeleton"), p.get("animation"), p.get("drawingAnimation"))
        comp = Composition(ex, top, nodes, res, f)
        seqd = [(comp, it) for it in comp.items]
        anchors = [a for a in st.iter("anchor") if a.get("play") == p.get("name", "")]
        props = [pr for el in ex.stage if el.tag == "props" for pr in el.iter("prop")]
        if with_prop and anchors and props:
            an = next((n for n in nodes if n.name == anchors[0].get("node") and n.drawings), None)
            if an is not None:
                AM, _ = model(an, f, {})
                pr = props[0]
                ptop, pnodes = ex.build(pr.get("skeleton"), pr.get("animation"), pr.get("drawingAnimation"))
                pcomp = Composition(ex, ptop, pnodes, res, prop_frame if prop_frame is not None else f, pre=AM)
                k = next((i for i, (_, it) in enumerate(seqd) if it["node"] is an), len(seqd))
                seqd[k:k] = [(pcomp, it) for it in pcomp.items]
        out += seqd
    return out


def render(ex, clip, f, res, view, size, scale):
    cv = Canvas(size[0], size[1], view, scale)
    for comp, it in compose_clip(ex, clip, f, res):
        draw_item(cv, comp, it)
    return cv


def preview(out, path, res, frames_per_clip=5):
    ex = Export(out)
    clips = [el.get("name") for el in ex.stage if el.tag == "stage"]
    scale = 0.5
    view = (-250.0, 280.0)
    cw, ch = int(500 * scale), int(500 * scale)
    cols = frames_per_clip
    W, H = cw * cols, ch * len(clips)
    img = bytearray(W * H * 4)
    for r, clip in enumerate(clips):
        st = clip_info(ex, clip)
        da = st.find("play").get("drawingAnimation")
        n = max(float(d.get("frame", 1)) + float(d.get("repeat", 1)) - 1
                for dd in ex.dra.iter("drawingAnimation") if dd.get("name") == da for d in dd.iter("drw"))
        for c in range(cols):
            f = 1 + round(c * (n - 1) / max(1, cols - 1))
            cv = render(ex, clip, f, res, view, (cw, ch), scale)
            for j in range(ch):
                for i in range(cw):
                    k = (j * cw + i) * 4
                    a = cv.px[k + 3]
                    bg = (0.93, 0.95, 0.98) if ((i // 10 + j // 10) % 2) else (0.86, 0.9, 0.95)
                    if j > (view[1] + 200) * scale:
                        bg = (0.80, 0.86, 0.78)
                    px = [cv.px[k + q] + bg[q] * (1 - a) for q in range(3)]
                    d = ((r * ch + j) * W + c * cw + i) * 4
                    img[d:d + 4] = bytes([min(255, int(v * 255 + 0.5)) for v in px] + [255])
            print("  %s frame %g" % (clip, f))
    write_png(path, W, H, img)
    print("wrote", path)


def dump(out, clip, f, res):
    ex = Export(out)
    print("clip %s frame %g (%s): draw order back -> front" % (clip, f, res))
    for comp, it in compose_clip(ex, clip, f, res):
        M = it["M"]
        cut = it["cut"][0] if it["cut"] else "-"
        print("  %-20s %-28s z=%-6g op=%-5.3g cut=%-13s bones=%d origin=(%.2f, %.2f)"
              % (it["node"].name, it["name"], it["z"], it["op"], cut, len(it["bones"] or []), M[2], M[5]))
    st = clip_info(ex, clip)
    p = st.find("play")
    top, nodes = ex.build(p.get("skeleton"), p.get("animation"), p.get("drawingAnimation"))
    cache = {}
    print("node model origins / pivot points:")
    for n in nodes:
        if n.tag in ("peg", "bone"):
            M, z = model(n, f, cache)
            px, py, _ = ch_val(n, "pivot", f, (0.0, 0.0, 0.0))
            print("  %-32s origin=(%.3f, %.3f) pivot->(%.3f, %.3f)" % ((n.name, M[2], M[5]) + m_ap(M, px, py)))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default=DEFAULT_OUT)
    ap.add_argument("--loose", default=DEFAULT_LOOSE, help="where the loose-sprite .tbg goes")
    ap.add_argument("--loose-only", action="store_true", help="only write the loose-sprite .tbg from --out")
    ap.add_argument("--check", action="store_true", help="validate the export instead of generating it")
    ap.add_argument("--preview", metavar="PNG", help="render a contact sheet of every clip")
    ap.add_argument("--res", default="sd")
    ap.add_argument("--dump", nargs=2, metavar=("CLIP", "FRAME"), help="print the draw list of a clip frame")
    a = ap.parse_args()
    if a.check:
        errors, notes = check(a.out)
        for n in notes:
            print("note:", n)
        for e in errors:
            print("ERROR:", e)
        print("%d error(s)" % len(errors))
        return 1 if errors else 0
    if a.preview:
        preview(a.out, a.preview, a.res)
        return 0
    if a.dump:
        dump(a.out, a.dump[0], float(a.dump[1]), a.res)
        return 0
    if a.loose_only:
        write_loose_tbg(a.out, a.loose)
        return 0
    print("generating", a.out)
    generate(a.out)
    write_loose_tbg(a.out, a.loose)
    errors, notes = check(a.out)
    for e in errors:
        print("ERROR:", e)
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
