// The page's render scheduler: a pool of Web Workers (one per core by
// default), each with its own wasm instance of minirt, and the progressive
// schedule over them. A render is a generation: every worker loads the scene
// (and the moved camera, if any), one draws the coarse preview, then tiles
// go out — at most two jobs in flight per worker, each job one tile and a
// range of sample indices — and come back as transferred buffers (the
// tile's running sums and its RGBA bytes), painted as they arrive. Replies
// of older generations are dropped. Stop terminates the workers; the next
// render starts new ones. No SharedArrayBuffer: only messages.

import { Schedule } from './schedule.js';

/** One traced pixel per PREVIEW_BLOCK × PREVIEW_BLOCK pixels in the coarse preview. */
export const PREVIEW_BLOCK = 8;

/** Jobs a worker holds at once (one running, one waiting: no idle gap between jobs). */
const IN_FLIGHT = 2;

/** Worker crashes one render survives (each replaced by a new worker) before it fails. */
const MAX_CRASHES = 3;

export class Renderer {
  /**
   * `canvas`: the picture; `module`: the compiled minirt WebAssembly.Module;
   * `workers`: how many; `workerUrl`: the render worker's script;
   * `onProgress({state, samplesDone, samples, mode, elapsed, error})` after
   * each change (`mode`: 'classic' or 'path', the one rendered in).
   */
  constructor({ canvas, module, workers, workerUrl, onProgress }) {
    this.canvas = canvas;
    this.context = canvas.getContext('2d');
    this.module = module;
    this.workerCount = workers;
    this.workerUrl = workerUrl;
    this.onProgress = onProgress;
    this.pool = [];
    this.files = [];
    this.generation = 0;
    this.scene = null; // {text, summary, camera, mode}
    this.job = null; // the current generation's schedule and state
  }

  /** Hands every worker the files scenes may name ([[name, ArrayBuffer]], copied). */
  setAssets(files) {
    this.files = files;
    for (const member of this.pool) member.worker.postMessage({ type: 'assets', files });
  }

  /**
   * Renders `text` (checked: `summary` is its report's scene) through
   * `camera` (null: the scene's) in `mode` ('scene', 'classic' or 'path').
   */
  render(text, summary, camera, { previewOnly = false, mode = 'scene' } = {}) {
    this.scene = { text, summary, camera, mode };
    this.#ensureWorkers();
    const generation = this.#nextGeneration();
    for (const member of this.pool) this.#sendScene(member, generation);
    this.#begin(previewOnly);
  }

  /** Renders the current scene through `camera`, without loading it again. */
  moveCamera(camera, { previewOnly = false } = {}) {
    if (!this.scene) return;
    this.scene.camera = camera;
    if (this.pool.length === 0) {
      this.render(this.scene.text, this.scene.summary, camera, { previewOnly, mode: this.scene.mode });
      return;
    }
    const generation = this.#nextGeneration();
    for (const member of this.pool) member.worker.postMessage(this.#cameraMessage(generation));
    this.#begin(previewOnly);
  }

  /** Terminates every worker; the picture stays as it is. */
  stop() {
    for (const member of this.pool) member.worker.terminate();
    this.pool = [];
    this.#nextGeneration();
    if (this.rendering) this.#settle('stopped');
  }

  /** True while a render is going on. */
  get rendering() {
    return this.job?.state === 'rendering';
  }

  #nextGeneration() {
    this.generation += 1;
    return this.generation;
  }

  #ensureWorkers() {
    while (this.pool.length < this.workerCount) this.pool.push(this.#spawn());
  }

