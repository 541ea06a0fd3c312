// Per-frame JavaScript + WebAssembly time of a crowd under node (docs/performance.md, "In the
// browser"): N instances of an export's first stage clip, each updated by 1/60 s and its draw data
// read through the JS API (what the page's renderer does before handing it to WebGL).
//   node bench/web/crowd.mjs EXPORT_FOLDER_OR_FILE [N=100] [FRAMES=300]
import fs from 'node:fs';
import path from 'node:path';
import { nodeHrt } from '../../tests/web/node-hrt.mjs';

const [input, n = '100', frames = '300'] = process.argv.slice(2);
if (!input) { console.error('usage: node bench/web/crowd.mjs EXPORT [N] [FRAMES]'); process.exit(2); }
const hrt = await nodeHrt();
const files = (dir, prefix = '') => fs.readdirSync(dir, { withFileTypes: true }).flatMap((e) => e.isDirectory()
  ? files(path.join(dir, e.name), `${prefix}${e.name}/`) : [{ path: prefix + e.name, data: fs.readFileSync(path.join(dir, e.name)) }]);
const t0 = performance.now();
const project = fs.statSync(input).isDirectory() ? hrt.loadFolder(files(input), path.basename(input))
                                                   : hrt.loadBytes(fs.readFileSync(input), path.basename(input));
const loadMs = performance.now() - t0;
const clip = project.stageClips[0].name;
const crowd = Array.from({ length: Number(n) }, (_, k) => {
  const i = project.createInstance().play(clip);
  i.update((k * 0.37) % 1);
  return i;
});
const step = () => { let v = 0; for (const i of crowd) { i.update(1 / 60); v += i.drawData().vertexCount; } return v; };
for (let f = 0; f < 60; f++) step();   // warm-up: buffers grown, code optimised
const times = [];
let vertices = 0;
for (let f = 0; f < Number(frames); f++) {
  const s = performance.now();
  vertices = step();
  times.push(performance.now() - s);
}
times.sort((a, b) => a - b);
const median = times[times.length >> 1];
console.log(`${path.basename(input)} ${clip}: load ${loadMs.toFixed(1)} ms; ${n} instances: median ${median.toFixed(2)} ms per frame ` +
            `(p10 ${times[Math.floor(times.length * 0.1)].toFixed(2)}, p90 ${times[Math.floor(times.length * 0.9)].toFixed(2)}), ` +
            `${(median * 1000 / Number(n)).toFixed(1)} µs per instance, ${vertices} vertices per frame`);
