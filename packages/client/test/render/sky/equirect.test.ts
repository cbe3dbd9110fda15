import { describe, expect, it } from 'vitest';
import { equirectDirection, equirectUv, samplePanorama } from '../../../src/render/sky/equirect';
import { hdriNames } from '../../../src/render/sky/hdri-names';
import { skyFromHdri } from '../../../src/render/sky/hdri-skies';

describe('the HDR skies’ panorama mapping (chapter 7, 7.7.3)', () => {
  it('puts the zenith on row 0, the horizon half-way, −z at the left edge and +z in the middle', () => {
    expect(equirectUv([0, 1, 0])[1]).toBeCloseTo(0, 6);
    expect(equirectUv([1, 0, 0])[1]).toBeCloseTo(0.5, 6);
    expect(equirectUv([0, 0, 1])[0]).toBeCloseTo(1, 6);
    expect(equirectUv([0, 0, -1])[0]).toBeCloseTo(0.5, 6);
    expect(equirectUv([1, 0, 0])[0]).toBeCloseTo(0.75, 6);
  });

  it('is its own inverse over the sphere', () => {
    for (let k = 0; k < 50; k++) {
      const u = (k * 0.618) % 1;
      const v = 0.02 + ((k * 0.377) % 0.96);
      const d = equirectDirection(u, v);
      expect(Math.hypot(...d)).toBeCloseTo(1, 9);
      const [u2, v2] = equirectUv(d);
      expect(u2).toBeCloseTo(u, 9);
      expect(v2).toBeCloseTo(v, 9);
    }
  });

  it('samples a texel at its centre and wraps round the horizon', () => {
    const width = 8;
    const height = 4;
    const rgb = new Float32Array(width * height * 3);
    for (let k = 0; k < width * height; k++) rgb[k * 3] = k;
    const p = { width, height, rgb };
    expect(samplePanorama(p, equirectDirection(2.5 / width, 1.5 / height))[0]).toBeCloseTo(1 * width + 2, 6);
    // On the seam (u = 0) the first and last columns are averaged.
    expect(samplePanorama(p, equirectDirection(0, 1.5 / height))[0]).toBeCloseTo(width + (0 + 7) / 2, 6);
  });
});

describe('the HDR skies’ lighting (render/sky/hdri-skies.ts)', () => {
  it('gives each HDRI a sun above the horizon by day and a moon at night, and the night cue', () => {
    for (const name of hdriNames) {
      const sky = skyFromHdri(name);
      expect(Math.hypot(...sky.sunDirection), name).toBeCloseTo(1, 3);
      if (sky.night >= 1) {
        expect(Math.max(...sky.sunIrradiance), name).toBe(0);
        expect(Math.max(...sky.moonIrradiance), name).toBeGreaterThan(0);
        expect(sky.exposure, name).toBe(4);
      } else {
        expect(sky.sunDirection[1], name).toBeGreaterThan(0);
        expect(Math.max(...sky.sunIrradiance), name).toBeGreaterThan(0);
      }
    }
    // The clear day's sun is as bright as chapter 6's noon sun (3.2) within a factor of two.
    expect(skyFromHdri('day').sunIrradiance[1]).toBeGreaterThan(1.6);
    expect(skyFromHdri('day').sunIrradiance[1]).toBeLessThan(6.4);
  });
});
