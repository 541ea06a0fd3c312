// Loads the built modules under node: Emscripten 3.1.6's ES module output looks for `require`
// and `__dirname`, which ES modules lack, and fetches its .wasm by URL, which node cannot for
// file: URLs; both are given to it here.
import { createRequire } from 'node:module';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { createHrt } from '../../web/src/hrt.mjs';

export const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
export const DIST = process.env.HRT_WEB_DIST ?? path.join(ROOT, 'build-web/dist');

export async function nodeHrt({ runtimeOnly = false } = {}) {
  globalThis.require ??= createRequire(import.meta.url);
  globalThis.__dirname ??= DIST;
  const name = runtimeOnly ? 'hrt-runtime' : 'hrt';
  return createHrt({
    moduleUrl: path.join(DIST, `${name}.mjs`),
    moduleOptions: { wasmBinary: fs.readFileSync(path.join(DIST, `${name}.wasm`)) },
  });
}
