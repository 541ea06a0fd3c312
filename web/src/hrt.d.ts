// TypeScript declarations of web/src/hrt.mjs, the JavaScript API over hrt's WebAssembly build
// (docs/web.md), and of the WebGL2 renderer beside it.

export class HrtError extends Error {
  readonly name: 'HrtError';
  /** hrt_status code (capi/hrt.h); 0 for errors raised by the JavaScript layer itself. */
  readonly status: number;
  /** e.g. "HRT_ERROR_CORRUPT", "HRT_ERROR_NOT_FOUND" (docs/c-api.md lists them). */
  readonly statusName: string;
}

export interface CreateOptions {
  /** Load hrt-runtime (reads compiled .hrt files only, smaller) instead of hrt. */
  runtimeOnly?: boolean;
  /** Where the module's .mjs is (default: ../dist/ beside hrt.mjs). */
  moduleUrl?: string | URL;
  /** Passed to the Emscripten module factory (e.g. wasmBinary under node). */
  moduleOptions?: Record<string, unknown>;
}

export function createHrt(options?: CreateOptions): Promise<Hrt>;

export interface FolderFile {
  /** Path relative to the export folder, or under one top folder. */
  path: string;
  data: ArrayBuffer | Uint8Array;
}

export type Source = string | URL | ArrayBuffer | ArrayBufferView | Blob | FolderFile[] | FileSystemDirectoryEntry;

export interface Hrt {
  version(): string;
  /** Any source: a URL (fetched), bytes, a File, a folder's files or a dropped folder's entry. */
  /** options.clips: the clips to load from an export (only what they play is read); a .hrt opens whole. */
  load(source: Source, options?: { name?: string; clips?: string[] }): Promise<Project>;
  /** A .hrt (told by its magic) or an archive: .tbg or a zipped export folder. */
  loadBytes(data: ArrayBuffer | ArrayBufferView, name?: string): Project;
  loadFolder(files: FolderFile[], name?: string): Project;
}

export interface SoundInfo { name: string; path: string | null; time: number; }

export interface ClipInfo {
  index: number;
  name: string;
  kind: 'stage' | 'props';
  /** In frames (frames 1 … length). */
  length: number;
  /** The export's play@framerate, 0 when it names none. */
  frameRate: number;
  skinGroups: string[];
  skins: string[];
  sounds: SoundInfo[];
}

export interface SheetInfo { index: number; name: string; resolution: string; width: number; height: number; }

export interface Bounds { x0: number; y0: number; x1: number; y1: number; empty: boolean; }

export interface Project {
  readonly name: string;
  readonly clips: ClipInfo[];
  readonly stageClips: ClipInfo[];
  readonly sheets: SheetInfo[];
  readonly resolutions: string[];
  readonly warnings: string[];
  readonly disposed: boolean;
  clip(name: string): ClipInfo;
  /** Premultiplied RGBA8, rows top to bottom; decodes on every call. */
  sheetPixels(index: number): { width: number; height: number; pixels: Uint8Array };
  /** A sound file of the export (also from inside a .tbg), or null. */
  soundData(name: string): Promise<Uint8Array | null>;
  clipBounds(clip: string, resolution?: string | null): Bounds;
  createInstance(): Instance;
  /** Frees the project, its instances and its files in the module's memory. */
  dispose(): void;
}

export type PlayMode = 'once' | 'loop' | 'ping-pong' | 'static';

export interface PlayOptions {
  mode?: PlayMode;
  /** loop, ping-pong: passes before the clip ends; 0 = forever. */
  passes?: number;
  reverse?: boolean;
  firstFrame?: number;
  lastFrame?: number;
  speed?: number;
  frameRate?: number;
  wholeFrames?: boolean;
}

export type EventType = 'started' | 'looped' | 'ended' | 'sound' | 'marker';

export interface HrtEvent {
  type: EventType;
  clip: string;
  frame: number;
  /** How long before the end of the update it happened. */
  secondsAgo: number;
  /** A prop's own playback: its id. */
  prop: number | null;
  marker?: number;
  sound?: string;
  soundPath?: string | null;
  soundOffset?: number;
}

export interface Batch {
  sheet: number;
  firstIndex: number;
  indexCount: number;
  /** 0 none, 1 cutter, 2 inverse cutter. */
  mask: number;
  matteSheet: number;
  matteRect: [number, number, number, number];
}

/** One frame's draw data in three parts (capi/hrt.h hrt_draw_data): upload the dynamic part every
 *  frame, the colours when colorVersion differs from the one last uploaded, and the static part
 *  when staticVersion does. Versions are never shared by two instances. */
