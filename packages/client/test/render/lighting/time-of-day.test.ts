import { describe, expect, it } from 'vitest';
import { skyAtHour } from '../../../src/render/lighting/time-of-day';

const raceSun = [0.4, 1, 0.6] as [number, number, number];

describe('timeOfDay: the sun on its arc over the race', () => {
  it('rises at 6, stands highest at noon on the side of the race’s sun, sets at 18, is down at 21', () => {
    expect(skyAtHour(6, raceSun).sunDirection[1]).toBeCloseTo(0, 12);
    expect(skyAtHour(18, raceSun).sunDirection[1]).toBeCloseTo(0, 12);
    const noon = skyAtHour(12, raceSun).sunDirection;
    expect(noon[1]).toBeCloseTo(Math.cos((20 * Math.PI) / 180), 12);
    // The noon sun leans towards the race's sun's azimuth.
    expect(noon[0] * 0.4 + noon[2] * 0.6).toBeGreaterThan(0);
    expect(skyAtHour(21, raceSun).sunDirection[1]).toBeLessThan(-0.5);
    for (const h of [0, 3, 9, 15, 21])
      expect(Math.hypot(...skyAtHour(h, raceSun).sunDirection)).toBeCloseTo(1, 12);
  });

  it('is day at 15 and night at 21: no sun at night, a dim moon, a dark sky', () => {
    const day = skyAtHour(15, raceSun);
    const night = skyAtHour(21, raceSun);
    expect(day.night).toBe(0);
    expect(night.night).toBe(1);
    expect(Math.max(...night.sunIrradiance)).toBe(0);
    expect(Math.max(...night.moonIrradiance)).toBeGreaterThan(0);
    expect(Math.max(...night.moonIrradiance)).toBeLessThan(Math.max(...day.sunIrradiance) / 20);
    expect(Math.max(...night.skyRadiance)).toBeLessThan(Math.max(...day.skyRadiance) / 10);
  });

  it('warms the sun near the horizon (less blue than red) and dims it under clouds', () => {
    const [r, , b] = skyAtHour(6.5, raceSun).sunIrradiance;
    expect(b / r).toBeLessThan(0.5);
    const [nr, , nb] = skyAtHour(12, raceSun).sunIrradiance;
    expect(nb / nr).toBeGreaterThan(0.85);
    expect(skyAtHour(12, raceSun, 1).sunIrradiance[0]).toBeCloseTo(0.3 * nr, 12);
  });

  it('opens the camera up at night and lights from below with the ground’s bounce (hemisphere light)', () => {
    const day = skyAtHour(15, raceSun);
    const night = skyAtHour(21, raceSun);
    expect(day.exposure).toBe(1);
    expect(night.exposure).toBe(4);
    // The ground bounces 18 % of what falls on it: the sun, the moon, the sky.
    const onGround = (s: typeof day, c: number) =>
      s.sunIrradiance[c] * Math.max(0, s.sunDirection[1]) +
      s.moonIrradiance[c] * Math.max(0, s.moonDirection[1]) +
      s.ambientIrradiance[c];
    for (const s of [day, night])
      for (let c = 0; c < 3; c++) expect(s.groundIrradiance[c]).toBeCloseTo(0.18 * onGround(s, c), 12);
    expect(Math.max(...night.groundIrradiance)).toBeGreaterThan(0);
  });

  it('rejects an hour outside [0, 24], naming it', () => {
    expect(() => skyAtHour(25, raceSun)).toThrow('lighting: timeOfDay 25 is not an hour in [0, 24]');
  });
});
