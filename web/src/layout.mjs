// Byte layouts of the C API's structs (capi/hrt.h) on wasm32, as the JavaScript side reads them.
// web/src/module_main.cpp checks every offset here with static_assert, so a change to hrt.h that
// moves a field fails the web build instead of reading garbage.
export const CLIP_INFO = { size: 40, name: 0, kind: 4, length: 8, frameRate: 12, playCount: 16, anchorCount: 20,
  soundCount: 24, metaCount: 28, skinGroupCount: 32, skinCount: 36 };
export const SHEET_INFO = { size: 28, name: 0, resolution: 4, filePath: 8, png: 12, pngSize: 16, width: 20, height: 24 };
export const SOUND_INFO = { size: 12, name: 0, path: 4, time: 8 };
export const BOUNDS = { size: 40, x0: 0, y0: 8, x1: 16, y1: 24, empty: 32 };
export const PLAY_OPTIONS = { size: 56, mode: 0, passes: 4, reverse: 8, firstFrame: 16, lastFrame: 24, speed: 32,
  frameRate: 40, wholeFrames: 48 };
export const EVENT = { size: 56, type: 0, clip: 4, clipName: 8, frame: 16, secondsAgo: 24, prop: 32, marker: 36,
  soundName: 40, soundPath: 44, soundOffset: 48 };
export const DRAW_DATA = { size: 64, positions: 0, matteCoords: 4, vertexCount: 8, maskedFirst: 12, maskedEnd: 16,
  colors: 20, colorVersion: 24, uvs: 32, indices: 36, indexCount: 40, batches: 44, batchCount: 48, staticVersion: 56 };
export const BATCH = { size: 36, sheet: 0, firstIndex: 4, indexCount: 8, mask: 12, matteSheet: 16, matteRect: 20 };
export const VERTEX_POSITION = { size: 8, x: 0, y: 4 };
export const VERTEX_COLOR = { size: 4, r: 0, g: 1, b: 2, a: 3 };
export const VERTEX_UV = { size: 8, u: 0, v: 4 };
export const MATTE_COORD = { size: 8, mu: 0, mv: 4 };
export const LOCATOR = { size: 48, x: 0, y: 8, z: 16, rotation: 24, scaleX: 32, scaleY: 40 };
export const NODE_HIT = { size: 16, nodeName: 0, node: 4, poseIndex: 8, prop: 12 };
export const ANCHOR_INFO = { size: 8, node: 0, play: 4 };
export const DRAW_SETTINGS = { size: 20, meshStep: 0, tint: 4 };
export const JOINT = { size: 32, x: 0, y: 8, name: 16, parent: 20, inMatte: 24 };
export const BONE = { size: 72, restStart: 0, restEnd: 16, start: 32, end: 48, joint: 64, parent: 68 };
export const OPEN_OPTIONS = { size: 12, maxTextureSide: 0, clips: 4, clipCount: 8 };
