// The player page (web/index.html): drop an export, pick clips and looks, watch events. Also
// exposes window.hrtPlayer for the browser tests (tests/web/browser.test.mjs).
import { createHrt } from './hrt.mjs';
import { WebGLRenderer, viewTransform } from './webgl-renderer.mjs';
import { SoundPlayer } from './sound-player.mjs';
import './hrt-player-element.mjs';

const $ = (id) => document.getElementById(id);
const ui = {
  file: $('file'), status: $('status'), view: $('view'), overlay: $('overlay'), clip: $('clip'), play: $('play'),
  step: $('step'), speed: $('speed'), scrub: $('scrub'), frame: $('frame'), mode: $('mode'), fade: $('fade'),
  resolution: $('resolution'), skin: $('skin'), background: $('background'), count: $('count'),
  bounds: $('show-bounds'), anchors: $('show-anchors'), hull: $('show-hull'), bones: $('show-bones'),
  events: $('events'), error: $('error'),
};

// The *At times (performance.now(), from navigation start) split a page load's way to its first
// frame for the browser test: this script running, the module compiled, the export opened.
const state = { project: null, instances: [], paused: false, view: null, eventCount: 0, lastTime: 0,
  frameTimes: [], scriptAt: performance.now(), moduleAt: null, openedAt: null, firstFrameAt: null };
// The modules, each compiled at most once: the runtime-only one (a third of the size) for a .hrt
// when the full one, with the importer, is not there already; the full one for anything else.
const modules = { runtime: null, full: null };
// ?src= starts downloading and compiling before the WebGL context is made below (SwiftShader takes
// tens of milliseconds to make one), so the two overlap.
const params = new URLSearchParams(location.search);
const early = params.get('src') ? startFetch(params.get('src')) : null;
const renderer = new WebGLRenderer(ui.view, {
  preserveDrawingBuffer: true,
  onContextLost: () => setStatus('WebGL context lost; waiting for it to come back…'),
  onContextRestored: () => setStatus('WebGL context restored'),
});
const sounds = new SoundPlayer();
const overlay = ui.overlay.getContext('2d');   // made now, while the module compiles, not at the first frame

function setStatus(text) { ui.status.textContent = text; }
function showError(e) {
  ui.error.hidden = false;
  ui.error.textContent = e && e.message ? e.message : String(e);
}
function clearError() { ui.error.hidden = true; ui.error.textContent = ''; }

function logEvent(e, index) {
  state.eventCount++;
  if (index !== 0) return;   // the log shows the first instance's events
  const li = document.createElement('li');
  li.textContent = `${e.type} ${e.clip} @${e.frame.toFixed(2)}${e.sound ? ` ${e.sound}` : ''}${e.marker !== undefined ? ` #${e.marker}` : ''}`;
  li.dataset.type = e.type;
  ui.events.append(li);
  while (ui.events.children.length > 200) ui.events.firstChild.remove();
  ui.events.scrollTop = ui.events.scrollHeight;
}

function moduleFor(name) { return /\.hrt$/i.test(name ?? '') && !modules.full ? 'runtime' : 'full'; }

function hrt(kind = 'full') {
  modules[kind] ??= createHrt({ runtimeOnly: kind === 'runtime' }).then((h) => {
    state.moduleAt ??= performance.now();
    return h;
  }, (e) => {
    modules[kind] = null;   // the next open tries again
    throw e;
  });
  return modules[kind];
}

// Starts loading a URL's export and its module; gives its name and a promise of its bytes.
function startFetch(url) {
  const name = decodeURIComponent(url.split('/').pop() || 'export');
  hrt(moduleFor(name)).catch(() => {});   // open() reports a failure
  const bytes = fetch(url).then(async (r) => {
    if (!r.ok) throw new Error(`${url}: HTTP ${r.status}`);
    return new Uint8Array(await r.arrayBuffer());
  });
  bytes.catch(() => {});   // handled when open() awaits it, not an unhandled rejection before
  return { name, bytes };
}

