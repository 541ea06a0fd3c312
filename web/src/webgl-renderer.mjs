// WebGL2 backend: draws instances' draw data (skinned on the CPU by hrt) into one canvas, as
// src/render/gl/gl_renderer.cpp does for OpenGL 3.3 — premultiplied blending (ONE,
// ONE_MINUS_SRC_ALPHA), bilinear clamp-to-edge textures, cutter and inverse-cutter mattes in the
// fragment shader with the software rasteriser's matte clamp. Any number of characters share the
// one context; textures are cached per project and rebuilt after a context loss.
//
// Each instance has its own buffers, one per stream of its draw data (Instance.drawData()): the
// positions go up every frame, the matte coordinates of its masked vertices too, the colours only
// when the draw data's colorVersion differs from the one their buffer holds, and the UVs, all the
// matte coordinates and the indices only when its staticVersion does (and everything when the
// buffers grow). renderer.stats counts the bytes since begin().

const VERTEX_SHADER = `#version 300 es
layout(location = 0) in vec2 aPosition;   // world, skinned on the CPU
layout(location = 1) in vec2 aUv;
layout(location = 2) in vec2 aMatteUv;
layout(location = 3) in vec4 aColour;     // premultiplied, normalised bytes
uniform vec3 uToNdcX;                     // world -> normalised device coordinates, row by row
uniform vec3 uToNdcY;
out vec2 vUv;
out vec2 vMatteUv;
out vec4 vColour;
void main() {
  vec3 h = vec3(aPosition, 1.0);
  gl_Position = vec4(dot(uToNdcX, h), dot(uToNdcY, h), 0.0, 1.0);
  vUv = aUv;
  vMatteUv = aMatteUv;
  vColour = aColour;
}`;

const FRAGMENT_SHADER = `#version 300 es
precision highp float;
in vec2 vUv;
in vec2 vMatteUv;
in vec4 vColour;
uniform sampler2D uTexture;
uniform sampler2D uMatte;
uniform float uAdd;                       // factor = add + mult * matte alpha
uniform float uMult;                      // 0 for unmasked batches
uniform bool uHasMatte;                   // false: matte alpha is 0
uniform vec4 uMatteClamp;                 // u0, v0, u1, v1: texel centres of the matte rect
out vec4 outColour;
void main() {
  float factor = uAdd;
  if (uMult != 0.0 && uHasMatte) {
    vec2 m = clamp(vMatteUv, uMatteClamp.xy, uMatteClamp.zw);
    factor = uAdd + uMult * texture(uMatte, m).a;
  }
  outColour = vColour * texture(uTexture, vUv) * factor;
}`;

const MASK_CUTTER = 1, MASK_INVERSE_CUTTER = 2;

// The software rasteriser's matte clamp: the rect's sides moved in to its border texel centres.
function centreClamp(lo, hi, size) {
  if (lo > hi) [lo, hi] = [hi, lo];
  const half = 0.5 / size;
  let a = lo + half, b = hi - half;
  if (a > b) a = b = 0.5 * (lo + hi);
  return [a, b];
}

// worldToPixel for a world rectangle (y up) shown in a width × height area (pixel y down), exactly
// hrt::viewTransform (src/render/view_transform.cpp). Returns {a, b, c, d, tx, ty}.
export function viewTransform(x0, y0, x1, y1, width, height) {
  const m = { a: 0, b: 0, c: 0, d: 0, tx: width * 0.5, ty: height * 0.5 };
  if (x1 !== x0) { m.a = width / (x1 - x0); m.tx = -x0 * m.a; }
  if (y1 !== y0) { m.d = -height / (y1 - y0); m.ty = -y1 * m.d; }
  return m;
}

