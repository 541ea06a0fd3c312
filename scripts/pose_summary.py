#!/usr/bin/env python3
"""Summarises `hrt pose` JSON (stdin) as a readable draw list per frame."""
import json
import sys

pose = json.load(sys.stdin)
print(f"clip {pose['clip']!r} ({pose['kind']}), resolution {pose['resolution']!r}, length {pose['length']}")
for frame in pose["frames"]:
    draws = frame["draws"] or []
    print(f"frame {frame['frame']}: {len(draws)} draws back to front, "
          f"{len(frame['nodes'])} nodes, {len(frame['bones'])} bones")
    for d in draws:
        extra = []
        if d["mask"]:
            extra.append(f"{d['mask']['mode']} by {d['mask']['matteSprite']}")
        if d["mesh"]:
            extra.append(f"skinned {d['mesh']['cols']}x{d['mesh']['rows']} mesh")
        if d["opacity"] != 1:
            extra.append(f"opacity {d['opacity']:.2f}")
        m = d["matrix"]
        print(f"  {d['node']:<22} {d['sprite']:<26} z {d['z']:<4g} at ({m[4]:8.2f}, {m[5]:8.2f})  "
              + ", ".join(extra))
