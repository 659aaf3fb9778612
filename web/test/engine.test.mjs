// The wasm module loaded directly in Node, as the page's workers load it:
// the library's diagnostics (line, column, message, help, the editor's
// offsets), and renders driven by the page's own schedule compared byte for
// byte with `minirt render`.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { readFileSync } from 'node:fs';
import { Engine, EngineError } from '../src/engine.js';
import { Schedule } from '../src/schedule.js';
import { checkNative, decodePng, differingPixels, renderNative, wasmBytes } from './native.mjs';
import { repo } from './browser.mjs';

const engine = await Engine.create(wasmBytes());

/** Renders the loaded scene through `schedule`, its jobs taken in a shuffled order. */
function renderScheduled(width, height, samples, seed = 1) {
  const schedule = new Schedule(width, height, samples, 16);
  const rgb = Buffer.alloc(width * height * 3);
  let random = seed;
  while (!schedule.finished()) {
    const jobs = [];
    for (let job = schedule.next(); job; job = schedule.next()) jobs.push(job);
    while (jobs.length > 0) {
      random = (random * 1103515245 + 12345) % 2147483648;
      const [job] = jobs.splice(random % jobs.length, 1);
      const { sums, rgba } = engine.renderBlock(job.block, job.first, job.end, job.sums);
      schedule.complete(job.tile, job.end, sums);
      const { x, y, width: w, height: h } = job.block;
      for (let row = 0; row < h; row += 1) {
        for (let column = 0; column < w; column += 1) {
          const from = (row * w + column) * 4;
          const to = ((y + row) * width + x + column) * 3;
          rgb[to] = rgba[from];
          rgb[to + 1] = rgba[from + 1];
          rgb[to + 2] = rgba[from + 2];
        }
      }
    }
  }
  return rgb;
}

const BROKEN = [
  'A 0.2 255,255,255',
  'C 0,0,-5 0,0,1 60',
  '# é😀 a comment with non-ASCII characters',
  'sph 0,0,0 2 255,0,0',
  'sp 0, 0, 0 2 255,0,0',
  'L -3,3,-3 1.5',
  '',
].join('\n');

test('diagnostics carry the library line, column, message and help', () => {
  const report = engine.check(BROKEN);
  assert.equal(report.ok, false);
  assert.equal(report.scene, null);
  const summary = report.diagnostics.map((d) => [d.severity, d.kind, d.line, d.column]);
  assert.deepEqual(summary, [
    ['error', 'UnknownIdentifier', 4, 1],
    ['error', 'MalformedVector', 5, 4],
    ['error', 'OutOfRange', 6, 11],
  ]);
  const [unknown, vector, range] = report.diagnostics;
  assert.match(unknown.message, /unknown identifier `sph`/);
  assert.match(unknown.help, /did you mean `sp`\?/);
  assert.match(vector.message, /blank/);
  assert.match(range.message, /light.*1\.5/);
});

test('marker offsets are UTF-16 positions of the field in the text', () => {
  const report = engine.check(BROKEN);
  const slice = (d) => BROKEN.slice(d.from, d.to);
  assert.equal(slice(report.diagnostics[0]), 'sph');
  assert.equal(slice(report.diagnostics[2]), '1.5');
});

test('hover and completion come from the element docs, placed in UTF-16 units', () => {
  const text = '# 😀\nsp 0,0,0 2 255,0,0 shiny\nM shiny 255,255,255 0.5\n';
  const at = text.indexOf(' 2 ') + 1;
  const hover = engine.hover(text, at);
  assert.match(hover.markdown, /^\*\*sphere diameter — must be > 0\*\*/);
  assert.equal(text.slice(hover.from, hover.to), '2');
  assert.equal(engine.hover(text, 1), null, 'a comment has no docs');
  const material = engine.hover(text, text.indexOf('shiny'));
  assert.match(material.markdown, /defined on line 3/);
  const lines = engine.complete('s', 1);
  const sphere = lines.find((item) => item.label === 'sp');
  assert.equal(sphere.apply, 'sp 0,0,0 1 255,255,255');
  assert.deepEqual([sphere.from, sphere.to, sphere.kind], [0, 1, 'keyword']);
  const names = engine.complete(`${text}pl 0,0,0 0,1,0 9,9,9 `, text.length + 21);
  assert.deepEqual(names.map((item) => item.label), ['shiny']);
});

test('the listing is what `minirt check` prints', () => {
  const report = engine.check(BROKEN);
  const native = checkNative(BROKEN);
  assert.equal(native.status, 1);
  assert.ok(native.stderr.startsWith(`Error\n${report.text}`), `${native.stderr}\n---\n${report.text}`);
});

