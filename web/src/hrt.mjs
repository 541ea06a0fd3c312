// hrt for JavaScript: a thin layer over the C API (capi/hrt.h) of the WebAssembly module.
// Exports are loaded into the module's in-memory file system and opened with hrt_import_open (the
// runtime-only module: hrt_project_open, compiled .hrt only), so folders, .tbg archives (or any
// zipped export folder) and compiled .hrt files take the same path as natively. Every failing call throws an HrtError carrying hrt's own message. docs/web.md.
import * as L from './layout.mjs';

const EVENT_TYPES = ['started', 'looped', 'ended', 'sound', 'marker'];
const MODES = { once: 0, loop: 1, 'ping-pong': 2, pingpong: 2, static: 3 };
const HRT_MAGIC = [0x48, 0x52, 0x54, 0x50, 0x52, 0x4f, 0x4a, 0x1a];   // "HRTPROJ\x1a"
const NO_INDEX = 0xffffffff;

export class HrtError extends Error {
  constructor(message, status = 0, statusName = '') {
    super(message);
    this.name = 'HrtError';
    this.status = status;
    this.statusName = statusName;
  }
}

// Loads the module. options.runtimeOnly picks hrt-runtime (reads .hrt only, smaller);
// options.moduleUrl overrides where the module's .mjs is.
export async function createHrt(options = {}) {
  const file = options.runtimeOnly ? 'hrt-runtime' : 'hrt';
  const url = options.moduleUrl ?? new URL(`../dist/${file}.mjs`, import.meta.url).href;
  const moduleOptions = { ...options.moduleOptions };
  // In a browser the .wasm downloads and compiles (off the main thread) while its loader is
  // fetched and run, not after: Emscripten's loader would only start on it once it runs.
  const early = !moduleOptions.wasmBinary && !moduleOptions.instantiateWasm && typeof fetch === 'function' &&
    typeof WebAssembly.compileStreaming === 'function' && !globalThis.process?.versions?.node;
  const [factory, wasm] = await Promise.all([import(url).then((m) => m.default),
    early ? compileWasm(new URL(`${file}.wasm`, new URL(url, import.meta.url)).href) : null]);
  let failed = () => {};
  const instantiateFailed = new Promise((_, reject) => { failed = reject; });
  if (wasm) {
    moduleOptions.instantiateWasm = (imports, receive) => {
      WebAssembly.instantiate(wasm, imports).then((instance) => receive(instance, wasm), failed);
      return {};   // the exports come later, through receive
    };
  }
  return new Hrt(await Promise.race([factory(moduleOptions), instantiateFailed]));
}

function compileWasm(url) {
  return WebAssembly.compileStreaming(fetch(url)).catch(async () => {
    const response = await fetch(url);   // a server that does not say application/wasm
    if (!response.ok) throw new HrtError(`${url}: HTTP ${response.status}`);
    return WebAssembly.compile(await response.arrayBuffer());
  });
}

class Hrt {
  constructor(m) {
    this.m = m;
    this.nextDir = 0;
    this.scratch = m._malloc(256);   // out-parameters of one call at a time (single-threaded)
  }

  // --- memory helpers -------------------------------------------------------------------------
  u8() { return this.m.HEAPU8; }
  u32(p) { return this.m.HEAPU32[p >>> 2]; }
  i32(p) { return this.m.HEAP32[p >>> 2]; }
  f32(p) { return this.m.HEAPF32[p >>> 2]; }
  f64(p) { return this.m.HEAPF64[p >>> 3]; }
  str(p) { return p ? this.m.UTF8ToString(p) : null; }
  cstr(s) {   // a NUL-terminated copy in the heap; the caller frees it
    const n = this.m.lengthBytesUTF8(s) + 1;
    const p = this.m._malloc(n);
    this.m.stringToUTF8(s, p, n);
    return p;
  }
  withStrings(strings, fn) {
    const ptrs = strings.map((s) => (s == null ? 0 : this.cstr(String(s))));
    try {
      return fn(...ptrs);
    } finally {
      for (const p of ptrs) if (p) this.m._free(p);
    }
  }
  // fn(pointer to an hrt_open_options naming `clips`), or fn(0) for every clip.
  withOpenOptions(clips, fn) {
    if (!clips || clips.length === 0) return fn(0);
    const m = this.m;
    const names = clips.map((c) => this.cstr(String(c)));
    const list = m._malloc(4 * names.length);
    const options = m._malloc(L.OPEN_OPTIONS.size);
    try {
      m.HEAPU8.fill(0, options, options + L.OPEN_OPTIONS.size);
      names.forEach((p, i) => { m.HEAPU32[(list >>> 2) + i] = p; });
      m.HEAPU32[(options + L.OPEN_OPTIONS.clips) >>> 2] = list;
      m.HEAPU32[(options + L.OPEN_OPTIONS.clipCount) >>> 2] = names.length;
      return fn(options);
    } finally {
      for (const p of names) m._free(p);
      m._free(list);
      m._free(options);
    }
  }
  check(status) {
    if (status !== 0) {
      const message = this.str(this.m._hrt_last_error()) || 'hrt call failed';
      const name = this.str(this.m._hrt_status_name(status));
      this.m._hrt_clear_error();
      throw new HrtError(message, status, name);
    }
  }

