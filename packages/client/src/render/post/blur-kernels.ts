/**
 * The blur kernels of book §10.1.1 Blurring, as one-dimensional weights: both the box filter and the
 * Gaussian are separable, so the 2D filter is a horizontal pass followed by a vertical one with the same
 * weights, (2N + 1) + (2N + 1) taps per pixel instead of (2N + 1)². The shaders of the blur passes take
 * these weights as uniforms; this file is also the CPU reference the unit tests check them against.
 */

/** Largest radius N a blur pass supports (the shader's constant loop bound). */
export const maxBlurRadius = 24;

/** The box filter of radius N (book eq. 10.2 is N = 2): 2N + 1 equal weights summing to 1. */
export function boxWeights(radius: number): Float32Array {
  checkRadius(radius);
  return new Float32Array(2 * radius + 1).fill(1 / (2 * radius + 1));
}

/**
 * The Gaussian of standard deviation σ (book eqs. 10.3–10.4; the book prints 2σ where the exponent has
 * 2σ², and 1/(2πσ) where the normalised 2D Gaussian has 1/(2πσ²) — normalising makes the constant
 * irrelevant), cut at N = ⌈3σ⌉ as the book suggests and normalised so the weights sum to 1.
 */
export function gaussianWeights(sigma: number): Float32Array {
  if (!(sigma > 0)) throw new Error(`blur: sigma ${sigma} must be > 0`);
  const radius = gaussianRadius(sigma);
  const weights = new Float32Array(2 * radius + 1);
  let sum = 0;
  for (let i = -radius; i <= radius; i++) {
    const w = Math.exp(-(i * i) / (2 * sigma * sigma));
    weights[i + radius] = w;
    sum += w;
  }
  for (let i = 0; i < weights.length; i++) weights[i] /= sum;
  return weights;
}

/** N = ⌈3σ⌉ (the Gaussian's support "practically limited to 3σ"), capped at `maxBlurRadius`. */
export function gaussianRadius(sigma: number): number {
  return Math.min(maxBlurRadius, Math.max(1, Math.ceil(3 * sigma)));
}

/**
 * The box radius whose filter has standard deviation σ: a box of 2N + 1 texels has variance N(N + 1)/3,
 * so N is the nearest integer to (√(1 + 12σ²) − 1)/2 (at least 1), and `blur=box` and `blur=gaussian`
 * with one σ blur by about as much.
 */
export function boxRadiusForSigma(sigma: number): number {
  if (!(sigma > 0)) throw new Error(`blur: sigma ${sigma} must be > 0`);
  return Math.min(maxBlurRadius, Math.max(1, Math.round((Math.sqrt(1 + 12 * sigma * sigma) - 1) / 2)));
}

/** The 1D weights of the `blur` setting's filter for this σ. */
export function blurWeights(kind: 'box' | 'gaussian', sigma: number): Float32Array {
  return kind === 'box' ? boxWeights(boxRadiusForSigma(sigma)) : gaussianWeights(sigma);
}

/** Taps per pixel of a blur of radius N: separable, two passes of 2N + 1; in 2D, (2N + 1)². */
export function tapsPerPixel(radius: number, separable: boolean): number {
  const side = 2 * radius + 1;
  return separable ? 2 * side : side * side;
}

function checkRadius(radius: number): void {
  if (!(Number.isInteger(radius) && radius >= 0 && radius <= maxBlurRadius))
    throw new Error(`blur: radius ${radius} must be an integer in [0, ${maxBlurRadius}]`);
}

/** A one-channel image, row-major, for the CPU reference. */
export interface GreyImage {
  width: number;
  height: number;
  pixels: Float64Array;
}

/** Clamped lookup (the post targets sample with CLAMP_TO_EDGE). */
function at(image: GreyImage, x: number, y: number): number {
  const cx = Math.min(image.width - 1, Math.max(0, x));
  const cy = Math.min(image.height - 1, Math.max(0, y));
  return image.pixels[cy * image.width + cx];
}

/** One pass of a separable blur along x or y with 1D weights (what one blur pass's shader does). */
export function blurPass(image: GreyImage, weights: ArrayLike<number>, axis: 'x' | 'y'): GreyImage {
  const radius = (weights.length - 1) / 2;
  const out = new Float64Array(image.pixels.length);
  for (let y = 0; y < image.height; y++)
    for (let x = 0; x < image.width; x++) {
      let sum = 0;
      for (let i = -radius; i <= radius; i++)
        sum += weights[i + radius] * (axis === 'x' ? at(image, x + i, y) : at(image, x, y + i));
      out[y * image.width + x] = sum;
    }
  return { width: image.width, height: image.height, pixels: out };
}

/** The 2D filter of book eq. 10.1 with the kernel w(i)·w(j) (the product of two 1D kernels). */
export function blur2D(image: GreyImage, weights: ArrayLike<number>): GreyImage {
  const radius = (weights.length - 1) / 2;
  const out = new Float64Array(image.pixels.length);
  for (let y = 0; y < image.height; y++)
    for (let x = 0; x < image.width; x++) {
      let sum = 0;
      for (let j = -radius; j <= radius; j++)
        for (let i = -radius; i <= radius; i++)
          sum += weights[i + radius] * weights[j + radius] * at(image, x + i, y + j);
      out[y * image.width + x] = sum;
    }
  return { width: image.width, height: image.height, pixels: out };
}

/** Unsharp masking (book, chapter 10 "Sharpen"): I + λ (I − I_smooth), per pixel. */
export function unsharpMask(image: GreyImage, smooth: GreyImage, amount: number): GreyImage {
  const out = new Float64Array(image.pixels.length);
  for (let i = 0; i < out.length; i++)
    out[i] = image.pixels[i] + amount * (image.pixels[i] - smooth.pixels[i]);
  return { width: image.width, height: image.height, pixels: out };
}
