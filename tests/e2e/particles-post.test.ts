import { writeFileSync } from 'node:fs';
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import type { ClientState } from '../../packages/client/src/test-hook';
import { canvasPng, clientState } from './helpers/browser';
import { useBrowser } from './helpers/browser-session';
import { type RgbaImage, readPng } from './helpers/golden';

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

/** Mean absolute difference of two pictures, grey levels per channel. */
function meanDifference(a: RgbaImage, b: RgbaImage): number {
  let sum = 0;
  for (let i = 0; i < a.data.length; i += 4)
    for (let c = 0; c < 3; c++) sum += Math.abs(a.data[i + c] - b.data[i + c]);
  return sum / ((a.data.length / 4) * 3);
}

describe('chapter 10: particles', () => {
  it('rain at 1 runs 10 000 drops and changes the picture; at 0 there are none', async () => {
    const dry = await shoot({ rain: 0 });
    expect(dry.state.render.passes).toContain('particles');
    expect(dry.state.render.particles).toBe(0);
    const wet = await shoot({ rain: 1 });
    expect(wet.state.render.particles).toBeGreaterThanOrEqual(10_000);
    expect(meanDifference(dry.image, wet.image)).toBeGreaterThan(0.5);
  });
});
