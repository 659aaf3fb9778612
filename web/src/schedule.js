// The progressive schedule of one picture: which block of pixels gets which
// samples next. The picture is cut into square tiles; each tile holds the
// running sums of its first `done` samples (a Float32Array that travels to a
// worker and back). A job adds the next range of sample indices to one tile:
// 1 sample, then 1, 2, 4, 8, then 16 at a time, so the first full picture
// comes quickly and later passes waste little on messages. Each tile's
// samples are added in index order from zero, exactly as `minirt render`
// adds them, so the converged picture is its bytes whatever the order in
// which tiles come back. Pure logic: no DOM, no workers (tested in Node).

/** Edge of the square tiles, in pixels. */
export const TILE_SIZE = 64;

/** The largest number of samples one job adds. */
export const MAX_STEP = 16;

/** The end of the next sample range of a tile holding `done` of `total`. */
export function nextEnd(done, total) {
  const step = done < 1 ? 1 : Math.min(done, MAX_STEP);
  return Math.min(done + step, total);
}

export class Schedule {
  /** A schedule for a width×height picture of `samples` samples per pixel. */
  constructor(width, height, samples, tileSize = TILE_SIZE) {
    this.samples = samples;
    this.tiles = [];
    for (let y = 0; y < height; y += tileSize) {
      for (let x = 0; x < width; x += tileSize) {
        const block = { x, y, width: Math.min(tileSize, width - x), height: Math.min(tileSize, height - y) };
        this.tiles.push({ block, done: 0, busy: false, sums: null });
      }
    }
  }

  /**
   * The next job, {tile, block, first, end, sums}, marking its tile busy:
   * the idle tile with the fewest samples (the first such in row order);
   * null when every unfinished tile is busy or all are done.
   */
  next() {
    let best = -1;
    for (let index = 0; index < this.tiles.length; index += 1) {
      const tile = this.tiles[index];
      if (tile.busy || tile.done >= this.samples) continue;
      if (best < 0 || tile.done < this.tiles[best].done) best = index;
    }
    if (best < 0) return null;
    const tile = this.tiles[best];
    tile.busy = true;
    const sums = tile.sums;
    tile.sums = null; // transferred to the worker
    return { tile: best, block: tile.block, first: tile.done, end: nextEnd(tile.done, this.samples), sums };
  }

  /** Takes back a finished job's tile with its sums of `end` samples. */
  complete(index, end, sums) {
    const tile = this.tiles[index];
    tile.done = end;
    tile.sums = sums;
    tile.busy = false;
  }

  /** Gives up a job whose sums were lost (its worker died): the tile starts again from zero. */
  abandon(index) {
    const tile = this.tiles[index];
    tile.done = 0;
    tile.sums = null;
    tile.busy = false;
  }

  /** Samples every pixel holds so far. */
  samplesDone() {
    return this.tiles.reduce((least, tile) => Math.min(least, tile.done), this.samples);
  }

  /** True when every tile holds all its samples. */
  finished() {
    return this.samplesDone() >= this.samples;
  }
}
