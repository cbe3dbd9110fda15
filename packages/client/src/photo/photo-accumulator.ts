import { toneMapToSrgb } from '@nvmc/trace';

/**
 * The photo's running mean (book §11.2: a pixel's colour is the sum of N estimates divided by N): each
 * pass a worker sends adds one sample per pixel of its rows, so rows may be a pass apart while the
 * workers run; every row is divided by its own count.
 */
export class PhotoAccumulator {
  readonly width: number;
  readonly height: number;
  private readonly sum: Float64Array;
  private readonly rowSamples: Uint32Array;

  constructor(width: number, height: number) {
    if (!(Number.isInteger(width) && width > 0 && Number.isInteger(height) && height > 0))
      throw new Error(`photo mode: a picture of ${width} × ${height} pixels is not possible`);
    this.width = width;
    this.height = height;
    this.sum = new Float64Array(width * height * 3);
    this.rowSamples = new Uint32Array(height);
  }

  /** Adds one sample per pixel of `rows` (`pixels`: 3 floats a pixel, the rows one after another). */
  add(rows: readonly number[], pixels: Float32Array): void {
    const rowFloats = this.width * 3;
    if (pixels.length !== rows.length * rowFloats)
      throw new Error(`photo mode: ${pixels.length} floats for ${rows.length} rows of ${this.width} pixels`);
    rows.forEach((y, k) => {
      if (!(Number.isInteger(y) && y >= 0 && y < this.height))
        throw new Error(`photo mode: row ${y} is outside the picture`);
      const at = y * rowFloats;
      for (let i = 0; i < rowFloats; i++) this.sum[at + i] += pixels[k * rowFloats + i];
      this.rowSamples[y]++;
    });
  }

  /** Samples per pixel every row has (the least of the rows). */
  get samplesPerPixel(): number {
    let least = Number.POSITIVE_INFINITY;
    for (const n of this.rowSamples) least = Math.min(least, n);
    return least;
  }

  /** The mean radiance, linear RGB, 3 floats a pixel; rows without a sample yet are black. */
  mean(): Float32Array {
    const out = new Float32Array(this.width * this.height * 3);
    const rowFloats = this.width * 3;
    for (let y = 0; y < this.height; y++) {
      const n = this.rowSamples[y];
      if (n === 0) continue;
      for (let i = y * rowFloats; i < (y + 1) * rowFloats; i++) out[i] = this.sum[i] / n;
    }
    return out;
  }

  /** The picture as sRGB bytes (RGBA), tone-mapped as `nvmc render` writes its PNG. */
  toRgba(): Uint8ClampedArray<ArrayBuffer> {
    const bytes = toneMapToSrgb({ width: this.width, height: this.height, pixels: this.mean() });
    return new Uint8ClampedArray(bytes);
  }
}
