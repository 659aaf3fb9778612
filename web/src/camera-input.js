// Moving the camera on the picture: drag to orbit around the point the
// camera looks at, Shift-drag (or the right button) to look around in
// place, the wheel to move along the line of sight; from the keyboard, with
// the picture focused, arrows orbit, Shift+arrows look, + and − (or Page
// Up / Page Down) move, R resets. While the mouse moves only the coarse
// preview is drawn (once per frame); letting go renders fully.

import { dolly, look, orbit, pivot } from './camera.js';

/** Degrees turned per pixel dragged. */
const DEGREES_PER_PIXEL = 0.3;
/** Degrees turned per arrow key press. */
const DEGREES_PER_KEY = 5;
/** Quiet time after the last wheel step before the full render, in ms. */
const WHEEL_SETTLE_MS = 250;

/**
 * Wires `canvas` to `control`: {camera(): the camera shown or null,
 * move(camera, {previewOnly}), reset()}.
 */
export function attachCameraInput(canvas, control) {
  let drag = null;
  let frame = 0;
  let pending = null;
  let wheelTimer = 0;

  const preview = (camera) => {
    pending = camera;
    if (!frame) {
      frame = requestAnimationFrame(() => {
        frame = 0;
        if (pending) control.move(pending, { previewOnly: true });
      });
    }
  };

  canvas.addEventListener('contextmenu', (event) => event.preventDefault());
  canvas.addEventListener('pointerdown', (event) => {
    const camera = control.camera();
    if (!camera) return;
    canvas.setPointerCapture(event.pointerId);
    const mode = event.shiftKey || event.button === 2 ? 'look' : 'orbit';
    drag = { mode, start: camera, center: pivot(camera), x: event.clientX, y: event.clientY, moved: null };
  });
  canvas.addEventListener('pointermove', (event) => {
    if (!drag) return;
    const dx = (event.clientX - drag.x) * DEGREES_PER_PIXEL;
    const dy = (event.clientY - drag.y) * DEGREES_PER_PIXEL;
    drag.moved =
      drag.mode === 'look' ? look(drag.start, dx, -dy) : orbit(drag.start, drag.center, -dx, dy);
    preview(drag.moved);
  });
  const release = () => {
    if (drag?.moved) {
      pending = null;
      control.move(drag.moved, { previewOnly: false });
    }
    drag = null;
  };
  canvas.addEventListener('pointerup', release);
  canvas.addEventListener('pointercancel', release);

  canvas.addEventListener(
    'wheel',
    (event) => {
      const camera = control.camera();
      if (!camera) return;
      event.preventDefault();
      const reach = Math.hypot(...pivot(camera).map((value, i) => value - camera.position[i]));
      const moved = dolly(camera, -Math.sign(event.deltaY) * Math.max(reach * 0.1, 0.05));
      preview(moved);
      clearTimeout(wheelTimer);
      wheelTimer = setTimeout(() => control.move(moved, { previewOnly: false }), WHEEL_SETTLE_MS);
    },
    { passive: false },
  );

  canvas.addEventListener('keydown', (event) => {
    const camera = control.camera();
    if (!camera) return;
    const moved = keyMove(camera, event);
    if (moved === 'reset') {
      control.reset();
    } else if (moved) {
      control.move(moved, { previewOnly: false });
    } else {
      return;
    }
    event.preventDefault();
  });
}

/** The camera after a key press, 'reset', or null for a key that moves nothing. */
function keyMove(camera, event) {
  const arrows = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, 1], ArrowDown: [0, -1] };
  if (event.key in arrows) {
    const [x, y] = arrows[event.key].map((step) => step * DEGREES_PER_KEY);
    return event.shiftKey ? look(camera, x, y) : orbit(camera, pivot(camera), -x, -y);
  }
  const reach = Math.hypot(...pivot(camera).map((value, i) => value - camera.position[i]));
  if (['+', '=', 'PageUp'].includes(event.key)) return dolly(camera, reach * 0.1);
  if (['-', '_', 'PageDown'].includes(event.key)) return dolly(camera, -reach * 0.1);
  if (event.key === 'r' || event.key === 'R') return 'reset';
  return null;
}
