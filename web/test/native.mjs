// The native side of the comparisons: the `minirt` command (MINIRT_CLI, or
// built here with cargo when unset), a scene rendered by it and its PNG
// decoded (pngjs), and the wasm module the page serves (web/dist, built by
// scripts/build-web.sh).

import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, writeFileSync, copyFileSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { PNG } from 'pngjs';
import { repo } from './browser.mjs';

let cli = process.env.MINIRT_CLI;

/** The `minirt` command: MINIRT_CLI, or `cargo build --release -p minirt-cli`'s. */
export function minirtCli() {
  if (cli) return cli;
  execFileSync('cargo', ['build', '--release', '-p', 'minirt-cli'], { cwd: repo, stdio: 'inherit' });
  const metadata = JSON.parse(execFileSync('cargo', ['metadata', '--format-version', '1', '--no-deps'], { cwd: repo }));
  cli = path.join(metadata.target_directory, 'release', 'minirt');
  return cli;
}

/** The wasm module built into web/dist (fails with what to run when it is missing). */
export function wasmBytes() {
  const file = path.join(repo, 'web', 'dist', 'minirt_web.wasm');
  if (!existsSync(file)) throw new Error(`${file} is missing: run scripts/build-web.sh first`);
  return readFileSync(file);
}

/**
 * `minirt render` of scene `text` (written as `name` in a fresh folder with
 * `files`, {name: path}, the command given `args` too): its pixels as
 * {width, height, rgb}.
 */
export function renderNative(text, { name = 'scene.rt', files = {}, args = [] } = {}) {
  const folder = mkdtempSync(path.join(os.tmpdir(), 'minirt-native-'));
  const scene = path.join(folder, name);
  writeFileSync(scene, text);
  for (const [fileName, source] of Object.entries(files)) copyFileSync(source, path.join(folder, fileName));
  const output = path.join(folder, 'out.png');
  execFileSync(minirtCli(), ['render', scene, '-o', output, '--quiet', ...args]);
  return decodePng(readFileSync(output));
}

/** `minirt check` of scene `text` named `name`, run in its folder: {status, stderr}. */
export function checkNative(text, name = 'scene.rt') {
  const folder = mkdtempSync(path.join(os.tmpdir(), 'minirt-check-'));
  writeFileSync(path.join(folder, name), text);
  try {
    execFileSync(minirtCli(), ['check', name], { cwd: folder, stdio: 'pipe', env: { ...process.env, NO_COLOR: '1' } });
    return { status: 0, stderr: '' };
  } catch (error) {
    return { status: error.status, stderr: error.stderr.toString() };
  }
}

/** A PNG's pixels as RGB bytes. */
export function decodePng(bytes) {
  const png = PNG.sync.read(bytes, { skipRescale: true });
  const rgb = Buffer.alloc(png.width * png.height * 3);
  for (let i = 0, j = 0; i < png.data.length; i += 4, j += 3) png.data.copy(rgb, j, i, i + 3);
  return { width: png.width, height: png.height, rgb };
}

/** How many pixels of two RGB pictures of one size differ. */
export function differingPixels(a, b) {
  let count = 0;
  for (let i = 0; i < a.length; i += 3) {
    if (a[i] !== b[i] || a[i + 1] !== b[i + 1] || a[i + 2] !== b[i + 2]) count += 1;
  }
  return count;
}
