import { describe, expect, it } from 'vitest';
import {
  basis,
  irradianceAt,
  irradianceCoefficients,
  projectCube,
  texelSolidAngle,
} from '../../../src/render/ibl/spherical-harmonics';
import { cubeFaces } from '../../../src/render/sky/preetham';

const size = 32;

describe('irradiance from nine spherical harmonics', () => {
  it('gives the six faces of a cube their whole 4π of solid angle', () => {
    let total = 0;
    for (let j = 0; j < size; j++) for (let i = 0; i < size; i++) total += texelSolidAngle(i, j, size);
    expect(6 * total).toBeCloseTo(4 * Math.PI, 10);
  });

  it('turns a constant sky of radiance L into irradiance π·L in every direction (E convention)', () => {
    const L = [0.7, 1.3, 2.1];
    const radiance = projectCube(
      cubeFaces(size, () => L),
      size,
    );
    for (const n of [
      [0, 1, 0],
      [0, -1, 0],
      [1, 0, 0],
      [0.6, 0, 0.8],
    ]) {
      const e = irradianceAt(radiance, n);
      for (let c = 0; c < 3; c++) expect(e[c]).toBeCloseTo(Math.PI * L[c], 4);
    }
  });

  it('turns a sky bright only above into the cosine lobe integral π(1 + cos θ)/2', () => {
    const radiance = projectCube(
      cubeFaces(size, (d) => (d[1] > 0 ? [1, 1, 1] : [0, 0, 0])),
      size,
    );
    for (const theta of [0, Math.PI / 4, Math.PI / 2, (3 * Math.PI) / 4, Math.PI]) {
      const n = [Math.sin(theta), Math.cos(theta), 0];
      const expected = (Math.PI * (1 + Math.cos(theta))) / 2;
      // The cube's texels sample the step at the horizon: within 0.1 % of π.
      expect(Math.abs(irradianceAt(radiance, n)[0] - expected)).toBeLessThan(3e-3);
    }
  });

  it('replaces what is under the horizon with the ground when asked', () => {
    const radiance = projectCube(
      cubeFaces(size, () => [1, 1, 1]),
      size,
      [0, 0, 0],
    );
    expect(Math.abs(irradianceAt(radiance, [0, 1, 0])[1] - Math.PI)).toBeLessThan(3e-3);
    expect(Math.abs(irradianceAt(radiance, [0, -1, 0])[1])).toBeLessThan(3e-3);
  });

  it('matches a brute-force cosine integral over the cube for a sky that varies', () => {
    // A sky with band 0–1 content only: SH9 represents its irradiance exactly.
    const sky = (d: readonly number[]) => {
      const l = Math.hypot(d[0], d[1], d[2]);
      return [1 + (0.5 * d[0]) / l, 1 + (0.8 * d[1]) / l, 1 - (0.3 * d[2]) / l];
    };
    const faces = cubeFaces(size, sky);
    const radiance = projectCube(faces, size);
    const n = [0.36, 0.48, 0.8];
    const brute = [0, 0, 0];
    const directions = cubeFaces(size, (d) => {
      const l = Math.hypot(d[0], d[1], d[2]);
      return [d[0] / l, d[1] / l, d[2] / l];
    });
    for (let face = 0; face < 6; face++)
      for (let j = 0; j < size; j++)
        for (let i = 0; i < size; i++) {
          const k = (j * size + i) * 4;
          const w = directions[face];
          const cosine = Math.max(0, n[0] * w[k] + n[1] * w[k + 1] + n[2] * w[k + 2]);
          for (let c = 0; c < 3; c++) brute[c] += faces[face][k + c] * cosine * texelSolidAngle(i, j, size);
        }
    const e = irradianceAt(radiance, n);
    // The max(0, ·) lobe has bands above 2 too: SH9 keeps all but about 1 % of it.
    for (let c = 0; c < 3; c++) expect(Math.abs(e[c] - brute[c]) / brute[c]).toBeLessThan(0.01);
  });

  it('gives the shader coefficients whose polynomial is the same irradiance', () => {
    const radiance = projectCube(
      cubeFaces(size, (d) => (d[1] > 0 ? [1, 2, 3] : [0.1, 0.1, 0.1])),
      size,
    );
    const shader = irradianceCoefficients(radiance);
    const n = [0, 0.6, 0.8];
    const y = basis(n[0], n[1], n[2]);
    for (let c = 0; c < 3; c++) {
      let e = 0;
      for (let k = 0; k < 9; k++) e += shader[k * 3 + c] * y[k];
      expect(e).toBeCloseTo(irradianceAt(radiance, n)[c], 4);
    }
  });

  it('names what is wrong with faces of the wrong size', () => {
    expect(() => projectCube([new Float32Array(4)], size)).toThrow(/6 cube faces of 4096 floats/);
  });
});
