import { writeFileSync } from 'node:fs';
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import type { ClientState } from '../../packages/client/src/test-hook';
import { canvasPng, clientState } from './helpers/browser';
import { useBrowser } from './helpers/browser-session';
import { type RgbaImage, readPng } from './helpers/golden';
import { leanPicture } from './helpers/lean-picture';

// Chapter 10's particles and the effects beyond the book (bloom, FXAA) on the live race, each judged
// against the same frame without it. One small page at a time, each closed before the next opens.

const browser = useBrowser({ timeoutMs: 60_000 });
const size = { width: 320, height: 180 };
const shots = process.env.NVMC_SHOTS;

async function shoot(
  query: Record<string, string | number>,
): Promise<{ state: ClientState; image: RgbaImage }> {
  const { page } = await browser.open({
    ...size,
    query: {
      chapter: 10,
      // Chapters 7–9's passes (textures, sky box, shadows, flares) are not what these tests read, and
      // on SwiftShader they double each page's start; rain, bloom and FXAA work on the frame as it is.
      ...leanPicture,
      logPanel: 0,
      t: 5,
      paused: 1,
      unsharp: 0,
      depthOfField: 0,
      camera: 'chase',
      ...query,
    },
  });
  const state = await clientState(page);
  const png = await canvasPng(page);
  if (shots)
    writeFileSync(
      `${shots}/particles_${Object.entries(query)
        .map(([k, v]) => `${k}-${v}`)
        .join('_')}.png`,
      png,
    );
  await (page as Page).close();
  return { state, image: readPng(png) };
}

/** The plain frame (no rain, no antialiasing), shot once and shared by the tests that compare with it. */
let plainFrame: Promise<{ state: ClientState; image: RgbaImage }> | null = null;
const plain = () => {
  plainFrame ??= shoot({ rain: 0, antialiasing: 'off' });
  return plainFrame;
};

/** Mean absolute difference of two pictures, grey levels per channel. */
function meanDifference(a: RgbaImage, b: RgbaImage): number {
  let sum = 0;
  for (let i = 0; i < a.data.length; i += 4)
    for (let c = 0; c < 3; c++) sum += Math.abs(a.data[i + c] - b.data[i + c]);
  return sum / ((a.data.length / 4) * 3);
}

/** Luminance (0–255) of a pixel of the picture, y down. */
function lum(image: RgbaImage, x: number, y: number): number {
  const i = (y * image.width + x) * 4;
  return 0.2126 * image.data[i] + 0.7152 * image.data[i + 1] + 0.0722 * image.data[i + 2];
}

/** The sum of squared luminance steps between neighbours (the staircase of an aliased edge is most of it). */
function gradientEnergy(image: RgbaImage): number {
  let energy = 0;
  for (let y = 0; y < image.height - 1; y++)
    for (let x = 0; x < image.width - 1; x++)
      energy +=
        (lum(image, x + 1, y) - lum(image, x, y)) ** 2 + (lum(image, x, y + 1) - lum(image, x, y)) ** 2;
  return energy;
}

describe('chapter 10: particles, bloom, antialiasing', () => {
  it('rain at 1 runs 10 000 drops and changes the picture; at 0 there are none', async () => {
    const dry = await plain();
    expect(dry.state.render.passes).toContain('particles');
    expect(dry.state.render.particles).toBe(0);
    const wet = await shoot({ rain: 1 });
    expect(wet.state.render.particles).toBeGreaterThanOrEqual(10_000);
    expect(meanDifference(dry.image, wet.image)).toBeGreaterThan(0.5);
  });

  it('bloom brightens around the lamps at night and leaves the dark dark', async () => {
    const night = { timeOfDay: 21, camera: 'observer' };
    const plain = await shoot({ ...night, bloom: 0 });
    const glow = await shoot({ ...night, bloom: 1, bloomThreshold: 1 });
    expect(glow.state.render.passes).toContain('bloom');
    // Pixels near a saturated pixel (a lamp) get brighter; pixels far from any light stay as they were.
    let nearGain = 0;
    let near = 0;
    let farChange = 0;
    let far = 0;
    const bright: [number, number][] = [];
    for (let y = 0; y < size.height; y++)
      for (let x = 0; x < size.width; x++) if (lum(plain.image, x, y) > 240) bright.push([x, y]);
    expect(bright.length).toBeGreaterThan(0);
    for (let y = 0; y < size.height; y += 2)
      for (let x = 0; x < size.width; x += 2) {
        let d = Number.POSITIVE_INFINITY;
        for (const [bx, by] of bright) d = Math.min(d, Math.hypot(bx - x, by - y));
        const change = lum(glow.image, x, y) - lum(plain.image, x, y);
        if (d >= 3 && d <= 8 && lum(plain.image, x, y) < 200) {
          nearGain += change;
          near++;
        } else if (d > 60 && lum(plain.image, x, y) < 40) {
          farChange += Math.abs(change);
          far++;
        }
      }
    expect(near).toBeGreaterThan(10);
    expect(far).toBeGreaterThan(100);
    expect(nearGain / near).toBeGreaterThan(4);
    expect(farChange / far).toBeLessThan(1.5);
  });

  it('FXAA lowers the staircase energy of the edges and leaves flat regions as they were', async () => {
    const aliased = await plain();
    const smoothed = await shoot({ rain: 0, antialiasing: 'fxaa' });
    const passes = smoothed.state.render.passes;
    expect(passes.indexOf('fxaa')).toBeGreaterThan(passes.indexOf('tone-map'));
    const before = gradientEnergy(aliased.image);
    const after = gradientEnergy(smoothed.image);
    console.info(
      `FXAA: gradient energy ${after.toFixed(0)} against ${before.toFixed(0)} (${(after / before).toFixed(3)})`,
    );
    expect(after).toBeLessThan(0.9 * before);
    // Not a blur: where the plain picture is flat (its 3×3 neighbourhood within 6 levels) nothing moves.
    let flat = 0;
    let change = 0;
    for (let y = 1; y < size.height - 1; y++)
      for (let x = 1; x < size.width - 1; x++) {
        let lo = 255;
        let hi = 0;
        for (let dy = -1; dy <= 1; dy++)
          for (let dx = -1; dx <= 1; dx++) {
            const l = lum(aliased.image, x + dx, y + dy);
            lo = Math.min(lo, l);
            hi = Math.max(hi, l);
          }
        if (hi - lo > 6) continue;
        flat++;
        change += Math.abs(lum(smoothed.image, x, y) - lum(aliased.image, x, y));
      }
    expect(flat).toBeGreaterThan(0.3 * size.width * size.height);
    expect(change / flat).toBeLessThan(0.5);
  });
});
