// The page's pure modules: the status line, the progressive schedule, the camera moves and
// its `C` line (read back by the library), the share link's encoding, and
// the `.rt` highlighter's token kinds.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { MAX_STEP, Schedule, nextEnd } from '../src/schedule.js';
import { cLine, dolly, look, number, orbit, pivot } from '../src/camera.js';
import { decodeScene, encodeScene, hashOf, sceneFromHash } from '../src/share.js';
import { Engine } from '../src/engine.js';
import { parseInline, parseMarkdown } from '../src/markdown.js';
import { formatProgress } from '../src/progress.js';
import { wasmBytes } from './native.mjs';

test('the status line names path mode, and only path mode', () => {
  const done = { state: 'done', samplesDone: 4, samples: 4, elapsed: 1234 };
  assert.equal(formatProgress({ ...done, mode: 'path' }, { ok: true }), 'Done: 4/4 samples (path mode) in 1.2 s');
  assert.equal(formatProgress({ ...done, mode: 'classic' }, { ok: true }), 'Done: 4/4 samples in 1.2 s');
});

test('sample ranges double up to MAX_STEP and end at the total', () => {
  const ends = [];
  for (let done = 0; done < 100; done = nextEnd(done, 100)) ends.push(nextEnd(done, 100));
  assert.deepEqual(ends.slice(0, 6), [1, 2, 4, 8, 16, 32]);
  assert.equal(ends.at(-1), 100);
  for (let i = 1; i < ends.length; i += 1) assert.ok(ends[i] - ends[i - 1] <= MAX_STEP);
  assert.equal(nextEnd(0, 1), 1);
});

test('the schedule covers the picture once and hands out the least-sampled tile first', () => {
  const schedule = new Schedule(130, 70, 3, 64);
  assert.equal(schedule.tiles.length, 3 * 2);
  const covered = schedule.tiles.reduce((sum, tile) => sum + tile.block.width * tile.block.height, 0);
  assert.equal(covered, 130 * 70);
  const first = schedule.next();
  assert.deepEqual([first.tile, first.first, first.end, first.sums], [0, 0, 1, null]);
  schedule.complete(first.tile, first.end, new Float32Array(3));
  // Tile 0 now has a sample more than the others: they come first.
  const order = [];
  for (let job = schedule.next(); job; job = schedule.next()) order.push(job.tile);
  assert.deepEqual(order, [1, 2, 3, 4, 5, 0]);
  assert.equal(schedule.samplesDone(), 0);
  assert.equal(schedule.finished(), false);
});

test('an abandoned tile starts again from zero', () => {
  const schedule = new Schedule(10, 10, 2, 64);
  const job = schedule.next();
  schedule.complete(job.tile, job.end, new Float32Array(300));
  const again = schedule.next();
  assert.equal(again.first, 1);
  schedule.abandon(again.tile);
  assert.deepEqual([schedule.next().first, schedule.tiles[0].sums], [0, null]);
});

const camera = { position: [0, 2, 10], direction: [0, 0, -1], fov: 60 };
const close = (a, b) => a.every((value, i) => Math.abs(value - b[i]) < 1e-9);
const distance = (a, b) => Math.hypot(...a.map((value, i) => value - b[i]));

test('orbiting keeps the distance to the pivot and keeps facing it', () => {
  const center = pivot(camera);
  assert.ok(close(center, [0, 2, 0]));
  const moved = orbit(camera, center, 90, 0);
  assert.ok(Math.abs(distance(moved.position, center) - 10) < 1e-9);
  const facing = moved.position.map((value, i) => (center[i] - value) / 10);
  assert.ok(close(facing, moved.direction));
  assert.ok(Math.abs(moved.position[1] - 2) < 1e-9, 'a yaw keeps the height');
  const high = orbit(camera, center, 0, 500);
  assert.ok(high.direction[1] > -1 && high.direction[1] < -0.99, 'pitch stops short of the pole');
});

test('looking turns in place and dolly moves along the view', () => {
  const turned = look(camera, 90, 0);
  assert.ok(close(turned.position, camera.position));
  assert.ok(close(turned.direction, [1, 0, 0]), `${turned.direction}`);
  assert.ok(close(dolly(camera, 3).position, [0, 2, 7]));
  assert.ok(close(pivot({ ...camera, direction: [0, 0, 1] }), [0, 2, 20]), 'origin behind: 10 ahead');
});

test('the C line keeps the optional fields and the library reads it back', async () => {
  assert.equal(number(-0.0000001), '0');
  assert.equal(number(1.5), '1.5');
  assert.equal(number(-2), '-2');
  const moved = orbit(camera, pivot(camera), 33, 12);
  const line = cLine(moved, { samples: 4, bounces: null, threads: null });
  assert.match(line, /^C -?[\d.]+,-?[\d.]+,-?[\d.]+ -?[\d.]+,-?[\d.]+,-?[\d.]+ 60 4$/);
  assert.equal(cLine(camera, { samples: null, bounces: 2, threads: null }), 'C 0,2,10 0,0,-1 60 100 2');
  const engine = await Engine.create(wasmBytes());
  const report = engine.check(`A 0.2 255,255,255\n${line}\nsp 0,0,0 1 255,0,0\n`);
  assert.equal(report.ok, true, report.text);
  assert.ok(distance(report.scene.camera.position, moved.position) < 1e-5);
  assert.ok(distance(report.scene.camera.direction, moved.direction) < 1e-5);
});

test('scenes survive the share link, whatever their characters', () => {
  const text = 'sp 0,0,0 2 255,0,0 # é 😀 ~?&=+/\n'.repeat(2000);
  const encoded = encodeScene(text);
  assert.match(encoded, /^[A-Za-z0-9_-]+$/);
  assert.equal(decodeScene(encoded), text);
  assert.equal(sceneFromHash(hashOf(text)), text);
  assert.equal(sceneFromHash('#other=1&scene=' + encodeScene('A')), 'A');
  assert.equal(sceneFromHash('#nothing'), null);
  assert.equal(decodeScene('//not base64'), null);
});

test('the docs Markdown becomes paragraphs, lists, code blocks, code and bold', () => {
  const blocks = parseMarkdown('**`sp`** — sphere\n\nA sphere.\n\n```\nsp center diameter\n```\n\n- `center` — V3\n- `diameter` — Number\n\nExample: `sp 0,0,0 1 9,9,9`');
  assert.deepEqual(blocks.map((b) => b.type), ['p', 'p', 'pre', 'ul', 'p']);
  assert.deepEqual(blocks[0].lines[0], [
    { text: 'sp', bold: true, code: true },
    { text: ' — sphere', bold: false },
  ]);
  assert.equal(blocks[2].text, 'sp center diameter');
  assert.equal(blocks[3].items.length, 2);
  assert.deepEqual(parseInline('a `b'), [{ text: 'a `b', bold: false }], 'an unclosed tick stays text');
});