test('a good scene reports its size, samples and camera', () => {
  const report = engine.check('R 64 48\nA 0.2 255,255,255\nC 1,2,3 0,0,-1 70 9 2\nsp 0,0,-5 2 255,0,0\n');
  assert.equal(report.ok, true);
  assert.deepEqual(report.diagnostics, []);
  const { width, height, samples, bounces, camera } = report.scene;
  assert.deepEqual([width, height, samples, bounces], [64, 48, 9, 2]);
  assert.deepEqual(camera.position, [1, 2, 3]);
  assert.deepEqual(camera.direction, [0, 0, -1]);
  assert.equal(camera.fov, 70);
  assert.equal(camera.line, 3);
});

test('a missing texture is an error at the line that names it, until the file is given', () => {
  const text = 'A 0.2 255,255,255\nC 0,0,-5 0,0,1 60\nTF grid my_grid.png\nsp 0,0,0 2 255,255,255 m grid\nM m 255,255,255 0\n';
  engine.clearAssets();
  const missing = engine.check(text);
  assert.equal(missing.ok, false);
  assert.equal(missing.diagnostics[0].kind, 'Asset');
  assert.equal(missing.diagnostics[0].line, 3);
  engine.addAsset('my_grid.png', readFileSync(path.join(repo, 'scenes', 'textures', 'uv_grid.png')));
  assert.equal(engine.check(text).ok, true);
  engine.clearAssets();
});

test('a picture larger than the page renders is an error at the R line', () => {
  const report = engine.check('A 0.2 255,255,255\nC 0,0,-5 0,0,1 60\nR 8000 8000\nsp 0,0,0 1 9,9,9\n');
  assert.equal(report.ok, false);
  assert.equal(report.diagnostics[0].line, 3);
  assert.match(report.diagnostics[0].message, /at most/);
});

test('a render through the page schedule is the bytes of minirt render', () => {
  const text = [
    'R 70 45',
    'A 0.15 255,255,255',
    'C 0,1.5,6 0,-0.2,-1 60 6 3',
    'L -4,5,4 0.8 255,240,220',
    'L 4,3,2 0.4 160,180,255',
    'pl 0,-1,0 0,1,0 255,255,255 floor check',
    'sp -1,0,0 2 230,60,60 glossy',
    'sp 1.3,0,-1 2 220,220,220 mirror grid',
    'cy 2,-0.2,1 0,1,0 0.8 1.6 60,90,220',
    'co -2.2,1,1 0,-1,0 0.6 2 200,200,40',
    'tr -2,-1,2 -1,-1,3 -1.5,0.5,2.5 40,200,200',
    'M floor 255,255,255 0.1',
    'MA glossy 230,60,60 0 0.8 0.6 60',
    'M mirror 220,220,220 0.5',
    'TC check 255,255,255 40,40,40 1',
    'TF grid uv_grid.png',
    '',
  ].join('\n');
  const grid = path.join(repo, 'scenes', 'textures', 'uv_grid.png');
  engine.clearAssets();
  engine.addAsset('uv_grid.png', readFileSync(grid));
  const report = engine.load(text);
  assert.equal(report.ok, true, report.text);
  const native = renderNative(text, { files: { 'uv_grid.png': grid } });
  assert.deepEqual([native.width, native.height], [70, 45]);
  for (const seed of [1, 7]) {
    const rgb = renderScheduled(70, 45, 6, seed);
    assert.equal(differingPixels(rgb, native.rgb), 0, `seed ${seed}: pixels differ from minirt render`);
  }
  engine.clearAssets();
});

test('the example scenes render as minirt render renders them', () => {
  const folder = path.join(repo, 'scenes');
  const earth = readFileSync(path.join(folder, 'textures', 'earth.rt'), 'utf8');
  engine.clearAssets();
  for (const name of ['earth_day.jpg', 'earth_relief.jpg']) {
    engine.addAsset(name, readFileSync(path.join(folder, 'textures', name)));
  }
  // Smaller, with fewer samples, than the example itself (the same maths).
  const text = earth.replace(/^R .*$/m, 'R 120 84').replace(/ 40 16 3$/m, ' 40 3 3');
  assert.notEqual(text, earth);
  assert.equal(engine.load(text).ok, true);
  const files = Object.fromEntries(
    ['earth_day.jpg', 'earth_relief.jpg'].map((name) => [name, path.join(folder, 'textures', name)]),
  );
  const native = renderNative(text, { name: 'earth.rt', files });
  assert.equal(differingPixels(renderScheduled(120, 84, 3), native.rgb), 0);
  engine.clearAssets();
});

