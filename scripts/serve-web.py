#!/usr/bin/env python3
"""Serves the player page on 127.0.0.1 only (docs/web.md).

  scripts/serve-web.py [--port N] [--data DIR]

/ is web/, /dist/ the built modules (build-web/dist, scripts/build-web.sh), /data/ an optional
folder of exports to open with ?src=/data/NAME. Every response carries the Content-Security-Policy
the page must work under; nothing needs COOP/COEP (the build has no threads). --port 0 picks a free
port; the chosen one is printed as "serving http://127.0.0.1:PORT/" on the first line.
"""
import argparse
import http.server
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CSP = "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--port", type=int, default=8765)
    parser.add_argument("--data", default=None, help="folder served at /data/")
    parser.add_argument("--dist", default=os.path.join(ROOT, "build-web", "dist"))
    args = parser.parse_args()
    mounts = [("/dist/", os.path.abspath(args.dist))]
    if args.data:
        mounts.append(("/data/", os.path.abspath(args.data)))
    web = os.path.join(ROOT, "web")

    class Handler(http.server.SimpleHTTPRequestHandler):
        extensions_map = {**http.server.SimpleHTTPRequestHandler.extensions_map,
                          ".mjs": "text/javascript", ".js": "text/javascript", ".wasm": "application/wasm",
                          ".tbg": "application/octet-stream", ".hrt": "application/octet-stream"}

        def translate_path(self, path):
            clean = path.split("?", 1)[0].split("#", 1)[0]
            for prefix, folder in mounts:
                if clean.startswith(prefix):
                    return os.path.join(folder, *[p for p in clean[len(prefix):].split("/") if p not in ("", ".", "..")])
            return os.path.join(web, *[p for p in clean.split("/") if p not in ("", ".", "..")])

        def end_headers(self):
            self.send_header("Content-Security-Policy", CSP)
            self.send_header("Cache-Control", "no-store")
            super().end_headers()

        def log_message(self, fmt, *a):
            if os.environ.get("HRT_SERVE_LOG"):
                super().log_message(fmt, *a)

    server = http.server.ThreadingHTTPServer(("127.0.0.1", args.port), Handler)
    print(f"serving http://127.0.0.1:{server.server_address[1]}/", flush=True)
    try:
        server.serve_forever()
    except KeyboardInterrupt:
        pass


if __name__ == "__main__":
    sys.exit(main())
