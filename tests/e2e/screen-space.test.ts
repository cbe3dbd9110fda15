import { writeFileSync } from 'node:fs';
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import type { ClientState } from '../../packages/client/src/test-hook';
import { canvasPng, clientState, setClientTime, waitFrames } from './helpers/browser';
import { useBrowser } from './helpers/browser-session';
import { type RgbaImage, readPng } from './helpers/golden';

// Chapter 10's screen-space effects on the live race, judged by the picture's gradient energy (the sum of
// squared luminance differences between neighbouring pixels): a blur takes it away where it acts and
// leaves it where it does not.

const browser = useBrowser({ timeoutMs: 60_000 });
const size = { width: 320, height: 180 };
const shots = process.env.NVMC_SHOTS;

async function open(
  query: Record<string, string | number>,
): Promise<{ page: Page; state: ClientState; image: RgbaImage }> {
  const { page } = await browser.open({
    ...size,
    query: { chapter: 10, logPanel: 0, t: 5, paused: 1, unsharp: 0, ...query },
  });
  const state = await clientState(page);
  const png = await canvasPng(page);
  if (shots)
    writeFileSync(
      `${shots}/${Object.entries(query)
        .map(([k, v]) => `${k}-${v}`)
        .join('_')}.png`,
      png,
    );
  return { page, state, image: readPng(png) };
}

/** Gradient energy of the luminance inside [x0, x1) × [y0, y1) (canvas pixels, y down). */
function gradientEnergy(image: RgbaImage, x0: number, y0: number, x1: number, y1: number): number {
  const lum = (x: number, y: number) => {
    const i = (y * image.width + x) * 4;
    return 0.2126 * image.data[i] + 0.7152 * image.data[i + 1] + 0.0722 * image.data[i + 2];
  };
  let energy = 0;
  for (let y = Math.max(0, y0); y < Math.min(image.height - 1, y1); y++)
    for (let x = Math.max(0, x0); x < Math.min(image.width - 1, x1); x++)
      energy += (lum(x + 1, y) - lum(x, y)) ** 2 + (lum(x, y + 1) - lum(x, y)) ** 2;
  return energy;
}

/**
 * How much the car's own paint (red pixels of the sharp picture inside the box) changed in the other
 * picture: the mean absolute difference, grey levels, over those pixels, and how many there were.
 */
function paintChange(
  sharp: RgbaImage,
  other: RgbaImage,
  x0: number,
  y0: number,
  x1: number,
  y1: number,
): { pixels: number; meanChange: number } {
  let pixels = 0;
  let change = 0;
  for (let y = Math.max(0, y0); y < Math.min(sharp.height, y1); y++)
    for (let x = Math.max(0, x0); x < Math.min(sharp.width, x1); x++) {
      const i = (y * sharp.width + x) * 4;
      const [r, g, b] = [sharp.data[i], sharp.data[i + 1], sharp.data[i + 2]];
      if (!(r > 120 && g < 90 && b < 90)) continue;
      pixels++;
      for (let c = 0; c < 3; c++) change += Math.abs(sharp.data[i + c] - other.data[i + c]) / 3;
    }
  return { pixels, meanChange: pixels > 0 ? change / pixels : 0 };
}

/** The canvas pixel of a world point and its view-space depth (metres in front of the eye). */
function project(state: ClientState, p: readonly number[]): { x: number; y: number; depth: number } {
  const m = state.camera.viewProjection;
  const v = state.camera.view;
  const cx = m[0] * p[0] + m[4] * p[1] + m[8] * p[2] + m[12];
  const cy = m[1] * p[0] + m[5] * p[1] + m[9] * p[2] + m[13];
  const cw = m[3] * p[0] + m[7] * p[1] + m[11] * p[2] + m[15];
  const vz = v[2] * p[0] + v[6] * p[1] + v[10] * p[2] + v[14];
  return {
    x: Math.round(((cx / cw + 1) / 2) * state.canvas.width),
    y: Math.round(((1 - cy / cw) / 2) * state.canvas.height),
    depth: -vz,
  };
}

