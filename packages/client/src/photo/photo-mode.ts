import { PhotoAccumulator } from './photo-accumulator';
import { type PhotoJob, workerRows } from './photo-job';
import type { PhotoWorkerMessage, PhotoWorkerStart } from './photo-worker';

/** What `state().ui.photo` reports: open or not, and how far the picture has come. */
export interface PhotoState {
  open: boolean;
  width: number;
  height: number;
  workers: number;
  /** Samples every pixel has so far (0 until each worker has sent its first pass). */
  samplesPerPixel: number;
  /** Triangles the tracer's BVH holds (0 until the first worker has built its scene). */
  triangles: number;
  error: string | null;
}

export interface PhotoModeOptions {
  /** The canvas the photo lies over (same place and size on the page). */
  canvas: HTMLCanvasElement;
  /** Workers to trace with; the page's cores less one by default. */
  workers?: number;
  /** The file name Save gives the PNG. */
  fileName: string;
  onClose(): void;
}

/**
 * The game's photo mode (issue 17, item 9; book chapter 11, Global Illumination): the frozen frame
 * path-traced progressively in Web Workers over the raster frame, a split slider between the two,
 * samples per pixel and time shown, and the picture saved as a PNG. Closing terminates the workers.
 */
export class PhotoMode {
  readonly element: HTMLElement;
  private readonly picture: HTMLCanvasElement;
  private readonly status: HTMLElement;
  private readonly workers: Worker[] = [];
  private readonly accumulator: PhotoAccumulator;
  private readonly startedAt = performance.now();
  private readonly options: PhotoModeOptions;
  private triangles = 0;
  private error: string | null = null;
  private drawQueued = false;
  private closed = false;

  constructor(job: PhotoJob, options: PhotoModeOptions) {
    this.options = options;
    this.accumulator = new PhotoAccumulator(job.width, job.height);
    const doc = options.canvas.ownerDocument;
    this.element = doc.createElement('section');
    this.element.className = 'nvmc-photo';
    this.element.setAttribute('aria-label', 'Photo mode');
    this.picture = doc.createElement('canvas');
    this.picture.className = 'nvmc-photo-picture';
    this.picture.width = job.width;
    this.picture.height = job.height;
    const bar = doc.createElement('div');
    bar.className = 'nvmc-photo-bar';
    this.status = doc.createElement('span');
    this.status.className = 'nvmc-photo-status';
    const split = doc.createElement('input');
    split.type = 'range';
    split.min = '0';
    split.max = '100';
    split.value = '100';
    split.title = 'Split: path-traced on the left, the raster frame on the right';
    split.setAttribute('aria-label', 'Split between the photo and the raster frame');
    split.addEventListener('input', () => this.setSplit(Number(split.value)));
    const button = (label: string, action: () => void) => {
      const node = doc.createElement('button');
      node.type = 'button';
      node.textContent = label;
      node.addEventListener('click', action);
      return node;
    };
    bar.append(
      this.status,
      split,
      button('Save PNG', () => void this.save()),
      button('Close (K)', () => this.close()),
    );
    this.element.append(this.picture, bar);
    doc.body.append(this.element);
    this.place();
    doc.defaultView?.addEventListener('resize', this.place);
    const count = Math.max(1, Math.min(options.workers ?? defaultWorkers(), job.height));
    for (let index = 0; index < count; index++) this.startWorker(job, workerRows(job.height, index, count));
    this.showStatus();
  }

  get state(): PhotoState {
    return {
      open: !this.closed,
      width: this.accumulator.width,
      height: this.accumulator.height,
      workers: this.workers.length,
      samplesPerPixel: this.accumulator.samplesPerPixel,
      triangles: this.triangles,
      error: this.error,
    };
  }

  /** The picture so far as RGBA bytes (what the overlay shows), for tests and for Save. */
  pixels(): Uint8ClampedArray<ArrayBuffer> {
    return this.accumulator.toRgba();
  }

  close(): void {
    if (this.closed) return;
    this.closed = true;
    for (const worker of this.workers) worker.terminate();
    this.options.canvas.ownerDocument.defaultView?.removeEventListener('resize', this.place);
    this.element.remove();
    this.options.onClose();
  }

  private startWorker(job: PhotoJob, rows: number[]): void {
    const worker = new Worker(new URL('./photo-worker.ts', import.meta.url), { type: 'module' });
    worker.onmessage = (event: MessageEvent<PhotoWorkerMessage>) => {
      const message = event.data;
      if (message.kind === 'ready') this.triangles = message.triangles;
      else if (message.kind === 'pass') {
        this.accumulator.add(message.rows, message.pixels);
        this.queueDraw();
      } else this.fail(message.message);
      this.showStatus();
    };
    worker.onerror = (event) => this.fail(event.message || 'a photo worker failed to start');
    worker.postMessage({ job, rows } satisfies PhotoWorkerStart);
    this.workers.push(worker);
  }

  private fail(message: string): void {
    this.error = `photo mode: ${message}`;
    for (const worker of this.workers) worker.terminate();
    this.showStatus();
  }

  /** Draws at most once an animation frame, however many passes arrive in it. */
  private queueDraw(): void {
    if (this.drawQueued) return;
    this.drawQueued = true;
    requestAnimationFrame(() => {
      this.drawQueued = false;
      if (this.closed) return;
      const { width, height } = this.accumulator;
      const image = new ImageData(this.accumulator.toRgba(), width, height);
      this.picture.getContext('2d')?.putImageData(image, 0, 0);
    });
  }

  private showStatus(): void {
    if (this.error) {
      this.status.textContent = this.error;
      return;
    }
    const seconds = (performance.now() - this.startedAt) / 1000;
    const { width, height, samplesPerPixel } = this.accumulator;
    this.status.textContent =
      `path traced · ${samplesPerPixel} spp · ${seconds.toFixed(1)} s · ${width}×${height} · ` +
      `${this.workers.length} worker${this.workers.length === 1 ? '' : 's'}` +
      (this.triangles ? ` · ${this.triangles.toLocaleString('en')} triangles` : ' · building the BVH…');
  }

  /** The photo covers the left `percent` of the frame; the raster frame shows to its right. */
  private setSplit(percent: number): void {
    this.picture.style.clipPath = `inset(0 ${100 - percent}% 0 0)`;
  }

  /** Over the canvas, wherever the page's layout puts it. */
  private readonly place = () => {
    const box = this.options.canvas.getBoundingClientRect();
    Object.assign(this.picture.style, {
      left: `${box.left}px`,
      top: `${box.top}px`,
      width: `${box.width}px`,
      height: `${box.height}px`,
    });
  };

  private async save(): Promise<void> {
    const { downloadCanvasPng } = await import('../ui/screenshot');
    await downloadCanvasPng(this.picture, this.options.fileName);
  }
}

function defaultWorkers(): number {
  return Math.max(1, (navigator.hardwareConcurrency || 2) - 1);
}
