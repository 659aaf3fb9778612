// The checker: a wasm instance of minirt that only reads scenes (parse and
// resolve, with the page's files) and answers with the library's report —
// every error and warning at its line and column, or the scene's size,
// samples and camera. In a worker of its own so that decoding a texture
// after a keystroke never stalls typing, and so that checking a new text
// never interrupts the picture being rendered. It also answers the editor's
// hovers and completions (the element docs of `minirt lsp`, from the same
// module).

import { Engine } from './engine.js';

let engine = null;
let queue = Promise.resolve();

self.onmessage = (event) => {
  queue = queue.then(() => handle(event.data)).catch((error) => {
    const crashed = error instanceof WebAssembly.RuntimeError;
    const { id, type } = event.data;
    if (type === 'hover' || type === 'complete') self.postMessage({ type: 'answered', id, answer: null, crashed });
    else self.postMessage({ type: 'failed', id, crashed, reason: error?.message ?? String(error) });
  });
};

async function handle(message) {
  if (message.type === 'init') {
    engine = await Engine.create(message.module);
  } else if (message.type === 'assets') {
    engine.clearAssets();
    for (const [name, bytes] of message.files) engine.addAsset(name, bytes);
  } else if (message.type === 'check') {
    self.postMessage({ type: 'checked', id: message.id, report: engine.check(message.text) });
  } else if (message.type === 'hover') {
    self.postMessage({ type: 'answered', id: message.id, answer: engine.hover(message.text, message.at) });
  } else if (message.type === 'complete') {
    self.postMessage({ type: 'answered', id: message.id, answer: engine.complete(message.text, message.at) });
  }
}
