// The player page in a real browser: Debian's headless chromium (SwiftShader's WebGL2) driven by
// puppeteer-core, the page served by scripts/serve-web.py on 127.0.0.1 under the page's CSP.
// Run by tests/web/run.sh (./test.sh's web stage). HRT_UPDATE_SCREENSHOTS=1 rewrites
// docs/images/web-*.png.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { spawn, execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import puppeteer from 'puppeteer-core';
import { decodePng } from './png.mjs';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
// The page's WebGL2 frames against the software rasteriser's golden images (docs/web.md gives
// the measured figures): SwiftShader's rasterisation and filtering differ along edges by up to
// 8–11 of 255 on about 3% of the channels, so the largest difference allowed is 16 and at most 1%
// of the channels may differ by more than 3 (a wrong matte, a missing or misplaced drawing fails
// both by far).
const GOLDEN_TOLERANCE = 16;
const GOLDEN_LOOSE_SHARE = 0.01;
const data = fs.mkdtempSync(path.join(os.tmpdir(), 'hrt-web-'));
let server, browser, page, base;
const consoleErrors = [];

function zipFolder(folder, out) {
  execFileSync('zip', ['-q', '-r', '-X', out, '.'], { cwd: folder });
}

before(async () => {
  zipFolder(path.join(ROOT, 'examples/demo'), path.join(data, 'demo.tbg'));
  execFileSync('node', [path.join(ROOT, 'build-web/hrt-cli.js'), 'convert', path.join(ROOT, 'examples/demo'),
                        '-o', path.join(data, 'demo.hrt'), '--embed-textures'], { stdio: 'ignore' });
  fs.writeFileSync(path.join(data, 'broken.tbg'), Buffer.from('PK\x03\x04 this is not really an archive'));
  const wishling = path.join(ROOT, '../shared/samples/wishling');
  if (fs.existsSync(path.join(wishling, 'stage.xml'))) zipFolder(wishling, path.join(data, 'wishling.zip'));
  server = spawn('python3', [path.join(ROOT, 'scripts/serve-web.py'), '--port', '0', '--data', data],
                 { stdio: ['ignore', 'pipe', 'inherit'] });
  base = await new Promise((resolve, reject) => {
    server.stdout.once('data', (d) => resolve(String(d).match(/http:\/\/\S+/)[0]));
    server.once('exit', (code) => reject(new Error(`serve-web.py exited with ${code}`)));
  });
  browser = await puppeteer.launch({
    executablePath: process.env.HRT_CHROMIUM ?? '/usr/bin/chromium',
    headless: true,
    protocolTimeout: 60000,   // a hung page fails its test within a minute instead of three
    args: ['--headless=new', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--no-sandbox',
           '--disable-gpu-sandbox', '--no-first-run', '--mute-audio'],
  });
  page = await browser.newPage();
  page.on('console', (m) => { if (m.type() === 'error') consoleErrors.push(m.text()); });
  page.on('pageerror', (e) => consoleErrors.push(String(e)));
  page.on('requestfailed', (r) => consoleErrors.push(`request failed: ${r.url()}`));
  await page.setViewport({ width: 1040, height: 620 });
  await page.goto(`${base}?src=/data/demo.tbg`, { waitUntil: 'load' });
  await page.waitForFunction(() => window.hrtPlayer?.state.firstFrameAt != null, { timeout: 30000 });
});

after(async () => {
  await browser?.close();
  server?.kill();
  fs.rmSync(data, { recursive: true, force: true });
});