  version() {
    this.check(this.m._hrt_version(this.scratch));
    const v = this.u32(this.scratch);
    return `${Math.floor(v / 10000)}.${Math.floor(v / 100) % 100}.${v % 100}`;
  }

  // --- loading --------------------------------------------------------------------------------
  // `source`: an ArrayBuffer or typed array (.hrt, .tbg or a zipped export folder), a Blob/File,
  // a URL string or URL (fetched), an array of {path, data} (an export folder's files, paths
  // relative to the folder or under one top folder), or a FileSystemDirectoryEntry (a dropped
  // folder). options.name names the export in messages; options.clips, the clips to load from an
  // export (hrt_open_options.clips: only what they play is read; a .hrt opens whole).
  async load(source, options = {}) {
    const clips = options.clips ?? null;
    if (clips !== null && !Array.isArray(clips)) throw new HrtError('load: options.clips must be an array of clip names');
    if (typeof source === 'string' || source instanceof URL) {
      const response = await fetch(source);
      if (!response.ok) throw new HrtError(`${source}: HTTP ${response.status}`);
      const name = options.name ?? decodeURIComponent(String(source).split('/').pop() || 'export');
      return this.loadBytes(new Uint8Array(await response.arrayBuffer()), name, clips);
    }
    if (typeof Blob !== 'undefined' && source instanceof Blob) {
      return this.loadBytes(new Uint8Array(await source.arrayBuffer()), options.name ?? source.name ?? 'export', clips);
    }
    if (source instanceof ArrayBuffer || ArrayBuffer.isView(source)) {
      return this.loadBytes(source, options.name ?? 'export', clips);
    }
    if (Array.isArray(source)) return this.loadFolder(source, options.name ?? 'export', clips);
    if (source && source.isDirectory) return this.loadFolder(await readDirectoryEntry(source), source.name, clips);
    throw new HrtError('load: expected an ArrayBuffer, a File, a URL, a list of files or a directory entry');
  }

  // One file's bytes: a compiled .hrt (by its magic) or else an archive (.tbg, zipped folder).
  loadBytes(data, name = 'export', clips = null) {
    const bytes = data instanceof Uint8Array ? data : new Uint8Array(data.buffer ?? data, data.byteOffset ?? 0, data.byteLength);
    const compiled = HRT_MAGIC.every((b, i) => bytes[i] === b);
    const dir = this.makeDir();
    const base = safeName(name).replace(/\.(hrt|tbg|zip)$/i, '') || 'export';
    const path = `${dir}/${base}${compiled ? '.hrt' : '.tbg'}`;
    this.m.FS.writeFile(path, bytes);
    return this.openPath(path, dir, name, bytes, clips);
  }

