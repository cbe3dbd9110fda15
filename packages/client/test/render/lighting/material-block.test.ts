import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import {
  MaterialBlock,
  type MaterialValues,
  materialBlockBinding,
  materialFloats,
  materialLayout,
  packMaterial,
} from '../../../src/render/lighting/material-block';
import { recordingContext } from '../../helpers/recording-gl';
import { blockMembers, std140Offsets } from '../../helpers/std140';

const shader = (name: string) =>
  readFileSync(new URL(`../../../src/render/shaders/${name}`, import.meta.url), 'utf8');

const uniformOf: Record<keyof typeof materialLayout, string> = {
  baseColor: 'uBaseColor',
  opacity: 'uOpacity',
  emission: 'uEmission',
  roughness: 'uRoughness',
  metalness: 'uMetalness',
  specular: 'uSpecular',
  reflectance: 'uReflectance',
};

const paint: MaterialValues = {
  baseColor: [0.8, 0.1, 0.2],
  opacity: 1,
  emission: [0, 0, 0.5],
  roughness: 0.3,
  metalness: 0.9,
  specular: 0.5,
  reflectance: 0.12,
};

describe("the lit shaders' Material block", () => {
  it('packs each field at the std140 offset the shaders declare it at', () => {
    const members = blockMembers(shader('lit.frag.glsl'), 'Material');
    const { offsets, floats } = std140Offsets(members);
    for (const [field, uniform] of Object.entries(uniformOf))
      expect([field, materialLayout[field as keyof typeof materialLayout]]).toEqual([
        field,
        offsets[uniform],
      ]);
    // Everything the block declares fits one slot.
    expect(floats).toBe(materialFloats);
    const out = new Float32Array(materialFloats).fill(-1);
    packMaterial(out, 0, paint);
    const at = (uniform: string, k = 0) => out[offsets[uniform] + k];
    expect([at('uBaseColor'), at('uBaseColor', 1), at('uBaseColor', 2)]).toEqual(
      Array.from(paint.baseColor, Math.fround),
    );
    expect(at('uOpacity')).toBe(1);
    expect(at('uEmission', 2)).toBe(0.5);
    expect(at('uRoughness')).toBe(Math.fround(0.3));
    expect(at('uMetalness')).toBe(Math.fround(0.9));
    expect(at('uSpecular')).toBe(0.5);
    expect(at('uReflectance')).toBe(Math.fround(0.12));
  });

  it('is declared the same, member for member, by the vertex and the fragment shader', () => {
    // GLSL ES links a block two stages declare only if the declarations match.
    expect(blockMembers(shader('lit.vert.glsl'), 'Material')).toEqual(
      blockMembers(shader('lit.frag.glsl'), 'Material'),
    );
  });
});

describe('MaterialBlock', () => {
  function block() {
    const recording = recordingContext();
    const made = new MaterialBlock(recording.context, 2);
    recording.calls.length = 0;
    return { ...recording, block: made };
  }

  it("uploads an item's slot once and binds it only when another slot was bound", () => {
    const { block: b, calls, count } = block();
    const car = {};
    const road = {};
    b.use(car, paint);
    b.use(car, paint);
    expect(count('bufferSubData')).toBe(1);
    expect(count('bindBufferRange')).toBe(1);
    b.use(road, { ...paint, metalness: 0 });
    b.use(car, paint);
    expect(count('bufferSubData')).toBe(2);
    const ranges = calls.filter(([name]) => name === 'bindBufferRange');
    const stride = b.slotStride * 4;
    expect(ranges.map((c) => [c[2], c[4], c[5]])).toEqual([
      [materialBlockBinding, 0, materialFloats * 4],
      [materialBlockBinding, stride, materialFloats * 4],
      [materialBlockBinding, 0, materialFloats * 4],
    ]);
    // The car's uploaded floats are its packed values, at its slot.
    const upload = calls.find(([name]) => name === 'bufferSubData')!;
    const expected = new Float32Array(materialFloats);
    packMaterial(expected, 0, paint);
    expect(upload[1 + 1]).toBe(0);
    expect([...(upload[3] as Float32Array).subarray(0, materialFloats)]).toEqual([...expected]);
  });

  it('uploads again when a value changed, and starts over in its first slot when all are taken', () => {
    const { block: b, calls, count } = block();
    const items = [{}, {}, {}];
    b.use(items[0], paint);
    b.use(items[0], { ...paint, emission: [0, 0, 1] });
    expect(count('bufferSubData')).toBe(2);
    b.use(items[1], paint);
    expect(b.slotCount).toBe(2);
    // Two slots: the third item takes the first one again, and the first item a new slot after it.
    b.use(items[2], { ...paint, roughness: 1 });
    expect(b.slotCount).toBe(1);
    b.use(items[0], paint);
    expect(b.slotCount).toBe(2);
    const offsets = calls.filter(([name]) => name === 'bindBufferRange').map((c) => c[4]);
    expect(offsets).toEqual([0, b.slotStride * 4, 0, b.slotStride * 4]);
    expect(count('bufferData')).toBe(0);
  });
});