test('the page loads the demo from ?src= and draws a first frame', async () => {
  const t = await page.evaluate(() => ({
    firstFrame: window.hrtPlayer.state.firstFrameAt,
    clips: window.hrtPlayer.state.project.stageClips.map((c) => c.name),
  }));
  assert.deepEqual(t.clips, ['Hop_Idle', 'Hop_Walk', 'Hop_Wave']);
  const csp = await page.evaluate(async () => (await fetch('/')).headers.get('content-security-policy'));
  assert.match(csp, /script-src 'self' 'wasm-unsafe-eval'/);
  // Load → first frame, measured in fresh pages (the module comes from the server each time): the
  // .tbg through the full module, the .hrt through the runtime-only one.
  for (const file of ['demo.tbg', 'demo.hrt']) {
    const fresh = await browser.newPage();
    await fresh.goto(`${base}?src=/data/${file}`, { waitUntil: 'load' });
    await fresh.waitForFunction(() => window.hrtPlayer?.state.firstFrameAt != null, { timeout: 30000 });
    const at = await fresh.evaluate(() => {
      const s = window.hrtPlayer.state;
      return { script: s.scriptAt, module: s.moduleAt, opened: s.openedAt, first: s.firstFrameAt,
        modules: performance.getEntriesByType('resource').map((e) => e.name).filter((n) => n.endsWith('.wasm')) };
    });
    console.log(`[web] page load -> first frame of ${file}: ${at.first.toFixed(0)} ms (navigation start = 0; ` +
                `player script ${at.script.toFixed(0)}, module ready ${at.module.toFixed(0)}, ` +
                `${file} opened ${at.opened.toFixed(0)})`);
    assert.deepEqual(at.modules.map((n) => n.split('/').pop()), [file.endsWith('.hrt') ? 'hrt-runtime.wasm' : 'hrt.wasm']);
    await fresh.close();
  }
});

const goldens = [
  ['Hop_Idle', 1, 'demo_idle_1.png'], ['Hop_Walk', 5, 'demo_walk_5.png'], ['Hop_Wave', 5.5, 'demo_wave_5.5.png'],
];
for (const [clip, frame, file] of goldens) {
  test(`golden frame ${file} matches the software rasteriser within ${GOLDEN_TOLERANCE}/255`, async () => {
    const pixels = await page.evaluate((clip, frame) => Array.from(window.hrtPlayer.still({
      clip, frame, width: 256, height: 320, view: [-200, -230, 200, 270], background: '#f4f1ea' })), clip, frame);
    const want = decodePng(fs.readFileSync(path.join(ROOT, 'tests/golden', file)));
    assert.equal(pixels.length, want.rgba.length);
    let worst = 0, differing = 0, loose = 0;
    for (let i = 0; i < pixels.length; i++) {
      const d = Math.abs(pixels[i] - want.rgba[i]);
      if (d > worst) worst = d;
      if (d > 0) differing++;
      if (d > 3) loose++;
    }
    console.log(`[golden] ${file}: largest channel difference ${worst}, ${differing} of ${pixels.length} channels differ, ${loose} by more than 3`);
    assert.ok(worst <= GOLDEN_TOLERANCE, `largest difference ${worst} > ${GOLDEN_TOLERANCE}`);
    assert.ok(loose <= GOLDEN_LOOSE_SHARE * pixels.length, `${loose} channels differ by more than 3`);
  });
}

