// The minirt wasm module, wrapped: one instance of crates/minirt-web and its
// C-ABI exports behind plain JavaScript methods. Copies text, files and
// running sums into the module's memory, calls the export, and reads the
// answer back (JSON for reports, RGBA bytes for pixels). Used by the render
// workers, the checker worker and the Node tests alike, so the page and the
// tests talk to the library the same way.

const encoder = new TextEncoder();
const decoder = new TextDecoder();

/** Status codes of crates/minirt-web/src/abi.rs. */
const SCENE_OK = 1;
const REFUSED = -1;

/** The modes minirt_set_mode takes, by their codes. */
export const MODES = ['scene', 'classic', 'path'];

/** An error thrown when the module refuses a call (the message is the module's). */
export class EngineError extends Error {}

export class Engine {
  /** Instantiates `module` (a WebAssembly.Module, or the .wasm bytes). */
  static async create(module) {
    const compiled = module instanceof WebAssembly.Module ? module : await WebAssembly.compile(module);
    const instance = await WebAssembly.instantiate(compiled, {});
    return new Engine(instance.exports);
  }

  constructor(exports) {
    this.exports = exports;
    exports.minirt_init();
  }

  /** Keeps a file (an image, an OBJ model) under the name a scene uses. */
  addAsset(name, bytes) {
    this.#withBytes(encoder.encode(name), (namePointer, nameLength) =>
      this.#withBytes(new Uint8Array(bytes), (dataPointer, dataLength) =>
        this.#status(this.exports.minirt_add_asset(namePointer, nameLength, dataPointer, dataLength)),
      ),
    );
  }

  /** Forgets every file. */
  clearAssets() {
    this.exports.minirt_clear_assets();
  }

  /** Parses and resolves a scene: the report (ok, diagnostics, text, scene). */
  check(text) {
    return this.#readScene(text, this.exports.minirt_check);
  }

  /** Like check, and prepares the scene for rendering when it has no error. */
  load(text) {
    return this.#readScene(text, this.exports.minirt_load);
  }

  /** The hover at UTF-16 offset `at` of `text`: {from, to, markdown} or null. */
  hover(text, at) {
    return this.#withBytes(encoder.encode(text), (pointer, length) => {
      this.#status(this.exports.minirt_hover(pointer, length, at));
      return JSON.parse(decoder.decode(this.#result()));
    });
  }

  /** The completions at UTF-16 offset `at` of `text`: [{label, kind, detail, info, from, to, apply}]. */
  complete(text, at) {
    return this.#withBytes(encoder.encode(text), (pointer, length) => {
      this.#status(this.exports.minirt_complete(pointer, length, at));
      return JSON.parse(decoder.decode(this.#result()));
    });
  }

  /**
   * Renders from now on in `mode`: 'scene' (path mode when the scene has a
   * PT line, else classic), 'classic' or 'path', as `minirt render --mode`.
   */
  setMode(mode) {
    const code = MODES.indexOf(mode);
    if (code < 0) throw new EngineError(`mode ${mode} is not one of ${MODES.join(', ')}`);
    this.#status(this.exports.minirt_set_mode(code));
  }

  /** Renders from now on through a camera at `position` looking along `direction`. */
  setCamera(position, direction) {
    this.#status(this.exports.minirt_set_camera(...position, ...direction));
  }

  /**
   * Adds samples first..end of the block {x, y, width, height} to `sums` (a
   * Float32Array of width·height·3, or null for none yet); returns the new
   * sums and the block's RGBA bytes for `end` samples.
   */
  renderBlock(block, first, end, sums) {
    const length = block.width * block.height * 3;
    const values = sums ?? new Float32Array(length);
    if (values.length !== length) throw new EngineError(`${values.length} sums for a block of ${length / 3} pixels`);
    const bytes = new Uint8Array(values.buffer, values.byteOffset, values.byteLength);
    let rgba;
    this.#withBytes(bytes, (pointer) => {
      this.#status(
        this.exports.minirt_render_block(block.x, block.y, block.width, block.height, first, end, pointer),
      );
      rgba = this.#result().slice();
      bytes.set(new Uint8Array(this.exports.memory.buffer, pointer, bytes.length));
    });
    return { sums: values, rgba };
  }

  /** The coarse preview, one pixel per block×block: RGBA bytes. */
  preview(block) {
    this.#status(this.exports.minirt_preview(block));
    return this.#result().slice();
  }

  /** The message of the panic that stopped the instance ("" if none). */
  panicMessage() {
    this.exports.minirt_panic_message();
    return decoder.decode(this.#result());
  }

  #readScene(text, read) {
    return this.#withBytes(encoder.encode(text), (pointer, length) => {
      this.#status(read(pointer, length));
      return JSON.parse(decoder.decode(this.#result()));
    });
  }

  /** Copies `bytes` into a fresh block of the module's memory for the call. */
  #withBytes(bytes, call) {
    const pointer = this.exports.minirt_alloc(bytes.length);
    try {
      new Uint8Array(this.exports.memory.buffer, pointer, bytes.length).set(bytes);
      return call(pointer, bytes.length);
    } finally {
      this.exports.minirt_free(pointer, bytes.length);
    }
  }

  /** The last answer, as a view of the module's memory (valid until the next call). */
  #result() {
    const pointer = this.exports.minirt_result_ptr();
    const length = this.exports.minirt_result_len();
    return new Uint8Array(this.exports.memory.buffer, pointer, length);
  }

  #status(status) {
    if (status === REFUSED) throw new EngineError(decoder.decode(this.#result()));
    return status === SCENE_OK;
  }
}