// Loads a source (anything Hrt.load takes, or a promise of bytes) and replaces what is shown.
// Errors go to the page.
async function open(source, name) {
  clearError();
  const started = performance.now();
  let project;
  try {
    const module = await hrt(moduleFor(name));
    project = await module.load(await source, { name });
    state.openedAt = performance.now();
  } catch (e) {
    showError(e);
    setStatus(`could not open ${name ?? 'the export'}`);
    return false;
  }
  disposeProject();
  state.project = project;
  ui.clip.replaceChildren(...project.stageClips.map((c) => new Option(`${c.name} (${c.length} frames)`, c.name)));
  ui.resolution.replaceChildren(...project.resolutions.map((r) => new Option(r, r)));
  ui.events.replaceChildren();
  state.eventCount = 0;
  const first = project.stageClips[0];
  if (!first) {
    showError(`${name}: no stage clip to play`);
    return false;
  }
  ui.clip.value = first.name;
  setClip(first.name, false);
  state.firstFrameAt = null;
  state.loadStarted = started;
  setStatus(`${name}: ${project.clips.length} clips, ${project.sheets.length} sheets` +
            (project.warnings.length ? `, ${project.warnings.length} warnings` : ''));
  return true;
}

function disposeProject() {
  if (!state.project) return;
  renderer.forget(state.project);
  state.project.dispose();
  state.project = null;
  state.instances = [];
}

function playOptions() { return { mode: ui.mode.value, speed: Number(ui.speed.value) || 1 }; }

function makeInstances() {
  const p = state.project, n = Math.max(1, Math.min(400, Number(ui.count.value) || 1));
  for (const i of state.instances) i.dispose();
  state.instances = [];
  for (let k = 0; k < n; k++) {
    const inst = p.createInstance();
    inst.on('*', (e) => logEvent(e, k));
    if (k === 0) inst.on('sound', (e) => sounds.play(p, e));
    state.instances.push(inst);
  }
}

// Plays `clip` on every instance: outright, or crossfading from what plays.
function setClip(clip, fade) {
  const p = state.project;
  if (!p) return;
  const seconds = Number(ui.fade.value) || 0;
  try {
    if (!fade || state.instances.length === 0) {
      makeInstances();
      state.instances.forEach((inst, k) => {
        inst.play(clip, playOptions());
        if (ui.resolution.value) inst.setResolution(ui.resolution.value);
        inst.update(k * 0.13 % 1);   // instances apart in time, so a crowd is not one pose
      });
    } else {
      for (const inst of state.instances) inst.crossfade(clip, seconds, playOptions());
    }
    const c = p.clip(clip);
    ui.scrub.max = String(c.length);
    ui.skin.replaceChildren(new Option('(all skins)', ''),
      ...c.skinGroups.flatMap((g) => c.skins.map((s) => new Option(`${g}: ${s}`, `${g}\u0000${s}`))));
    state.view = p.clipBounds(clip, ui.resolution.value || null);
  } catch (e) {
    showError(e);
  }
}

function layout(count) {   // a grid of cells, one per instance
  const cols = Math.min(count, Math.ceil(Math.sqrt(count * ui.view.width / ui.view.height)));
  const rows = Math.ceil(count / cols);
  return { cols, rows, w: ui.view.width / cols, h: ui.view.height / rows };
}

function cellTransform(k, grid) {
  const v = state.view && !state.view.empty ? state.view : { x0: -100, y0: -100, x1: 100, y1: 100 };
  const margin = 0.05 * Math.max(v.x1 - v.x0, v.y1 - v.y0);
  let x0 = v.x0 - margin, x1 = v.x1 + margin, y0 = v.y0 - margin, y1 = v.y1 + margin;
  // Keep the aspect: grow the shorter side of the view to the cell's.
  const cellAspect = grid.w / grid.h, aspect = (x1 - x0) / (y1 - y0);
  if (aspect < cellAspect) { const grow = ((y1 - y0) * cellAspect - (x1 - x0)) / 2; x0 -= grow; x1 += grow; }
  else { const grow = ((x1 - x0) / cellAspect - (y1 - y0)) / 2; y0 -= grow; y1 += grow; }
  const m = viewTransform(x0, y0, x1, y1, grid.w, grid.h);
  m.tx += (k % grid.cols) * grid.w;
  m.ty += Math.floor(k / grid.cols) * grid.h;
  return m;
}

function hexColour(hex) {
  const v = parseInt(hex.slice(1), 16);
  return [(v >> 16 & 255) / 255, (v >> 8 & 255) / 255, (v & 255) / 255, 1];
}