  // An export folder given as its files.
  loadFolder(files, name = 'export', clips = null) {
    const dir = this.makeDir();
    let paths = files.map((f) => String(f.path).replace(/^\/+/, ''));
    // Files under one top folder (a dropped folder's entries): open that folder.
    const tops = new Set(paths.map((p) => p.split('/')[0]));
    const hasStage = paths.includes('stage.xml');
    if (!hasStage && tops.size === 1 && paths.every((p) => p.includes('/'))) {
      paths = paths.map((p) => p.slice(p.indexOf('/') + 1));
    }
    const root = `${dir}/${safeName(name) || 'export'}`;
    this.m.FS.mkdir(root);
    files.forEach((f, i) => {
      const parts = paths[i].split('/').filter((s) => s && s !== '.' && s !== '..');
      let at = root;
      for (const part of parts.slice(0, -1)) {
        at += `/${part}`;
        if (!this.m.FS.analyzePath(at).exists) this.m.FS.mkdir(at);
      }
      const data = f.data instanceof Uint8Array ? f.data : new Uint8Array(f.data);
      this.m.FS.writeFile(`${at}/${parts[parts.length - 1]}`, data);
    });
    return this.openPath(root, dir, name, null, clips);
  }

  makeDir() {
    const dir = `/hrt-${this.nextDir++}`;
    this.m.FS.mkdir(dir);
    return dir;
  }

  openPath(path, dir, name, bytes, clips) {
    try {
      // The full module has the importer; the runtime-only one opens .hrt files alone.
      const m = this.m;
      const open = m._hrt_import_open
        ? (p) => this.withOpenOptions(clips, (o) => m._hrt_import_open(p, o, this.scratch))
        : (p) => m._hrt_project_open(p, this.scratch);
      this.withStrings([path], (p) => this.check(open(p)));
    } catch (e) {
      removeTree(this.m.FS, dir);
      // Messages name the in-memory path; show the name the caller gave instead.
      e.message = e.message.split(path).join(name);
      throw e;
    }
    return new Project(this, this.u32(this.scratch), dir, name, bytes);
  }
}

class Project {
  constructor(hrt, handle, dir, name, archiveBytes) {
    this.hrt = hrt;
    this.handle = handle;
    this.dir = dir;
    this.name = name;
    this.archiveBytes = archiveBytes;   // for sounds inside an archive (soundData)
    this.instances = new Set();
    this.disposed = false;
    this.clips = this.readClips();
    this.sheets = this.readSheets();
    this.resolutions = [...new Set(this.sheets.map((s) => s.resolution))];
    this.warnings = this.readWarnings();
  }

  get live() {
    if (this.disposed) throw new HrtError(`project ${this.name} was disposed`);
    return this.handle;
  }

  readWarnings() {
    const h = this.hrt, s = h.scratch, out = [];
    h.check(h.m._hrt_project_warning_count(this.live, s));
    const n = h.u32(s);
    for (let i = 0; i < n; i++) {
      h.check(h.m._hrt_project_warning(this.live, i, s));
      out.push(h.str(h.u32(s)));
    }
    return out;
  }

  readClips() {
    const h = this.hrt, s = h.scratch, clips = [];
    h.check(h.m._hrt_project_clip_count(this.live, s));
    const n = h.u32(s);
    for (let c = 0; c < n; c++) {
      h.check(h.m._hrt_project_clip_info(this.live, c, s));
      const I = L.CLIP_INFO;
      const clip = {
        index: c, name: h.str(h.u32(s + I.name)), kind: h.i32(s + I.kind) === 1 ? 'props' : 'stage',
        length: h.f32(s + I.length), frameRate: h.f32(s + I.frameRate),
        soundCount: h.u32(s + I.soundCount), skinGroupCount: h.u32(s + I.skinGroupCount),
        skinCount: h.u32(s + I.skinCount),
      };
      clip.skinGroups = [];
      for (let g = 0; g < clip.skinGroupCount; g++) {
        h.check(h.m._hrt_project_skin_group(this.live, c, g, s));
        clip.skinGroups.push(h.str(h.u32(s)));
      }
      clip.skins = [];
      for (let k = 0; k < clip.skinCount; k++) {
        h.check(h.m._hrt_project_skin(this.live, c, k, s));
        clip.skins.push(h.str(h.u32(s)));
      }
      clip.sounds = [];
      for (let k = 0; k < clip.soundCount; k++) {
        h.check(h.m._hrt_project_sound(this.live, c, k, s));
        clip.sounds.push({ name: h.str(h.u32(s + L.SOUND_INFO.name)), path: h.str(h.u32(s + L.SOUND_INFO.path)),
          time: h.f32(s + L.SOUND_INFO.time) });
      }
      clips.push(clip);
    }
    return clips;
  }

