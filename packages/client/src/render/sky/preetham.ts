/**
 * The clear sky of Preetham, Shirley and Smits, "A Practical Analytic Model for Daylight" (SIGGRAPH 1999),
 * written from the paper: the luminance Y and chromaticities x, y of the sky in a direction are the
 * zenith's values times Perez's distribution F(θ, γ) / F(0, θs), θ the direction's angle from the zenith
 * and γ its angle from the sun, with coefficients linear in the turbidity T (the paper's appendix A.2).
 * The sky of chapter 7's skybox (book 7.7.3) follows the sun of chapter 6's time of day.
 */

export type Vec3 = readonly [number, number, number];

interface Perez {
  a: number;
  b: number;
  c: number;
  d: number;
  e: number;
}

/** The paper's distribution coefficients for Y, x and y at turbidity T. */
export function perezCoefficients(turbidity: number): { Y: Perez; x: Perez; y: Perez } {
  const t = turbidity;
  return {
    Y: {
      a: 0.1787 * t - 1.463,
      b: -0.3554 * t + 0.4275,
      c: -0.0227 * t + 5.3251,
      d: 0.1206 * t - 2.5771,
      e: -0.067 * t + 0.3703,
    },
    x: {
      a: -0.0193 * t - 0.2592,
      b: -0.0665 * t + 0.0008,
      c: -0.0004 * t + 0.2125,
      d: -0.0641 * t - 0.8989,
      e: -0.0033 * t + 0.0452,
    },
    y: {
      a: -0.0167 * t - 0.2608,
      b: -0.095 * t + 0.0092,
      c: -0.0079 * t + 0.2102,
      d: -0.0441 * t - 1.6537,
      e: -0.0109 * t + 0.0529,
    },
  };
}

/** Perez's F(θ, γ) = (1 + A e^(B / cos θ)) (1 + C e^(D γ) + E cos² γ). */
export function perez(p: Perez, cosTheta: number, gamma: number): number {
  const cosGamma = Math.cos(gamma);
  return (1 + p.a * Math.exp(p.b / cosTheta)) * (1 + p.c * Math.exp(p.d * gamma) + p.e * cosGamma * cosGamma);
}

/** The zenith's luminance (kcd/m²) and chromaticity for the sun θs from the zenith (the paper's A.2). */
export function zenith(turbidity: number, thetaSun: number): { Y: number; x: number; y: number } {
  const t = turbidity;
  const chi = (4 / 9 - t / 120) * (Math.PI - 2 * thetaSun);
  const Y = (4.0453 * t - 4.971) * Math.tan(chi) - 0.2155 * t + 2.4192;
  const s = thetaSun;
  const s2 = s * s;
  const s3 = s2 * s;
  const x =
    t * t * (0.00166 * s3 - 0.00375 * s2 + 0.00209 * s) +
    t * (-0.02903 * s3 + 0.06377 * s2 - 0.03202 * s + 0.00394) +
    (0.11693 * s3 - 0.21196 * s2 + 0.06052 * s + 0.25886);
  const y =
    t * t * (0.00275 * s3 - 0.0061 * s2 + 0.00317 * s) +
    t * (-0.04214 * s3 + 0.0897 * s2 - 0.04153 * s + 0.00516) +
    (0.15346 * s3 - 0.26756 * s2 + 0.0667 * s + 0.26688);
  return { Y, x, y };
}

/** CIE xyY to linear sRGB (Rec. 709 primaries, D65). */
export function xyYToLinearRgb(x: number, y: number, Y: number): [number, number, number] {
  const X = (x / y) * Y;
  const Z = ((1 - x - y) / y) * Y;
  return [
    3.2406 * X - 1.5372 * Y - 0.4986 * Z,
    -0.9689 * X + 1.8758 * Y + 0.0415 * Z,
    0.0557 * X - 0.204 * Y + 1.057 * Z,
  ];
}

/** The sun never sets for the model: below this far from the zenith its formulas leave their range. */
const lowestSun = Math.PI / 2 - 0.02;

/**
 * The sky's colour towards each unit direction (y up) for a sun towards `sun`, linear RGB with the
 * zenith's luminance 1 (the caller scales it to the scene's units). Directions below the horizon take
 * the horizon's colour (the ground hides them; reflections of the ground see a plain horizon).
 */
export function preethamSky(sun: Vec3, turbidity = 3): (direction: Vec3) => [number, number, number] {
  if (!(turbidity >= 1.7 && turbidity <= 10))
    throw new Error(`render: sky: turbidity must be in [1.7, 10] (the paper's range), got ${turbidity}`);
  const sunLength = Math.hypot(sun[0], sun[1], sun[2]);
  if (!(sunLength > 0)) throw new Error('render: sky: the sun direction is zero');
  const s: Vec3 = [sun[0] / sunLength, sun[1] / sunLength, sun[2] / sunLength];
  const thetaSun = Math.min(Math.acos(Math.max(-1, Math.min(1, s[1]))), lowestSun);
  const coefficients = perezCoefficients(turbidity);
  const z = zenith(turbidity, thetaSun);
  const atZenith = {
    Y: perez(coefficients.Y, 1, thetaSun),
    x: perez(coefficients.x, 1, thetaSun),
    y: perez(coefficients.y, 1, thetaSun),
  };
  return (direction) => {
    const length = Math.hypot(direction[0], direction[1], direction[2]);
    const d = [direction[0] / length, direction[1] / length, direction[2] / length];
    const cosTheta = Math.max(d[1], 0.02);
    const cosGamma = Math.max(-1, Math.min(1, d[0] * s[0] + d[1] * s[1] + d[2] * s[2]));
    const gamma = Math.acos(cosGamma);
    const Y = perez(coefficients.Y, cosTheta, gamma) / atZenith.Y;
    const x = (z.x * perez(coefficients.x, cosTheta, gamma)) / atZenith.x;
    const y = (z.y * perez(coefficients.y, cosTheta, gamma)) / atZenith.y;
    const rgb = xyYToLinearRgb(x, y, Y);
    return [Math.max(0, rgb[0]), Math.max(0, rgb[1]), Math.max(0, rgb[2])];
  };
}

/**
 * The world direction through the centre of texel (i, j) of cube face `face` (GL's order +x −x +y −y +z −z,
 * row j = 0 first in memory), by the GL specification's face table (book 7.7.2, cube mapping).
 */
export function cubeTexelDirection(
  face: number,
  i: number,
  j: number,
  size: number,
): [number, number, number] {
  const sc = (2 * (i + 0.5)) / size - 1;
  const tc = (2 * (j + 0.5)) / size - 1;
  switch (face) {
    case 0:
      return [1, -tc, -sc];
    case 1:
      return [-1, -tc, sc];
    case 2:
      return [sc, 1, tc];
    case 3:
      return [sc, -1, -tc];
    case 4:
      return [sc, -tc, 1];
    case 5:
      return [-sc, -tc, -1];
    default:
      throw new Error(`render: cube face must be 0…5, got ${face}`);
  }
}

/** Six faces of `size`² RGBA float texels of `radiance` by direction (what the sky's cube map holds). */
export function cubeFaces(size: number, radiance: (direction: Vec3) => readonly number[]): Float32Array[] {
  return [0, 1, 2, 3, 4, 5].map((face) => {
    const texels = new Float32Array(size * size * 4);
    for (let j = 0; j < size; j++)
      for (let i = 0; i < size; i++) {
        const c = radiance(cubeTexelDirection(face, i, j, size));
        texels.set([c[0], c[1], c[2], 1], (j * size + i) * 4);
      }
    return texels;
  });
}