// While the draw list stays, a frame uploads the positions, the masked vertices' matte
// coordinates and, when colorVersion changed, the colours; the UVs, every matte coordinate and the
// indices go up only when staticVersion changes (or the buffers grow). Hop_Idle's draw list stays
// for runs of frames and changes between them (its vertex count too, so the buffers grow), and its
// colours stay with it. Hop_Walk's draw list stays through frames 1…16, but it animates
// Hop_Shadow's opacity, so its colours change on every frame. Either way the pixels must be those
// of a fresh instance, whose buffers get every stream.
for (const [clip, minimum] of [['Hop_Idle', { staticKept: 10, colorKept: 10, colorChanged: 0 }],
                               ['Hop_Walk', { staticKept: 15, colorKept: 0, colorChanged: 15 }]]) {
  test(`${clip}: the renderer uploads the colours only when colorVersion changes, the static streams only when staticVersion does, and draws the same`, async () => {
    const r = await page.evaluate((clip) => {
      const h = window.hrtPlayer, renderer = h.renderer, gl = renderer.gl;
      const width = 256, height = 320, view = [-200, -230, 200, 270], background = '#f4f1ea';
      const read = () => {
        const px = new Uint8Array(width * height * 4);
        gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, px);
        return px;
      };
      h.still({ clip, frame: 1, width, height, view, background });   // sizes the canvas, stops the loop
      // hrt::viewTransform of `view` (webgl-renderer.mjs viewTransform), as still() draws with.
      const m = { a: width / (view[2] - view[0]), b: 0, c: 0, d: -height / (view[3] - view[1]) };
      m.tx = -view[0] * m.a;
      m.ty = -view[3] * m.d;
      const inst = h.state.project.createInstance().play(clip, { mode: 'loop' });
      const frames = [];
      try {
        for (let f = 1; f <= 16; f++) {
          inst.seek(f).update(0);
          const d = inst.drawData();
          const frame = { frame: f, version: d.staticVersion, colorVersion: d.colorVersion, vertices: d.vertexCount,
            indices: d.indices.length, masked: d.maskedEnd - d.maskedFirst };
          renderer.begin([0xf4 / 255, 0xf1 / 255, 0xea / 255, 1]);
          renderer.draw(inst, m);
          Object.assign(frame, renderer.stats);
          const drawn = read();
          // The same frame from a fresh instance, whose buffers get every stream.
          const fresh = h.still({ clip, frame: f, width, height, view, background });
          const stride = width * 4;
          let differing = 0;
          for (let y = 0; y < height; y++) {
            const row = drawn.subarray((height - 1 - y) * stride, (height - y) * stride);
            const want = fresh.subarray(y * stride, (y + 1) * stride);
            for (let x = 0; x < stride; x++) if (row[x] !== want[x]) differing++;
          }
          frame.differing = differing;
          frames.push(frame);
        }
      } finally {
        inst.dispose();
      }
      return frames;
    }, clip);
    let staticKept = 0, colorKept = 0, colorChanged = 0;
    for (const [k, f] of r.entries()) {
      const colours = f.vertices * 4;                             // r, g, b, a a vertex
      const whole = f.vertices * (8 + 8) + f.indices * 4;         // UVs, every matte coordinate, indices
      assert.equal(f.differing, 0, `frame ${f.frame}: ${f.differing} channels differ from a fresh instance's`);
      if (k > 0 && f.version === r[k - 1].version) {
        staticKept++;
        assert.equal(f.staticUploads, 0, `frame ${f.frame}: static streams uploaded again`);
        assert.equal(f.staticBytesUploaded, 0, `frame ${f.frame}: static streams uploaded again`);
        if (f.colorVersion === r[k - 1].colorVersion) {
          colorKept++;
          assert.equal(f.colorUploads, 0, `frame ${f.frame}: colours uploaded again`);
          assert.equal(f.colorBytesUploaded, 0, `frame ${f.frame}: colours uploaded again`);
          assert.equal(f.bytesUploaded, f.vertices * 8 + f.masked * 8, `frame ${f.frame}`);
        } else {
          colorChanged++;
          assert.equal(f.colorUploads, 1, `frame ${f.frame}`);
          assert.equal(f.colorBytesUploaded, colours, `frame ${f.frame}`);
          assert.equal(f.bytesUploaded, f.vertices * 8 + colours + f.masked * 8, `frame ${f.frame}`);
        }
      } else {
        // A static change comes with a colour change: both go up, the whole matte stream with them.
        if (k > 0) assert.notEqual(f.colorVersion, r[k - 1].colorVersion, `frame ${f.frame}: static change without a colour change`);
        assert.equal(f.staticUploads, 1, `frame ${f.frame}`);
        assert.equal(f.staticBytesUploaded, whole, `frame ${f.frame}`);
        assert.equal(f.colorUploads, 1, `frame ${f.frame}`);
        assert.equal(f.colorBytesUploaded, colours, `frame ${f.frame}`);
        assert.equal(f.bytesUploaded, f.vertices * 8 + colours + whole, `frame ${f.frame}`);
      }
    }
    const kept = (same) => r.find((f, k) => k > 0 && f.version === r[k - 1].version &&
      (f.colorVersion === r[k - 1].colorVersion) === same);
    const still = kept(true), tinted = kept(false);
    console.log(`[web] ${clip} upload per frame: ` +
      (still ? `${still.bytesUploaded} bytes while the draw list and colours stay (${still.vertices} positions × 8 + ` +
        `${still.masked} masked matte coordinates × 8), ` : '') +
      (tinted ? `${tinted.bytesUploaded} while the draw list stays and the colours change (${tinted.vertices} ` +
        `positions × 8 + colours × 4 + ${tinted.masked} masked matte coordinates × 8), ` : '') +
      `${r[0].bytesUploaded} with the static streams (${r[0].vertices} vertices, ${r[0].indices} indices); ` +
      `static part kept on ${staticKept} of 15 frames, colours kept on ${colorKept}, colours alone changed on ${colorChanged}`);
    assert.ok(staticKept >= minimum.staticKept, `the static part kept on only ${staticKept} of 15 frames`);
    assert.ok(colorKept >= minimum.colorKept, `the colours kept on only ${colorKept} of 15 frames`);
    assert.ok(colorChanged >= minimum.colorChanged, `the colours alone changed on only ${colorChanged} of 15 frames`);
  });
}

