import { readFileSync } from 'node:fs';
import { decodeLtcTable, type P3, rectangleLightRadiance } from '@nvmc/scene';
import { type mat4, vec4 } from 'gl-matrix';
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { patchEye } from '../../packages/client/src/lab/lab-scene';
import { areaLightCorners, areaLightRadiance } from '../../packages/client/src/render/lighting/frame-lights';
import type { ClientState } from '../../packages/client/src/test-hook';
import { clientState } from './helpers/browser';
import { useBrowser } from './helpers/browser-session';
import { pointOnPlaneAt, readScenePixel } from './helpers/screen-space';

// The lab's rectangle light (`areaLights=ltc`, issue 12; book chapter 6, area lights, eqs. 6.48–6.49): the
// flat patch at z = 0 facing +z under a rectangle parallel to it, shining down on it, read back from the
// half-float scene target without tone mapping. A Lambertian patch reflects ρ · L_e · F with F the
// closed-form factor of a parallel rectangle (known without our code); a Cook–Torrance patch what the CPU
// form of the shader (@nvmc/scene's ltc-evaluate.ts, with the same table file) says.

const browser = useBrowser({ timeoutMs: 60_000 });
const size = { width: 160, height: 120 };
/** The rectangle: centre, half-sizes along x and y, radiance. */
const area = { centre: [0.3, -0.2, 1.5] as P3, half: [0.6, 0.4] as const, radiance: 5 };

async function openLab(query: Record<string, string>): Promise<{ page: Page; state: ClientState }> {
  const { page } = await browser.open({
    ...size,
    query: {
      scene: 'lab',
      paused: 1,
      toneMapping: 'none',
      areaLights: 'ltc',
      labArea: [...area.centre, ...area.half, area.radiance].join(','),
      ...query,
    },
  });
  const state = await clientState(page);
  expect(state.lab?.mode).toBe('patch');
  expect(state.render.lights.area).toHaveLength(1);
  expect(state.render.lights.point).toHaveLength(0);
  return { page, state };
}

/** The form factor to a parallel rectangle a × b at height c over one corner (Howell's catalogue). */
function cornerFormFactor(a: number, b: number, c: number): number {
  const A = a / c;
  const B = b / c;
  const sa = Math.sqrt(1 + A * A);
  const sb = Math.sqrt(1 + B * B);
  return ((A / sa) * Math.atan(B / sa) + (B / sb) * Math.atan(A / sb)) / (2 * Math.PI);
}

/** The rectangle of the lab light seen from P on the patch, by four corner rectangles. */
function formFactorAt(P: P3): number {
  const [x0, x1] = [area.centre[0] - area.half[0] - P[0], area.centre[0] + area.half[0] - P[0]];
  const [y0, y1] = [area.centre[1] - area.half[1] - P[1], area.centre[1] + area.half[1] - P[1]];
  const part = (x: number, y: number) =>
    Math.sign(x) * Math.sign(y) * cornerFormFactor(Math.abs(x), Math.abs(y), area.centre[2]);
  return part(x1, y1) - part(x0, y1) - part(x1, y0) + part(x0, y0);
}

function expectWithin1Percent(actual: readonly number[], expected: readonly number[], what: string) {
  for (let c = 0; c < 3; c++)
    expect(
      Math.abs(actual[c] - expected[c]),
      `${what}, channel ${c}: ${actual[c]} vs ${expected[c]}`,
    ).toBeLessThanOrEqual(0.01 * Math.abs(expected[c]) + 1e-5);
}

/** Points of the patch under the light's centre, under its edge, and beyond its sides and corner. */
const samplePoints = [
  [0.3, -0.2],
  [0.9, -0.2],
  [-0.8, 0.7],
  [1.2, -1.1],
] as const;

/** The canvas pixels of the sample points (y down). */
function samplePixels(state: ClientState): [number, number][] {
  return samplePoints.map(([px, py]) => {
    const clip = vec4.transformMat4(
      vec4.create(),
      [px, py, 0, 1],
      state.camera.viewProjection as unknown as mat4,
    );
    return [
      Math.floor(((clip[0] / clip[3] + 1) / 2) * state.canvas.width),
      Math.floor(((1 - clip[1] / clip[3]) / 2) * state.canvas.height),
    ];
  });
}

describe('the lab: a rectangle light with linearly transformed cosines (areaLights=ltc)', () => {
  it('a Lambertian patch reflects ρ · L_e · F, F the closed-form factor of the rectangle, within 1 %', async () => {
    const rho = [0.6, 0.4, 0.2];
    const { page, state } = await openLab({ brdf: 'lambert', labPatch: `${rho.join(',')},0.5,0` });
    // The light's radiance as the lab made it from labArea.
    expect(areaLightRadiance(state.render.lights.area[0])[0]).toBeCloseTo(area.radiance, 5);
    for (const [x, y] of samplePixels(state)) {
      const F = formFactorAt(pointOnPlaneAt(state, x, y, 2, 0));
      expect(F).toBeGreaterThan(0.02);
      expectWithin1Percent(
        await readScenePixel(page, x, y),
        rho.map((r) => r * area.radiance * F),
        `Lambert at (${x}, ${y})`,
      );
    }
  });

  it('a Cook–Torrance patch reflects what the CPU form with the same table says, within 1 %', async () => {
    const table = decodeLtcTable(new Uint8Array(readFileSync('assets/ltc/cook-torrance.ltc')), 'the table');
    const patch = { baseColor: [0.5, 0.3, 0.1], roughness: 0.35 };
    const { page, state } = await openLab({
      brdf: 'cook-torrance',
      labPatch: `${patch.baseColor.join(',')},${patch.roughness},0`,
    });
    const light = state.render.lights.area[0];
    const corners = areaLightCorners(light) as unknown as readonly [P3, P3, P3, P3];
    const rectangle = { corners, normal: [0, 0, -1] as P3, range: 1000 + Math.hypot(...area.half) };
    for (const [x, y] of samplePixels(state)) {
      const P = pointOnPlaneAt(state, x, y, 2, 0);
      const d = [patchEye[0] - P[0], patchEye[1] - P[1], patchEye[2] - P[2]];
      const l = Math.hypot(d[0], d[1], d[2]);
      const V: P3 = [d[0] / l, d[1] / l, d[2] / l];
      const expected = patch.baseColor.map((albedo) =>
        rectangleLightRadiance(
          rectangle,
          area.radiance,
          P,
          [0, 0, 1],
          V,
          'cook-torrance',
          {
            albedo,
            roughness: patch.roughness,
            metalness: 0,
            specular: 0.5,
          },
          table,
        ),
      );
      expectWithin1Percent(await readScenePixel(page, x, y), expected, `Cook–Torrance at (${x}, ${y})`);
    }
  });
});
