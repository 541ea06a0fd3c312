// The JavaScript API (web/src/hrt.mjs) under node: every way of loading, playback, events,
// queries, errors as exceptions, the runtime-only module, disposal.
import { test, before } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { nodeHrt, ROOT } from './node-hrt.mjs';

const demo = path.join(ROOT, 'examples/demo');
const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'hrt-api-'));
let hrt, tbg, zipped, compiled;

function folderFiles(dir, prefix = '') {
  return fs.readdirSync(dir, { withFileTypes: true }).flatMap((e) => e.isDirectory()
    ? folderFiles(path.join(dir, e.name), `${prefix}${e.name}/`)
    : [{ path: `${prefix}${e.name}`, data: fs.readFileSync(path.join(dir, e.name)) }]);
}

before(async () => {
  hrt = await nodeHrt();
  execFileSync('zip', ['-q', '-r', '-X', path.join(tmp, 'demo.tbg'), '.'], { cwd: demo });
  execFileSync('zip', ['-q', '-r', '-X', path.join(tmp, 'demo.zip'), 'demo'], { cwd: path.dirname(demo) });
  tbg = fs.readFileSync(path.join(tmp, 'demo.tbg'));
  zipped = fs.readFileSync(path.join(tmp, 'demo.zip'));
  const native = process.env.HRT_NATIVE_CLI ?? path.join(ROOT, 'build/hrt');
  if (fs.existsSync(native)) {
    execFileSync(native, ['convert', demo, '-o', path.join(tmp, 'demo.hrt')]);
    compiled = fs.readFileSync(path.join(tmp, 'demo.hrt'));
  }
});

test('a .tbg, a zipped folder and a folder of files load the same clips', () => {
  const names = (p) => p.clips.map((c) => `${c.name}:${c.kind}:${c.length}`);
  const a = hrt.loadBytes(tbg, 'demo.tbg');
  const b = hrt.loadBytes(zipped.buffer.slice(zipped.byteOffset, zipped.byteOffset + zipped.byteLength), 'demo.zip');
  const c = hrt.loadFolder(folderFiles(demo, 'demo/'), 'demo');
  assert.deepEqual(names(a), ['Hop_Idle:stage:24', 'Hop_Walk:stage:16', 'Hop_Wave:stage:20', 'Hop_Props:props:24']);
  assert.deepEqual(names(b), names(a));
  assert.deepEqual(names(c), names(a));
  assert.deepEqual(a.resolutions, ['hd', 'sd']);
  for (const p of [a, b, c]) p.dispose();
});

test('options.clips loads only the clips named; an unknown name is an HrtError listing the clips', async () => {
  const one = await hrt.load(tbg, { name: 'demo.tbg', clips: ['Hop_Walk'] });
  assert.deepEqual(one.clips.map((c) => c.name), ['Hop_Walk']);
  const walk = one.createInstance().play('Hop_Walk');
  walk.update(0.5);
  assert.ok(walk.drawData().vertexCount > 0);
  one.dispose();
  const two = hrt.loadFolder(folderFiles(demo, 'demo/'), 'demo', ['Hop_Props', 'Hop_Idle']);
  assert.deepEqual(two.clips.map((c) => c.name), ['Hop_Idle', 'Hop_Props']);
  two.dispose();
  await assert.rejects(hrt.load(tbg, { name: 'demo.tbg', clips: ['Hop_%s'] }),
    (e) => e.name === 'HrtError' && e.statusName === 'HRT_ERROR_NOT_FOUND' && /no clip named 'Hop_%s'; its clips are 'Hop_Idle'/.test(e.message));
  await assert.rejects(hrt.load(tbg, { clips: 'Hop_Walk' }), (e) => e.name === 'HrtError' && /array/.test(e.message));
  const every = await hrt.load(tbg, { name: 'demo.tbg', clips: [] });
  assert.equal(every.clips.length, 4);
  every.dispose();
});

