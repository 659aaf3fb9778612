// The playground page: wires the editor, the checker, the renderer, the
// examples and files, the camera and the buttons together. The contract
// tests hold (docs/architecture.md): <canvas id="view"> at the scene's
// resolution; document.body.dataset.status is "rendering", "done" or
// "error"; index.html#scene=BASE64URL renders that scene.

import { createEditor, editorText, setEditorText, showDiagnostics } from './editor.js';
import { Checker } from './checker.js';
import { Renderer } from './renderer.js';
import { AssetStore, exampleText, loadExamples } from './assets.js';
import { attachCameraInput } from './camera-input.js';
import { cLine } from './camera.js';
import { autosave, hashOf, restore, sceneFromHash } from './share.js';
import { formatProgress } from './progress.js';

/** Quiet time after the last keystroke before the scene is checked and rendered, in ms. */
const DEBOUNCE_MS = 300;
/** The example shown on a first visit. */
const FIRST_EXAMPLE = 'showcase.rt';

const $ = (id) => document.getElementById(id);
const canvas = $('view');
/** The browser's storage, or null where even asking for it is refused. */
const storage = (() => {
  try {
    return window.localStorage;
  } catch {
    return null;
  }
})();

const state = {
  report: null, // the report on the editor's text (null while checking)
  shown: null, // the summary of the scene whose picture is shown
  camera: null, // a camera moved with the mouse, or null for the scene's
  progress: null, // the renderer's last progress
  name: 'scene.rt',
};

function setStatus() {
  let status = 'rendering';
  if (state.report && !state.report.ok) status = 'error';
  else if (state.progress?.state === 'failed') status = 'error';
  else if (state.report && state.progress && state.progress.state !== 'rendering' && !state.progress.previewOnly) {
    status = 'done';
  }
  document.body.dataset.status = status;
  // The last render's time in ms, for the speed measurement (web/bench/speed.mjs).
  if (status === 'done') document.body.dataset.renderMs = String(Math.round(state.progress.elapsed));
  document.body.dataset.stopped = String(state.progress?.state === 'stopped');
  $('progress').textContent = formatProgress(state.progress, state.report);
  $('stop').disabled = status !== 'rendering' || !state.progress;
}

function say(message) {
  $('message').textContent = message;
}

