/**
 * Chapter 10's exercise of an ambient-occlusion map baked from the street's height (book chapter 10,
 * ambient occlusion: the share of the hemisphere over a point that the surface round it leaves open to
 * the sky), the texture-space twin of the client's screen-space AO (render/passes/ssao-pass.ts): for
 * each texel, `directions` rays along the surface, each marched `radius` texels over the height field,
 * keep the highest horizon, and a ray's horizon at elevation h hides sin h of its slice of the sky
 * (horizon-based AO on a flat tangent plane). 1 is open ground, less in grooves and at the foot of a
 * stone. The height field wraps, like the textures it is baked for, and the bake has no randomness.
 */
export interface OcclusionOptions {
  /** Rays per texel, evenly spaced round the circle (the first along +x). */
  directions?: number;
  /** How far each ray marches, texels (one texel a step). */
  radius?: number;
}

/** A height field sampled at each texel's centre, row 0 at v = 0 (as `paintImage` paints). */
export function heightField(
  width: number,
  height: number,
  heightAt: (u: number, v: number) => number,
): Float32Array {
  const h = new Float32Array(width * height);
  for (let y = 0; y < height; y++)
    for (let x = 0; x < width; x++) h[y * width + x] = heightAt((x + 0.5) / width, (y + 0.5) / height);
  return h;
}

/**
 * The occlusion of every texel of `heights` (width × height, in texel units: a height of 1 stands one
 * texel above the plane; `normalMapFromHeight`'s surface is `strength` × its height), 1 open, 0 closed.
 */
export function horizonOcclusion(
  heights: Float32Array,
  width: number,
  height: number,
  { directions = 8, radius = 8 }: OcclusionOptions = {},
): Float32Array {
  if (heights.length !== width * height)
    throw new Error(`ambient occlusion: ${heights.length} heights for a ${width}×${height} field`);
  if (!Number.isInteger(directions) || directions < 1)
    throw new Error(`ambient occlusion: directions must be an integer ≥ 1, got ${directions}`);
  if (!Number.isInteger(radius) || radius < 1)
    throw new Error(`ambient occlusion: radius must be an integer ≥ 1, got ${radius}`);
  const at = (x: number, y: number) =>
    heights[(((y % height) + height) % height) * width + (((x % width) + width) % width)];
  // Bilinear between the four texel centres round (x, y), wrapping.
  const sample = (x: number, y: number) => {
    const x0 = Math.floor(x);
    const y0 = Math.floor(y);
    const fx = x - x0;
    const fy = y - y0;
    const top = at(x0, y0) * (1 - fx) + at(x0 + 1, y0) * fx;
    const bottom = at(x0, y0 + 1) * (1 - fx) + at(x0 + 1, y0 + 1) * fx;
    return top * (1 - fy) + bottom * fy;
  };
  // Unit steps, rounded where they are (nearly) axis-aligned so a ray along x stays on its row.
  const steps = Array.from({ length: directions }, (_, k) => {
    const angle = (2 * Math.PI * k) / directions;
    const round = (v: number) => (Math.abs(v) < 1e-12 ? 0 : v);
    return [round(Math.cos(angle)), round(Math.sin(angle))];
  });
  const occlusion = new Float32Array(width * height);
  for (let y = 0; y < height; y++) {
    for (let x = 0; x < width; x++) {
      const here = at(x, y);
      let hidden = 0;
      for (const [dx, dy] of steps) {
        // The horizon's slope: the steepest rise seen along the ray.
        let slope = 0;
        for (let s = 1; s <= radius; s++)
          slope = Math.max(slope, (sample(x + dx * s, y + dy * s) - here) / s);
        hidden += slope / Math.hypot(1, slope);
      }
      occlusion[y * width + x] = 1 - hidden / directions;
    }
  }
  return occlusion;
}
