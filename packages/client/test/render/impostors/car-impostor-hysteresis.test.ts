import { mat4 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import type { DrawItem } from '../../../src/render/frame';
import { frameViews } from '../../../src/render/frame-plan';
import {
  CarImpostorHysteresis,
  carImpostorBand,
} from '../../../src/render/impostors/car-impostor-hysteresis';
import { carSwitchDistance } from '../../../src/render/impostors/car-impostor-rule';
import { presetSettings } from '../../../src/settings/presets';

const fovY = (50 * Math.PI) / 180;
const height = 720;
const perspective = mat4.perspective(mat4.create(), fovY, 16 / 9, 0.5, 2000);
const box = { min: [-0.95, 0, -2.1], max: [0.95, 1.4, 2.1] };
const diagonal = Math.hypot(1.9, 1.4, 4.2);
const pixels = 40;
const switchDistance = carSwitchDistance(diagonal, fovY, height, pixels);
const view = mat4.lookAt(mat4.create(), [0, 0.7, 0], [0, 0.7, -1], [0, 1, 0]);
const camera = {
  view,
  projection: perspective,
  viewProjection: mat4.multiply(mat4.create(), perspective, view),
};
const settings = { ...presetSettings('9'), carImpostor: 'on' as const, carImpostorPixels: pixels };
const body = { group: 'cars', carPart: 'paint', mesh: { name: 'car.body' } } as DrawItem;

/** Each frame's impostor state of cars at these distances (ids 1, 2, …), the frame plan deciding. */
function impostorsOver(frames: readonly number[][], hysteresis?: CarImpostorHysteresis): boolean[][] {
  return frames.map((distances) => {
    const bodies = distances.map((z) => mat4.fromTranslation(mat4.create(), [0, 0, -z]) as Float32Array);
    const ids = distances.map((_, i) => i + 1);
    const views = frameViews(settings, 'chase', camera, {
      cars: { bodies, ids, hysteresis, box, heightPixels: height },
    });
    const impostors = views.find((v) => v.name === 'carImpostors')!;
    return bodies.map((b) => impostors.includeInstance!(body, b));
  });
}

/** How often a sequence of states changes. */
const changes = (states: readonly boolean[]) => states.filter((s, i) => i > 0 && s !== states[i - 1]).length;

/**
 * A car driving away and back through the switch distance `trips` times (from 0.6 to 1.4 of it), with a
 * wobble of ±4 % on top (the springs, the chase camera's lag) that crosses the switch many times on each
 * pass; 600 frames.
 */
function backAndForth(trips: number): number[] {
  return Array.from({ length: 600 }, (_, i) => {
    const slow = 1 - 0.4 * Math.cos((2 * Math.PI * trips * i) / 600);
    return switchDistance * slow * (1 + 0.04 * Math.sin(i * 2.1));
  });
}

/** How many times a ratio sequence crosses the whole band: from below 1 − band to above 1, or back. */
function bandCrossings(ratios: readonly number[], band: number): number {
  let side: 'near' | 'far' | null = null;
  let crossings = 0;
  for (const r of ratios) {
    const now: 'near' | 'far' | null = r > 1 ? 'far' : r < 1 - band ? 'near' : side;
    if (side !== null && now !== side) crossings++;
    side = now;
  }
  return crossings;
}

describe("the car impostor's switch with hysteresis (9.4.2 #2)", () => {
  it('changes a car at most once per crossing of the band, where a single threshold flickers', () => {
    const distances = backAndForth(3);
    const ratios = distances.map((d) => d / switchDistance);
    const crossings = bandCrossings(ratios, carImpostorBand);
    // Three trips out and back: six crossings of the band.
    expect(crossings).toBe(6);
    const kept = impostorsOver(
      distances.map((d) => [d]),
      new CarImpostorHysteresis(),
    ).map((frame) => frame[0]);
    expect(changes(kept)).toBeLessThanOrEqual(crossings);
    // Every crossing of the whole band does switch it: out far it is the impostor, near its mesh.
    expect(changes(kept)).toBe(crossings);
    const plain = impostorsOver(distances.map((d) => [d])).map((frame) => frame[0]);
    expect(changes(plain)).toBeGreaterThan(3 * crossings);
  });

  it('switches to the impostor at the threshold and back only below (1 − band) of its distance', () => {
    const hysteresis = new CarImpostorHysteresis(0.15);
    const at = (f: number) => impostorsOver([[f * switchDistance]], hysteresis)[0][0];
    expect(at(0.99)).toBe(false);
    expect(at(1.01)).toBe(true);
    expect(at(0.9)).toBe(true);
    expect(at(0.86)).toBe(true);
    expect(at(0.84)).toBe(false);
    expect(at(0.99)).toBe(false);
    expect(at(1.01)).toBe(true);
  });

  it("keeps each car's state by its id, and forgets cars no longer there", () => {
    const hysteresis = new CarImpostorHysteresis(0.15);
    // Car 1 goes far (impostor), car 2 stays near; both then sit at 0.9 of the distance, inside the band.
    expect(hysteresis.update([1, 2], [pixels / 1.1, pixels / 0.5], pixels)).toEqual([true, false]);
    expect(hysteresis.update([1, 2], [pixels / 0.9, pixels / 0.9], pixels)).toEqual([true, false]);
    // The order of the cars does not matter, their ids do.
    expect(hysteresis.update([2, 1], [pixels / 0.9, pixels / 0.9], pixels)).toEqual([false, true]);
    // Car 1 leaves for a frame: back inside the band it takes the plain rule again.
    hysteresis.update([2], [pixels / 0.9], pixels);
    expect(hysteresis.update([1, 2], [pixels / 0.9, pixels / 0.9], pixels)).toEqual([false, false]);
    expect(() => hysteresis.update([1], [1, 2], pixels)).toThrow(/1 car ids for 2 projected sizes/);
    expect(() => new CarImpostorHysteresis(1)).toThrow(/band must be in \[0, 1\)/);
  });
});