export class WebGLRenderer {
  // canvas: an HTMLCanvasElement or OffscreenCanvas. options.preserveDrawingBuffer for reading
  // pixels back (tests, screenshots); options.onContextLost / onContextRestored callbacks.
  constructor(canvas, options = {}) {
    this.canvas = canvas;
    this.options = options;
    this.textures = new Map();   // project -> Map(sheet -> {texture, width, height})
    this.buffers = new Map();    // instance -> its buffer set (bufferSet)
    // Since the last begin(): bytes given to bufferSubData in all; the part of them that was
    // colours, and the draws that uploaded those; the part that was static streams (UVs, every
    // matte coordinate, indices), and the draws that uploaded those.
    this.stats = { bytesUploaded: 0, colorBytesUploaded: 0, colorUploads: 0, staticBytesUploaded: 0, staticUploads: 0 };
    this.lost = false;
    this.frameWorldToPixel = null;
    canvas.addEventListener?.('webglcontextlost', (e) => {
      e.preventDefault();        // lets the browser restore the context later
      this.lost = true;
      this.textures.clear();
      this.buffers.clear();      // gone with the context
      options.onContextLost?.();
    });
    canvas.addEventListener?.('webglcontextrestored', () => {
      this.init();
      options.onContextRestored?.();
    });
    this.init();
  }

  init() {
    const gl = this.canvas.getContext('webgl2', {
      premultipliedAlpha: true, alpha: true, antialias: false, depth: false, stencil: false,
      preserveDrawingBuffer: !!this.options.preserveDrawingBuffer,
    });
    if (!gl) throw new Error('WebGL2 is not available');
    this.gl = gl;
    this.lost = gl.isContextLost();
    this.buffers.clear();
    if (this.lost) return;
    this.program = link(gl, VERTEX_SHADER, FRAGMENT_SHADER);
    const u = (n) => gl.getUniformLocation(this.program, n);
    this.u = { toNdcX: u('uToNdcX'), toNdcY: u('uToNdcY'), texture: u('uTexture'), matte: u('uMatte'), add: u('uAdd'),
      mult: u('uMult'), hasMatte: u('uHasMatte'), matteClamp: u('uMatteClamp') };
    gl.useProgram(this.program);
    gl.uniform1i(this.u.texture, 0);
    gl.uniform1i(this.u.matte, 1);
  }