test('path mode renders as minirt render renders it, whether the scene or the page asks for it', () => {
  // The Cornell box of scenes/path, smaller and with fewer samples.
  const cornell = readFileSync(path.join(repo, 'scenes', 'path', 'cornell.rt'), 'utf8')
    .replace(/^R .*$/m, 'R 40 40')
    .replace(/^(C .*) 512 8$/m, '$1 6 4');
  assert.match(cornell, /^C .* 6 4$/m);
  engine.setMode('scene');
  const report = engine.load(cornell);
  assert.equal(report.ok, true, report.text);
  assert.equal(report.scene.mode, 'path');
  const native = renderNative(cornell);
  const scheduled = renderScheduled(40, 40, 6, 3);
  assert.equal(differingPixels(scheduled, native.rgb), 0, 'path mode: pixels differ from minirt render');
  // The page's switch over the scene's PT: classic, as --mode classic.
  engine.setMode('classic');
  assert.equal(differingPixels(renderScheduled(40, 40, 6), renderNative(cornell, { args: ['--mode', 'classic'] }).rgb), 0);
  assert.ok(differingPixels(renderScheduled(40, 40, 6), scheduled) > 100, 'the mode did change the picture');
  // A classic scene in path mode, as --mode path; the switch holds over loads.
  const classic = 'R 32 24\nA 0.2 255,255,255\nC 0,0,-5 0,0,1 60 4 2\nL 0,3,-3 0.8\nsp 0,0,0 2 255,0,0\npl 0,-1,0 0,1,0 200,200,200\n';
  engine.setMode('path');
  assert.equal(engine.load(classic).scene.mode, 'classic');
  const pathNative = renderNative(classic, { args: ['--mode', 'path'] });
  assert.equal(differingPixels(renderScheduled(32, 24, 4), pathNative.rgb), 0);
  const onePass = renderNative(classic, { args: ['--mode', 'path', '--samples', '1'] });
  assert.deepEqual(engine.preview(1), new Uint8Array(rgbaOf(onePass.rgb)), 'the preview is path mode, sRGB-encoded, too');
  assert.throws(() => engine.setMode('fast'), /not one of scene, classic, path/);
  engine.setMode('scene');
});

test('the coarse preview has one pixel per 8x8 block', () => {
  engine.load('R 20 10\nA 0.2 255,255,255\nC 0,0,-5 0,0,1 60 1\nL 0,3,-3 0.8\nsp 0,0,0 2 255,0,0\n');
  assert.equal(engine.preview(8).length, 3 * 2 * 4);
});

test('calls outside the picture or with a bad camera are refused with a message, not a trap', () => {
  engine.load('R 20 10\nA 0.2 255,255,255\nC 0,0,-5 0,0,1 60 2\nsp 0,0,0 2 255,0,0\n');
  assert.throws(() => engine.renderBlock({ x: 16, y: 0, width: 8, height: 4 }, 0, 1, null), EngineError);
  assert.throws(() => engine.renderBlock({ x: 0, y: 0, width: 4, height: 4 }, 1, 3, null), /samples 1\.\.3/);
  assert.throws(() => engine.setCamera([0, 0, 0], [0, 0, 0]), /non-zero direction/);
  // Still alive and right after the refusals.
  const { rgba } = engine.renderBlock({ x: 0, y: 0, width: 4, height: 4 }, 0, 2, null);
  assert.equal(rgba.length, 64);
});

test('a moved camera renders what that camera line renders', () => {
  const scene = (camera) => `R 32 24\nA 0.2 255,255,255\n${camera}\nL 0,3,-3 0.8\nsp 0,0,0 2 255,0,0\npl 0,-1,0 0,1,0 200,200,200\n`;
  engine.load(scene('C 0,0,-5 0,0,1 60 1'));
  engine.setCamera([1, 2, -4], [-0.2, -0.4, 0.8]);
  const moved = renderScheduled(32, 24, 1);
  const direction = [-0.2, -0.4, 0.8].map((v) => v / Math.hypot(-0.2, -0.4, 0.8));
  const native = renderNative(scene(`C 1,2,-4 ${direction.join(',')} 60 1`));
  assert.ok(differingPixels(moved, native.rgb) <= 2, 'the moved camera matches its C line (to its rounding)');
  assert.ok(differingPixels(moved, renderNative(scene('C 0,0,-5 0,0,1 60 1')).rgb) > 50, 'the camera did move');
});

/** RGB bytes with an opaque alpha added, as the canvas takes them. */
function rgbaOf(rgb) {
  const rgba = Buffer.alloc((rgb.length / 3) * 4, 255);
  for (let pixel = 0; pixel < rgb.length / 3; pixel += 1) rgb.copy(rgba, pixel * 4, pixel * 3, pixel * 3 + 3);
  return rgba;
}

test('PNG decoding of the native output keeps 8-bit RGB', () => {
  const { width, height, rgb } = decodePng(readFileSync(path.join(repo, 'scenes', 'textures', 'uv_grid.png')));
  assert.equal(rgb.length, width * height * 3);
});
