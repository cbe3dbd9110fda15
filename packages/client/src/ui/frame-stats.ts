/**
 * The last few hundred frames' timings, kept in fixed ring buffers so recording a frame allocates
 * nothing: the frame interval (time between animation frames), the CPU time the client's JavaScript
 * spent on the frame (simulation step, camera, draw submission) and, where the GPU timer exists, the
 * GPU time. The HUD's frame graph and the render benchmark read the same figures.
 */

export type FrameSeries = 'frameMs' | 'cpuMs' | 'gpuMs' | 'simulationMs' | 'drawMs';

/** Where a frame's CPU time went, in ms: the simulation's fixed ticks and the drawing (the renderer's
 * JavaScript: the frame's lights and views, culling, every pass's submission). */
export interface FrameParts {
  simulationMs: number;
  drawMs: number;
}

export interface FrameStatsOptions {
  /** Frames kept. */
  capacity?: number;
}

export interface FrameSummary {
  /** Frames the figures are taken over. */
  frames: number;
  frameMsP50: number;
  frameMsP95: number;
  cpuMsP50: number;
  cpuMsP95: number;
  /** null when no frame had a GPU time. */
  gpuMsP50: number | null;
  /** Of cpuMs, the simulation's share and the drawing's (null when no frame said). */
  simulationMsP50: number | null;
  drawMsP50: number | null;
  drawMsP95: number | null;
}

class Ring {
  readonly values: Float64Array;
  /** Index the next value goes to. */
  next = 0;
  count = 0;

  constructor(capacity: number) {
    this.values = new Float64Array(capacity);
  }

  push(value: number): void {
    this.values[this.next] = value;
    this.next = (this.next + 1) % this.values.length;
    if (this.count < this.values.length) this.count++;
  }

  /** The i-th newest value (0 = newest). */
  recent(i: number): number {
    const n = this.values.length;
    return this.values[(this.next - 1 - i + 2 * n) % n];
  }

  clear(): void {
    this.next = 0;
    this.count = 0;
  }
}

/**
 * The p-quantile (0 ≤ p ≤ 1) of the first `count` values of `scratch`, sorted in place, by the
 * nearest-rank method: the smallest value with at least p · count values at or below it.
 */
export function nearestRank(scratch: Float64Array, count: number, p: number): number {
  if (count === 0) return Number.NaN;
  const sorted = scratch.subarray(0, count).sort();
  const rank = Math.max(1, Math.ceil(p * count));
  return sorted[rank - 1];
}

export class FrameStats {
  readonly capacity: number;
  private readonly series: Record<FrameSeries, Ring>;
  private readonly scratch: Float64Array;
  /** Frames recorded since the stats were made, never reset: a reader tells how many are new. */
  private recordedFrames = 0;
  /** Times `clear` has run: a reader that keeps a picture of the frames starts it again. */
  private clears = 0;

  constructor({ capacity = 240 }: FrameStatsOptions = {}) {
    if (!(Number.isInteger(capacity) && capacity >= 1))
      throw new Error(`ui: frame stats: capacity ${capacity} is not an integer ≥ 1`);
    this.capacity = capacity;
    this.series = {
      frameMs: new Ring(capacity),
      cpuMs: new Ring(capacity),
      gpuMs: new Ring(capacity),
      simulationMs: new Ring(capacity),
      drawMs: new Ring(capacity),
    };
    this.scratch = new Float64Array(capacity);
  }

  /** Records one frame; `gpuMs` null when there is no GPU timer (or no result yet). */
  record(frameMs: number, cpuMs: number, gpuMs: number | null, parts: FrameParts | null = null): void {
    this.recordedFrames++;
    this.series.frameMs.push(frameMs);
    this.series.cpuMs.push(cpuMs);
    if (gpuMs !== null) this.series.gpuMs.push(gpuMs);
    if (parts !== null) {
      this.series.simulationMs.push(parts.simulationMs);
      this.series.drawMs.push(parts.drawMs);
    }
  }

  /** Frames recorded since the stats were made (`clear` does not reset it). */
  get recorded(): number {
    return this.recordedFrames;
  }

  /** How many times the stats were cleared. */
  get clearCount(): number {
    return this.clears;
  }

  /** Frames recorded in a series (at most `capacity`). */
  count(series: FrameSeries): number {
    return this.series[series].count;
  }

  /** The i-th newest value of a series (0 = the last frame). */
  recent(series: FrameSeries, i: number): number {
    const ring = this.series[series];
    if (!(i >= 0 && i < ring.count)) throw new Error(`ui: frame stats: no ${series} value ${i} frames back`);
    return ring.recent(i);
  }

  /** The p-quantile of a series over the frames kept (NaN when empty). Sorts a scratch copy: no allocation. */
  percentile(series: FrameSeries, p: number): number {
    if (!(p >= 0 && p <= 1)) throw new Error(`ui: frame stats: percentile ${p} is not in [0, 1]`);
    const ring = this.series[series];
    this.scratch.set(ring.values.subarray(0, ring.count));
    return nearestRank(this.scratch, ring.count, p);
  }

  /** The p-quantile of the newest `frames` values of a series (the HUD's last two seconds). */
  recentPercentile(series: FrameSeries, p: number, frames: number): number {
    if (!(p >= 0 && p <= 1)) throw new Error(`ui: frame stats: percentile ${p} is not in [0, 1]`);
    const ring = this.series[series];
    const n = Math.min(frames, ring.count);
    for (let i = 0; i < n; i++) this.scratch[i] = ring.recent(i);
    return nearestRank(this.scratch, n, p);
  }

  /** Medians and 95th percentiles of the frames kept (for the benchmark and the test hook). */
  summary(): FrameSummary {
    const gpu = this.count('gpuMs') > 0 ? this.percentile('gpuMs', 0.5) : null;
    const parts = this.count('drawMs') > 0;
    return {
      frames: this.count('frameMs'),
      frameMsP50: this.percentile('frameMs', 0.5),
      frameMsP95: this.percentile('frameMs', 0.95),
      cpuMsP50: this.percentile('cpuMs', 0.5),
      cpuMsP95: this.percentile('cpuMs', 0.95),
      gpuMsP50: gpu,
      simulationMsP50: parts ? this.percentile('simulationMs', 0.5) : null,
      drawMsP50: parts ? this.percentile('drawMs', 0.5) : null,
      drawMsP95: parts ? this.percentile('drawMs', 0.95) : null,
    };
  }

  /** Forgets every frame (the benchmark starts measuring after warming up). */
  clear(): void {
    this.clears++;
    for (const ring of Object.values(this.series)) ring.clear();
  }
}