async function start() {
  const workers = workerCount();
  const [module, examples] = await Promise.all([
    fetch('minirt_web.wasm').then((response) => response.arrayBuffer()).then((bytes) => WebAssembly.compile(bytes)),
    loadExamples('scenes/index.json'),
  ]);
  const assets = new AssetStore(examples.files);
  const checker = new Checker(module, 'check-worker.js');
  const renderer = new Renderer({
    canvas,
    module,
    workers,
    workerUrl: 'render-worker.js',
    onProgress: (progress) => {
      state.progress = progress;
      setStatus();
    },
  });
  const shareAssets = () => {
    checker.setAssets(assets.all());
    renderer.setAssets(assets.all());
  };
  shareAssets();

  let timer = 0;
  const check = async () => {
    const text = editorText(editor);
    state.report = null;
    setStatus();
    const report = await checker.check(text);
    if (!report || editorText(editor) !== text) return; // a newer text is on its way
    state.report = report;
    showDiagnostics(editor, text, report);
    $('problems').textContent = report.text || 'No problems.';
    if (report.ok) {
      if (!sameCamera(state.shown?.camera, report.scene.camera)) state.camera = null;
      state.shown = report.scene;
      renderer.render(text, report.scene, state.camera, { mode: $('mode').value });
    }
    setStatus();
  };
  const edited = (text) => {
    autosave(storage, text);
    clearTimeout(timer);
    timer = setTimeout(check, DEBOUNCE_MS);
  };

  const initial = await initialScene(examples);
  if (initial.example) state.name = initial.example.file;
  const editor = createEditor($('editor'), initial.text, edited, checker);
  fillExamples(examples, initial.example, async (scene) => {
    state.name = scene.file;
    setEditorText(editor, await exampleText(examples, scene));
  });

  const addFiles = async (files) => {
    for (const file of files) assets.add(file.name, await file.arrayBuffer());
    $('files-list').textContent = assets
      .addedFiles()
      .map(([name, size]) => `${name} (${Math.ceil(size / 1024)} kB)`)
      .join(', ');
    shareAssets();
    say(`Added ${[...files].map((file) => file.name).join(', ')}.`);
    clearTimeout(timer);
    check();
  };
  $('files').addEventListener('change', (event) => addFiles(event.target.files));
  document.addEventListener('dragover', (event) => {
    event.preventDefault();
    document.body.classList.add('dropping');
  });
  document.addEventListener('dragleave', () => document.body.classList.remove('dropping'));
  document.addEventListener('drop', (event) => {
    event.preventDefault();
    document.body.classList.remove('dropping');
    if (event.dataTransfer?.files.length) addFiles(event.dataTransfer.files);
  });

  const currentCamera = () => state.camera ?? state.shown?.camera ?? null;
  attachCameraInput(canvas, {
    camera: currentCamera,
    move: (camera, options) => {
      state.camera = camera;
      renderer.moveCamera(camera, options);
    },
    reset: () => resetCamera(),
  });
  const resetCamera = () => {
    state.camera = null;
    if (state.shown) renderer.moveCamera(state.shown.camera);
  };

  $('stop').addEventListener('click', () => {
    renderer.stop();
    say('Stopped. Edit the scene or press Render to go on.');
  });
  $('render').addEventListener('click', () => {
    clearTimeout(timer);
    check();
  });
  $('reset-camera').addEventListener('click', resetCamera);
  $('mode').addEventListener('change', () => {
    clearTimeout(timer);
    check();
  });
  $('copy-camera').addEventListener('click', () => {
    const camera = currentCamera();
    if (!camera) return;
    const line = cLine(camera, state.shown.camera);
    copy(line, `Camera: ${line}`);
  });
  $('share').addEventListener('click', () => {
    history.replaceState(null, '', hashOf(editorText(editor)));
    copy(location.href, 'The link to this scene is in the address bar (textures other than the examples are not in it).');
  });
  $('download-png').addEventListener('click', () => {
    canvas.toBlob((blob) => blob && download(blob, state.name.replace(/\.rt$/, '') + '.png'), 'image/png');
  });
  $('download-rt').addEventListener('click', () => {
    download(new Blob([editorText(editor)], { type: 'text/plain' }), state.name);
  });
  window.addEventListener('hashchange', () => {
    const text = sceneFromHash(location.hash);
    if (text !== null && text !== editorText(editor)) setEditorText(editor, text);
  });

  check();
}

/**
 * The scene to start with, {text, example}: the link's, else the autosaved
 * one, else the first example (then `example` is its manifest entry).
 */
async function initialScene(examples) {
  const linked = sceneFromHash(location.hash);
  if (linked !== null) return { text: linked, example: null };
  const saved = restore(storage);
  if (saved) return { text: saved, example: null };
  const first = examples.scenes.find((scene) => scene.file === FIRST_EXAMPLE) ?? examples.scenes[0];
  return first ? { text: await exampleText(examples, first), example: first } : { text: '', example: null };
}

/** Lists the examples in the picker (`shown` selected) and loads the one picked. */
function fillExamples(examples, shown, pick) {
  const select = $('examples');
  for (const [index, scene] of examples.scenes.entries()) {
    const option = document.createElement('option');
    option.value = String(index);
    option.textContent = scene.path.replace(/^scenes\//, '');
    option.title = scene.title;
    option.selected = scene === shown;
    select.append(option);
  }
  select.addEventListener('change', () => {
    const scene = examples.scenes[Number(select.value)];
    if (scene) pick(scene);
  });
}

/** Workers to start: `?workers=N` in the address, else one per core. */
function workerCount() {
  const asked = Number(new URLSearchParams(location.search).get('workers'));
  const count = Number.isInteger(asked) && asked > 0 ? asked : navigator.hardwareConcurrency || 2;
  return Math.min(count, 32);
}

function sameCamera(a, b) {
  if (!a || !b) return false;
  const same = (x, y) => x.every((value, i) => value === y[i]);
  return same(a.position, b.position) && same(a.direction, b.direction) && a.fov === b.fov;
}

function copy(text, message) {
  say(message);
  navigator.clipboard?.writeText(text).then(
    () => say(`${message} (copied)`),
    () => {},
  );
}

function download(blob, name) {
  const link = document.createElement('a');
  link.href = URL.createObjectURL(blob);
  link.download = name;
  link.click();
  setTimeout(() => URL.revokeObjectURL(link.href), 1000);
}

start().catch((error) => {
  document.body.dataset.status = 'error';
  say(`The playground could not start: ${error.message}`);
});
