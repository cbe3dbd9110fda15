import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { type FrameLights, maxSpotLights } from '../../../src/render/lighting/frame-lights';
import {
  LightsBlock,
  lightsBlockBinding,
  lightsFloats,
  lightsLayout,
  maxProjectedSpots,
  packLights,
} from '../../../src/render/lighting/lights-block';
import { recordingContext } from '../../helpers/recording-gl';
import { blockMembers, std140Offsets } from '../../helpers/std140';

const lighting = readFileSync(new URL('../../../src/render/shaders/lighting.glsl', import.meta.url), 'utf8');

const uniformOf: Record<keyof typeof lightsLayout, string> = {
  spotPosition: 'uSpotPosition',
  spotAxis: 'uSpotAxis',
  spotColor: 'uSpotColor',
  spotProjector: 'uSpotProjector',
  directionalDirection: 'uDirectionalDirection',
  directionalIrradiance: 'uDirectionalIrradiance',
  ambient: 'uAmbient',
  directionalCount: 'uDirectionalCount',
  ambientGround: 'uAmbientGround',
  pointCount: 'uPointCount',
  up: 'uUp',
  spotCount: 'uSpotCount',
};

/** Lights whose every value is distinct, to see each land where the shader reads it. */
function lights(): FrameLights {
  const spot = (k: number) => Float32Array.from({ length: 4 * maxSpotLights }, (_, i) => k + i);
  return {
    directional: [
      { direction: [0.1, 0.2, 0.3], irradiance: [1, 2, 3] },
      { direction: [0.4, 0.5, 0.6], irradiance: [4, 5, 6] },
    ],
    ambient: [7, 8, 9],
    ambientGround: [10, 11, 12],
    up: [0, 1, 0.5],
    pointCount: 23,
    spots: { position: spot(100), axis: spot(200), color: spot(300), count: 5 },
  } as unknown as FrameLights;
}

describe("the lit shaders' Lights block", () => {
  const members = blockMembers(lighting, 'Lights', {
    MAX_SPOTS: maxSpotLights,
    MAX_PROJECTED: maxProjectedSpots,
  });
  const { offsets, floats } = std140Offsets(members);

  it('packs each light at the std140 offset lighting.glsl declares it at', () => {
    for (const [field, uniform] of Object.entries(uniformOf))
      expect([field, lightsLayout[field as keyof typeof lightsLayout]]).toEqual([field, offsets[uniform]]);
    expect(floats).toBe(lightsFloats);
    const bytes = new ArrayBuffer(lightsFloats * 4);
    const f = new Float32Array(bytes);
    const n = new Int32Array(bytes);
    const projectors = Float32Array.from({ length: 16 * maxProjectedSpots }, (_, i) => 1000 + i);
    packLights(f, n, lights(), projectors);
    expect(f[offsets.uSpotPosition + 5]).toBe(105);
    expect(f[offsets.uSpotAxis + 4 * maxSpotLights - 1]).toBe(200 + 4 * maxSpotLights - 1);
    expect(f[offsets.uSpotColor]).toBe(300);
    expect(f[offsets.uSpotProjector + 17]).toBe(1017);
    // vec3 arrays: an element every four floats.
    expect([...f.subarray(offsets.uDirectionalDirection + 4, offsets.uDirectionalDirection + 7)]).toEqual(
      [0.4, 0.5, 0.6].map(Math.fround),
    );
    expect([...f.subarray(offsets.uDirectionalIrradiance + 4, offsets.uDirectionalIrradiance + 7)]).toEqual([
      4, 5, 6,
    ]);
    expect([...f.subarray(offsets.uAmbient, offsets.uAmbient + 3)]).toEqual([7, 8, 9]);
    expect([...f.subarray(offsets.uAmbientGround, offsets.uAmbientGround + 3)]).toEqual([10, 11, 12]);
    expect([...f.subarray(offsets.uUp, offsets.uUp + 3)]).toEqual([0, 1, 0.5]);
    // The counts are ints.
    expect([n[offsets.uDirectionalCount], n[offsets.uPointCount], n[offsets.uSpotCount]]).toEqual([2, 23, 5]);
  });

  it("uploads each view's lights, packed, to the block's binding point", () => {
    const { context, calls } = recordingContext();
    const block = new LightsBlock(context);
    calls.length = 0;
    block.write(lights(), null);
    expect(calls.map(([name]) => name)).toEqual(['bindBufferBase', 'bufferSubData']);
    expect(calls[0][2]).toBe(lightsBlockBinding);
    const uploaded = calls[1][3] as Float32Array;
    expect(uploaded.length).toBe(lightsFloats);
    expect(uploaded[lightsLayout.spotColor]).toBe(300);
  });
});