  readSheets() {
    const h = this.hrt, s = h.scratch, out = [];
    h.check(h.m._hrt_project_sheet_count(this.live, s));
    const n = h.u32(s);
    for (let i = 0; i < n; i++) {
      h.check(h.m._hrt_project_sheet_info(this.live, i, s));
      const I = L.SHEET_INFO;
      out.push({ index: i, name: h.str(h.u32(s + I.name)), resolution: h.str(h.u32(s + I.resolution)),
        width: h.i32(s + I.width), height: h.i32(s + I.height) });
    }
    return out;
  }

  get stageClips() { return this.clips.filter((c) => c.kind === 'stage'); }
  clip(name) {
    const c = this.clips.find((k) => k.name === name);
    if (!c) throw new HrtError(`no clip named '${name}'`);
    return c;
  }

  // Premultiplied RGBA8 pixels of sheet `index` ({width, height, pixels}); decodes on every call.
  sheetPixels(index) {
    const h = this.hrt, s = h.scratch;
    const status = h.m._hrt_project_sheet_pixels(this.live, index, 0, 0, s, s + 4);
    if (status !== 5) h.check(status);   // 5: HRT_ERROR_BUFFER_TOO_SMALL, the size query
    h.m._hrt_clear_error();
    const width = h.i32(s), height = h.i32(s + 4), size = width * height * 4;
    const p = h.m._malloc(size);
    try {
      h.check(h.m._hrt_project_sheet_pixels(this.live, index, p, size, s, s + 4));
      return { width, height, pixels: h.u8().slice(p, p + size) };
    } finally {
      h.m._free(p);
    }
  }

  // The bytes of a sound file of the export (audio/<name>), or null when it has none.
  async soundData(name) {
    const fs = this.hrt.m.FS;
    for (const clip of this.clips) {
      for (const s of clip.sounds) {
        if (s.name === name && s.path && fs.analyzePath(s.path).exists) return fs.readFile(s.path);
      }
    }
    if (this.archiveBytes) return unzipEntry(this.archiveBytes, (p) => p === `audio/${name}` || p.endsWith(`/audio/${name}`));
    return null;
  }

  // The union of every whole frame's bounds of a stage clip ({x0, y0, x1, y1, empty}).
  clipBounds(clip, resolution = null) {
    const h = this.hrt, s = h.scratch;
    h.withStrings([resolution], (r) => h.check(h.m._hrt_project_clip_bounds(this.live, this.clip(clip).index, r, s)));
    return readBounds(h, s);
  }

  createInstance() {
    const h = this.hrt;
    h.check(h.m._hrt_instance_create(this.live, h.scratch));
    const instance = new Instance(this, h.u32(h.scratch));
    this.instances.add(instance);
    return instance;
  }

  // Frees the project, its instances and its files in the module's memory.
  dispose() {
    if (this.disposed) return;
    for (const i of [...this.instances]) i.dispose();
    this.hrt.check(this.hrt.m._hrt_project_release(this.handle));
    this.disposed = true;
    removeTree(this.hrt.m.FS, this.dir);
    this.archiveBytes = null;
  }
}

function readBounds(h, s) {
  const B = L.BOUNDS;
  return { x0: h.f64(s + B.x0), y0: h.f64(s + B.y0), x1: h.f64(s + B.x1), y1: h.f64(s + B.y1), empty: h.i32(s + B.empty) !== 0 };
}

class Instance {
  constructor(project, handle) {
    this.project = project;
    this.hrt = project.hrt;
    this.handle = handle;
    this.listeners = new Map();
    this.disposed = false;
    this.options = this.hrt.m._malloc(L.PLAY_OPTIONS.size);
    this.drawStruct = this.hrt.m._malloc(L.DRAW_DATA.size);
    this.batchCache = null;   // drawData()'s batches, kept while staticVersion stays
  }

  get live() {
    if (this.disposed) throw new HrtError('instance was disposed');
    return this.handle;
  }

