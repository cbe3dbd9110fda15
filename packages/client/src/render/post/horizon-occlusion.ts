/**
 * Horizon-based ambient occlusion (book chapter 10, "Ambient occlusion and screen-space AO"; the book
 * has no client for it): the CPU reference of what `shaders/ssao.frag.glsl` computes per pixel.
 *
 * The book integrates, over the directions θ round the point, how far the horizon h(θ) rises above the
 * tangent t(θ): A(p) = (1/2π) ∫ (sin h(θ) − sin t(θ)) W dθ (10.24), both angles read from the depth
 * buffer in the view plane's frame. We measure the horizon in the tangent frame itself (the angle above
 * the tangent plane, the H of 10.23 before it is split into h − t): under a perspective camera the
 * samples of a flat ground do not lie in the view plane's (x′, z) slice, and sin h − sin t would darken
 * open ground; in the tangent frame a plane's samples lie on it and occlude nothing. The discrete sum is
 * (1/N_d) Σ_{i=0}^{N_d−1} (the book prints 1/(2π) and a sum to N_d), with HBAO's fall-off W = 1 − r²/R²
 * applied to each rise of the horizon. A is the occluded share (0 open, 1 closed); the ambient light is
 * scaled by 1 − intensity · A.
 */

export type Vec3 = readonly [number, number, number];

/** The view-space position (metres, eye at the origin) the depth buffer holds at a pixel, null off it. */
export type PositionAt = (x: number, y: number) => Vec3 | null;

export interface HorizonSampling {
  /** N_d, directions round the point. */
  directions: number;
  /** Samples along each direction. */
  steps: number;
  /** R, metres: samples farther than this occlude nothing. */
  radius: number;
  /** How far the samples reach on the screen, pixels (R projected at the point's depth). */
  radiusPixels: number;
  /** Turns the directions (fraction of one direction's angle) and shifts the samples (fraction of a step). */
  rotation?: number;
  jitter?: number;
  /** Sine of the angle above the tangent plane a horizon must rise before it counts (hides depth noise). */
  bias?: number;
  /** false: W = 1 (the book's generic weight), for the analytic cases. */
  falloff?: boolean;
}

/**
 * How far the horizon rises in one screen direction: Σ over the samples that lift it of W(r) times
 * the rise of its sine above the tangent plane, scaled so a horizon at 90° gives 1.
 */
export function directionOcclusion(
  positionAt: PositionAt,
  pixel: readonly [number, number],
  point: Vec3,
  normal: Vec3,
  direction: readonly [number, number],
  sampling: HorizonSampling,
): number {
  const bias = sampling.bias ?? 0;
  const jitter = sampling.jitter ?? 0.5;
  let sinHorizon = bias;
  let occlusion = 0;
  for (let j = 0; j < sampling.steps; j++) {
    const r = (sampling.radiusPixels * (j + jitter)) / sampling.steps;
    const sample = positionAt(
      Math.round(pixel[0] + direction[0] * r),
      Math.round(pixel[1] + direction[1] * r),
    );
    if (!sample) continue;
    const d: Vec3 = [sample[0] - point[0], sample[1] - point[1], sample[2] - point[2]];
    const distance = Math.hypot(d[0], d[1], d[2]);
    if (distance < 1e-6 || distance > sampling.radius) continue;
    const sinElevation = (d[0] * normal[0] + d[1] * normal[1] + d[2] * normal[2]) / distance;
    if (sinElevation <= sinHorizon) continue;
    const weight =
      sampling.falloff === false ? 1 : 1 - (distance * distance) / (sampling.radius * sampling.radius);
    occlusion += weight * (sinElevation - sinHorizon);
    sinHorizon = sinElevation;
  }
  return occlusion / (1 - bias);
}

/** A(p), the occluded share of the hemisphere: the mean over N_d directions of `directionOcclusion`. */
export function horizonOcclusion(
  positionAt: PositionAt,
  pixel: readonly [number, number],
  normal: Vec3,
  sampling: HorizonSampling,
): number {
  if (!(sampling.directions >= 1 && sampling.steps >= 1))
    throw new Error(`ssao: ${sampling.directions} directions × ${sampling.steps} steps must both be ≥ 1`);
  if (!(sampling.radius > 0)) throw new Error(`ssao: radius ${sampling.radius} m must be > 0`);
  const point = positionAt(pixel[0], pixel[1]);
  if (!point) throw new Error(`ssao: pixel ${pixel[0]}, ${pixel[1]} has no surface`);
  const rotation = sampling.rotation ?? 0;
  let sum = 0;
  for (let i = 0; i < sampling.directions; i++) {
    const angle = (2 * Math.PI * (i + rotation)) / sampling.directions;
    sum += directionOcclusion(positionAt, pixel, point, normal, [Math.cos(angle), Math.sin(angle)], sampling);
  }
  return sum / sampling.directions;
}

/** The ambient light's factor the AO buffer holds: 1 − intensity · A, within [0, 1]. */
export function ambientFactor(occlusion: number, intensity: number): number {
  return Math.min(1, Math.max(0, 1 - intensity * occlusion));
}

/**
 * The weight of a sample in the AO buffer's bilateral blur: a Gaussian of its distance, pixels, times a
 * Gaussian of its depth's relative difference from the pixel's, so occlusion does not leak across the
 * edge of a building onto the sky or the road behind it (the depth-aware blur keeps edges sharp).
 */
export function bilateralWeight(
  offset: number,
  sigmaPixels: number,
  pixelDepth: number,
  sampleDepth: number,
  depthSharpness: number,
): number {
  const relative = (sampleDepth - pixelDepth) / Math.max(pixelDepth, 1e-4);
  return (
    Math.exp(-(offset * offset) / (2 * sigmaPixels * sigmaPixels)) *
    Math.exp(-(relative * relative) * depthSharpness * depthSharpness)
  );
}
