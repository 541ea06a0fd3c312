// Plays an export's sound events through WebAudio. The AudioContext starts on the first user
// gesture (browsers keep audio locked until then); decoded sounds are cached per project.
export class SoundPlayer {
  constructor() {
    this.context = null;
    this.buffers = new WeakMap();   // project -> Map(name -> Promise<AudioBuffer|null>)
  }

  unlock() {
    if (typeof AudioContext === 'undefined') return;
    if (!this.context) this.context = new AudioContext();
    if (this.context.state === 'suspended') this.context.resume();
  }

  // A sound event of Instance.update: starts the file `secondsAgo` late, to stay in sync.
  async play(project, event) {
    if (!this.context || this.context.state !== 'running') return;
    let cache = this.buffers.get(project);
    if (!cache) this.buffers.set(project, (cache = new Map()));
    if (!cache.has(event.sound)) {
      cache.set(event.sound, project.soundData(event.sound).then((bytes) =>
        bytes ? this.context.decodeAudioData(bytes.slice().buffer) : null).catch(() => null));
    }
    const buffer = await cache.get(event.sound);
    if (!buffer) return;
    const source = this.context.createBufferSource();
    source.buffer = buffer;
    source.connect(this.context.destination);
    source.start(0, Math.max(0, (event.soundOffset ?? 0) + event.secondsAgo));
  }
}