function drawFrame() {
  const t0 = performance.now();
  if (!renderer.begin(hexColour(ui.background.value))) return;
  const grid = layout(state.instances.length);
  overlay.clearRect(0, 0, ui.overlay.width, ui.overlay.height);
  state.instances.forEach((inst, k) => {
    const m = cellTransform(k, grid);
    renderer.draw(inst, m);
    drawOverlays(overlay, inst, m);
  });
  state.frameTimes.push(performance.now() - t0);
  if (state.frameTimes.length > 120) state.frameTimes.shift();
  if (state.firstFrameAt === null && state.instances.length) state.firstFrameAt = performance.now();
}

function drawOverlays(o, inst, m) {
  const px = (x, y) => [m.a * x + m.c * y + m.tx, m.b * x + m.d * y + m.ty];
  if (ui.bounds.checked) {
    const b = inst.bounds();
    if (!b.empty) {
      const [ax, ay] = px(b.x0, b.y1), [bx, by] = px(b.x1, b.y0);
      o.strokeStyle = '#3c8'; o.strokeRect(ax, ay, bx - ax, by - ay);
    }
  }
  if (ui.hull.checked) {
    const hull = inst.convexHull();
    o.strokeStyle = '#c83'; o.beginPath();
    hull.forEach(([x, y], i) => (i ? o.lineTo(...px(x, y)) : o.moveTo(...px(x, y))));
    o.closePath(); o.stroke();
  }
  if (ui.bones.checked) drawSkeleton(o, inst, px);
  if (ui.anchors.checked) {
    o.fillStyle = '#e44';
    for (const a of inst.anchors()) {
      try {
        const l = inst.locator(a.node), [x, y] = px(l.x, l.y);
        o.beginPath(); o.arc(x, y, 4, 0, 2 * Math.PI); o.fill();
      } catch { /* an anchor of another play: not in this frame */ }
    }
  }
}

// The pegs and drawings as a tree of pivots (blue), and the deformation bones: grey at rest,
// orange as this frame bends them.
function drawSkeleton(o, inst, px) {
  const joints = inst.skeleton();
  o.strokeStyle = 'rgba(80, 220, 255, 0.65)'; o.fillStyle = 'rgba(80, 220, 255, 0.85)'; o.lineWidth = 1;
  o.beginPath();
  for (const j of joints) {
    if (j.inMatte || j.parent === null) continue;
    const p = joints[j.parent];
    o.moveTo(...px(p.x, p.y)); o.lineTo(...px(j.x, j.y));
  }
  o.stroke();
  for (const j of joints) {
    if (j.inMatte) continue;
    const [x, y] = px(j.x, j.y);
    o.fillRect(x - 2, y - 2, 4, 4);
  }
  for (const b of inst.bones()) {
    o.strokeStyle = 'rgba(160, 160, 160, 0.55)'; o.lineWidth = 1;
    o.beginPath(); o.moveTo(...px(...b.restStart)); o.lineTo(...px(...b.restEnd)); o.stroke();
    o.strokeStyle = 'rgba(255, 150, 40, 0.9)'; o.fillStyle = o.strokeStyle; o.lineWidth = 3;
    const [sx, sy] = px(...b.start);
    o.beginPath(); o.moveTo(sx, sy); o.lineTo(...px(...b.end)); o.stroke();
    o.beginPath(); o.arc(sx, sy, 4, 0, 2 * Math.PI); o.fill();
  }
  o.lineWidth = 1;
}

function tick(now) {
  const dt = state.lastTime ? Math.min(0.1, (now - state.lastTime) / 1000) : 0;
  state.lastTime = now;
  if (state.project && state.instances.length) {
    try {
      if (!state.paused) for (const inst of state.instances) inst.update(dt);
      drawFrame();
      const first = state.instances[0];
      ui.frame.textContent = `${first.clip} frame ${first.frame.toFixed(2)}`;
      if (!state.paused) ui.scrub.value = String(first.frame);
    } catch (e) {
      showError(e);
    }
  }
  if (!state.manual) requestAnimationFrame(tick);
}

