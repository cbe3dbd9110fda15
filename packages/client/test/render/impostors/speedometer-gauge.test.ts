import { describe, expect, it } from 'vitest';
import { dashboardTop } from '../../../src/render/cockpit-shape';
import {
  dialMaxKmh,
  digitUvRect,
  needleAngleDegrees,
  needleDirection,
  speedDigits,
  speedometerLayout,
} from '../../../src/render/impostors/speedometer-gauge';
import { dialPicture, digitStripPicture, needlePicture } from '../../../src/render/impostors/sprite-pictures';

describe('the speedometer of client 9.0', () => {
  it('turns the needle 140° − 1°/km/h: 0, 50, 100 and 200 km/h', () => {
    expect(needleAngleDegrees(0)).toBe(140);
    expect(needleAngleDegrees(50)).toBe(90);
    expect(needleAngleDegrees(100)).toBe(40);
    expect(needleAngleDegrees(200)).toBe(-60);
    // Half the range points straight up; past the range the needle rests on its stop; reversing reads as speed.
    expect(needleAngleDegrees(dialMaxKmh / 2)).toBe(0);
    expect(needleAngleDegrees(400)).toBe(-140);
    expect(needleAngleDegrees(-50)).toBe(90);
    expect(() => needleAngleDegrees(Number.NaN)).toThrow(/speed NaN km\/h is not a number/);
  });

  it('points the needle up at 0°, to the lower left at rest and the lower right at the end of the scale', () => {
    const up = needleDirection(0);
    expect(up[0]).toBeCloseTo(0, 12);
    expect(up[1]).toBeCloseTo(1, 12);
    const rest = needleDirection(needleAngleDegrees(0));
    expect(rest[0]).toBeLessThan(0);
    expect(rest[1]).toBeLessThan(0);
    const end = needleDirection(needleAngleDegrees(dialMaxKmh));
    expect(end[0]).toBeCloseTo(-rest[0], 12);
    expect(end[1]).toBeCloseTo(rest[1], 12);
  });

  it("shows three digits, blank leading zeros, no digit 10 above 99 km/h (the book client's bug)", () => {
    expect(speedDigits(0)).toEqual([null, null, 0]);
    expect(speedDigits(57.9)).toEqual([null, 5, 7]);
    expect(speedDigits(100)).toEqual([1, 0, 0]);
    expect(speedDigits(199.99)).toEqual([1, 9, 9]);
    expect(speedDigits(5000)).toEqual([9, 9, 9]);
    for (let kmh = 0; kmh < 400; kmh += 0.7)
      for (const d of speedDigits(kmh)) if (d !== null) expect(d).toBeLessThanOrEqual(9);
    expect(digitUvRect(5)).toEqual([0.5, 0, 0.6, 1]);
    expect(digitUvRect(7)[0]).toBeCloseTo(0.7, 12);
    expect(digitUvRect(7)[2]).toBeCloseTo(0.8, 12);
    expect(() => digitUvRect(10)).toThrow(/digit 10 is not an integer in 0–9/);
  });

  it('keeps its size relative to the shorter side: round, on screen, at any size and pixel ratio', () => {
    for (const [w, h] of [
      [320, 180],
      [640, 360],
      [1280, 720],
      [2560, 1440],
      [360, 800],
      [1, 1],
    ]) {
      for (const driver of [false, true]) {
        const { dial, digits } = speedometerLayout(w, h, driver);
        expect(dial.halfSize[0]).toBe(dial.halfSize[1]);
        expect(dial.halfSize[0]).toBeCloseTo(0.1 * Math.min(w, h), 9);
        for (const rect of [dial, ...digits]) {
          expect(rect.centre[0] - rect.halfSize[0]).toBeGreaterThanOrEqual(-1e-9);
          expect(rect.centre[0] + rect.halfSize[0]).toBeLessThanOrEqual(w + 1e-9);
          expect(rect.centre[1] - rect.halfSize[1]).toBeGreaterThanOrEqual(-1e-9);
        }
      }
    }
    // Twice the pixels (pixel ratio 2): the same picture, twice as large.
    const one = speedometerLayout(640, 360, false);
    const two = speedometerLayout(1280, 720, false);
    expect(two.dial.centre).toEqual([2 * one.dial.centre[0], 2 * one.dial.centre[1]]);
  });

  it("sits under the dashboard's top edge in the driver's view", () => {
    const [w, h] = [640, 360];
    const { dial } = speedometerLayout(w, h, true);
    const ndcX = (dial.centre[0] / w) * 2 - 1;
    const topPixel = ((dashboardTop(ndcX) + 1) / 2) * h;
    expect(dial.centre[1] + dial.halfSize[1]).toBeLessThan(topPixel);
  });

  it('draws its pictures the same every time, the needle pointing up from the centre', () => {
    const needle = needlePicture();
    expect(needlePicture().texels).toEqual(needle.texels);
    const alphaAt = (x: number, y: number) => needle.texels[(y * needle.width + x) * 4 + 3];
    const c = needle.width / 2;
    expect(alphaAt(c, c + 40)).toBeGreaterThan(200); // above the centre (rows run bottom to top)
    expect(alphaAt(c, c - 30)).toBe(0); // below the hub: nothing
    expect(alphaAt(c + 30, c)).toBe(0);
    const strip = digitStripPicture();
    expect(strip.width).toBe(10 * 32);
    // Digit 1 lights only its right-hand segments; 8 lights the middle bar too.
    const stripAlpha = (x: number, y: number) => strip.texels[(y * strip.width + x) * 4 + 3];
    expect(stripAlpha(32 + 16, 32)).toBe(0);
    expect(stripAlpha(8 * 32 + 16, 32)).toBeGreaterThan(200);
    const dial = dialPicture([140, 0, -140]);
    expect(dial.texels.length).toBe(128 * 128 * 4);
    // Premultiplied: no channel above its alpha.
    for (const picture of [needle, strip, dial])
      for (let i = 0; i < picture.texels.length; i += 4)
        for (let k = 0; k < 3; k++)
          expect(picture.texels[i + k]).toBeLessThanOrEqual(picture.texels[i + 3] + 1);
  });
});
