#!/usr/bin/env python3
"""Generates gdnative_api_struct.gen.h from a Godot 3 source tree's gdnative_api.json.

    godot_api_header.py GODOT_SOURCE/modules/gdnative OUTPUT_HEADER

Godot's SCons build makes the header with modules/gdnative/gdnative_builders.py; this drives that
same builder outside SCons (the engine's own generator, so the struct layout matches the engine the
source package belongs to). Only the header is written: the .gen.cpp half fills the struct inside
the engine and is of no use to a library. Called by scripts/godot-deps.sh.
"""
import json
import os
import sys


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: godot_api_header.py GODOT_SOURCE/modules/gdnative OUTPUT_HEADER")
    module_dir, output = sys.argv[1], sys.argv[2]
    # gdnative_builders imports platform_methods from the source tree's root.
    sys.path[:0] = [module_dir, os.path.normpath(os.path.join(module_dir, "..", ".."))]
    import gdnative_builders  # noqa: E402 (needs the path above)

    with open(os.path.join(module_dir, "gdnative_api.json")) as f:
        api = json.load(f)
    header = gdnative_builders._build_gdnative_api_struct_header(api)
    with open(output, "w") as f:
        f.write(header)


if __name__ == "__main__":
    main()
