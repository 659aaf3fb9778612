// Builds the static playground into web/dist/: the page and its styles, the
// bundles of main.js and the two workers (CodeMirror included, from the npm
// packages pinned in package-lock.json), the wasm module built by
// scripts/build-web.sh, and the example scenes of scenes/ with their files
// plus a manifest (scenes/index.json) the page's picker reads.
// Usage: node build.mjs PATH/TO/minirt_web.wasm

import { build } from 'esbuild';
import { copyFile, mkdir, readdir, readFile, rm, writeFile } from 'node:fs/promises';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const dist = path.join(here, 'dist');
const scenes = path.join(here, '..', 'scenes');
const wasm = process.argv[2];
if (!wasm) {
  console.error('usage: node build.mjs PATH/TO/minirt_web.wasm');
  process.exit(2);
}

await rm(dist, { recursive: true, force: true });
await mkdir(dist, { recursive: true });
await build({
  entryPoints: ['main.js', 'render-worker.js', 'check-worker.js'].map((file) => path.join(here, 'src', file)),
  outdir: dist,
  bundle: true,
  format: 'esm',
  minify: true,
  sourcemap: true,
  target: 'es2022',
  logLevel: 'warning',
});
for (const file of ['index.html', 'style.css']) await copyFile(path.join(here, file), path.join(dist, file));
await copyFile(wasm, path.join(dist, 'minirt_web.wasm'));

// The examples: every file under scenes/ (but its README), and the manifest.
const manifest = { scenes: [], files: [] };
async function copyScenes(folder) {
  for (const entry of (await readdir(folder, { withFileTypes: true })).sort((a, b) => a.name.localeCompare(b.name))) {
    const source = path.join(folder, entry.name);
    const relative = path.relative(scenes, source).split(path.sep).join('/');
    if (entry.isDirectory()) {
      await copyScenes(source);
      continue;
    }
    if (entry.name === 'README.md') continue;
    await mkdir(path.join(dist, 'scenes', path.dirname(relative)), { recursive: true });
    await copyFile(source, path.join(dist, 'scenes', relative));
    if (entry.name.endsWith('.rt')) {
      const firstLine = (await readFile(source, 'utf8')).split('\n')[0];
      const title = firstLine.startsWith('#') ? firstLine.replace(/^#\s*/, '') : entry.name;
      manifest.scenes.push({ file: entry.name, path: relative, title });
    } else {
      manifest.files.push(relative);
    }
  }
}
await copyScenes(scenes);
await writeFile(path.join(dist, 'scenes', 'index.json'), JSON.stringify(manifest, null, 2));
console.log(`web/dist: ${manifest.scenes.length} example scenes, ${manifest.files.length} files`);
