import { type BrdfName, reflectedTimesCosine } from '@nvmc/scene';
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import { patchEye } from '../../packages/client/src/lab/lab-scene';
import type { ClientState } from '../../packages/client/src/test-hook';
import { clientState } from './helpers/browser';
import { useBrowser } from './helpers/browser-session';
import { pixelOf, pointOnPlaneAt, readScenePixel } from './helpers/screen-space';

// The material lab's analytic read-back tests (issue 12, "Tests"; book chapter 6, the reflection models):
// a flat patch facing +z at z = 0, the eye on its axis, one point light at a known place and no ambient,
// rendered into the half-float scene target; the linear radiance read back before tone mapping must be
// what each model's equation predicts, within 1 %. A small canvas; the paused lab draws once per page.

const browser = useBrowser({ timeoutMs: 60_000 });
const size = { width: 200, height: 150 };

type V3 = [number, number, number];
const sub = (a: readonly number[], b: readonly number[]): V3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const len = (a: readonly number[]) => Math.hypot(a[0], a[1], a[2]);
const unit = (a: readonly number[]): V3 => {
  const l = len(a);
  return [a[0] / l, a[1] / l, a[2] / l];
};

/** The lab in patch mode with this model, patch and light (a paused lab draws nothing more once shown). */
async function openLab(query: Record<string, string>): Promise<{ page: Page; state: ClientState }> {
  const { page } = await browser.open({
    ...size,
    query: { scene: 'lab', paused: 1, toneMapping: 'none', ...query },
  });
  const state = await clientState(page);
  expect(state.lab?.mode).toBe('patch');
  return { page, state };
}

/** The lab light's irradiance at P on a surface facing it (inverse square, the range's fade). */
function irradianceAt(state: ClientState, P: readonly number[]): { E: number; L: V3 } {
  const light = state.render.lights.point[0];
  const toLight = sub(light.position, P);
  const d = len(toLight);
  const fade = Math.max(0, 1 - (d / light.range) ** 4) ** 2;
  return { E: (light.intensity * fade) / (d * d), L: unit(toLight) };
}

/** What the model predicts at pixel (x, y): E · f_r · cos θ_i, per channel. */
function predicted(state: ClientState, model: BrdfName, x: number, y: number): V3 {
  const P = pointOnPlaneAt(state, x, y, 2, 0);
  const { E, L } = irradianceAt(state, P);
  const V = unit(sub(patchEye, P));
  const m = state.lab!.patch!;
  return [0, 1, 2].map(
    (c) =>
      E *
      reflectedTimesCosine(model, [0, 0, 1], V, L, {
        albedo: m.baseColor[c],
        roughness: m.roughness,
        metalness: m.metalness,
        specular: m.specular,
      }),
  ) as V3;
}

function expectWithin1Percent(actual: readonly number[], expected: readonly number[], what: string) {
  for (let c = 0; c < 3; c++)
    expect(
      Math.abs(actual[c] - expected[c]),
      `${what}, channel ${c}: ${actual[c]} vs ${expected[c]}`,
    ).toBeLessThanOrEqual(0.01 * Math.abs(expected[c]) + 1e-5);
}

