import { describe, expect, it } from 'vitest';
import { brdfOfItem, materialClass } from '../../../src/render/lighting/material-class';
import { presetSettings } from '../../../src/settings/presets';

// Issue 12: each material class its own reflection model (brdfPaint, brdfRoad, brdfBuildings).

const item = (name: string, group: 'scenery' | 'cars' | 'treesAndLamps' = 'scenery', brdf?: 'minnaert') => ({
  group,
  material: { name, brdf },
});

describe('the material classes and their reflection models', () => {
  it('sorts the race and the car: paint, road, buildings, the rest', () => {
    expect(materialClass(item('paint', 'cars'))).toBe('paint');
    expect(materialClass(item('car.body', 'cars'))).toBe('paint');
    expect(materialClass(item('glass', 'cars'))).toBe('other');
    for (const road of ['ground', 'track', 'curbs']) expect(materialClass(item(road))).toBe('road');
    for (const walls of ['buildings', 'tunnels']) expect(materialClass(item(walls))).toBe('buildings');
    expect(materialClass(item('tree.crown', 'treesAndLamps'))).toBe('other');
  });

  it("lights each class with its setting, `same` with brdf's, a material's own model before both", () => {
    const settings = {
      ...presetSettings('6'),
      brdf: 'phong' as const,
      brdfPaint: 'cook-torrance' as const,
      brdfRoad: 'oren-nayar' as const,
      brdfBuildings: 'same' as const,
    };
    expect(brdfOfItem(item('paint', 'cars'), settings)).toBe('cook-torrance');
    expect(brdfOfItem(item('track'), settings)).toBe('oren-nayar');
    expect(brdfOfItem(item('buildings'), settings)).toBe('phong');
    expect(brdfOfItem(item('glass', 'cars'), settings)).toBe('phong');
    expect(brdfOfItem(item('paint', 'cars', 'minnaert'), settings)).toBe('minnaert');
  });
});
