import { cubeTexelDirection } from '../sky/preetham';

/**
 * Diffuse image-based lighting from nine spherical-harmonic coefficients (chapter 7, environment
 * mapping, beyond the book: Ramamoorthi and Hanrahan's irradiance environment map). A cube map's radiance
 * L(ω) is projected onto the real spherical harmonics of bands 0–2, and the irradiance a surface facing n
 * gets, E(n) = ∫ L(ω) max(0, n·ω) dω, is the same nine coefficients each scaled by the cosine lobe's own
 * coefficient of its band (π, 2π/3, π/4). Convention: E is irradiance, so a constant sky of radiance L
 * gives E = π·L, and a Lambertian surface of albedo ρ reflects ρ/π · E (book eq. 6.19), as the sun's
 * irradiance is used in the lit shader.
 */

/** The cosine lobe's coefficient per band, Â_l (l = 0, 1, 2). */
export const cosineLobeBands = [Math.PI, (2 * Math.PI) / 3, Math.PI / 4] as const;

/** The band of each of the nine coefficients, in the order `basis` writes them. */
const bandOf = [0, 1, 1, 1, 2, 2, 2, 2, 2] as const;

/** The nine real spherical harmonics at a unit direction (x, y, z), into `out`. */
export function basis(
  x: number,
  y: number,
  z: number,
  out: Float64Array = new Float64Array(9),
): Float64Array {
  out[0] = 0.282094792;
  out[1] = 0.488602512 * y;
  out[2] = 0.488602512 * z;
  out[3] = 0.488602512 * x;
  out[4] = 1.092548431 * x * y;
  out[5] = 1.092548431 * y * z;
  out[6] = 0.315391565 * (3 * z * z - 1);
  out[7] = 1.092548431 * x * z;
  out[8] = 0.546274215 * (x * x - y * y);
  return out;
}

/** The solid angle of the part of a cube face (at distance 1) from (0, 0) to (x, y), signed. */
function cornerArea(x: number, y: number): number {
  return Math.atan2(x * y, Math.sqrt(x * x + y * y + 1));
}

/** The exact solid angle of texel (i, j) of a cube face of `size`² texels (the six faces sum to 4π). */
export function texelSolidAngle(i: number, j: number, size: number): number {
  const x0 = (2 * i) / size - 1;
  const x1 = (2 * (i + 1)) / size - 1;
  const y0 = (2 * j) / size - 1;
  const y1 = (2 * (j + 1)) / size - 1;
  return cornerArea(x0, y0) - cornerArea(x0, y1) - cornerArea(x1, y0) + cornerArea(x1, y1);
}

/**
 * The radiance of a cube map (six faces of size² RGBA floats, GL's order +x −x +y −y +z −z, as
 * sky/sky-cube.ts holds them) projected on the nine harmonics: 27 numbers, RGB per coefficient.
 * `below`, when given, replaces the radiance of directions under the horizon (y < 0: the ground hides
 * the sky there and sends back its own light).
 */
export function projectCube(
  faces: readonly Float32Array[],
  size: number,
  below: readonly number[] | null = null,
): Float64Array {
  if (faces.length !== 6 || faces.some((f) => f.length !== size * size * 4))
    throw new Error(`render: spherical harmonics take 6 cube faces of ${size * size * 4} floats`);
  const coefficients = new Float64Array(27);
  const y = new Float64Array(9);
  for (let face = 0; face < 6; face++) {
    const texels = faces[face];
    for (let j = 0; j < size; j++)
      for (let i = 0; i < size; i++) {
        const d = cubeTexelDirection(face, i, j, size);
        const length = Math.hypot(d[0], d[1], d[2]);
        basis(d[0] / length, d[1] / length, d[2] / length, y);
        const w = texelSolidAngle(i, j, size);
        const k = (j * size + i) * 4;
        const ground = below !== null && d[1] < 0;
        for (let c = 0; c < 3; c++) {
          const radiance = ground ? below[c] : texels[k + c];
          for (let n = 0; n < 9; n++) coefficients[n * 3 + c] += radiance * y[n] * w;
        }
      }
  }
  return coefficients;
}

/**
 * The coefficients the lit shader takes (`uIblIrradiance`): each scaled by its band's cosine lobe, so
 * E(n) = Σ coefficient · Y(n), the shader's polynomial, as Float32 for the uniform.
 */
export function irradianceCoefficients(radiance: Float64Array): Float32Array {
  const out = new Float32Array(27);
  for (let n = 0; n < 9; n++)
    for (let c = 0; c < 3; c++) out[n * 3 + c] = radiance[n * 3 + c] * cosineLobeBands[bandOf[n]];
  return out;
}

/** The irradiance E(n) (RGB) a surface facing the unit normal n gets, from projected radiance. */
export function irradianceAt(radiance: Float64Array, n: readonly number[]): [number, number, number] {
  const y = basis(n[0], n[1], n[2]);
  const e: [number, number, number] = [0, 0, 0];
  for (let k = 0; k < 9; k++)
    for (let c = 0; c < 3; c++) e[c] += cosineLobeBands[bandOf[k]] * radiance[k * 3 + c] * y[k];
  return e;
}