async function drop(name) {
  await page.evaluate(async (name) => {
    const bytes = await (await fetch(`/data/${name}`)).arrayBuffer();
    const transfer = new DataTransfer();
    transfer.items.add(new File([bytes], name));
    document.dispatchEvent(new DragEvent('drop', { dataTransfer: transfer, bubbles: true, cancelable: true }));
  }, name);
}

test('a dropped .tbg plays: its frame advances and its events reach the log', async () => {
  await page.evaluate(() => window.hrtPlayer.resume());
  await drop('demo.tbg');
  await page.waitForFunction(() => window.hrtPlayer.state.project && window.hrtPlayer.state.instances.length === 1);
  const f0 = await page.evaluate(() => window.hrtPlayer.state.instances[0].frame);
  await page.waitForFunction((f0) => window.hrtPlayer.state.instances[0].frame !== f0, { timeout: 10000 }, f0);
  await page.waitForFunction(() => document.querySelectorAll('#events li').length > 0, { timeout: 10000 });
  assert.equal(await page.evaluate(() => window.hrtPlayer.error), null);
});

test('events arrive exactly once per pass, however the time is cut', async () => {
  const counts = await page.evaluate(() => {
    const p = window.hrtPlayer.state.project, out = [];
    for (const steps of [1, 7, 60, 240]) {
      const inst = p.createInstance(), seen = [];
      inst.on('*', (e) => seen.push(`${e.type}@${e.frame.toFixed(3)}`));
      inst.play('Hop_Walk', { mode: 'loop', passes: 2 });
      for (let s = 0; s < steps; s++) inst.update(2 / steps);   // 2 s: both 16-frame passes at 24 fps
      out.push(seen);
      inst.dispose();
    }
    return out;
  });
  for (const seen of counts) {
    assert.deepEqual(seen.filter((e) => e.startsWith('started')).length, 1, seen.join(' '));
    assert.deepEqual(seen.filter((e) => e.startsWith('looped')).length, 1, seen.join(' '));
    assert.deepEqual(seen.filter((e) => e.startsWith('ended')).length, 1, seen.join(' '));
    assert.deepEqual(seen.filter((e) => e.startsWith('sound')).length, 2, seen.join(' '));
  }
  assert.deepEqual(counts[1], counts[3]);
});

