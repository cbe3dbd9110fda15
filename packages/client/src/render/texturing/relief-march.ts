/**
 * Relief mapping on the CPU (chapter 9, ray-traced impostors and relief mapping, Figure 9.12 "the way
 * height field is ray traced by the fragment shader"): the reference of texturing.frag.glsl's
 * `reliefUv`, step for step, so a unit test can check the march against an analytic answer.
 *
 * The height field h(u, v) ∈ [0, 1] lies under the surface: h = 1 is the polygon itself, h = 0 is
 * `depth` metres below it. The view ray enters the polygon at `uv` and goes down, away from the eye;
 * `toEye` is the direction to the eye in the tangent frame (x along u, y along v, z out of the surface,
 * unit length), and `tile` the metres one unit of u and of v spans, so the march moves in texture
 * units while depth is in metres.
 */

export type ReliefMode = 'parallax' | 'pom';

export interface ReliefMarch {
  /** Linear-search steps from the surface down to the deepest level (the shader's, for a ray along the normal). */
  minSteps: number;
  /** The same at grazing incidence: the count grows as the ray flattens. */
  maxSteps: number;
  /** Halvings of the last step (binary-search refinement). */
  refinements: number;
}

/** The shader's march (texturing.frag.glsl must use the same numbers). */
export const reliefMarch: ReliefMarch = { minSteps: 8, maxSteps: 32, refinements: 6 };

/** Below this the ray is treated as this flat: at true grazing incidence the offset would be unbounded. */
export const minimumToEyeZ = 0.08;

/**
 * The texture coordinates the relief shows at `uv`: with `parallax`, the offset of parallax mapping with
 * offset limiting (uv shifted along the view by the depth read at `uv`, not divided by the cosine: the
 * shift stays bounded at grazing angles); with `pom`, parallax occlusion mapping: the ray marched in
 * equal depth steps until it is below the height field, then the crossing refined by halving.
 */
export function reliefUv(
  heightAt: (u: number, v: number) => number,
  uv: readonly [number, number],
  toEye: readonly [number, number, number],
  depth: number,
  tile: readonly [number, number],
  mode: ReliefMode,
  march: ReliefMarch = reliefMarch,
): [number, number] {
  const [u0, v0] = uv;
  if (mode === 'parallax') {
    const below = 1 - heightAt(u0, v0);
    return [u0 - (toEye[0] * depth * below) / tile[0], v0 - (toEye[1] * depth * below) / tile[1]];
  }
  const z = Math.max(toEye[2], minimumToEyeZ);
  // Texture units the ray moves per unit of depth fraction (from the surface, 0, to the bottom, 1).
  const du = (-toEye[0] / z) * (depth / tile[0]);
  const dv = (-toEye[1] / z) * (depth / tile[1]);
  const steps = Math.round(march.maxSteps + (march.minSteps - march.maxSteps) * Math.abs(toEye[2]));
  const step = 1 / steps;
  const below = (d: number) => d >= 1 - heightAt(u0 + du * d, v0 + dv * d);
  let d = 0;
  for (let i = 0; i < steps && !below(d); i++) d += step;
  if (!below(d)) d = 1;
  // The crossing lies between the last depth above the field and the first below it.
  let above = Math.max(0, d - step);
  let under = d;
  if (d > 0)
    for (let i = 0; i < march.refinements; i++) {
      const middle = (above + under) / 2;
      if (below(middle)) under = middle;
      else above = middle;
    }
  return [u0 + du * under, v0 + dv * under];
}