  #spawn() {
    const worker = new Worker(this.workerUrl, { type: 'module' });
    const member = { worker, inFlight: 0, tiles: [] };
    worker.onmessage = (event) => this.#receive(member, event.data);
    worker.onerror = (event) => {
      event.preventDefault();
      this.#replace(member, event.message || 'the render worker failed to start');
    };
    worker.postMessage({ type: 'init', module: this.module });
    if (this.files.length > 0) worker.postMessage({ type: 'assets', files: this.files });
    return member;
  }

  /**
   * Replaces a dead worker by a fresh one holding the current scene; its
   * tiles start again (their sums went with it). A render whose workers
   * keep dying fails with the reason; with no render going on the worker is
   * only dropped (the next render starts what is missing).
   */
  #replace(member, reason) {
    member.worker.terminate();
    const index = this.pool.indexOf(member);
    if (index < 0) return;
    const job = this.job;
    if (!job || job.state !== 'rendering' || job.crashes >= MAX_CRASHES) {
      this.pool.splice(index, 1);
      if (job?.state === 'rendering') this.#fail(`the renderer stopped: ${reason}`);
      return;
    }
    job.crashes += 1;
    for (const tile of member.tiles) job.schedule.abandon(tile);
    const fresh = this.#spawn();
    this.pool[index] = fresh;
    this.#sendScene(fresh, job.generation);
    if (!job.previewDone) this.#sendPreview(fresh);
    this.#dispatch(fresh);
  }

  #sendScene(member, generation) {
    member.worker.postMessage({ type: 'load', generation, text: this.scene.text, mode: this.scene.mode });
    if (this.scene.camera) member.worker.postMessage(this.#cameraMessage(generation));
  }

  #cameraMessage(generation) {
    const { position, direction } = this.scene.camera;
    return { type: 'camera', generation, position, direction };
  }

  #begin(previewOnly) {
    const { width, height, samples } = this.scene.summary;
    if (this.canvas.width !== width || this.canvas.height !== height) {
      this.canvas.width = width;
      this.canvas.height = height;
    }
    this.job = {
      generation: this.generation,
      schedule: new Schedule(width, height, samples),
      state: 'rendering',
      previewOnly,
      previewDone: false,
      started: performance.now(),
      elapsed: 0,
      crashes: 0,
    };
    for (const member of this.pool) member.tiles = [];
    this.#sendPreview(this.pool[0]);
    this.#report();
  }

  #sendPreview(member) {
    member.worker.postMessage({ type: 'preview', generation: this.generation, block: PREVIEW_BLOCK });
    member.inFlight += 1;
  }

  #receive(member, message) {
    if (message.type === 'loaded') {
      if (message.generation === this.generation && !message.report.ok) this.#fail(message.report.text);
      return;
    }
    member.inFlight = Math.max(0, member.inFlight - 1);
    if (message.type === 'failed' && message.crashed) {
      this.#replace(member, message.reason);
      return;
    }
    const job = this.job;
    if (job && message.generation === job.generation && job.state === 'rendering') {
      member.tiles = member.tiles.filter((tile) => tile !== message.tile);
      this.#take(job, message);
    }
    this.#dispatch(member);
  }

  /** Uses a reply of the current render. */
  #take(job, message) {
    if (message.type === 'failed') {
      this.#fail(message.reason);
    } else if (message.type === 'preview') {
      this.#paintPreview(message.rgba);
      job.previewDone = true;
      if (job.previewOnly) this.#finish();
      else for (const other of this.pool) this.#dispatch(other);
    } else if (message.type === 'job') {
      this.#paint(message.block, message.rgba);
      job.schedule.complete(message.tile, message.end, message.sums);
      if (job.schedule.finished()) this.#finish();
      else this.#report();
    }
  }

  /** Sends `member` jobs of the current render until it holds IN_FLIGHT of them. */
  #dispatch(member) {
    const job = this.job;
    if (!job || job.state !== 'rendering' || !job.previewDone || !this.pool.includes(member)) return;
    while (member.inFlight < IN_FLIGHT) {
      const next = job.schedule.next();
      if (!next) return;
      const message = { type: 'job', generation: job.generation, ...next };
      member.worker.postMessage(message, next.sums ? [next.sums.buffer] : []);
      member.inFlight += 1;
      member.tiles.push(next.tile);
    }
  }

  #paint(block, rgba) {
    const pixels = new ImageData(new Uint8ClampedArray(rgba.buffer, rgba.byteOffset, rgba.length), block.width);
    this.context.putImageData(pixels, block.x, block.y);
  }

  #paintPreview(rgba) {
    const { width, height } = this.scene.summary;
    const coarse = new OffscreenCanvas(Math.ceil(width / PREVIEW_BLOCK), Math.ceil(height / PREVIEW_BLOCK));
    coarse.getContext('2d').putImageData(new ImageData(new Uint8ClampedArray(rgba.buffer), coarse.width), 0, 0);
    this.context.imageSmoothingEnabled = false;
    this.context.drawImage(coarse, 0, 0, coarse.width * PREVIEW_BLOCK, coarse.height * PREVIEW_BLOCK);
  }

  #finish() {
    this.#settle('done');
  }

  #fail(reason) {
    this.job.error = reason;
    this.#settle('failed');
  }

  /** Ends the current render in `state` (done, failed, stopped), its time taken. */
  #settle(state) {
    this.job.elapsed = performance.now() - this.job.started;
    this.job.state = state;
    this.#report();
  }

  #report() {
    const job = this.job;
    if (job.state === 'rendering') job.elapsed = performance.now() - job.started;
    this.onProgress({
      state: job.state,
      previewOnly: job.previewOnly,
      samplesDone: job.schedule.samplesDone(),
      samples: job.schedule.samples,
      mode: this.scene.mode === 'scene' ? this.scene.summary.mode : this.scene.mode,
      elapsed: job.elapsed,
      error: job.error,
    });
  }
}
