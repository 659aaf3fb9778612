// The page's side of the checker worker (check-worker.js): `check(text)`
// answers with the library's report for the newest text only — an older
// request still running when a newer one is made resolves to null, so a
// slow check never overwrites the markers of a later keystroke. A worker
// that dies is replaced and the newest text checked again. The same worker
// answers the editor's hovers and completions (`hover`, `complete`).

export class Checker {
  constructor(module, workerUrl) {
    this.module = module;
    this.workerUrl = workerUrl;
    this.files = [];
    this.latest = 0;
    this.waiting = new Map();
    this.questions = new Map();
    this.asked = 0;
    this.#spawn();
  }

  /** The hover at UTF-16 offset `at` of `text` ({from, to, markdown} or null). */
  hover(text, at) {
    return this.#ask('hover', text, at);
  }

  /** The completions at UTF-16 offset `at` of `text` (a list, empty when none). */
  async complete(text, at) {
    return (await this.#ask('complete', text, at)) ?? [];
  }

  #ask(type, text, at) {
    this.asked += 1;
    const id = `q${this.asked}`;
    return new Promise((resolve) => {
      this.questions.set(id, resolve);
      this.worker.postMessage({ type, id, text, at });
    });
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
    if (message.type === 'answered') {
      const resolve = this.questions.get(message.id);
      this.questions.delete(message.id);
      resolve?.(message.answer);
      if (!message.crashed) return;
      message = { type: 'failed', crashed: true, id: null, reason: 'a hover or completion stopped the checker' };
    }
    if (message.type === 'failed' && message.crashed) {
      for (const resolve of this.questions.values()) resolve(null);
      this.questions.clear();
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
