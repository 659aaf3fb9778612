// The page in real headless Chromium (Debian's, through playwright-core),
// served by scripts/serve-web.sh from web/dist: a scene from the link
// renders to the bytes of `minirt render` (and downloads as them), in
// either mode of the mode switch; an error is marked on its line
// with the library's message and the picture stays; a texture and an OBJ
// model come in through the file input; Stop stops; an example renders with its
// textures; the mouse and the keys move the camera, which is copied as a
// `C` line; the share link carries the scene; and no page logs a console
// error. A screenshot is left for a person to look at.

import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { canvasPixels, launch, openPage, repo, serve, waitForStatus } from './browser.mjs';
import { decodePng, differingPixels, renderNative, wasmBytes } from './native.mjs';
import { Engine } from '../src/engine.js';
import { hashOf, sceneFromHash } from '../src/share.js';

const SMALL = [
  'R 160 100',
  'A 0.15 255,255,255',
  'C 0,1.2,6 0,-0.15,-1 60 4 3',
  'L -4,5,4 0.8 255,240,220',
  'L 4,3,2 0.4 160,180,255',
  'pl 0,-1,0 0,1,0 255,255,255 floor check',
  'sp -1,0,0 2 230,60,60 glossy',
  'sp 1.3,0,-1 2 220,220,220 mirror',
  'M floor 255,255,255 0.1',
  'MA glossy 230,60,60 0 0.8 0.6 60',
  'M mirror 220,220,220 0.5',
  'TC check 255,255,255 40,40,40 1',
  '',
].join('\n');
const GRID = path.join(repo, 'scenes', 'textures', 'uv_grid.png');

let server;
let browser;
let engine;
before(async () => {
  engine = await Engine.create(wasmBytes());
  server = await serve();
  browser = await launch();
});
after(async () => {
  await browser?.close();
  server?.stop();
});

/** Opens the page on `text` with two workers and waits for `status`. */
async function open(text, status = 'done') {
  const page = await openPage(browser.context, `${server.url}index.html?workers=2${hashOf(text)}`);
  await waitForStatus(page, status);
  return page;
}

function assertNoProblems(page) {
  assert.deepEqual(page.problems, [], 'the page logged errors');
}

/** The editor's text as CodeMirror shows it. */
async function editorText(page) {
  return page.evaluate(() => [...document.querySelectorAll('.cm-content .cm-line')].map((l) => l.textContent).join('\n'));
}

test('a scene in the link renders to the bytes of minirt render', async () => {
  const page = await open(SMALL);
  const shown = await canvasPixels(page);
  const native = renderNative(SMALL);
  assert.deepEqual([shown.width, shown.height], [native.width, native.height]);
  assert.equal(differingPixels(shown.rgb, native.rgb), 0, 'the canvas differs from minirt render');
  assert.match(await page.textContent('#progress'), /Done: 4\/4 samples in \d+\.\d s/);
  const [png] = await Promise.all([page.waitForEvent('download'), page.click('#download-png')]);
  const downloaded = decodePng(readFileSync(await png.path()));
  assert.equal(differingPixels(downloaded.rgb, native.rgb), 0, 'the downloaded PNG differs from minirt render');
  const [rt] = await Promise.all([page.waitForEvent('download'), page.click('#download-rt')]);
  assert.equal(rt.suggestedFilename(), 'scene.rt');
  assert.equal(readFileSync(await rt.path(), 'utf8'), SMALL);
  assertNoProblems(page);
  await page.close();
});

test('the mode switch renders path mode as minirt render --mode path does, and back', async () => {
  const page = await open(SMALL);
  await page.selectOption('#mode', 'path');
  await page.waitForFunction(() => /Done: 4\/4 samples \(path mode\)/.test(document.getElementById('progress').textContent));
  await waitForStatus(page, 'done');
  const path = await canvasPixels(page);
  assert.equal(differingPixels(path.rgb, renderNative(SMALL, { args: ['--mode', 'path'] }).rgb), 0, 'path mode differs from minirt render --mode path');
  await page.selectOption('#mode', 'classic');
  await page.waitForFunction(() => /Done: 4\/4 samples in/.test(document.getElementById('progress').textContent));
  await waitForStatus(page, 'done');
  assert.equal(differingPixels((await canvasPixels(page)).rgb, renderNative(SMALL).rgb), 0, 'classic again differs from minirt render');
  assertNoProblems(page);
  await page.close();
});

