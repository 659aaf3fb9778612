// The camera moved with the mouse and keys, and written back as a `C` line.
// A camera is {position: [x,y,z], direction: [x,y,z] (unit), fov} in world
// units, right-handed with world +Y up, as docs/format.md ("Scene-wide elements", "Objects") says. Pure
// functions: each returns a new camera (tested in Node).

/** How close to straight up or down a camera may turn, in degrees from the horizon. */
export const MAX_PITCH = 89;

const add = (a, b) => a.map((value, i) => value + b[i]);
const sub = (a, b) => a.map((value, i) => value - b[i]);
const scale = (a, k) => a.map((value) => value * k);
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const length = (a) => Math.sqrt(dot(a, a));
const normalize = (a) => scale(a, 1 / (length(a) || 1));
const radians = (degrees) => (degrees * Math.PI) / 180;

/** Heading (degrees, about +Y, 0 looking along −Z) and pitch (degrees up) of a direction. */
function angles(direction) {
  const [x, y, z] = normalize(direction);
  return { heading: (Math.atan2(x, -z) * 180) / Math.PI, pitch: (Math.asin(Math.max(-1, Math.min(1, y))) * 180) / Math.PI };
}

/** The unit direction of a heading and a pitch (degrees), the pitch kept off the poles. */
function direction(heading, pitch) {
  const p = radians(Math.max(-MAX_PITCH, Math.min(MAX_PITCH, pitch)));
  const h = radians(heading);
  return [Math.cos(p) * Math.sin(h), Math.sin(p), -Math.cos(p) * Math.cos(h)];
}

/**
 * The point the camera orbits: on its line of sight, where that line comes
 * closest to the world origin (scenes are mostly built around it), at
 * least 1 unit ahead; 10 units ahead when the origin is behind the camera.
 */
export function pivot(camera) {
  const ahead = -dot(camera.position, normalize(camera.direction));
  const distance = ahead > 0 ? Math.max(ahead, 1) : 10;
  return add(camera.position, scale(normalize(camera.direction), distance));
}

/** The camera turned around `center` by `yaw` degrees (about +Y) and `pitch` degrees up, still facing it. */
export function orbit(camera, center, yaw, pitch) {
  const offset = sub(camera.position, center);
  const distance = length(offset);
  const { heading, pitch: elevation } = angles(scale(offset, -1));
  const facing = direction(heading + yaw, elevation - pitch);
  return { ...camera, position: sub(center, scale(facing, distance)), direction: facing };
}

/** The camera turned in place by `yaw` degrees to the right and `pitch` degrees up. */
export function look(camera, yaw, pitch) {
  const { heading, pitch: elevation } = angles(camera.direction);
  return { ...camera, direction: direction(heading + yaw, elevation + pitch) };
}

/** The camera moved `distance` units along its line of sight (negative: back). */
export function dolly(camera, distance) {
  return { ...camera, position: add(camera.position, scale(normalize(camera.direction), distance)) };
}

/** A number with at most six decimals and no trailing zeros (`-0` as `0`). */
export function number(value) {
  const text = value.toFixed(6).replace(/0+$/, '').replace(/\.$/, '');
  return text === '-0' || text === '' ? '0' : text;
}

/**
 * The camera as a `C` line, keeping the optional samples / bounces / threads
 * fields the scene's line had (`fields` holds them, null when absent).
 */
export function cLine(camera, fields = {}) {
  const vector = (v) => v.map(number).join(',');
  const parts = ['C', vector(camera.position), vector(normalize(camera.direction)), number(camera.fov)];
  const optional = [fields.samples, fields.bounces, fields.threads];
  const given = optional.reduce((last, value, index) => (value == null ? last : index + 1), 0);
  // A later field needs the earlier ones written: those absent get the
  // format's defaults (samples 100, bounces 3; threads 1).
  const defaults = [100, 3, 1];
  for (let index = 0; index < given; index += 1) parts.push(String(optional[index] ?? defaults[index]));
  return parts.join(' ');
}
