import { describe, expect, it } from 'vitest';
import { readLabParams } from '../../src/lab/lab-params';

const read = (query: string) => readLabParams(new URLSearchParams(query));

describe('the material lab parameters (?scene=lab&labSplit=…&labPatch=…&labLight=…)', () => {
  it('reads a split, a patch and a light', () => {
    expect(read('labSplit=phong,cook-torrance&labPatch=0.5,0.4,0.3,0.2,1&labLight=1,2,3,7')).toEqual({
      ok: true,
      params: {
        split: ['phong', 'cook-torrance'],
        patch: { baseColor: [0.5, 0.4, 0.3], roughness: 0.2, metalness: 1 },
        light: { position: [1, 2, 3], intensity: 7 },
        area: null,
      },
    });
    const plain = read('labPatch=1&labLight=0,0,2');
    expect(plain.ok && plain.params.patch).toEqual({
      baseColor: [0.5, 0.5, 0.5],
      roughness: 0.5,
      metalness: 0,
    });
    expect(plain.ok && plain.params.light?.intensity).toBe(40);
    expect(read('')).toEqual({ ok: true, params: { split: null, patch: null, light: null, area: null } });
    const classes = read('labSplit=cook-torrance,classes');
    expect(classes.ok && classes.params.split).toEqual(['cook-torrance', 'classes']);
    const area = read('labPatch=1&labArea=0.3,-0.2,1.5,0.6,0.4,5');
    expect(area.ok && area.params.area).toEqual({
      centre: [0.3, -0.2, 1.5],
      halfSize: [0.6, 0.4],
      radiance: 5,
    });
  });

  it('names every bad parameter and applies none of them', () => {
    const result = read('labSplit=phong,glossy&labPatch=0.5,0.5,2,0.5,0&labLight=1,2');
    expect(result.ok).toBe(false);
    if (result.ok) return;
    expect(result.errors).toEqual([
      expect.stringContaining('lab: ?labSplit="phong,glossy" is not two of lambert, phong'),
      'lab: ?labPatch="0.5,0.5,2,0.5,0": every value must be in [0, 1]',
      'lab: ?labLight="1,2" is not 3 or 4 comma-separated numbers',
    ]);
    expect(read('labLight=0,0,1,-1')).toEqual({
      ok: false,
      errors: ['lab: ?labLight="0,0,1,-1": the intensity must be > 0'],
    });
    expect(read('labArea=0,0,1,0.5,0,2')).toEqual({
      ok: false,
      errors: ['lab: ?labArea="0,0,1,0.5,0,2": the half-sizes and the radiance must be > 0'],
    });
    expect(read('labArea=0,0,1').ok).toBe(false);
  });
});
