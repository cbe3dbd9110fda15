import { describe, expect, it } from 'vitest';
import { cockpitLight } from '../../src/render/cockpit-light';
import { skyAtHour } from '../../src/render/lighting/time-of-day';

function lightsAt(hours: number) {
  const sky = skyAtHour(hours, [0.3, 0.8, 0.5]);
  return {
    ambient: sky.ambientIrradiance,
    directional: [{ direction: sky.sunDirection, irradiance: sky.sunIrradiance }],
    exposure: sky.exposure,
  };
}

describe("the cockpit's light in a lit frame", () => {
  it('is about the unlit colour at noon, dims at dusk and is the instruments’ glow at night', () => {
    const noon = cockpitLight(lightsAt(12));
    const dusk = cockpitLight(lightsAt(18));
    const night = cockpitLight(lightsAt(21));
    expect(noon).toBeGreaterThan(0.8);
    expect(noon).toBeLessThan(1.2);
    expect(dusk).toBeLessThan(noon);
    expect(dusk).toBeGreaterThan(night);
    expect(night).toBeLessThan(0.15);
  });

  it('grows with the exposure and never passes 2 (the Reinhard curve)', () => {
    const noon = lightsAt(12);
    expect(cockpitLight({ ...noon, exposure: 2 })).toBeGreaterThan(cockpitLight(noon));
    expect(cockpitLight({ ...noon, exposure: 1e6 })).toBeLessThan(2);
  });
});