describe('chapter 10: screen-space effects', () => {
  it('depth of field focused on the car keeps its edges and takes the far background’s away', async () => {
    const sharp = await open({ camera: 'chase', depthOfField: 0 });
    const car = project(sharp.state, [sharp.state.car.position[0], 0.6, sharp.state.car.position[2]]);
    expect(car.depth).toBeGreaterThan(2);
    const focused = await open({
      camera: 'chase',
      depthOfField: 1,
      focusDistance: Math.round(car.depth * 2) / 2,
    });
    expect(focused.state.render.passes).toContain('depth-of-field-x');
    const around = [car.x - 30, car.y - 18, car.x + 30, car.y + 14] as const;
    const far = [0, Math.round(size.height * 0.2), size.width, Math.round(size.height * 0.45)] as const;
    const carBefore = gradientEnergy(sharp.image, ...around);
    const carAfter = gradientEnergy(focused.image, ...around);
    const farBefore = gradientEnergy(sharp.image, ...far);
    const farAfter = gradientEnergy(focused.image, ...far);
    // The car's paint barely changes (its circle is about a pixel): the blurred road and background
    // behind it do not wash over it (2.0 grey levels here; 4.4 when samples behind reach it freely).
    const carChange = paintChange(sharp.image, focused.image, ...around);
    expect(carChange.pixels).toBeGreaterThan(300);
    expect(carChange.meanChange).toBeLessThan(3);
    expect(carBefore).toBeGreaterThan(0);
    expect(carAfter).toBeGreaterThan(0.8 * carBefore);
    expect(farAfter).toBeLessThan(0.5 * farBefore);
    // The same view blurred (σ = 2: N = 6, 13 taps a pass) loses its edges everywhere, and sharpening it
    // back with unsharp masking gains edges over the sharp picture.
    const blurred = await open({ camera: 'chase', depthOfField: 0, blur: 'gaussian', blurSigma: 2 });
    expect(blurred.state.render.passes).toEqual(expect.arrayContaining(['blur-x', 'blur-y']));
    expect(blurred.state.render.postTapsPerPixel).toBe(26);
    const whole = [0, 0, size.width, size.height] as const;
    expect(gradientEnergy(blurred.image, ...whole)).toBeLessThan(0.3 * gradientEnergy(sharp.image, ...whole));
    expect(gradientEnergy(blurred.image, ...around)).toBeLessThan(0.3 * carBefore);
  });

  it('ambient occlusion darkens the foot of a building and not the open ground in front of it', async () => {
    // A fixed view of a building's wall of the countryside race from 12 m, the grass in front of it:
    // the wall meets the ground about rows 122–136 of the 180, the grass below row 150 is open.
    const wallView = async (ssao: number) => {
      const { page } = await browser.open({
        ...size,
        query: { chapter: 10, logPanel: 0, t: 5, paused: 1, unsharp: 0, depthOfField: 0, particles: 0, ssao },
      });
      await page.evaluate(() =>
        window.nvmc!.setCameraPath({ keys: [{ t: 0, eye: [19.74, 3, 8.86], target: [12.7, 1, 18.58] }] }),
      );
      const state = await setClientTime(page, 5);
      const png = await canvasPng(page);
      if (shots) writeFileSync(`${shots}/ssao-${ssao}.png`, png);
      return { state, image: readPng(png) };
    };
    const plain = await wallView(0);
    const occluded = await wallView(1);
    expect(occluded.state.render.passes).toEqual(
      expect.arrayContaining(['ssao', 'ssao-blur-x', 'ssao-blur-y', 'ssao-apply']),
    );
    // The AO buffer is a target of the frame (the inspector's I key shows it).
    expect(occluded.state.render.targets.map((t) => t.name)).toEqual(
      expect.arrayContaining(['ssao', 'ssao-blur']),
    );
    /** How much darker the occluded picture is in the rows [y0, y1), grey levels (mean over x 40–300). */
    const darkening = (y0: number, y1: number) => {
      let sum = 0;
      for (let y = y0; y < y1; y++)
        for (let x = 40; x < 300; x++) {
          const i = (y * size.width + x) * 4;
          for (let c = 0; c < 3; c++) sum += (plain.image.data[i + c] - occluded.image.data[i + c]) / 3;
        }
      return sum / ((y1 - y0) * 260);
    };
    // 3.6 grey levels at the foot (the grass's ambient share is small beside the sun's), 0.00 in the open.
    expect(darkening(122, 136)).toBeGreaterThan(2);
    expect(Math.abs(darkening(155, 180))).toBeLessThan(0.2);
  });

  it('TAA brings the still chase view nearer a 2 × 2 supersampled picture than no antialiasing', async () => {
    const still = {
      chapter: 10,
      logPanel: 0,
      t: 5,
      paused: 1,
      camera: 'chase',
      unsharp: 0,
      depthOfField: 0,
      particles: 0,
      speedometer: 'off',
      lensFlares: 0,
    };
    const picture = async (antialiasing: string, deviceScaleFactor: number) => {
      const { page } = await browser.open({ ...size, deviceScaleFactor, query: { ...still, antialiasing } });
      // TAA's average: 16 jittered frames of the paused race (2 cycles of the 8 offsets).
      if (antialiasing === 'taa') await waitFrames(page, 16);
      const state = await clientState(page);
      const png = await canvasPng(page);
      if (shots) writeFileSync(`${shots}/antialiasing-${antialiasing}-${deviceScaleFactor}.png`, png);
      return { state, image: readPng(png) };
    };
    const fine = await picture('off', 2);
    const plain = await picture('off', 1);
    const taa = await picture('taa', 1);
    expect(taa.state.render.passes).toContain('taa');
    expect(fine.image.width).toBe(2 * size.width);
    /** Mean absolute difference, grey levels, from the supersampled picture's 2 × 2 means. */
    const error = (image: RgbaImage) => {
      let sum = 0;
      for (let y = 0; y < size.height; y++)
        for (let x = 0; x < size.width; x++)
          for (let c = 0; c < 3; c++) {
            let reference = 0;
            for (const [dx, dy] of [
              [0, 0],
              [1, 0],
              [0, 1],
              [1, 1],
            ])
              reference += fine.image.data[((2 * y + dy) * fine.image.width + 2 * x + dx) * 4 + c] / 4;
            sum += Math.abs(image.data[(y * size.width + x) * 4 + c] - reference);
          }
      return sum / (size.width * size.height * 3);
    };
    const plainError = error(plain.image);
    const taaError = error(taa.image);
    console.log(
      `TAA: mean difference from 2 × 2 supersampling ${taaError.toFixed(2)}, without ${plainError.toFixed(2)}`,
    );
    // 3.09 against 3.38 grey levels here (the grass's and the asphalt's texture detail, which neither
    // resolves, dominates the mean; the edges are where TAA gains).
    expect(taaError).toBeLessThan(0.95 * plainError);
    // Three pages and 16 frames drawn on the CPU: a generous bound, only against a hang.
  }, 300_000);
});