test('an error is marked on its line with the library message, and the last picture stays', async () => {
  const page = await open(SMALL);
  const before = await canvasPixels(page);
  await page.locator('.cm-content .cm-line').nth(6).click();
  await page.keyboard.press('End');
  await page.keyboard.type(' 9,9,9');
  await waitForStatus(page, 'error');
  const text = await editorText(page);
  const report = engine.check(text.endsWith('\n') ? text : `${text}\n`);
  assert.equal(report.ok, false);
  const [expected] = report.diagnostics;
  assert.equal(expected.line, 7);
  const markedLine = await page.evaluate(() => {
    const mark = document.querySelector('.cm-lintRange-error');
    return [...document.querySelectorAll('.cm-content .cm-line')].indexOf(mark?.closest('.cm-line')) + 1;
  });
  assert.equal(markedLine, 7, 'the marker is on line 7');
  await page.hover('.cm-lintRange-error');
  const tooltip = await page.locator('.cm-tooltip-lint').textContent({ timeout: 10_000 });
  assert.ok(tooltip.includes(expected.message), `${tooltip} should say ${expected.message}`);
  if (expected.help) assert.ok(tooltip.includes(expected.help));
  assert.ok((await page.textContent('#problems')).includes(`scene.rt:7:${expected.column}: error: ${expected.message}`));
  const after = await canvasPixels(page);
  assert.equal(differingPixels(before.rgb, after.rgb), 0, 'the last good picture stays');
  // Undoing the typo renders again.
  await page.keyboard.press('Control+z');
  await waitForStatus(page, 'done');
  assertNoProblems(page);
  await page.close();
});

test('hovering a field shows its docs and typing a line start offers the identifiers', async () => {
  const page = await open(SMALL);
  // The middle of the diameter field of line 7 (`sp -1,0,0 2 …`), found by a DOM range.
  const spot = await page.evaluate(() => {
    const line = document.querySelectorAll('.cm-content .cm-line')[6];
    const target = line.textContent.indexOf(' 2 ') + 1;
    const walker = document.createTreeWalker(line, NodeFilter.SHOW_TEXT);
    let seen = 0;
    for (let node = walker.nextNode(); node; node = walker.nextNode()) {
      if (target >= seen && target < seen + node.textContent.length) {
        const range = document.createRange();
        range.setStart(node, target - seen);
        range.setEnd(node, target - seen + 1);
        const box = range.getBoundingClientRect();
        return { x: box.x + box.width / 2, y: box.y + box.height / 2 };
      }
      seen += node.textContent.length;
    }
    return null;
  });
  assert.ok(spot, 'the diameter field is on line 7');
  await page.mouse.move(spot.x, spot.y);
  const tooltip = page.locator('.cm-tooltip-hover .rt-docs');
  await tooltip.waitFor({ timeout: 10_000 });
  assert.match(await tooltip.textContent(), /^sphere diameter — must be > 0/);
  const screenshot = path.join(process.env.MINIRT_WEB_SCREENSHOTS ?? os.tmpdir(), 'minirt-playground-hover.png');
  await page.screenshot({ path: screenshot });
  console.log(`screenshot of the hover: ${screenshot}`);
  await page.mouse.move(0, 0);
  await page.locator('.cm-content .cm-line').nth(12).click();
  await page.keyboard.press('End');
  await page.keyboard.type('\nc');
  const option = page.locator('.cm-tooltip-autocomplete li', { hasText: 'cy' });
  await option.first().waitFor({ timeout: 10_000 });
  await page.keyboard.type('y');
  await page.locator('.cm-tooltip-autocomplete li[aria-selected="true"]', { hasText: 'cy' }).waitFor({ timeout: 10_000 });
  await page.keyboard.press('Enter');
  assert.ok((await editorText(page)).includes('cy 0,0,0 0,1,0 1 2 255,255,255'), await editorText(page));
  await waitForStatus(page, 'done');
  assertNoProblems(page);
  await page.close();
});

test('a texture added through the file input is used under its name', async () => {
  const scene = SMALL.replace('sp 1.3,0,-1 2 220,220,220 mirror', 'sp 1.3,0,-1 2 220,220,220 mirror grid') + 'TF grid my_grid.png\n';
  const page = await open(scene, 'error');
  assert.match(await page.textContent('#problems'), /my_grid\.png/);
  await page.setInputFiles('#files', { name: 'my_grid.png', mimeType: 'image/png', buffer: readFileSync(GRID) });
  await waitForStatus(page, 'done');
  const shown = await canvasPixels(page);
  const native = renderNative(scene, { files: { 'my_grid.png': GRID } });
  assert.equal(differingPixels(shown.rgb, native.rgb), 0, 'the textured picture differs from minirt render');
  assert.match(await page.textContent('#files-list'), /my_grid\.png/);
  assertNoProblems(page);
  await page.close();
});

test('an OBJ model dropped in through the file input is read under its name', async () => {
  const cube = [
    'v -1 -1 -1', 'v 1 -1 -1', 'v 1 1 -1', 'v -1 1 -1', 'v -1 -1 1', 'v 1 -1 1', 'v 1 1 1', 'v -1 1 1',
    'f 1 2 3 4', 'f 5 8 7 6', 'f 1 5 6 2', 'f 2 6 7 3', 'f 3 7 8 4', 'f 4 8 5 1', '',
  ].join('\n');
  const scene = `${SMALL}mesh my_cube.obj 0,0.3,1 0.3,1,0.2 0.5 60,200,90\n`;
  const page = await open(scene, 'error');
  assert.match(await page.textContent('#problems'), /my_cube\.obj/);
  await page.setInputFiles('#files', { name: 'my_cube.obj', mimeType: 'text/plain', buffer: Buffer.from(cube) });
  await waitForStatus(page, 'done');
  const folder = mkdtempSync(path.join(os.tmpdir(), 'minirt-obj-'));
  writeFileSync(path.join(folder, 'my_cube.obj'), cube);
  const native = renderNative(scene, { files: { 'my_cube.obj': path.join(folder, 'my_cube.obj') } });
  assert.equal(differingPixels((await canvasPixels(page)).rgb, native.rgb), 0, 'the mesh differs from minirt render');
  assertNoProblems(page);
  await page.close();
});

