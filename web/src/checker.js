// The page's side of the checker worker (check-worker.js): `check(text)`
// answers with the library's report for the newest text only — an older
// request still running when a newer one is made resolves to null, so a
// slow check never overwrites the markers of a later keystroke. A worker
// that dies is replaced and the newest text checked again.

export class Checker {
  constructor(module, workerUrl) {
    this.module = module;
    this.workerUrl = workerUrl;
    this.files = [];
    this.latest = 0;
    this.waiting = new Map();
    this.#spawn();
  }

  /** Hands the checker the files scenes may name ([[name, ArrayBuffer]], copied). */
  setAssets(files) {
    this.files = files;
    this.worker.postMessage({ type: 'assets', files });
  }

  /** The report on `text`, or null when a newer check was asked for meanwhile. */
  check(text) {
    this.latest += 1;
    const id = this.latest;
    this.lastText = text;
    return new Promise((resolve) => {
      this.waiting.set(id, resolve);
      this.worker.postMessage({ type: 'check', id, text });
    });
  }

  #spawn() {
    this.worker = new Worker(this.workerUrl, { type: 'module' });
    this.worker.onmessage = (event) => this.#receive(event.data);
    this.worker.postMessage({ type: 'init', module: this.module });
    if (this.files.length > 0) this.worker.postMessage({ type: 'assets', files: this.files });
  }

  #receive(message) {
    if (message.type === 'failed' && message.crashed) {
      // Every pending check died with the instance: ask again for the newest.
      this.worker.terminate();
      this.#spawn();
      for (const [id, resolve] of this.waiting) {
        if (id !== this.latest) resolve(null);
      }
      const resolve = this.waiting.get(this.latest);
      this.waiting.clear();
      if (resolve && message.id === this.latest) {
        resolve(crashReport(message.reason));
      } else if (resolve) {
        this.waiting.set(this.latest, resolve);
        this.worker.postMessage({ type: 'check', id: this.latest, text: this.lastText });
      }
      return;
    }
    const resolve = this.waiting.get(message.id);
    if (!resolve) return;
    this.waiting.delete(message.id);
    resolve(message.id === this.latest ? (message.report ?? crashReport(message.reason)) : null);
  }
}

/** A report saying the checker itself failed on this text (a bug, never the author's fault). */
function crashReport(reason) {
  const message = `minirt stopped while reading this scene: ${reason}`;
  return {
    ok: false,
    omitted: 0,
    scene: null,
    text: `${message}\n`,
    diagnostics: [
      { severity: 'error', kind: 'Internal', line: 0, column: 0, from: 0, to: 0, message, help: null, notes: [] },
    ],
  };
}
