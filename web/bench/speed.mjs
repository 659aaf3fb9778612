// The playground's speed against the command, in one run (issue 14, item
// 5): the typical scene of scripts/bench_vs_povray.py at 960×540, 1 sample,
// rendered by `minirt render --threads 2` and by the page in headless
// Chromium with 2 workers, alternately, RUNS times each; prints the median
// wall times and the load average. The page's time is its own measure from
// the render request to the last tile painted (workers loading the scene,
// the coarse preview and the pass); "cold" is the first render after
// opening the page (workers started and the module instantiated too),
// "warm" a second render of the same scene (the Render button).
// With a SCENE (an example under scenes/, whose textures the page serves),
// that scene instead, as written.
// Usage: node web/bench/speed.mjs PATH/TO/minirt [RUNS] [SCENE.rt]   (after scripts/build-web.sh)

import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { launch, openPage, repo, serve, waitForStatus } from '../test/browser.mjs';
import { hashOf } from '../src/share.js';

const [cli, runsText = '5', sceneFile] = process.argv.slice(2);
if (!cli) {
  console.error('usage: node web/bench/speed.mjs PATH/TO/minirt [RUNS] [SCENE.rt]');
  process.exit(2);
}
const runs = Number(runsText);
const typical = execFileSync('python3', ['-c', 'import bench_vs_povray as b; print(b.typical_scene(1), end="")'], {
  cwd: path.join(repo, 'scripts'),
}).toString();
const work = mkdtempSync(path.join(os.tmpdir(), 'minirt-speed-'));
const scene = sceneFile ? readFileSync(sceneFile, 'utf8') : `R 960 540\n${typical}`;
// An example renders where it lies (its textures beside it).
const file = sceneFile ? path.resolve(sceneFile) : path.join(work, 'typical.rt');
if (!sceneFile) writeFileSync(file, scene);

const median = (values) => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)];
const server = await serve();
const browser = await launch();
const native = [];
const cold = [];
const warm = [];
try {
  for (let run = 0; run < runs; run += 1) {
    const started = performance.now();
    execFileSync(cli, ['render', file, '-o', path.join(work, 'out.png'), '--threads', '2', '--quiet']);
    native.push(performance.now() - started);

    const page = await openPage(browser.context, `${server.url}?workers=2${hashOf(scene)}`);
    await waitForStatus(page, 'done', 600_000);
    cold.push(Number(await page.evaluate(() => document.body.dataset.renderMs)));
    await page.evaluate(() => {
      delete document.body.dataset.renderMs;
      document.getElementById('render').click();
    });
    await page.waitForFunction(() => document.body.dataset.status === 'done' && document.body.dataset.renderMs, null, {
      timeout: 600_000,
    });
    warm.push(Number(await page.evaluate(() => document.body.dataset.renderMs)));
    if (page.problems.length) throw new Error(page.problems.join('\n'));
    await page.close();
  }
} finally {
  await browser.close();
  server.stop();
}
const format = (values) => `${median(values).toFixed(0)} ms (runs: ${values.map((v) => v.toFixed(0)).join(', ')})`;
console.log(`load average: ${os.loadavg().map((v) => v.toFixed(2)).join(' ')}`);
console.log(`minirt render --threads 2: ${format(native)}`);
console.log(`page, 2 workers, cold:     ${format(cold)}`);
console.log(`page, 2 workers, warm:     ${format(warm)}`);
console.log(`ratio warm/native: ${(median(warm) / median(native)).toFixed(2)}, cold/native: ${(median(cold) / median(native)).toFixed(2)}`);
readFileSync(file); // the scene stays in the temporary folder for a look