test('Stop terminates the render and the picture stops changing', async () => {
  const heavy = SMALL.replace('R 160 100', 'R 480 300').replace(' 60 4 3', ' 60 1024 3');
  const page = await open(heavy, 'rendering');
  await page.waitForFunction(() => /Rendering: [1-9]\d*\/1024/.test(document.getElementById('progress').textContent));
  await page.click('#stop');
  await waitForStatus(page, 'done');
  assert.equal(await page.evaluate(() => document.body.dataset.stopped), 'true');
  assert.match(await page.textContent('#progress'), /Stopped at \d+\/1024 samples/);
  const stopped = await canvasPixels(page);
  await page.waitForTimeout(800);
  const later = await canvasPixels(page);
  assert.equal(differingPixels(stopped.rgb, later.rgb), 0, 'nothing is painted after Stop');
  // Render starts new workers and goes on.
  await page.click('#render');
  await page.waitForFunction(() => /Rendering: [1-9]\d*\/1024/.test(document.getElementById('progress').textContent));
  await page.click('#stop');
  assertNoProblems(page);
  await page.close();
});

test('an example from the picker renders with its textures, as minirt render renders it', async () => {
  const page = await open(SMALL);
  const index = await page.evaluate(() =>
    [...document.querySelectorAll('#examples option')].find((o) => o.textContent === 'textures/earth.rt')?.value,
  );
  assert.ok(index, 'the picker lists textures/earth.rt');
  await page.selectOption('#examples', index);
  await page.waitForFunction(() => document.getElementById('view').width === 1000);
  await waitForStatus(page, 'done');
  const shown = await canvasPixels(page);
  const folder = path.join(repo, 'scenes', 'textures');
  const native = renderNative(readFileSync(path.join(folder, 'earth.rt'), 'utf8'), {
    name: 'earth.rt',
    files: Object.fromEntries(['earth_day.jpg', 'earth_relief.jpg'].map((n) => [n, path.join(folder, n)])),
  });
  assert.equal(differingPixels(shown.rgb, native.rgb), 0, 'earth.rt differs from minirt render');
  const screenshot = path.join(process.env.MINIRT_WEB_SCREENSHOTS ?? os.tmpdir(), 'minirt-playground.png');
  await page.screenshot({ path: screenshot });
  console.log(`screenshot of the playground: ${screenshot}`);
  assertNoProblems(page);
  await page.close();
});

test('the mouse and the keys move the camera, which is copied as a C line', async () => {
  const page = await open(SMALL);
  const start = await canvasPixels(page);
  const box = await page.locator('#view').boundingBox();
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2 + 60, box.y + box.height / 2 + 10, { steps: 6 });
  await page.mouse.up();
  await waitForStatus(page, 'done');
  const orbited = await canvasPixels(page);
  assert.ok(differingPixels(start.rgb, orbited.rgb) > 1000, 'dragging moved the camera');

  await page.click('#copy-camera');
  const line = (await page.textContent('#message')).match(/C \S+ \S+ 60 4 3/)?.[0];
  assert.ok(line, 'the message shows the camera as a C line');
  const moved = renderNative(SMALL.replace(/^C .*$/m, line));
  const changed = differingPixels(orbited.rgb, moved.rgb);
  assert.ok(changed <= 160, `the C line renders the moved picture (to its six decimals): ${changed} pixels differ`);

  await page.focus('#view');
  await page.keyboard.press('ArrowUp');
  await waitForStatus(page, 'done');
  assert.ok(differingPixels(orbited.rgb, (await canvasPixels(page)).rgb) > 1000, 'a key moved the camera');
  await page.click('#reset-camera');
  await waitForStatus(page, 'done');
  assert.equal(differingPixels(start.rgb, (await canvasPixels(page)).rgb), 0, 'reset brings the scene camera back');
  assertNoProblems(page);
  await page.close();
});

test('the share link and the autosave carry the scene', async () => {
  const page = await open(SMALL);
  await page.locator('.cm-content .cm-line').nth(0).click();
  await page.keyboard.press('Home');
  await page.keyboard.type('# shared\n');
  await waitForStatus(page, 'done');
  await page.click('#share');
  const hash = await page.evaluate(() => location.hash);
  const text = await editorText(page);
  assert.equal(sceneFromHash(hash), text);
  assert.ok(text.startsWith('# shared\nR 160 100'));
  // Without a link, the page opens on the autosaved text.
  const plain = await openPage(browser.context, `${server.url}index.html?workers=2`);
  await waitForStatus(plain, 'done');
  assert.equal(await editorText(plain), text);
  assertNoProblems(page);
  assertNoProblems(plain);
  await plain.close();
  await page.close();
});
