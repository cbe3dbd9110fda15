import { describe, expect, it } from 'vitest';
import { particleHash, particleRandom3 } from '../../../src/render/particles/particle-hash';
import { particleKind, rainBox, rainDrop } from '../../../src/render/particles/particle-kinds';
import {
  rainClock,
  rainDropAt,
  rainFallSeconds,
  rainPeriod,
  rainPhase,
} from '../../../src/render/particles/rain-drops';

const still: [number, number] = [0, 0];
const at = (index: number, time: number, eye: [number, number, number] = [0, 2, 0], wind = still) =>
  rainDropAt(index, rainClock(time), eye, wind);

describe('the rain as a function of the clock (the CPU reference of the particle shader, RAIN_DROPS)', () => {
  it('splits the clock into whole cycles and the seconds into the current one', () => {
    const clock = rainClock(3 * rainPeriod + 0.25);
    expect(clock.cycle).toBe(3);
    expect(clock.seconds).toBeCloseTo(0.25, 9);
    expect(rainClock(0)).toEqual({ cycle: 0, seconds: 0 });
  });

  it('falls at the set speed, straight down without wind, then splashes on the ground for its seconds', () => {
    // A moment of drop 7's fall: from the start of its cycle, well before it lands.
    const start = (1 - rainPhase(7)) * rainPeriod + 10 * rainPeriod;
    const a = at(7, start + 0.2);
    const b = at(7, start + 0.5);
    expect(a.kind).toBe(particleKind.rain);
    expect(b.kind).toBe(particleKind.rain);
    expect((a.position[1] - b.position[1]) / 0.3).toBeCloseTo(rainDrop.fallSpeed, 6);
    expect(a.position[1]).toBeCloseTo(rainBox.height - rainDrop.fallSpeed * 0.2, 6);
    expect([b.position[0], b.position[2]]).toEqual([a.position[0], a.position[2]]);
    expect(a.velocity).toEqual([0, -rainDrop.fallSpeed, 0]);
    // Landed: a splash where it fell, on the ground, growing, until the next cycle drops it again.
    const splash = at(7, start + rainFallSeconds + 0.05);
    expect(splash.kind).toBe(particleKind.splash);
    expect(splash.position[1]).toBe(0);
    expect(splash.position[0]).toBeCloseTo(a.position[0], 6);
    expect(splash.age).toBeCloseTo(0.05, 6);
    expect(splash.size).toBeGreaterThan(rainDrop.splashSize);
    const again = at(7, start + rainPeriod + 0.01);
    expect(again.kind).toBe(particleKind.rain);
    expect(again.generation).toBe(splash.generation + 1);
    expect(again.position[1]).toBeCloseTo(rainBox.height - rainDrop.fallSpeed * 0.01, 6);
  });

  it('drifts with the wind while it falls', () => {
    const wind: [number, number] = [1.2, -0.5];
    const start = (1 - rainPhase(3)) * rainPeriod;
    const a = at(3, start + 0.1, [0, 2, 0], wind);
    const b = at(3, start + 0.3, [0, 2, 0], wind);
    // Away from the box's sides, the drift is the wind times the time (a wrap would move it by a width).
    const dx = b.position[0] - a.position[0];
    const dz = b.position[2] - a.position[2];
    const width = 2 * rainBox.halfWidth;
    expect(Math.min(Math.abs(dx - 0.24), Math.abs(Math.abs(dx - 0.24) - width))).toBeLessThan(1e-6);
    expect(Math.min(Math.abs(dz + 0.1), Math.abs(Math.abs(dz + 0.1) - width))).toBeLessThan(1e-6);
  });

  it('keeps every drop inside the box round the eye, above the ground, wherever the eye goes', () => {
    const wind: [number, number] = [1.2, 0.5];
    let across = 0;
    let lowest = Number.POSITIVE_INFINITY;
    let highest = Number.NEGATIVE_INFINITY;
    for (let step = 0; step < 200; step++) {
      const time = step * 0.173;
      const eye: [number, number, number] = [step * 0.9 - 40, 2, 25 - step * 0.35];
      for (let i = 0; i < 50; i++) {
        const { position } = rainDropAt(i, rainClock(time), eye, wind);
        across = Math.max(across, Math.abs(position[0] - eye[0]), Math.abs(position[2] - eye[2]));
        lowest = Math.min(lowest, position[1]);
        highest = Math.max(highest, position[1]);
      }
    }
    expect(across).toBeLessThanOrEqual(rainBox.halfWidth);
    // The eye moved 180 m: the drops came with it, spread over the box.
    expect(across).toBeGreaterThan(0.9 * rainBox.halfWidth);
    expect(lowest).toBe(0);
    expect(highest).toBeLessThanOrEqual(rainBox.height);
  });

  it('spreads the drops over the box and their cycles over the period', () => {
    let left = 0;
    let falling = 0;
    const n = 4000;
    for (let i = 0; i < n; i++) {
      const drop = at(i, 100);
      if (drop.position[0] < 0) left++;
      if (drop.kind === particleKind.rain) falling++;
    }
    expect(left / n).toBeCloseTo(0.5, 1);
    // At any moment each drop is falling for its share of the period.
    expect(falling / n).toBeCloseTo(rainFallSeconds / rainPeriod, 1);
  });

  it('is the same for the same index and moment, another for the next cycle or another drop', () => {
    expect(at(42, 77.7)).toEqual(at(42, 77.7));
    expect(at(42, 77.7).position[0]).not.toBe(at(42, 77.7 + rainPeriod).position[0]);
    expect(at(42, 77.7).position[0]).not.toBe(at(43, 77.7).position[0]);
    expect(particleHash(1)).not.toBe(particleHash(2));
    let sum = 0;
    for (let s = 0; s < 4000; s++) sum += particleRandom3(s, 0)[0];
    expect(sum / 4000).toBeCloseTo(0.5, 1);
  });
});