describe('the material lab: a flat patch read back against the equations (book chapter 6)', () => {
  it('Lambert: ρ/π · E cos θ, E = I/d², facing the light and at 45° (eq. 6.19, 6.37)', async () => {
    const rho: V3 = [0.6, 0.4, 0.2];
    for (const [light, what] of [
      ['0,0,2,10', 'light 2 m in front'],
      ['2,0,2,10', 'light at 45°, 2√2 m away'],
    ] as const) {
      const { page: p, state } = await openLab({
        brdf: 'lambert',
        labPatch: `${rho.join(',')},0.5,0`,
        labLight: light,
      });
      // The pixel whose centre is nearest the patch's centre: E and cos θ written out, not from brdf.ts.
      const { x, y } = pixelOf(state, [0, 0, 0]);
      const P = pointOnPlaneAt(state, x, y, 2, 0);
      const toLight = sub(state.render.lights.point[0].position, P);
      const d = len(toLight);
      const cosTheta = toLight[2] / d;
      const E = 10 / (d * d);
      expect(what === 'light 2 m in front' ? cosTheta : Math.abs(cosTheta - Math.SQRT1_2)).toBeCloseTo(
        what === 'light 2 m in front' ? 1 : 0,
        2,
      );
      expectWithin1Percent(
        await readScenePixel(p, x, y),
        rho.map((r) => (r / Math.PI) * E * cosTheta),
        `Lambert, ${what}`,
      );
    }
  });

  for (const model of ['phong', 'blinn-phong'] as const) {
    it(`${model}: the highlight peaks where the mirror direction (the half vector) meets the eye`, async () => {
      // A light up and to the left: the mirror point on the patch is where the eye sees its image.
      const light: V3 = [-1.2, 0, 2];
      const { page: p, state } = await openLab({
        brdf: model,
        labPatch: '0.3,0.3,0.3,0.4,0',
        labLight: light.join(','),
      });
      // The light's image behind the plane (z → −z) seen from the eye: the mirror point, R = V (H = N).
      const t = patchEye[2] / (patchEye[2] + light[2]);
      const mirror: V3 = [patchEye[0] + (light[0] - patchEye[0]) * t, 0, 0];
      const row = pixelOf(state, mirror).y;
      const centre = pixelOf(state, mirror).x;
      // The BRDF itself (radiance over E cos θ_i) peaks there; the radiance leans towards the light.
      let peak = { x: -1, brdf: -1 };
      for (let x = centre - 12; x <= centre + 12; x++) {
        const value = await readScenePixel(p, x, row);
        const { E, L } = irradianceAt(state, pointOnPlaneAt(state, x, row, 2, 0));
        const brdf = value[1] / (E * L[2]);
        if (brdf > peak.brdf) peak = { x, brdf };
        if ((x - centre) % 4 === 0)
          expectWithin1Percent(value, predicted(state, model, x, row), `${model} at x ${x}`);
      }
      expect(
        Math.abs(peak.x - centre),
        `${model}: the peak at ${peak.x}, the mirror point at ${centre}`,
      ).toBeLessThanOrEqual(1);
    });
  }

  it("Cook–Torrance: Fresnel 0.04 at normal incidence for η = 1.5 (Schlick's ρ; eqs. 6.60, 6.65, 6.66)", async () => {
    // A black dielectric: no diffuse, only the specular lobe; the light on the eye's axis, so N = V = L = H
    // and the lobe is D(1) G F / (4 N·L N·V) · N·L = F / (4 π m²) with G = 1 (Beckmann, m = roughness²).
    const roughness = 0.5;
    const { page: p, state } = await openLab({
      brdf: 'cook-torrance',
      labPatch: `0,0,0,${roughness},0`,
      labLight: '0,0,2,10',
    });
    const { x, y } = pixelOf(state, [0, 0, 0]);
    const P = pointOnPlaneAt(state, x, y, 2, 0);
    const { E } = irradianceAt(state, P);
    const m = roughness * roughness;
    const value = await readScenePixel(p, x, y);
    const eta = 1.5;
    const F0 = ((eta - 1) / (eta + 1)) ** 2;
    expect(F0).toBeCloseTo(0.04, 12);
    for (let c = 0; c < 3; c++) {
      const fresnel = (value[c] * 4 * Math.PI * m * m) / E;
      expect(Math.abs(fresnel - F0), `Fresnel read back, channel ${c}: ${fresnel}`).toBeLessThanOrEqual(
        0.01 * F0,
      );
    }
    // And off the axis, the whole model as brdf.ts writes it.
    expectWithin1Percent(
      await readScenePixel(p, x + 20, y),
      predicted(state, 'cook-torrance', x + 20, y),
      'Cook–Torrance off axis',
    );
  });
});