export interface DrawData {
  /** Vertices in positions, matteCoords, colors and uvs each. */
  vertexCount: number;
  /** Dynamic: x, y (float32) a vertex, world space (y up), skinned. */
  positions: Float32Array;
  /** Dynamic: mu, mv (float32) a vertex, the matte's texture coordinates. Only those in
   *  [maskedFirst, maskedEnd) change from frame to frame; the others stay 0. */
  matteCoords: Float32Array;
  /** The vertices of masked draws; maskedFirst >= maskedEnd when there are none. */
  maskedFirst: number;
  maskedEnd: number;
  /** Colours: r, g, b, a (premultiplied bytes, tint × opacity) a vertex. */
  colors: Uint8Array;
  /** Changes whenever colors does (an opacity or the tint changed, or the static part did). */
  colorVersion: number;
  /** Static: u, v (float32) a vertex, in the batch's sheet. */
  uvs: Float32Array;
  /** Static: triangles, counter-clockwise in world space. */
  indices: Uint32Array;
  /** Static, in draw order (back to front); the same frozen array until staticVersion changes. */
  batches: readonly Readonly<Batch>[];
  /** Changes whenever what is drawn changes (draws, sprites, masks, winding), and with it uvs,
   *  indices, batches, the masked range or the matte coordinates outside it; colorVersion
   *  changes with it. */
  staticVersion: number;
}

export interface Locator { x: number; y: number; z: number; rotation: number; scaleX: number; scaleY: number; }

export interface Instance {
  readonly project: Project;
  readonly clip: string | null;
  readonly frame: number;
  readonly frameRate: number;
  readonly playing: boolean;
  readonly paused: boolean;
  readonly crossfading: boolean;
  readonly disposed: boolean;
  play(clip: string, options?: PlayOptions): this;
  queue(clip: string, options?: PlayOptions): this;
  clearQueue(): this;
  crossfade(clip: string, seconds: number, options?: PlayOptions): this;
  seek(frame: number): this;
  setSpeed(speed: number): this;
  setPaused(paused: boolean): this;
  setResolution(name: string): this;
  /** An empty or null skin shows every skin of the group again. */
  setSkin(group: string, skin: string | null): this;
  addMarker(clip: string, frame: number, id: number): this;
  clearMarkers(): this;
  /** '*' listens to every event; returns a function that removes the listener. */
  on(type: EventType | '*', listener: (event: HrtEvent, instance: Instance) => void): () => void;
  /** Advances time and returns this step's events (also given to the listeners). */
  update(seconds: number): HrtEvent[];
  /** Views into the module's memory, valid until the instance next changes (or the module's
   *  memory grows). */
  drawData(): DrawData;
  bounds(): Bounds;
  nodeAt(x: number, y: number): { node: string; nodeIndex: number; prop: number | null } | null;
  hitTest(x: number, y: number): boolean;
  convexHull(): Array<[number, number]>;
  /** Every node of the current clip's skeletons in pose order: pivot, name, parent index (null
   *  for a root), inMatte for nodes never drawn themselves (mattes, bone chains). */
  skeleton(): Array<{ x: number; y: number; name: string; parent: number | null; inMatte: boolean }>;
  /** Deformation bones of the current clip: ends at rest and this frame, their node (an index
   *  into skeleton()) and parent bone. */
  bones(): Array<{ restStart: [number, number]; restEnd: [number, number]; start: [number, number];
    end: [number, number]; joint: number; parent: number | null }>;
  locator(node: string): Locator;
  anchors(): Array<{ node: string; play: string }>;
  attachProp(propsClip: string, prop: string, anchorNode: string, parentPlay?: string | null): number;
  playProp(id: number, options?: PlayOptions): void;
  detachProp(id: number): void;
  dispose(): void;
}

// web/src/webgl-renderer.mjs
export interface Affine { a: number; b: number; c: number; d: number; tx: number; ty: number; }
export function viewTransform(x0: number, y0: number, x1: number, y1: number, width: number, height: number): Affine;
export class WebGLRenderer {
  constructor(canvas: HTMLCanvasElement | OffscreenCanvas, options?: {
    preserveDrawingBuffer?: boolean; onContextLost?: () => void; onContextRestored?: () => void;
  });
  readonly gl: WebGL2RenderingContext;
  readonly lost: boolean;
  /** Since the last begin(): bytes uploaded to buffers in all; the part of them that was colours,
   *  and the draws that uploaded those; the part that was static streams (UVs, every matte
   *  coordinate, indices), and the draws that uploaded those. */
  readonly stats: { bytesUploaded: number; colorBytesUploaded: number; colorUploads: number;
    staticBytesUploaded: number; staticUploads: number };
  /** Clears to a straight RGBA colour; false while the context is lost. */
  begin(clear?: [number, number, number, number]): boolean;
  /** Draws an instance's current frame, world → pixels (y down) by worldToPixel. */
  draw(instance: Instance, worldToPixel: Affine): void;
  /** Frees a project's textures and its instances' buffers (before disposing it). */
  forget(project: Project): void;
  /** Frees one instance's buffers; begin() frees those of disposed instances itself. */
  release(instance: Instance): void;
}