  // The texture of `sheet` of `project`, decoded and uploaded on first use.
  texture(project, sheet) {
    let sheets = this.textures.get(project);
    if (!sheets) this.textures.set(project, (sheets = new Map()));
    let t = sheets.get(sheet);
    if (t === undefined) {
      t = null;
      if (sheet < project.sheets.length) {
        const gl = this.gl;
        const { width, height, pixels } = project.sheetPixels(sheet);
        const texture = gl.createTexture();
        gl.bindTexture(gl.TEXTURE_2D, texture);
        gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
        gl.pixelStorei(gl.UNPACK_PREMULTIPLY_ALPHA_WEBGL, false);   // hrt's pixels are premultiplied already
        gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, false);
        gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA8, width, height, 0, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.LINEAR);
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.LINEAR);
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
        t = { texture, width, height };
      }
      sheets.set(sheet, t);
    }
    return t;
  }

  // Frees the textures of a project (call before disposing it).
  forget(project) {
    const sheets = this.textures.get(project);
    if (!sheets) return;
    if (!this.lost) for (const t of sheets.values()) if (t) this.gl.deleteTexture(t.texture);
    this.textures.delete(project);
    for (const instance of this.buffers.keys()) if (instance.project === project) this.release(instance);
  }

  // The buffers of one instance: a vertex array over a position buffer (8 bytes a vertex: x, y
  // float32), a colour buffer (4: the premultiplied colour's bytes), a UV buffer (8: u, v float32),
  // a matte coordinate buffer (8: mu, mv float32) and an index buffer. `colorVersion` and
  // `staticVersion` are the versions of the draw data their streams hold.
  bufferSet(instance) {
    let set = this.buffers.get(instance);
    if (set) return set;
    const gl = this.gl;
    set = { vao: gl.createVertexArray(), positions: gl.createBuffer(), colors: gl.createBuffer(), uvs: gl.createBuffer(),
      matteCoords: gl.createBuffer(), indices: gl.createBuffer(), vertexCapacity: 0, indexCapacity: 0,
      colorVersion: null, staticVersion: null, vertexCount: 0, indexCount: 0 };
    gl.bindVertexArray(set.vao);
    const attribute = (buffer, location, size, type, normalised, stride) => {
      gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
      gl.enableVertexAttribArray(location);
      gl.vertexAttribPointer(location, size, type, normalised, stride, 0);
    };
    attribute(set.positions, 0, 2, gl.FLOAT, false, 8);
    attribute(set.uvs, 1, 2, gl.FLOAT, false, 8);
    attribute(set.matteCoords, 2, 2, gl.FLOAT, false, 8);
    attribute(set.colors, 3, 4, gl.UNSIGNED_BYTE, true, 4);
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, set.indices);
    gl.bindVertexArray(null);
    this.buffers.set(instance, set);
    return set;
  }

  // Frees an instance's buffers (begin() also frees those of disposed instances).
  release(instance) {
    const set = this.buffers.get(instance);
    if (!set) return;
    this.buffers.delete(instance);
    if (this.lost) return;
    const gl = this.gl;
    gl.deleteVertexArray(set.vao);
    for (const b of [set.positions, set.colors, set.uvs, set.matteCoords, set.indices]) gl.deleteBuffer(b);
  }

  // Brings an instance's buffers up to its draw data `data`; the vertex array is bound. Version 0
  // (never given by hrt after a build) is uploaded every time, as the OpenGL backend does.
  upload(set, data) {
    const gl = this.gl, stats = this.stats;
    const vc = data.vertexCount, ic = data.indices.length;
    let whole = data.staticVersion === 0 || set.staticVersion !== data.staticVersion || set.vertexCount !== vc ||
      set.indexCount !== ic;
    if (vc > set.vertexCapacity) {
      // New storage has lost the old contents: every stream goes up again.
      set.vertexCapacity = Math.max(vc, set.vertexCapacity * 2);
      for (const [buffer, bytes, usage] of [[set.positions, 8, gl.DYNAMIC_DRAW], [set.colors, 4, gl.DYNAMIC_DRAW],
        [set.uvs, 8, gl.STATIC_DRAW], [set.matteCoords, 8, gl.DYNAMIC_DRAW]]) {
        gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
        gl.bufferData(gl.ARRAY_BUFFER, set.vertexCapacity * bytes, usage);
      }
      whole = true;
    }
    if (ic > set.indexCapacity) {
      set.indexCapacity = Math.max(ic, set.indexCapacity * 2);
      gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, set.indexCapacity * 4, gl.STATIC_DRAW);
      whole = true;
    }
    gl.bindBuffer(gl.ARRAY_BUFFER, set.positions);
    gl.bufferSubData(gl.ARRAY_BUFFER, 0, data.positions);
    stats.bytesUploaded += data.positions.byteLength;
    // A static change comes with a colour change; uploading the colours with it keeps that true
    // for the buffers too.
    if (whole || data.colorVersion === 0 || set.colorVersion !== data.colorVersion) {
      gl.bindBuffer(gl.ARRAY_BUFFER, set.colors);
      gl.bufferSubData(gl.ARRAY_BUFFER, 0, data.colors);
      stats.bytesUploaded += data.colors.byteLength;
      stats.colorBytesUploaded += data.colors.byteLength;
      stats.colorUploads++;
      set.colorVersion = data.colorVersion;
    }
    gl.bindBuffer(gl.ARRAY_BUFFER, set.matteCoords);
    if (whole) {
      gl.bufferSubData(gl.ARRAY_BUFFER, 0, data.matteCoords);
      gl.bindBuffer(gl.ARRAY_BUFFER, set.uvs);
      gl.bufferSubData(gl.ARRAY_BUFFER, 0, data.uvs);
      gl.bufferSubData(gl.ELEMENT_ARRAY_BUFFER, 0, data.indices);
      const bytes = data.matteCoords.byteLength + data.uvs.byteLength + data.indices.byteLength;
      stats.bytesUploaded += bytes;
      stats.staticBytesUploaded += bytes;
      stats.staticUploads++;
      set.staticVersion = data.staticVersion;
      set.vertexCount = vc;
      set.indexCount = ic;
    } else if (data.maskedEnd > data.maskedFirst) {
      const first = data.maskedFirst, count = Math.min(data.maskedEnd, vc) - first;
      if (count > 0) {
        gl.bufferSubData(gl.ARRAY_BUFFER, first * 8, data.matteCoords, first * 2, count * 2);
        stats.bytesUploaded += count * 8;
      }
    }
  }

  // Starts a frame: viewport to the canvas and clear to a straight RGBA colour (0…1).
  begin(clear = [0, 0, 0, 0]) {
    for (const key of Object.keys(this.stats)) this.stats[key] = 0;
    if (this.lost) return false;
    for (const instance of this.buffers.keys()) if (instance.disposed) this.release(instance);
    const gl = this.gl;
    gl.viewport(0, 0, this.canvas.width, this.canvas.height);
    const [r, g, b, a] = clear;
    gl.clearColor(r * a, g * a, b * a, a);
    gl.clear(gl.COLOR_BUFFER_BIT);
    return true;
  }

  // Draws one instance's current draw data with worldToPixel ({a, b, c, d, tx, ty}, pixels y down).
  draw(instance, worldToPixel) {
    if (this.lost) return;
    const gl = this.gl, data = instance.drawData(), project = instance.project;
    if (data.batches.length === 0) return;
    // Textures first: decoding a sheet may grow the module's memory and detach the views.
    for (const b of data.batches) {
      this.texture(project, b.sheet);
      if (b.mask !== 0) this.texture(project, b.matteSheet);
    }
    const fresh = instance.drawData();
    const set = this.bufferSet(instance);
    gl.bindVertexArray(set.vao);
    this.upload(set, fresh);

    const w = this.canvas.width, h = this.canvas.height, m = worldToPixel;
    const sx = 2 / w, sy = -2 / h;
    gl.disable(gl.DEPTH_TEST);
    gl.disable(gl.CULL_FACE);   // mirrored sprites and folded mesh cells arrive with the other winding
    gl.disable(gl.SCISSOR_TEST);
    gl.disable(gl.DITHER);
    gl.enable(gl.BLEND);
    gl.blendEquation(gl.FUNC_ADD);
    gl.blendFunc(gl.ONE, gl.ONE_MINUS_SRC_ALPHA);
    gl.useProgram(this.program);
    gl.uniform3f(this.u.toNdcX, sx * m.a, sx * m.c, sx * m.tx - 1);
    gl.uniform3f(this.u.toNdcY, sy * m.b, sy * m.d, sy * m.ty + 1);
    const indexTotal = fresh.indices.length;
    for (const b of fresh.batches) {
      const tex = this.texture(project, b.sheet);
      if (!tex || b.indexCount === 0 || b.firstIndex + b.indexCount > indexTotal) continue;
      gl.activeTexture(gl.TEXTURE0);
      gl.bindTexture(gl.TEXTURE_2D, tex.texture);
      let add = 1, mult = 0;
      if (b.mask === MASK_CUTTER) { add = 1; mult = -1; }
      if (b.mask === MASK_INVERSE_CUTTER) { add = 0; mult = 1; }
      const matte = b.mask === 0 ? null : this.texture(project, b.matteSheet);
      let clampRect = [0, 0, 1, 1];
      if (matte) {
        const [u0, u1] = centreClamp(b.matteRect[0], b.matteRect[2], matte.width);
        const [v0, v1] = centreClamp(b.matteRect[1], b.matteRect[3], matte.height);
        clampRect = [u0, v0, u1, v1];
        gl.activeTexture(gl.TEXTURE1);
        gl.bindTexture(gl.TEXTURE_2D, matte.texture);
      }
      gl.uniform1f(this.u.add, add);
      gl.uniform1f(this.u.mult, mult);
      gl.uniform1i(this.u.hasMatte, matte ? 1 : 0);
      gl.uniform4fv(this.u.matteClamp, clampRect);
      gl.drawElements(gl.TRIANGLES, b.indexCount, gl.UNSIGNED_INT, b.firstIndex * 4);
    }
    gl.bindVertexArray(null);
    gl.activeTexture(gl.TEXTURE0);
  }
}

function link(gl, vs, fs) {
  const compile = (type, source) => {
    const s = gl.createShader(type);
    gl.shaderSource(s, source);
    gl.compileShader(s);
    if (!gl.getShaderParameter(s, gl.COMPILE_STATUS) && !gl.isContextLost()) {
      throw new Error(`${type === gl.VERTEX_SHADER ? 'vertex' : 'fragment'} shader: ${gl.getShaderInfoLog(s)}`);
    }
    return s;
  };
  const p = gl.createProgram();
  gl.attachShader(p, compile(gl.VERTEX_SHADER, vs));
  gl.attachShader(p, compile(gl.FRAGMENT_SHADER, fs));
  gl.linkProgram(p);
  if (!gl.getProgramParameter(p, gl.LINK_STATUS) && !gl.isContextLost()) throw new Error(`link: ${gl.getProgramInfoLog(p)}`);
  return p;
}
