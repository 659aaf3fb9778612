// Writes scenes/models/bunny.obj and scenes/models/teapot.obj from the npm
// packages `bunny` (the Stanford bunny) and `teapot` (the Utah teapot), both
// public domain: positions and faces as the packages give them, plus
// area-weighted vertex normals (`vn`) and, for the teapot, (u, v) wrapped
// once around its upright axis (`vt`).
//
// Usage, from the repository root (needs Node.js and the npm registry):
//   mkdir -p /tmp/models && (cd /tmp/models && npm pack bunny@1.0.1 teapot@1.0.0 \
//     && for f in *.tgz; do mkdir -p "${f%.tgz}" && tar xzf "$f" -C "${f%.tgz}" --strip-components 1; done)
//   node scripts/models-to-obj.mjs /tmp/models
import { createRequire } from "node:module";
import { writeFileSync } from "node:fs";
import { join } from "node:path";

const folder = process.argv[2];
if (!folder) {
  console.error("usage: node scripts/models-to-obj.mjs FOLDER-WITH-bunny-1.0.1-AND-teapot-1.0.0");
  process.exit(2);
}
const require = createRequire(import.meta.url);

/** Area-weighted unit normals at every vertex. */
function vertexNormals(positions, cells) {
  const normals = positions.map(() => [0, 0, 0]);
  for (const [a, b, c] of cells) {
    const [pa, pb, pc] = [positions[a], positions[b], positions[c]];
    const u = [pb[0] - pa[0], pb[1] - pa[1], pb[2] - pa[2]];
    const v = [pc[0] - pa[0], pc[1] - pa[1], pc[2] - pa[2]];
    const n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
    for (const k of [a, b, c]) for (let i = 0; i < 3; i++) normals[k][i] += n[i];
  }
  return normals.map((n) => {
    const length = Math.hypot(...n) || 1;
    return n.map((x) => x / length);
  });
}

const number = (x) => Number(x.toFixed(6)).toString();

function writeObj(path, title, positions, cells, uvs) {
  const normals = vertexNormals(positions, cells);
  const lines = [`# ${title}`, `# ${positions.length} vertices, ${cells.length} triangles; written by scripts/models-to-obj.mjs`];
  for (const p of positions) lines.push(`v ${p.map(number).join(" ")}`);
  for (const n of normals) lines.push(`vn ${n.map(number).join(" ")}`);
  if (uvs) for (const t of uvs) lines.push(`vt ${t.map(number).join(" ")}`);
  for (const cell of cells) {
    const corner = (k) => (uvs ? `${k + 1}/${k + 1}/${k + 1}` : `${k + 1}//${k + 1}`);
    lines.push(`f ${cell.map(corner).join(" ")}`);
  }
  writeFileSync(path, lines.join("\n") + "\n");
  console.log(`${path}: ${positions.length} vertices, ${cells.length} triangles`);
}

const bunny = require(join(folder, "bunny-1.0.1"));
writeObj("scenes/models/bunny.obj", "The Stanford bunny (npm package bunny 1.0.1, public domain)", bunny.positions, bunny.cells);

const teapot = require(join(folder, "teapot-1.0.0"));
const low = Math.min(...teapot.positions.map((p) => p[1]));
const high = Math.max(...teapot.positions.map((p) => p[1]));
const uvs = teapot.positions.map(([x, y, z]) => [0.5 + Math.atan2(z, x) / (2 * Math.PI), (y - low) / (high - low)]);
writeObj("scenes/models/teapot.obj", "The Utah teapot (npm package teapot 1.0.0, public domain)", teapot.positions, teapot.cells, uvs);