test('a compiled .hrt loads in both modules; the runtime-only module refuses XML exports', async (t) => {
  if (!compiled) return t.skip('no native build/hrt to convert the demo with');
  const full = hrt.loadBytes(compiled, 'demo.hrt');
  const runtime = await nodeHrt({ runtimeOnly: true });
  const small = runtime.loadBytes(compiled, 'demo.hrt');
  assert.deepEqual(small.clips.map((c) => c.name), full.clips.map((c) => c.name));
  assert.throws(() => runtime.loadBytes(tbg, 'demo.tbg'), (e) => e.name === 'HrtError' && /demo\.tbg/.test(e.message));
  full.dispose();
  small.dispose();
});

test('play, queue, crossfade, seek, speed and loop modes', () => {
  const p = hrt.loadBytes(tbg, 'demo.tbg');
  const i = p.createInstance();
  i.play('Hop_Wave', { mode: 'once' }).queue('Hop_Idle');
  i.update(0);
  assert.equal(i.clip, 'Hop_Wave');
  i.update(2);   // 20 frames at 24 fps: the wave ends, the idle starts
  assert.equal(i.clip, 'Hop_Idle');
  i.crossfade('Hop_Walk', 0.25);
  i.update(0.1);
  assert.equal(i.crossfading, true);
  i.update(0.2);
  assert.equal(i.crossfading, false);
  assert.equal(i.clip, 'Hop_Walk');
  i.seek(8).update(0);
  assert.equal(i.frame, 8);
  i.setSpeed(2).update(1 / 24);
  assert.equal(i.frame, 10);
  i.play('Hop_Walk', { mode: 'ping-pong', passes: 2 });
  const types = i.update(2).map((e) => e.type);
  assert.deepEqual(types.filter((t) => t !== 'sound'), ['started', 'looped', 'ended']);
  assert.throws(() => i.play('Hop_Walk', { mode: 'sideways' }), /unknown play mode/);
  p.dispose();
});

test('events come once each, to listeners and as the return value', () => {
  const p = hrt.loadBytes(tbg, 'demo.tbg');
  const i = p.createInstance();
  const heard = [];
  i.on('sound', (e) => heard.push(e));
  i.addMarker('Hop_Walk', 9, 42);
  i.play('Hop_Walk', { mode: 'once' });
  const all = [];
  for (let k = 0; k < 100; k++) all.push(...i.update(1 / 60));
  assert.deepEqual(all.map((e) => e.type), ['started', 'sound', 'marker', 'ended']);
  assert.equal(heard.length, 1);
  assert.equal(heard[0].sound, 'hop.wav');
  assert.equal(all[2].marker, 42);
  p.dispose();
});

test('bounds, hit tests, hull, locators, draw data and sheet pixels', async () => {
  const p = hrt.loadBytes(tbg, 'demo.tbg');
  const i = p.createInstance().play('Hop_Idle');
  i.update(0);
  const b = i.bounds();
  assert.equal(b.empty, false);
  assert.ok(b.x1 > b.x0 && b.y1 > b.y0);
  assert.ok(i.hitTest((b.x0 + b.x1) / 2, (b.y0 + b.y1) / 2));
  assert.equal(i.nodeAt(b.x1 + 1000, 0), null);
  assert.ok(i.convexHull().length >= 3);
  const d = i.drawData();
  assert.ok(d.vertexCount > 0 && d.indices.length % 3 === 0 && d.batches.length > 0);
  assert.ok(d.batches.some((x) => x.mask === 1) && d.batches.some((x) => x.mask === 2), 'cutter and inverse cutter');
  const px = p.sheetPixels(0);
  assert.equal(px.pixels.length, px.width * px.height * 4);
  assert.ok((await p.soundData('hop.wav')).length > 44, 'the sound inside the .tbg');
  assert.throws(() => i.locator('No_Such_Node'), (e) => e.statusName === 'HRT_ERROR_NOT_FOUND');
  // The skeleton overlay's data: pivots in pose order, and the antenna's chain of three bones.
  const joints = i.skeleton();
  const mouth = joints.findIndex((j) => j.name === 'Hop_Mouth'), at = i.locator('Hop_Mouth');
  assert.deepEqual([joints[mouth].x, joints[mouth].y], [at.x, at.y]);
  assert.ok(joints.every((j, k) => j.parent === null || (j.parent < joints.length && j.parent !== k)));
  const bones = i.bones();
  assert.deepEqual(bones.map((b) => joints[b.joint].name), ['Hop_Antenna_Bone', 'Hop_Antenna_Bone_1', 'Hop_Antenna_Bone_2']);
  assert.deepEqual(bones.map((b) => b.parent), [null, 0, 1]);
  assert.deepEqual(bones[0].restStart, [0, 150]);
  assert.deepEqual(bones[1].start, bones[0].end);
  p.dispose();
});

