// A render worker: one wasm instance of minirt (the module compiled once by
// the page and posted here), holding the files and the scene it was sent,
// rendering the blocks it is asked for through the library's kernel and
// posting back the running sums and the RGBA bytes as transferable buffers.
// Messages are handled one at a time in order; every reply carries the
// generation of the scene and camera it was made with, and a job for any
// other generation than the one loaded here is refused, so a block is never
// rendered from a stale scene. Protocol: docs/architecture.md.

import { Engine, EngineError } from './engine.js';

let engine = null;
let generation = -1;
let queue = Promise.resolve();

self.onmessage = (event) => {
  queue = queue.then(() => handle(event.data)).catch(fail(event.data));
};

async function handle(message) {
  switch (message.type) {
    case 'init':
      engine = await Engine.create(message.module);
      return;
    case 'assets':
      engine.clearAssets();
      for (const [name, bytes] of message.files) engine.addAsset(name, bytes);
      return;
    case 'load': {
      engine.setMode(message.mode);
      const report = engine.load(message.text);
      generation = report.ok ? message.generation : -1;
      self.postMessage({ type: 'loaded', generation: message.generation, report });
      return;
    }
    case 'camera':
      if (generation < 0) return;
      engine.setCamera(message.position, message.direction);
      generation = message.generation;
      return;
    case 'preview': {
      current(message);
      const rgba = engine.preview(message.block);
      self.postMessage({ type: 'preview', generation, block: message.block, rgba }, [rgba.buffer]);
      return;
    }
    case 'job': {
      current(message);
      const { block, first, end } = message;
      const { sums, rgba } = engine.renderBlock(block, first, end, message.sums);
      self.postMessage({ type: 'job', generation, tile: message.tile, block, end, sums, rgba }, [
        sums.buffer,
        rgba.buffer,
      ]);
      return;
    }
    default:
      throw new EngineError(`unknown message ${message.type}`);
  }
}

/** Refuses work for a scene or camera other than the one held. */
function current(message) {
  if (message.generation !== generation) {
    throw new EngineError(`stale job (generation ${message.generation}, holding ${generation})`);
  }
}

/** Reports a failed message; a trap of the module means this instance is dead. */
function fail(message) {
  return (error) => {
    const crashed = error instanceof WebAssembly.RuntimeError;
    let reason = error?.message ?? String(error);
    if (crashed && engine) {
      try {
        reason = engine.panicMessage() || reason;
      } catch {
        // The instance cannot even say why: keep the trap's message.
      }
    }
    self.postMessage({ type: 'failed', generation: message.generation, tile: message.tile, crashed, reason });
  };
}
