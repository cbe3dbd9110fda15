import { describe, expect, it } from 'vitest';
import { readBakeReply, readBakeRequest } from '../../src/radiosity/bake-protocol';
import { radiosityLine } from '../../src/ui/hud-figures';

const request = () => ({
  kind: 'bake',
  race: { buildings: [] },
  sun: { direction: [0, 1, 0], irradiance: [3, 3, 3], angularRadius: 0.01 },
  sky: { kind: 'gradient', zenith: [0.2, 0.3, 0.5], horizon: [0.4, 0.4, 0.5], ground: [0.1, 0.1, 0.1] },
  maxPatchArea: 64,
  albedos: null,
});

const part = () => ({
  name: 'ground',
  positions: new Float32Array(9),
  normals: new Float32Array(9),
  uvs: null,
  tangents: null,
  colors: new Float32Array(9),
  radiance: new Float32Array(9),
  indices: Uint32Array.from([0, 1, 2]),
});

const ready = () => ({ kind: 'ready', patches: 3, iterations: 2, residual: 0.01, ms: 12, parts: [part()] });

describe('the radiosity bake worker protocol', () => {
  it('takes a well-formed request and replies as they are', () => {
    expect(readBakeRequest(request()).maxPatchArea).toBe(64);
    expect(readBakeRequest({ ...request(), sun: null }).sun).toBeNull();
    const albedos = { 'buildings.facade0': [0.3, 0.25, 0.2] };
    expect(readBakeRequest({ ...request(), albedos }).albedos).toEqual(albedos);
    expect(readBakeReply({ ...ready(), parts: [{ ...part(), tangents: new Float32Array(12) }] }).kind).toBe(
      'ready',
    );
    expect(readBakeReply(ready()).kind).toBe('ready');
    expect(readBakeReply({ kind: 'progress', patches: 3, iterations: 0, residual: 0 }).kind).toBe('progress');
    expect(readBakeReply({ kind: 'error', message: 'no' })).toEqual({ kind: 'error', message: 'no' });
  });

  it('refuses a bad request, saying what is wrong', () => {
    expect(() => readBakeRequest(null)).toThrow('radiosity bake: the request is null, not an object');
    expect(() => readBakeRequest({ ...request(), kind: 'render' })).toThrow(
      'the request\'s kind is "render", not "bake"',
    );
    expect(() => readBakeRequest({ ...request(), race: 3 })).toThrow('the request has no race');
    expect(() => readBakeRequest({ ...request(), maxPatchArea: 0 })).toThrow(
      'the largest patch area must be a positive number of m², got 0',
    );
    expect(() => readBakeRequest({ ...request(), sun: { direction: [0, 1] } })).toThrow(
      'the sun must be null or have a direction and an irradiance',
    );
    expect(() => readBakeRequest({ ...request(), sky: { kind: 'uniform' } })).toThrow(
      'the sky must be a gradient',
    );
    expect(() => readBakeRequest({ ...request(), albedos: undefined })).toThrow(
      'the albedos must be null or an object of colours by surface',
    );
    expect(() => readBakeRequest({ ...request(), albedos: { roofs: [0.2, 1.5, 0.2] } })).toThrow(
      'surface "roofs": the albedo must be 3 numbers from 0 to 1, got [0.2,1.5,0.2]',
    );
  });

  it('refuses a bad reply, saying what is wrong', () => {
    expect(() => readBakeReply('ready')).toThrow('the reply is string, not an object');
    expect(() => readBakeReply({ kind: 'done' })).toThrow('unknown reply kind "done"');
    expect(() => readBakeReply({ kind: 'progress', patches: -1, iterations: 0, residual: 0 })).toThrow(
      "the progress reply's patches is -1, not a number ≥ 0",
    );
    expect(() => readBakeReply({ ...ready(), parts: [{ ...part(), colors: [0, 0, 0] }] })).toThrow(
      'part "ground": colors must be a Float32Array of 3 floats a vertex',
    );
    expect(() =>
      readBakeReply({ ...ready(), parts: [{ ...part(), radiance: new Float32Array(6) }] }),
    ).toThrow('part "ground": radiance must be a Float32Array');
    expect(() =>
      readBakeReply({ ...ready(), parts: [{ ...part(), indices: Uint32Array.from([0, 1, 3]) }] }),
    ).toThrow('part "ground": index 3 is past its 3 vertices');
    expect(() =>
      readBakeReply({ ...ready(), parts: [{ ...part(), tangents: new Float32Array(9) }] }),
    ).toThrow('part "ground": tangents must be null or a Float32Array of 4 floats a vertex');
    expect(() =>
      readBakeReply({ ...ready(), parts: [{ ...part(), indices: Uint32Array.from([0, 1]) }] }),
    ).toThrow('indices must be a Uint32Array of whole triangles');
  });

  it("puts the bake's progress in one HUD line, none when it is off", () => {
    expect(radiosityLine(undefined)).toBeNull();
    expect(radiosityLine({ status: 'off', patches: 0, iterations: 0, residual: 0, ms: 0 })).toBeNull();
    expect(radiosityLine({ status: 'baking', patches: 12244, iterations: 0, residual: 0, ms: 800 })).toBe(
      'baking · 12,244 patches · 0 sweeps · 0.8 s',
    );
    expect(radiosityLine({ status: 'ready', patches: 5, iterations: 3, residual: 0.00123, ms: 2500 })).toBe(
      'ready · 5 patches · 3 sweeps · residual 1.2e-3 · 2.5 s',
    );
  });
});
