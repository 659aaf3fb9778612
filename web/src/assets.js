// The files scenes may name (`TF`, `B`, and OBJ models for `mesh`), held in
// memory under their file names: every texture of the example scenes
// (bundled into dist/scenes/ at build time), and the files the author adds
// by drag-and-drop or the file button, which win over an example's file of
// the same name. The library's MemoryLoader finds `textures/earth.png` in a
// scene under the name `earth.png`.

export class AssetStore {
  /** A store holding the examples' files (a Map from name to ArrayBuffer). */
  constructor(exampleFiles) {
    this.examples = exampleFiles;
    this.added = new Map();
  }

  /** Adds (or replaces) an author's file. */
  add(name, bytes) {
    this.added.set(name, bytes);
  }

  /** The author's files, as [name, size in bytes]. */
  addedFiles() {
    return [...this.added].map(([name, bytes]) => [name, bytes.byteLength]);
  }

  /** Every file, [[name, ArrayBuffer]], the author's last so they win. */
  all() {
    return [...this.examples, ...this.added];
  }
}

/** The example scenes and their files, from the manifest build.mjs wrote. */
export async function loadExamples(manifestUrl) {
  const manifest = await (await fetch(manifestUrl)).json();
  const base = new URL(manifestUrl, location.href);
  const files = new Map();
  await Promise.all(
    manifest.files.map(async (path) => {
      const response = await fetch(new URL(path, base));
      files.set(path.split('/').pop(), await response.arrayBuffer());
    }),
  );
  return { scenes: manifest.scenes, files, base };
}

/** The text of an example scene. */
export async function exampleText(examples, scene) {
  return (await fetch(new URL(scene.path, examples.base))).text();
}