test('a broken file shows its error in the page, and the page keeps working', async () => {
  await drop('broken.tbg');
  await page.waitForFunction(() => window.hrtPlayer.error !== null, { timeout: 10000 });
  const message = await page.evaluate(() => window.hrtPlayer.error);
  assert.match(message, /broken\.tbg/);
  await drop('demo.tbg');
  await page.waitForFunction(() => window.hrtPlayer.error === null && window.hrtPlayer.state.project, { timeout: 10000 });
});

test('100 instances draw in one canvas and one context', async () => {
  const result = await page.evaluate(() => {
    const h = window.hrtPlayer;
    h.setCount(100);
    const ms = h.run(1, 10);
    const gl = h.renderer.gl, w = gl.canvas.width, hgt = gl.canvas.height;
    const px = new Uint8Array(w * hgt * 4);
    gl.readPixels(0, 0, w, hgt, gl.RGBA, gl.UNSIGNED_BYTE, px);
    // Cells with something drawn: a pixel far from the background colour.
    const cols = Math.ceil(Math.sqrt(100 * w / hgt)), rows = Math.ceil(100 / cols), drawn = new Set();
    for (let y = 0; y < hgt; y += 2) {
      for (let x = 0; x < w; x += 2) {
        const i = (y * w + x) * 4;
        if (Math.abs(px[i] - 0xf4) + Math.abs(px[i + 1] - 0xf1) + Math.abs(px[i + 2] - 0xea) > 60) {
          drawn.add(Math.floor((hgt - 1 - y) / (hgt / rows)) * cols + Math.floor(x / (w / cols)));
        }
      }
    }
    return { instances: h.state.instances.length, ms, drawn: drawn.size };
  });
  console.log(`[web] 100 demo instances: ${result.ms.toFixed(2)} ms per frame (update + draw, SwiftShader), ${result.drawn} cells drawn`);
  assert.equal(result.instances, 100);
  assert.ok(result.drawn >= 100, `only ${result.drawn} of 100 cells show a character`);
  if (process.env.HRT_UPDATE_SCREENSHOTS) {
    await page.screenshot({ path: path.join(ROOT, 'docs/images/web-crowd.png') });
  }
  await page.evaluate(() => window.hrtPlayer.setCount(1));
});

test('a lost WebGL context is restored and drawing goes on', async () => {
  await page.bringToFront();   // a page in the background gets its context back only when shown
  const ok = await page.evaluate(async () => {
    const h = window.hrtPlayer, ext = h.renderer.gl.getExtension('WEBGL_lose_context');
    h.resume();   // the page's own frame loop runs while the context is away
    const within = (p, what) => Promise.race([p, new Promise((_, no) => setTimeout(() => no(new Error(`no ${what} within 10 s`)), 10000))]);
    const lost = new Promise((r) => h.renderer.canvas.addEventListener('webglcontextlost', r, { once: true }));
    ext.loseContext();
    await within(lost, 'webglcontextlost');
    // Chromium allows a restore only once the lost event's dispatch has returned (it reads
    // defaultPrevented then), so not from the listener's own microtask.
    await new Promise((r) => setTimeout(r, 50));
    if (!h.renderer.lost) throw new Error('the renderer did not notice the loss');
    h.run(0.1, 2);   // drawing while lost is skipped, without errors
    const restored = new Promise((r) => h.renderer.canvas.addEventListener('webglcontextrestored', r, { once: true }));
    ext.restoreContext();
    await within(restored, 'webglcontextrestored');
    h.run(0.1, 2);
    const gl = h.renderer.gl, px = new Uint8Array(4 * gl.canvas.width * gl.canvas.height);
    gl.readPixels(0, 0, gl.canvas.width, gl.canvas.height, gl.RGBA, gl.UNSIGNED_BYTE, px);
    let dark = 0;
    for (let i = 0; i < px.length; i += 4) if (px[i] < 120) dark++;
    return dark;
  });
  assert.ok(ok > 100, `nothing drawn after the context came back (${ok} dark pixels)`);
});

