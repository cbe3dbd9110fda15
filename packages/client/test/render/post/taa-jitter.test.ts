import { mat4, vec4 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { framePassNames } from '../../../src/render/frame-plan';
import { sceneBuffers } from '../../../src/render/post/scene-buffers';
import { halton, jitteredCamera, taaJitter, taaSampleCount } from '../../../src/render/post/taa-jitter';
import { presetSettings } from '../../../src/settings/presets';

describe('TAA: the Halton jitter (chapter 10 post-processing, beyond the book)', () => {
  it('is the radical inverse in bases 2 and 3', () => {
    expect([1, 2, 3, 4, 5, 6, 7, 8].map((i) => halton(i, 2))).toEqual([
      1 / 2,
      1 / 4,
      3 / 4,
      1 / 8,
      5 / 8,
      3 / 8,
      7 / 8,
      1 / 16,
    ]);
    const base3 = [1, 2, 3, 4, 5].map((i) => halton(i, 3));
    for (const [i, v] of [1 / 3, 2 / 3, 1 / 9, 4 / 9, 7 / 9].entries()) expect(base3[i]).toBeCloseTo(v, 15);
    expect(() => halton(0, 2)).toThrow(/index 0/);
    expect(() => halton(1, 1)).toThrow(/base 1/);
  });

  it('cycles through 8 distinct offsets inside the pixel, centred on it', () => {
    const offsets = Array.from({ length: taaSampleCount }, (_, i) => taaJitter(i));
    expect(new Set(offsets.map((o) => o.join(','))).size).toBe(taaSampleCount);
    for (const [x, y] of offsets) {
      expect(Math.abs(x)).toBeLessThan(0.5);
      expect(Math.abs(y)).toBeLessThan(0.5);
    }
    expect(taaJitter(taaSampleCount)).toEqual(taaJitter(0));
    // Over the cycle the mean offset is near the pixel's centre (within 1/16 of a pixel).
    const mean = offsets.reduce((m, o) => [m[0] + o[0] / 8, m[1] + o[1] / 8], [0, 0]);
    expect(Math.abs(mean[0])).toBeLessThan(1 / 16);
    expect(Math.abs(mean[1])).toBeLessThan(1 / 16);
  });

  it('moves every projected point by exactly the jitter, in pixels', () => {
    const projection = mat4.perspective(mat4.create(), Math.PI / 3, 16 / 9, 0.5, 500);
    const view = mat4.lookAt(mat4.create(), [3, 2, 10], [0, 0, 0], [0, 1, 0]);
    const viewProjection = mat4.multiply(mat4.create(), projection, view);
    const camera = { view, projection, viewProjection };
    const shifted = jitteredCamera(camera, [0.25, -0.375], 320, 180);
    const pixel = (m: mat4, p: [number, number, number]) => {
      const c = vec4.transformMat4(vec4.create(), [...p, 1], m);
      return [((c[0] / c[3] + 1) / 2) * 320, ((c[1] / c[3] + 1) / 2) * 180];
    };
    for (const p of [
      [0, 0, 0],
      [1, 2, -3],
      [-4, 0.5, 2],
    ] as [number, number, number][]) {
      const [x0, y0] = pixel(viewProjection, p);
      const [x1, y1] = pixel(shifted.viewProjection as mat4, p);
      expect(x1 - x0).toBeCloseTo(0.25, 3);
      expect(y1 - y0).toBeCloseTo(-0.375, 3);
    }
    const viaProjection = mat4.multiply(mat4.create(), shifted.projection as mat4, view);
    for (let i = 0; i < 16; i++) expect(viaProjection[i]).toBeCloseTo(shifted.viewProjection[i], 4);
  });

  it('asks for the velocity buffer and runs first among the post steps after SSAO', () => {
    const taa = { ...presetSettings('10'), antialiasing: 'taa' as const, ssao: true };
    expect(sceneBuffers(taa).velocity).toBe(true);
    const names = framePassNames(taa, 'photographer');
    expect(names.indexOf('taa')).toBe(names.indexOf('ssaoApply') + 1);
    expect(names).not.toContain('fxaa');
  });
});