  // options: {mode: 'once'|'loop'|'ping-pong'|'static', passes, reverse, firstFrame, lastFrame,
  // speed, frameRate, wholeFrames}; unset fields keep hrt's defaults.
  fillOptions(o = {}) {
    const h = this.hrt, p = this.options, P = L.PLAY_OPTIONS;
    h.check(h.m._hrt_play_options_default(p));
    if (o.mode !== undefined) {
      const mode = typeof o.mode === 'number' ? o.mode : MODES[o.mode];
      if (mode === undefined) throw new HrtError(`unknown play mode '${o.mode}' (once, loop, ping-pong, static)`);
      h.m.HEAP32[(p + P.mode) >>> 2] = mode;
    }
    if (o.passes !== undefined) h.m.HEAPU32[(p + P.passes) >>> 2] = o.passes;
    if (o.reverse !== undefined) h.m.HEAP32[(p + P.reverse) >>> 2] = o.reverse ? 1 : 0;
    if (o.firstFrame !== undefined) h.m.HEAPF64[(p + P.firstFrame) >>> 3] = o.firstFrame;
    if (o.lastFrame !== undefined) h.m.HEAPF64[(p + P.lastFrame) >>> 3] = o.lastFrame;
    if (o.speed !== undefined) h.m.HEAPF64[(p + P.speed) >>> 3] = o.speed;
    if (o.frameRate !== undefined) h.m.HEAPF64[(p + P.frameRate) >>> 3] = o.frameRate;
    if (o.wholeFrames !== undefined) h.m.HEAP32[(p + P.wholeFrames) >>> 2] = o.wholeFrames ? 1 : 0;
    return p;
  }

  play(clip, options) {
    const p = this.fillOptions(options);
    this.hrt.withStrings([clip], (c) => this.hrt.check(this.hrt.m._hrt_instance_play(this.live, c, p)));
    return this;
  }
  queue(clip, options) {
    const p = this.fillOptions(options);
    this.hrt.withStrings([clip], (c) => this.hrt.check(this.hrt.m._hrt_instance_queue(this.live, c, p)));
    return this;
  }
  clearQueue() { this.hrt.check(this.hrt.m._hrt_instance_clear_queue(this.live)); return this; }
  crossfade(clip, seconds, options) {
    const p = this.fillOptions(options);
    this.hrt.withStrings([clip], (c) => this.hrt.check(this.hrt.m._hrt_instance_crossfade(this.live, c, seconds, p)));
    return this;
  }
  seek(frame) { this.hrt.check(this.hrt.m._hrt_instance_seek(this.live, frame)); return this; }
  setSpeed(speed) { this.hrt.check(this.hrt.m._hrt_instance_set_speed(this.live, speed)); return this; }
  setPaused(paused) { this.hrt.check(this.hrt.m._hrt_instance_set_paused(this.live, paused ? 1 : 0)); return this; }
  setResolution(name) {
    this.hrt.withStrings([name], (r) => this.hrt.check(this.hrt.m._hrt_instance_set_resolution(this.live, r)));
    return this;
  }
  setSkin(group, skin) {
    this.hrt.withStrings([group, skin ?? ''], (g, k) => this.hrt.check(this.hrt.m._hrt_instance_set_skin(this.live, g, k)));
    return this;
  }
  addMarker(clip, frame, id) {
    this.hrt.withStrings([clip], (c) => this.hrt.check(this.hrt.m._hrt_instance_add_marker(this.live, c, frame, id)));
    return this;
  }
  clearMarkers() { this.hrt.check(this.hrt.m._hrt_instance_clear_markers(this.live)); return this; }

  // Listeners: 'started', 'looped', 'ended', 'sound', 'marker', or '*' for every event.
  on(type, fn) {
    if (type !== '*' && !EVENT_TYPES.includes(type)) throw new HrtError(`unknown event type '${type}'`);
    if (!this.listeners.has(type)) this.listeners.set(type, new Set());
    this.listeners.get(type).add(fn);
    return () => this.listeners.get(type)?.delete(fn);
  }

