import type { FrameStats } from './frame-stats';

export interface FrameGraphOptions {
  /** Size in CSS pixels. */
  width?: number;
  height?: number;
  /** Milliseconds at the top of the graph; taller bars are clipped. */
  maxMs?: number;
}

// Colours as constants: assigning a fresh string to fillStyle every frame would allocate. The background
// is opaque: the old graph, which painted a 55 % black over the last picture every frame, settled there.
const background = '#000000';
const frameColor = '#5b6573';
const cpuColor = '#4fc3f7';
const gpuColor = '#ffb74d';
const budgetColor = '#e57373';

/**
 * A bar graph of the last frames on a small 2D canvas, newest on the right: the frame interval in
 * grey, the CPU time in blue over it and the GPU time (where measured) as an orange tick; the red
 * line is the 60 Hz budget of 16.7 ms. One bar per canvas pixel column, drawn from the ring buffers
 * with no allocation. A frame scrolls the picture left by the frames recorded since the last draw and
 * draws only their bars (one column, most frames), rather than every column again.
 */
export class FrameGraph {
  readonly canvas: HTMLCanvasElement;
  private readonly context: CanvasRenderingContext2D;
  private readonly maxMs: number;
  /** `FrameStats.recorded` and `clearCount` when the graph was last drawn (NaN: never). */
  private drawnRecorded = Number.NaN;
  private drawnClears = Number.NaN;
  /** The stats drawn last: other stats are drawn whole. */
  private drawnStats: FrameStats | null = null;

  constructor(document: Document, { width = 160, height = 48, maxMs = 33.3 }: FrameGraphOptions = {}) {
    this.canvas = document.createElement('canvas');
    this.canvas.className = 'hud-frame-graph';
    this.canvas.width = width;
    this.canvas.height = height;
    this.canvas.style.width = `${width}px`;
    this.canvas.style.height = `${height}px`;
    const context = this.canvas.getContext('2d');
    if (!context) throw new Error('ui: frame graph: the browser gives no 2D canvas context');
    this.context = context;
    this.maxMs = maxMs;
  }

  /** Columns drawn by the last `draw` (for tests: 0 when no frame was recorded since the one before). */
  columnsDrawn = 0;

  draw(stats: FrameStats): void {
    const { width } = this.canvas;
    const whole =
      stats !== this.drawnStats || stats.clearCount !== this.drawnClears || !(this.drawnRecorded >= 0);
    const fresh = whole ? width : Math.min(width, stats.recorded - this.drawnRecorded);
    this.drawnStats = stats;
    this.drawnClears = stats.clearCount;
    this.drawnRecorded = stats.recorded;
    this.columnsDrawn = fresh;
    if (fresh === 0) return;
    const { context } = this;
    if (fresh < width) {
      // Scroll: the picture moves left by the new frames, and their columns on the right are drawn.
      context.globalCompositeOperation = 'copy';
      context.drawImage(this.canvas, -fresh, 0);
      context.globalCompositeOperation = 'source-over';
    }
    this.drawColumns(stats, width - fresh, fresh);
  }

  /** Draws `columns` columns from `left` on: the newest frame in the rightmost column. */
  private drawColumns(stats: FrameStats, left: number, columns: number): void {
    const { context, maxMs } = this;
    const { width, height } = this.canvas;
    const scale = height / maxMs;
    context.fillStyle = background;
    context.fillRect(left, 0, columns, height);
    const frames = Math.min(columns, stats.count('frameMs'));
    const gpuFrames = Math.min(columns, stats.count('gpuMs'));
    for (let i = 0; i < frames; i++) {
      const x = width - 1 - i;
      const frameBar = Math.min(height, stats.recent('frameMs', i) * scale);
      context.fillStyle = frameColor;
      context.fillRect(x, height - frameBar, 1, frameBar);
      const cpuBar = Math.min(height, stats.recent('cpuMs', i) * scale);
      context.fillStyle = cpuColor;
      context.fillRect(x, height - cpuBar, 1, cpuBar);
      if (i < gpuFrames) {
        const gpuY = height - Math.min(height, stats.recent('gpuMs', i) * scale);
        context.fillStyle = gpuColor;
        context.fillRect(x, gpuY, 1, 2);
      }
    }
    context.fillStyle = budgetColor;
    context.fillRect(left, Math.round(height - (1000 / 60) * scale), columns, 1);
  }
}