// --- controls ------------------------------------------------------------------------------------
ui.file.addEventListener('change', () => { const f = ui.file.files[0]; if (f) { sounds.unlock(); open(f, f.name); } });
ui.clip.addEventListener('change', () => setClip(ui.clip.value, true));
ui.play.addEventListener('click', () => {
  state.paused = !state.paused;
  ui.play.textContent = state.paused ? 'Play' : 'Pause';
  sounds.unlock();
});
ui.step.addEventListener('click', () => {
  state.paused = true;
  ui.play.textContent = 'Play';
  for (const inst of state.instances) inst.update(1 / (inst.frameRate || 24));
});
ui.scrub.addEventListener('input', () => {
  state.paused = true;
  ui.play.textContent = 'Play';
  for (const inst of state.instances) { inst.seek(Number(ui.scrub.value)); inst.update(0); }
});
ui.speed.addEventListener('change', () => { for (const i of state.instances) i.setSpeed(Number(ui.speed.value) || 1); });
ui.mode.addEventListener('change', () => setClip(ui.clip.value, false));
ui.count.addEventListener('change', () => setClip(ui.clip.value, false));
ui.resolution.addEventListener('change', () => {
  for (const i of state.instances) i.setResolution(ui.resolution.value);
  state.view = state.project.clipBounds(ui.clip.value, ui.resolution.value);
});
ui.skin.addEventListener('change', () => {
  const [group, skin] = ui.skin.value ? ui.skin.value.split('\u0000') : [null, ''];
  const c = state.project.clip(ui.clip.value);
  try {
    for (const i of state.instances) {
      if (group) i.setSkin(group, skin); else for (const g of c.skinGroups) i.setSkin(g, '');
    }
  } catch (e) { showError(e); }
});

// Drops: files (.tbg, .hrt, .zip) or a folder (read through webkitGetAsEntry).
document.addEventListener('dragover', (e) => { e.preventDefault(); document.body.classList.add('dragging'); });
document.addEventListener('dragleave', (e) => { if (!e.relatedTarget) document.body.classList.remove('dragging'); });
document.addEventListener('drop', async (e) => {
  e.preventDefault();
  document.body.classList.remove('dragging');
  sounds.unlock();
  const items = [...(e.dataTransfer.items ?? [])];
  const entry = items.length === 1 && items[0].webkitGetAsEntry ? items[0].webkitGetAsEntry() : null;
  if (entry && entry.isDirectory) { await open(entry, entry.name); return; }
  const file = e.dataTransfer.files[0];
  if (file) await open(file, file.name);
});

// --- for tests and scripts -----------------------------------------------------------------------
window.hrtPlayer = {
  open, state, renderer,
  get error() { return ui.error.hidden ? null : ui.error.textContent; },
  resume() { if (state.manual) { state.manual = false; requestAnimationFrame(tick); } },
  setCount(n) { ui.count.value = String(n); setClip(ui.clip.value, false); },
  // Draws `clip` at `frame` alone into a width × height canvas framed on `view`, as
  // `hrt render --size WxH --view x0,y0,x1,y1 --background` does; returns RGBA rows top to bottom.
  still({ clip, frame, width, height, view, background }) {
    state.manual = true;
    ui.view.width = width; ui.view.height = height;
    const inst = state.project.createInstance();
    try {
      inst.play(clip, { mode: 'static', firstFrame: frame });
      inst.update(0);
      renderer.begin(hexColour(background));
      renderer.draw(inst, viewTransform(view[0], view[1], view[2], view[3], width, height));
      const gl = renderer.gl, pixels = new Uint8Array(width * height * 4);
      gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
      const rows = new Uint8Array(pixels.length), stride = width * 4;
      for (let y = 0; y < height; y++) rows.set(pixels.subarray((height - 1 - y) * stride, (height - y) * stride), y * stride);
      return rows;
    } finally {
      inst.dispose();
    }
  },
  // Advances every instance by `seconds` in `steps` and draws; returns the mean ms per drawn frame.
  run(seconds, steps) {
    state.manual = true;
    const t0 = performance.now();
    for (let s = 0; s < steps; s++) {
      for (const inst of state.instances) inst.update(seconds / steps);
      drawFrame();
    }
    renderer.gl.finish();
    return (performance.now() - t0) / steps;
  },
};

requestAnimationFrame(tick);
if (early) {
  open(early.bytes, early.name);
} else {
  hrt().catch(showError);   // compiled while the user picks a file, so a drop opens at once
}