test('<hrt-player src clip> plays a character in another page', async () => {
  const embed = await browser.newPage();
  embed.on('console', (m) => { if (m.type() === 'error') consoleErrors.push(m.text()); });
  embed.on('pageerror', (e) => consoleErrors.push(String(e)));
  await embed.goto(`${base}embed.html`, { waitUntil: 'load' });
  await embed.waitForFunction(() => {
    const p = document.querySelector('hrt-player');
    return p.dataset.loaded === 'yes' && Number(p.dataset.events) >= 1;   // at least 'started'
  }, { timeout: 30000 });
  await embed.close();
});

test('the bones overlay draws the pivots and the antenna\'s bones', async () => {
  const counts = await page.evaluate(() => {
    const h = window.hrtPlayer, overlay = document.getElementById('overlay');
    h.setCount(1);
    const count = () => {
      h.run(0.1, 1);
      const px = overlay.getContext('2d').getImageData(0, 0, overlay.width, overlay.height).data;
      let orange = 0, blue = 0;
      for (let i = 0; i < px.length; i += 4) {
        if (px[i] > 200 && px[i + 1] > 110 && px[i + 1] < 190 && px[i + 2] < 100 && px[i + 3] > 150) orange++;
        if (px[i] < 120 && px[i + 1] > 180 && px[i + 2] > 200 && px[i + 3] > 100) blue++;
      }
      return { orange, blue };
    };
    const off = count();
    document.getElementById('show-bones').click();
    return { off, on: count() };
  });
  assert.deepEqual(counts.off, { orange: 0, blue: 0 });
  assert.ok(counts.on.orange > 30 && counts.on.blue > 30, JSON.stringify(counts.on));
});

test('page screenshot (docs/images/web-player.png) and Wishling crowd timing', async () => {
  await page.evaluate(() => {
    const view = document.getElementById('view');
    [view.width, view.height] = [640, 480];   // the golden frames left it at 256 × 320
    window.hrtPlayer.setCount(1);
    document.getElementById('show-bounds').click();
    document.getElementById('show-anchors').click();
    window.hrtPlayer.run(0.5, 3);
  });
  if (process.env.HRT_UPDATE_SCREENSHOTS) await page.screenshot({ path: path.join(ROOT, 'docs/images/web-player.png') });
  if (!fs.existsSync(path.join(data, 'wishling.zip'))) {
    console.log('[web] ../shared/samples/wishling absent: Wishling timing skipped');
    return;
  }
  await page.evaluate(() => window.hrtPlayer.open('/data/wishling.zip', 'wishling.zip'));
  await page.waitForFunction(() => window.hrtPlayer.state.project?.name === 'wishling.zip');
  const r = await page.evaluate(() => {
    const h = window.hrtPlayer;
    h.setCount(100);
    h.run(1, 5);   // warm-up: textures, buffers
    const gl = h.renderer.gl;
    // hrt evaluates lazily: update() advances time, drawData() evaluates and builds, so the two
    // are timed together, as a frame uses them.
    const t0 = performance.now();
    for (let s = 0; s < 20; s++) for (const i of h.state.instances) { i.update(1 / 60); i.drawData(); }
    const update = (performance.now() - t0) / 20;
    const total = h.run(20 / 60, 20);
    gl.finish();
    return { update, total, clip: h.state.instances[0].clip };
  });
  console.log(`[web] 100 Wishling instances (${r.clip}): update + drawData ${r.update.toFixed(2)} ms, update + drawData + WebGL draw (SwiftShader) ${r.total.toFixed(2)} ms per frame`);
});

test('no console errors', () => {
  assert.deepEqual(consoleErrors.filter((e) => !/favicon/.test(e)), []);
});
