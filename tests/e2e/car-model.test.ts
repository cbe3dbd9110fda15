import { describe, expect, it } from 'vitest';
import { canvasPng, clientState } from './helpers/browser';
import { useBrowser } from './helpers/browser-session';
import { compareImages, decodePng, exactTolerance, readPng } from './helpers/golden';

// The car model (issue 12, item 5): the built-in glTF car in the chase camera, `?car=` with a model
// that does not load (a banner, the built-in car) and with an OBJ (the book's format).
const browser = useBrowser();

/** Chapter 4's chase camera behind the player's car, 5 s into the race, paused. */
const chase = { chapter: 4, camera: 'chase', t: 5, paused: 1 };
const size = { width: 640, height: 480 };

/** A box 4 m long in x, 1 m high, 2 m wide: an OBJ car lying along x, fitted by a quarter turn. */
const boxObj = [
  'v -2 0 -1',
  'v 2 0 -1',
  'v 2 1 -1',
  'v -2 1 -1',
  'v -2 0 1',
  'v 2 0 1',
  'v 2 1 1',
  'v -2 1 1',
  'f 1 4 3 2',
  'f 5 6 7 8',
  'f 1 2 6 5',
  'f 4 8 7 3',
  'f 1 5 8 4',
  'f 2 3 7 6',
].join('\n');

/**
 * Pixels of the player's car paint (the built-in car's red, darkened or lightened by the flat shade)
 * in the middle of the lower half, where the chase camera holds the car: the curbs' red lies outside.
 */
function paintPixels(png: Buffer): number {
  const image = decodePng(png);
  let count = 0;
  for (let y = Math.round(image.height * 0.42); y < Math.round(image.height * 0.8); y++)
    for (let x = Math.round(image.width * 0.4); x < Math.round(image.width * 0.6); x++) {
      const [r, g, b] = image.pixel(x, y);
      if (r > 120 && g < 50 && b < 50) count++;
    }
  return count;
}

describe('the car model', () => {
  it('draws the built-in glTF car behind the chase camera, its body, wheels and glass', async () => {
    const { page } = await browser.open({ ...size, query: chase });
    const state = await clientState(page);
    expect(state.carModel).toEqual({
      source: 'the built-in car (assets/cars/nvmc-car.glb)',
      requested: null,
      error: null,
      bodyPieces: 6,
      wheels: 4,
    });
    // The car covers a good part of the middle of the picture in its paint.
    expect(paintPixels(await canvasPng(page))).toBeGreaterThan(2500);
  });

  it('shows a banner when ?car= does not load, and drives the built-in car instead', async () => {
    const { page } = await browser.open({ ...size, query: { ...chase, car: 'cars/no-such-car.glb' } });
    const banner = page.locator('#nvmc-car-error');
    expect(await banner.textContent()).toContain('car: cars/no-such-car.glb: HTTP 404');
    expect(await page.locator('#nvmc-error').count()).toBe(0);
    const state = await clientState(page);
    expect(state.carModel?.source).toBe('the built-in car (assets/cars/nvmc-car.glb)');
    expect(state.carModel?.error).toBe('car: cars/no-such-car.glb: HTTP 404');
    // The same picture as without ?car=: the built-in car, drawn the same.
    const fallback = await canvasPng(page);
    const { page: plain } = await browser.open({ ...size, query: chase });
    expect(
      compareImages(readPng(await canvasPng(plain)), readPng(fallback), exactTolerance).failures,
    ).toEqual([]);
    // And a file that is not a model at all is refused the same way, naming it.
    const { page: html } = await browser.open({ ...size, query: { ...chase, car: 'index.html' } });
    expect(await html.locator('#nvmc-car-error').textContent()).toContain(
      'car: model: index.html: not a glTF 2.0 file',
    );
  });

  it('loads an OBJ from ?car= (the book format), fitted to the car and painted', async () => {
    const url = `data:model/obj;base64,${Buffer.from(boxObj).toString('base64')}`;
    const { page } = await browser.open({ ...size, query: { ...chase, car: url } });
    const state = await clientState(page);
    expect(state.carModel).toMatchObject({ requested: url, error: null, bodyPieces: 1, wheels: 0 });
    expect(await page.locator('#nvmc-car-error').count()).toBe(0);
    // A grey box now, no red body in the middle.
    expect(paintPixels(await canvasPng(page))).toBeLessThan(100);
  });
});