  // Advances time by `seconds`; returns this step's events (also given to the listeners) in order.
  update(seconds) {
    const h = this.hrt, s = h.scratch;
    h.check(h.m._hrt_instance_update(this.live, seconds, s, s + 4));
    const base = h.u32(s), count = h.u32(s + 4), E = L.EVENT, events = [];
    for (let i = 0; i < count; i++) {
      const e = base + i * E.size;
      const prop = h.u32(e + E.prop);
      const event = {
        type: EVENT_TYPES[h.i32(e + E.type)], clip: h.str(h.u32(e + E.clipName)), frame: h.f64(e + E.frame),
        secondsAgo: h.f64(e + E.secondsAgo), prop: prop === NO_INDEX ? null : prop,
      };
      if (event.type === 'marker') event.marker = h.u32(e + E.marker);
      if (event.type === 'sound') {
        event.sound = h.str(h.u32(e + E.soundName));
        event.soundPath = h.str(h.u32(e + E.soundPath));
        event.soundOffset = h.f64(e + E.soundOffset);
      }
      events.push(event);
    }
    for (const event of events) {
      for (const fn of this.listeners.get(event.type) ?? []) fn(event, this);
      for (const fn of this.listeners.get('*') ?? []) fn(event, this);
    }
    return events;
  }

  get clip() {
    const h = this.hrt;
    h.check(h.m._hrt_instance_clip(this.live, h.scratch));
    const c = h.u32(h.scratch);
    return c === NO_INDEX ? null : this.project.clips[c].name;
  }
  get frame() { return this.readDouble(this.hrt.m._hrt_instance_frame); }
  get frameRate() { return this.readDouble(this.hrt.m._hrt_instance_frame_rate); }
  get playing() { return this.readInt(this.hrt.m._hrt_instance_playing) !== 0; }
  get paused() { return this.readInt(this.hrt.m._hrt_instance_paused) !== 0; }
  get crossfading() { return this.readInt(this.hrt.m._hrt_instance_crossfading) !== 0; }
  readDouble(fn) { this.hrt.check(fn(this.live, this.hrt.scratch)); return this.hrt.f64(this.hrt.scratch); }
  readInt(fn) { this.hrt.check(fn(this.live, this.hrt.scratch)); return this.hrt.i32(this.hrt.scratch); }

  // The current frame's draw data as views into the module's memory, valid until the instance
  // next changes (and until the module's memory grows: take the views again then). Three parts, as
  // capi/hrt.h hrt_draw_data:
  //   dynamic, rewritten every frame: positions (Float32Array, x, y per vertex, world, skinned) and
  //     matteCoords (Float32Array, mu, mv per vertex; only [maskedFirst, maskedEnd) change from
  //     frame to frame, the others stay 0);
  //   colours, rewritten when an opacity or the tint changes (or the static part does), and then
  //     colorVersion changes too: colors (Uint8Array, r, g, b, a premultiplied bytes per vertex);
  //   static, rewritten only when what is drawn changes, and then staticVersion changes too (and
  //     colorVersion with it): uvs (Float32Array, u, v per vertex), indices (Uint32Array), the
  //     matte coordinates outside the masked range, and batches ([{sheet, firstIndex, indexCount,
  //     mask, matteSheet, matteRect}], the same array until staticVersion changes).
  // vertexCount counts the vertices of positions, matteCoords, colors and uvs each. The versions
  // are the uint64_t's as numbers, never shared by two instances.
  drawData() {
    const h = this.hrt, d = this.drawStruct, D = L.DRAW_DATA;
    h.check(h.m._hrt_instance_draw_data(this.live, d));
    const buffer = h.m.HEAPU8.buffer;
    const u64 = (p) => h.u32(p) + h.u32(p + 4) * 0x100000000;
    const vc = h.u32(d + D.vertexCount), ic = h.u32(d + D.indexCount);
    const version = u64(d + D.staticVersion);
    const bp = h.u32(d + D.batches), bc = h.u32(d + D.batchCount);
    // The batches are static too: parsed again only when they change.
    const cache = this.batchCache;
    if (!cache || cache.version !== version || cache.pointer !== bp || cache.count !== bc) {
      this.batchCache = { version, pointer: bp, count: bc, batches: Object.freeze(readBatches(h, bp, bc)) };
    }
    return {
      vertexCount: vc,
      positions: new Float32Array(buffer, h.u32(d + D.positions), vc * 2),
      matteCoords: new Float32Array(buffer, h.u32(d + D.matteCoords), vc * 2),
      maskedFirst: h.u32(d + D.maskedFirst), maskedEnd: h.u32(d + D.maskedEnd),
      colors: new Uint8Array(buffer, h.u32(d + D.colors), vc * L.VERTEX_COLOR.size),
      colorVersion: u64(d + D.colorVersion),
      uvs: new Float32Array(buffer, h.u32(d + D.uvs), vc * 2),
      indices: new Uint32Array(buffer, h.u32(d + D.indices), ic),
      batches: this.batchCache.batches,
      staticVersion: version,
    };
  }

