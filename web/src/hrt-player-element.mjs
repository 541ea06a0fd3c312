// <hrt-player src="hop.tbg" clip="Hop_Walk" width="320" height="400" background="#f4f1ea" mode="loop">:
// one character in any page. A page loads each module (full, or runtime-only for a .hrt) once
// for all its elements.
import { createHrt } from './hrt.mjs';
import { WebGLRenderer, viewTransform } from './webgl-renderer.mjs';

const shared = { runtime: null, full: null };   // the modules every element shares

class HrtPlayerElement extends HTMLElement {
  static get observedAttributes() { return ['src', 'clip', 'mode', 'speed']; }

  connectedCallback() {
    if (!this.canvas) {
      this.canvas = document.createElement('canvas');
      this.canvas.width = Number(this.getAttribute('width') ?? 320);
      this.canvas.height = Number(this.getAttribute('height') ?? 320);
      this.append(this.canvas);
      this.renderer = new WebGLRenderer(this.canvas);
    }
    this.reload();
  }

  disconnectedCallback() {
    cancelAnimationFrame(this.frameRequest);
    this.release();
  }

  attributeChangedCallback(name) {
    if (!this.isConnected) return;
    if (name === 'src') this.reload();
    else this.restart();
  }

  release() {
    if (this.project) {
      this.renderer.forget(this.project);
      this.project.dispose();
    }
    this.project = this.instance = null;
  }

  async reload() {
    const src = this.getAttribute('src');
    if (!src || src === this.loadedSrc) return;
    this.loadedSrc = src;
    try {
      const url = new URL(src, document.baseURI);
      // The runtime-only module for a .hrt, as the player page does; each is compiled once per page.
      const kind = /\.hrt$/i.test(url.pathname) ? 'runtime' : 'full';
      shared[kind] ??= createHrt({ runtimeOnly: kind === 'runtime' });
      const project = await (await shared[kind]).load(url.href);
      this.release();
      this.project = project;
      this.restart();
      this.dispatchEvent(new CustomEvent('load', { detail: { project } }));
    } catch (error) {
      this.dispatchEvent(new CustomEvent('error', { detail: { error } }));
      this.textContent = '';
      this.append(this.canvas, Object.assign(document.createElement('pre'), { textContent: error.message }));
    }
  }

  restart() {
    if (!this.project) return;
    const clip = this.getAttribute('clip') ?? this.project.stageClips[0]?.name;
    this.instance?.dispose();
    this.instance = this.project.createInstance();
    this.instance.on('*', (e) => this.dispatchEvent(new CustomEvent('hrtevent', { detail: e })));
    this.instance.play(clip, { mode: this.getAttribute('mode') ?? 'loop', speed: Number(this.getAttribute('speed') ?? 1) });
    const b = this.project.clipBounds(clip);
    const margin = 0.05 * Math.max(b.x1 - b.x0, b.y1 - b.y0);
    this.transform = viewTransform(b.x0 - margin, b.y0 - margin, b.x1 + margin, b.y1 + margin,
                                   this.canvas.width, this.canvas.height);
    this.last = 0;
    cancelAnimationFrame(this.frameRequest);
    const step = (now) => {
      if (!this.instance) return;
      this.instance.update(this.last ? Math.min(0.1, (now - this.last) / 1000) : 0);
      this.last = now;
      const bg = this.getAttribute('background');
      const rgba = bg ? [parseInt(bg.slice(1, 3), 16) / 255, parseInt(bg.slice(3, 5), 16) / 255, parseInt(bg.slice(5, 7), 16) / 255, 1] : [0, 0, 0, 0];
      if (this.renderer.begin(rgba)) this.renderer.draw(this.instance, this.transform);
      this.frameRequest = requestAnimationFrame(step);
    };
    this.frameRequest = requestAnimationFrame(step);
  }
}

if (!customElements.get('hrt-player')) customElements.define('hrt-player', HrtPlayerElement);
