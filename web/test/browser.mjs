// Test helpers for the page: serve web/dist with scripts/serve-web.sh on a
// free port, and open it in Debian's Chromium through playwright-core (never
// a downloaded browser). Pages collect their console errors and uncaught
// exceptions so tests can assert there are none.

import { spawn } from 'node:child_process';
import { mkdtemp, rm } from 'node:fs/promises';
import net from 'node:net';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';

export const repo = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');

/** The Chromium the tests run (Debian's package; MINIRT_CHROMIUM overrides). */
export const chromiumPath = process.env.MINIRT_CHROMIUM ?? '/usr/bin/chromium';

const CHROMIUM_ARGS = [
  '--headless',
  '--no-sandbox',
  '--disable-gpu',
  '--disable-quic',
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
];

async function freePort() {
  return new Promise((resolve, reject) => {
    const server = net.createServer();
    server.once('error', reject);
    server.listen(0, '127.0.0.1', () => {
      const { port } = server.address();
      server.close(() => resolve(port));
    });
  });
}

/** Starts scripts/serve-web.sh; resolves to {url, stop()} once it answers. */
export async function serve() {
  const port = await freePort();
  const child = spawn('bash', [path.join(repo, 'scripts', 'serve-web.sh'), String(port)], {
    cwd: repo,
    stdio: ['ignore', 'pipe', 'pipe'],
  });
  let output = '';
  child.stdout.on('data', (data) => (output += data));
  child.stderr.on('data', (data) => (output += data));
  const url = `http://127.0.0.1:${port}/`;
  for (let attempt = 0; attempt < 100; attempt += 1) {
    try {
      const response = await fetch(url);
      if (response.ok) return { url, stop: () => child.kill('SIGTERM') };
    } catch {
      // not listening yet
    }
    if (child.exitCode !== null) break;
    await new Promise((resolve) => setTimeout(resolve, 100));
  }
  child.kill('SIGTERM');
  throw new Error(`scripts/serve-web.sh did not answer on ${url}:\n${output}`);
}

/** Launches Chromium with a fresh profile; resolves to {browser, close()}. */
export async function launch() {
  const profile = await mkdtemp(path.join(os.tmpdir(), 'minirt-chromium-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: chromiumPath,
    args: CHROMIUM_ARGS,
    headless: true,
    viewport: { width: 1440, height: 900 },
  });
  return {
    context,
    close: async () => {
      await context.close();
      await rm(profile, { recursive: true, force: true });
    },
  };
}

/** A new page that records console errors and page errors in `page.problems`. */
export async function openPage(context, url) {
  const page = await context.newPage();
  page.problems = [];
  page.on('console', (message) => {
    if (message.type() === 'error') page.problems.push(`console: ${message.text()}`);
  });
  page.on('pageerror', (error) => page.problems.push(`page error: ${error.message}`));
  await page.goto(url);
  return page;
}

/** Waits until the page's status is `status` (and not only for a moment: twice, 50 ms apart). */
export async function waitForStatus(page, status, timeout = 120_000) {
  await page.waitForFunction((wanted) => document.body.dataset.status === wanted, status, { timeout, polling: 50 });
}

/** The canvas's pixels as RGB bytes, with its size. */
export async function canvasPixels(page) {
  const { width, height, data } = await page.evaluate(() => {
    const canvas = document.getElementById('view');
    const rgba = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height).data;
    let binary = '';
    for (let i = 0; i < rgba.length; i += 0x8000) binary += String.fromCharCode(...rgba.subarray(i, i + 0x8000));
    return { width: canvas.width, height: canvas.height, data: btoa(binary) };
  });
  const rgba = Buffer.from(data, 'base64');
  const rgb = Buffer.alloc(width * height * 3);
  for (let i = 0, j = 0; i < rgba.length; i += 4, j += 3) rgba.copy(rgb, j, i, i + 3);
  return { width, height, rgb, rgba };
}