  bounds() {
    const h = this.hrt;
    h.check(h.m._hrt_instance_bounds(this.live, h.scratch));
    return readBounds(h, h.scratch);
  }
  // The drawing in front at world point (x, y): {node, nodeIndex, prop} or null.
  nodeAt(x, y) {
    const h = this.hrt, s = h.scratch, N = L.NODE_HIT;
    h.check(h.m._hrt_instance_node_at(this.live, x, y, s));
    const name = h.str(h.u32(s + N.nodeName));
    if (!name) return null;
    const prop = h.u32(s + N.prop);
    return { node: name, nodeIndex: h.u32(s + N.node), prop: prop === NO_INDEX ? null : prop };
  }
  hitTest(x, y) { return this.nodeAt(x, y) !== null; }
  convexHull() {
    const h = this.hrt, s = h.scratch;
    h.check(h.m._hrt_instance_convex_hull(this.live, s, s + 4));
    const p = h.u32(s), n = h.u32(s + 4), out = [];
    for (let i = 0; i < n; i++) out.push([h.f64(p + 16 * i), h.f64(p + 16 * i + 8)]);
    return out;
  }
  // Every node of the current clip's skeletons, in pose order: its pivot, name, parent (an index
  // into the same array, or null) and inMatte (never drawn itself: mattes and bone chains).
  skeleton() {
    const h = this.hrt, s = h.scratch, J = L.JOINT;
    h.check(h.m._hrt_instance_skeleton(this.live, s, s + 4));
    const p = h.u32(s), n = h.u32(s + 4), out = [];
    for (let i = 0, at = p; i < n; i++, at += J.size) {
      const parent = h.u32(at + J.parent);
      out.push({ x: h.f64(at + J.x), y: h.f64(at + J.y), name: h.str(h.u32(at + J.name)),
        parent: parent === NO_INDEX ? null : parent, inMatte: h.i32(at + J.inMatte) !== 0 });
    }
    return out;
  }
  // The current clip's deformation bones: [x, y] ends at rest and this frame, the joint (index into
  // skeleton()) and the parent bone (or null).
  bones() {
    const h = this.hrt, s = h.scratch, B = L.BONE;
    h.check(h.m._hrt_instance_bones(this.live, s, s + 4));
    const p = h.u32(s), n = h.u32(s + 4), out = [];
    const point = (at) => [h.f64(at), h.f64(at + 8)];
    for (let i = 0, at = p; i < n; i++, at += B.size) {
      const parent = h.u32(at + B.parent);
      out.push({ restStart: point(at + B.restStart), restEnd: point(at + B.restEnd), start: point(at + B.start),
        end: point(at + B.end), joint: h.u32(at + B.joint), parent: parent === NO_INDEX ? null : parent });
    }
    return out;
  }
  locator(node) {
    const h = this.hrt, s = h.scratch, O = L.LOCATOR;
    h.withStrings([node], (n) => h.check(h.m._hrt_instance_locator(this.live, n, s)));
    return { x: h.f64(s + O.x), y: h.f64(s + O.y), z: h.f64(s + O.z), rotation: h.f64(s + O.rotation),
      scaleX: h.f64(s + O.scaleX), scaleY: h.f64(s + O.scaleY) };
  }
  // Anchor nodes of the current clip (where props attach).
  anchors() {
    const h = this.hrt, s = h.scratch, out = [];
    h.check(h.m._hrt_instance_anchor_count(this.live, s));
    const n = h.u32(s);
    for (let i = 0; i < n; i++) {
      h.check(h.m._hrt_instance_anchor(this.live, i, s));
      out.push({ node: h.str(h.u32(s)), play: h.str(h.u32(s + 4)) });
    }
    return out;
  }
  attachProp(propsClip, prop, anchorNode, parentPlay = null) {
    const h = this.hrt;
    h.withStrings([propsClip, prop, anchorNode, parentPlay], (c, p, a, pp) =>
      h.check(h.m._hrt_instance_attach_prop(this.live, c, p, a, pp, h.scratch)));
    return h.u32(h.scratch);
  }
  playProp(id, options) { this.hrt.check(this.hrt.m._hrt_instance_play_prop(this.live, id, this.fillOptions(options))); }
  detachProp(id) { this.hrt.check(this.hrt.m._hrt_instance_detach_prop(this.live, id)); }