test('draw data: dynamic positions and matte coordinates, colours and static streams under their versions', () => {
  const p = hrt.loadBytes(tbg, 'demo.tbg');
  // Hop_Idle's draw list stays for runs of frames and changes between them (its vertex count too),
  // and its colours stay with it. Hop_Walk's draw list stays through frames 1…16, but it animates
  // Hop_Shadow's opacity, so its colours change on every frame.
  const expect = { Hop_Idle: { staticKept: 10, staticChanged: 2, colorKept: 10, colorChanged: 0 },
                   Hop_Walk: { staticKept: 15, staticChanged: 0, colorKept: 0, colorChanged: 15 } };
  const seen = new Set();   // versions of every instance: never shared by two
  for (const [clip, minimum] of Object.entries(expect)) {
    const i = p.createInstance().play(clip, { mode: 'loop' });
    const mine = new Set();
    let previous = null, staticKept = 0, staticChanged = 0, colorKept = 0, colorChanged = 0, moved = 0;
    for (let f = 1; f <= 16; f++) {
      i.seek(f).update(0);
      const d = i.drawData(), vc = d.vertexCount;
      assert.ok(d.positions instanceof Float32Array && d.positions.length === 2 * vc);
      assert.ok(d.matteCoords instanceof Float32Array && d.matteCoords.length === 2 * vc);
      assert.ok(d.colors instanceof Uint8Array && d.colors.length === 4 * vc);
      assert.ok(d.uvs instanceof Float32Array && d.uvs.length === 2 * vc);
      assert.ok(d.indices instanceof Uint32Array && d.indices.length % 3 === 0);
      assert.ok(d.indices.every((k) => k < vc));
      assert.ok(d.uvs.every((t) => t >= 0 && t <= 1), 'UVs within the sheet');
      for (let k = 0; k < vc; k++) {
        const [r, g, bl, a] = d.colors.subarray(4 * k, 4 * k + 4);
        assert.ok(r <= a && g <= a && bl <= a, 'premultiplied colours');
      }
      assert.ok(d.colors.some((c, k) => k % 4 === 3 && c === 255), 'opaque vertices');
      assert.ok(Number.isSafeInteger(d.staticVersion) && d.staticVersion > 0);
      assert.ok(Number.isSafeInteger(d.colorVersion) && d.colorVersion > 0);
      assert.ok(d.maskedFirst < d.maskedEnd && d.maskedEnd <= vc, 'the demo has masked draws');
      for (let k = 0; k < vc; k++) {
        if (k < d.maskedFirst || k >= d.maskedEnd) assert.ok(d.matteCoords[2 * k] === 0 && d.matteCoords[2 * k + 1] === 0);
      }
      const b = d.batches;
      assert.equal(b[0].firstIndex, 0);
      assert.equal(b[b.length - 1].firstIndex + b[b.length - 1].indexCount, d.indices.length);
      for (const v of [d.staticVersion, d.colorVersion]) {
        if (!mine.has(v)) assert.ok(!seen.has(v), `${clip} frame ${f}: version ${v} is another instance's too`);
        mine.add(v);
      }
      const now = { version: d.staticVersion, colorVersion: d.colorVersion, batches: b, colors: d.colors.slice(),
        uvs: d.uvs.slice(), indices: d.indices.slice(), positions: d.positions.slice(), masked: [d.maskedFirst, d.maskedEnd] };
      if (previous) {
        if (now.version === previous.version) {
          // An unchanged version promises unchanged static streams.
          staticKept++;
          assert.equal(now.batches, previous.batches, 'the same batches array while the version stays');
          assert.deepEqual(now.uvs, previous.uvs);
          assert.deepEqual(now.indices, previous.indices);
          assert.deepEqual(now.masked, previous.masked);
          if (now.colorVersion === previous.colorVersion) colorKept++;
          else colorChanged++;
        } else {
          staticChanged++;
          assert.notEqual(now.colorVersion, previous.colorVersion, `${clip} frame ${f}: a static change comes with a colour change`);
        }
        // An unchanged colour version promises unchanged colours.
        if (now.colorVersion === previous.colorVersion) assert.deepEqual(now.colors, previous.colors);
        if (now.positions.some((x, k) => x !== previous.positions[k])) moved++;
      }
      previous = now;
    }
    for (const v of mine) seen.add(v);
    console.log(`[web] ${clip} frames 2…16: static part kept on ${staticKept}, changed on ${staticChanged}; ` +
      `with the static part kept, colours kept on ${colorKept}, changed on ${colorChanged}; positions moved on ${moved}`);
    assert.ok(staticKept >= minimum.staticKept, `${clip}: the static part kept on only ${staticKept} of 15 frames`);
    assert.ok(staticChanged >= minimum.staticChanged, `${clip}: the static part changed on only ${staticChanged} of 15 frames`);
    assert.ok(colorKept >= minimum.colorKept, `${clip}: the colours kept on only ${colorKept} of 15 frames`);
    assert.ok(colorChanged >= minimum.colorChanged, `${clip}: the colours alone changed on only ${colorChanged} of 15 frames`);
    assert.ok(moved >= 10, `${clip}: positions moved on only ${moved} of 15 frames`);
    i.dispose();
  }
  // Two instances at the same frame of the same clip share no version.
  const [x, y] = [p.createInstance(), p.createInstance()];
  for (const i of [x, y]) i.play('Hop_Walk').seek(3).update(0);
  const dx = x.drawData(), colors = dx.colors.slice(), dy = y.drawData();   // (y may grow the memory)
  assert.deepEqual(dy.colors, colors);
  assert.notEqual(dx.staticVersion, dy.staticVersion);
  assert.notEqual(dx.colorVersion, dy.colorVersion);
  p.dispose();
});

test('every error is an HrtError with hrt\'s message; disposed handles throw', () => {
  assert.throws(() => hrt.loadBytes(new Uint8Array([1, 2, 3]), 'broken.tbg'),
                (e) => e.name === 'HrtError' && /^broken\.tbg: not a ZIP archive/.test(e.message) && e.statusName === 'HRT_ERROR_UNSUPPORTED');
  const p = hrt.loadBytes(tbg, 'demo.tbg');
  const i = p.createInstance();
  assert.throws(() => i.play('Nope'), /no clip named 'Nope'/);
  assert.throws(() => i.drawData(), (e) => e.statusName === 'HRT_ERROR_STATE');
  p.dispose();
  assert.throws(() => i.update(0.1), /disposed/);
  assert.throws(() => p.createInstance(), /disposed/);
});

test('many instances of one project, disposed with it', () => {
  const p = hrt.loadBytes(tbg, 'demo.tbg');
  const crowd = Array.from({ length: 200 }, (_, k) => p.createInstance().play(p.stageClips[k % 3].name));
  for (const i of crowd) i.update(0.5);
  assert.equal(new Set(crowd.map((i) => i.clip)).size, 3);
  p.dispose();
  assert.ok(crowd.every((i) => i.disposed));
});
