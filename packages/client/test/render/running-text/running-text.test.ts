import { describe, expect, it } from 'vitest';
import { flipRows, scrollOffset, scrollPerSecond } from '../../../src/render/running-text/running-text';

describe("chapter 7's running text (7.11)", () => {
  it('scrolls with the race clock, wrapping round the sign, and holds still when the clock does', () => {
    expect(scrollOffset(0)).toBe(0);
    expect(scrollOffset(1)).toBeCloseTo(scrollPerSecond, 12);
    expect(scrollOffset(1 / scrollPerSecond + 2)).toBeCloseTo(2 * scrollPerSecond, 12);
    expect(scrollOffset(-1)).toBeCloseTo(1 - scrollPerSecond, 12);
    expect(scrollOffset(3.25)).toBe(scrollOffset(3.25));
  });

  it("turns the canvas's rows (top first) into GL's (bottom first)", () => {
    // Two rows of one pixel each: the top red, the bottom blue.
    const canvas = new Uint8ClampedArray([255, 0, 0, 255, 0, 0, 255, 255]);
    expect([...flipRows(canvas, 1, 2)]).toEqual([0, 0, 255, 255, 255, 0, 0, 255]);
  });
});