  dispose() {
    if (this.disposed) return;
    this.hrt.check(this.hrt.m._hrt_instance_destroy(this.handle));
    this.hrt.m._free(this.options);
    this.hrt.m._free(this.drawStruct);
    this.disposed = true;
    this.project.instances.delete(this);
  }
}

function readBatches(h, bp, bc) {
  const B = L.BATCH, batches = [];
  for (let i = 0; i < bc; i++) {
    const b = bp + i * B.size;
    batches.push(Object.freeze({ sheet: h.u32(b + B.sheet), firstIndex: h.u32(b + B.firstIndex),
      indexCount: h.u32(b + B.indexCount), mask: h.u8()[b + B.mask], matteSheet: h.u32(b + B.matteSheet),
      matteRect: Object.freeze([h.f32(b + B.matteRect), h.f32(b + B.matteRect + 4), h.f32(b + B.matteRect + 8),
        h.f32(b + B.matteRect + 12)]) }));
  }
  return batches;
}

function safeName(name) {
  return String(name).split(/[\\/]/).pop().replace(/[^A-Za-z0-9._ -]/g, '_');
}

function removeTree(fs, path) {
  if (!fs.analyzePath(path).exists) return;
  const st = fs.stat(path);
  if (fs.isDir(st.mode)) {
    for (const e of fs.readdir(path)) if (e !== '.' && e !== '..') removeTree(fs, `${path}/${e}`);
    fs.rmdir(path);
  } else {
    fs.unlink(path);
  }
}

// Every file below a dropped folder (webkitGetAsEntry()), as {path, data}.
async function readDirectoryEntry(dir) {
  const out = [];
  const walk = async (entry, prefix) => {
    if (entry.isFile) {
      const file = await new Promise((resolve, reject) => entry.file(resolve, reject));
      out.push({ path: prefix + entry.name, data: new Uint8Array(await file.arrayBuffer()) });
    } else if (entry.isDirectory) {
      const reader = entry.createReader();
      for (;;) {
        const batch = await new Promise((resolve, reject) => reader.readEntries(resolve, reject));
        if (batch.length === 0) break;
        for (const e of batch) await walk(e, `${prefix}${entry.name}/`);
      }
    }
  };
  await walk(dir, '');
  return out;
}

// One entry of a zip archive (stored or deflated), found by its central directory; null when no
// entry matches. Used for sounds inside .tbg archives, which hrt does not hand out as files.
async function unzipEntry(bytes, match) {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  let eocd = -1;
  for (let i = bytes.length - 22; i >= Math.max(0, bytes.length - 65557); i--) {
    if (view.getUint32(i, true) === 0x06054b50) { eocd = i; break; }
  }
  if (eocd < 0) return null;
  const count = view.getUint16(eocd + 10, true);
  let at = view.getUint32(eocd + 16, true);
  const decoder = new TextDecoder();
  for (let n = 0; n < count && at + 46 <= bytes.length; n++) {
    if (view.getUint32(at, true) !== 0x02014b50) return null;
    const method = view.getUint16(at + 10, true), size = view.getUint32(at + 20, true);
    const nameLength = view.getUint16(at + 28, true), extra = view.getUint16(at + 30, true);
    const comment = view.getUint16(at + 32, true), local = view.getUint32(at + 42, true);
    const name = decoder.decode(bytes.subarray(at + 46, at + 46 + nameLength));
    if (match(name)) {
      const start = local + 30 + view.getUint16(local + 26, true) + view.getUint16(local + 28, true);
      const data = bytes.subarray(start, start + size);
      if (method === 0) return data.slice();
      if (method !== 8 || typeof DecompressionStream === 'undefined') return null;
      const stream = new Blob([data]).stream().pipeThrough(new DecompressionStream('deflate-raw'));
      return new Uint8Array(await new Response(stream).arrayBuffer());
    }
    at += 46 + nameLength + extra + comment;
  }
  return null;
}
