// Page load → first frame of the player page in headless chromium (docs/performance.md, "In the
// browser"): the demo as a .tbg and as a .hrt (textures embedded), loaded in fresh pages, medians
// of the split the page records (player script, module ready, export open, first frame). With
// OTHER_CHECKOUT, that checkout's page (its web/ folder, served with this build's modules) is
// loaded in the same rounds, interleaved, for a same-run comparison.
//   node bench/web/first_frame.mjs [ROUNDS=11] [OTHER_CHECKOUT]
// Needs build-web/dist (scripts/build-web.sh), build-web/hrt-cli.js, and tests/web's node_modules
// (tests/web/run.sh installs them). The first round is dropped: a fresh browser's first page pays
// for starting its GPU process.
import { spawn, execFileSync } from 'node:child_process';
import { createRequire } from 'node:module';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const puppeteer = createRequire(path.join(ROOT, 'tests/web/package.json'))('puppeteer-core');
const [rounds = '11', other] = process.argv.slice(2);
const data = fs.mkdtempSync(path.join(os.tmpdir(), 'hrt-first-frame-'));
execFileSync('zip', ['-q', '-r', '-X', path.join(data, 'demo.tbg'), '.'], { cwd: path.join(ROOT, 'examples/demo') });
execFileSync('node', [path.join(ROOT, 'build-web/hrt-cli.js'), 'convert', path.join(ROOT, 'examples/demo'), '-o',
                      path.join(data, 'demo.hrt'), '--embed-textures'], { stdio: 'ignore' });

async function serve(checkout) {
  const server = spawn('python3', [path.join(checkout, 'scripts/serve-web.py'), '--port', '0', '--data', data,
                                   '--dist', path.join(ROOT, 'build-web/dist')], { stdio: ['ignore', 'pipe', 'inherit'] });
  const base = await new Promise((resolve) => server.stdout.once('data', (d) => resolve(String(d).match(/http:\/\/\S+/)[0])));
  return { server, base };
}

const pages = { this: await serve(ROOT), ...(other ? { other: await serve(path.resolve(other)) } : {}) };
const browser = await puppeteer.launch({
  executablePath: process.env.HRT_CHROMIUM ?? '/usr/bin/chromium', headless: true,
  args: ['--headless=new', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--no-sandbox',
         '--disable-gpu-sandbox', '--no-first-run', '--mute-audio'],
});
const results = new Map();
try {
  for (let round = 0; round < Number(rounds); round++) {
    for (const [which, { base }] of Object.entries(pages)) {
      for (const file of ['demo.tbg', 'demo.hrt']) {
        const page = await browser.newPage();
        await page.goto(`${base}?src=/data/${file}`, { waitUntil: 'load' });
        await page.waitForFunction(() => window.hrtPlayer?.state.firstFrameAt != null, { timeout: 30000 });
        const at = await page.evaluate(() => {
          const s = window.hrtPlayer.state;
          return [s.scriptAt, s.moduleAt, s.openedAt, s.firstFrameAt];
        });
        await page.close();
        if (round === 0) continue;
        const key = `${which} page, ${file}`;
        if (!results.has(key)) results.set(key, []);
        results.get(key).push(at);
      }
    }
  }
} finally {
  await browser.close();
  for (const { server } of Object.values(pages)) server.kill();
  fs.rmSync(data, { recursive: true, force: true });
}
for (const [key, runs] of results) {
  const median = (i) => {
    const v = runs.map((r) => r[i]).sort((a, b) => a - b);
    return v[v.length >> 1].toFixed(0);
  };
  console.log(`${key}: median of ${runs.length}: player script ${median(0)} ms, module ready ${median(1)}, ` +
              `export open ${median(2)}, first frame ${median(3)}`);
}
