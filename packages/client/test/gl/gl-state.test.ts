import { describe, expect, it } from 'vitest';
import { GLState } from '../../src/gl/gl-state';

/**
 * A WebGL2 context that only records what is called on it: every upper-case name is a distinct
 * constant, every other name a function appending [name, ...args] to `calls`.
 */
function recordingGl() {
  const calls: unknown[][] = [];
  const constants = new Map<string, number>();
  const gl = new Proxy(
    {},
    {
      get(_target, name: string) {
        if (/^[A-Z0-9_]+$/.test(name)) {
          if (!constants.has(name)) constants.set(name, 0x1000 + constants.size);
          return constants.get(name);
        }
        return (...args: unknown[]) => {
          calls.push([name, ...args]);
        };
      },
    },
  ) as WebGL2RenderingContext;
  return { gl, calls, constant: (name: string) => (gl as unknown as Record<string, number>)[name] };
}

describe('GLState, the one cache every state change goes through', () => {
  it('binds a texture for sampling with no call at all where it is already bound, and binds it elsewhere', () => {
    const { gl, calls, constant } = recordingGl();
    const state = new GLState(gl);
    const [albedo, normal] = [{ id: 'albedo' }, { id: 'normal' }] as unknown as WebGLTexture[];
    state.bindTexture(2, constant('TEXTURE_2D'), albedo);
    state.bindTexture(3, constant('TEXTURE_2D'), normal);
    calls.length = 0;
    // Unit 3 is active: bindTexture would switch to unit 2 even though the albedo is bound there.
    state.bindTextureForSampling(2, constant('TEXTURE_2D'), albedo);
    state.bindTextureForSampling(3, constant('TEXTURE_2D'), normal);
    expect(calls).toEqual([]);
    state.bindTextureForSampling(2, constant('TEXTURE_2D'), normal);
    expect(calls).toEqual([
      ['activeTexture', constant('TEXTURE0') + 2],
      ['bindTexture', constant('TEXTURE_2D'), normal],
    ]);
  });

  it('sets a stencil test once and skips the same state the next time', () => {
    const { gl, calls, constant } = recordingGl();
    const state = new GLState(gl);
    state.applyPipeline({ stencil: { mode: 'write', ref: 1 } });
    expect(calls).toContainEqual(['enable', constant('STENCIL_TEST')]);
    expect(calls).toContainEqual(['stencilFunc', constant('ALWAYS'), 1, 0xff]);
    expect(calls).toContainEqual(['stencilOp', constant('KEEP'), constant('KEEP'), constant('REPLACE')]);
    calls.length = 0;
    state.applyPipeline({ stencil: { mode: 'write', ref: 1 } });
    expect(calls.filter(([name]) => String(name).startsWith('stencil'))).toEqual([]);
    state.applyPipeline({ stencil: { mode: 'notEqual', ref: 1 } });
    expect(calls).toContainEqual(['stencilFunc', constant('NOTEQUAL'), 1, 0xff]);
    calls.length = 0;
    state.applyPipeline({});
    expect(calls).toContainEqual(['disable', constant('STENCIL_TEST')]);
  });

  it('forgets the stencil state after a context loss', () => {
    const { gl, calls } = recordingGl();
    const state = new GLState(gl);
    state.applyPipeline({ stencil: { mode: 'equal', ref: 1 } });
    state.forget();
    calls.length = 0;
    state.applyPipeline({ stencil: { mode: 'equal', ref: 1 } });
    expect(calls.some(([name]) => name === 'stencilFunc')).toBe(true);
  });

  it('counts draw calls and triangles, instanced ones included, until reset', () => {
    const { gl, calls, constant } = recordingGl();
    const state = new GLState(gl);
    state.drawElements(constant('TRIANGLES'), 36, constant('UNSIGNED_SHORT'));
    state.drawElements(constant('TRIANGLES'), 30, constant('UNSIGNED_SHORT'), 100);
    state.drawElements(constant('LINES'), 24, constant('UNSIGNED_SHORT'), 100);
    state.drawArrays(constant('TRIANGLES'), 3);
    // Nothing to draw is no draw call.
    state.drawElements(constant('TRIANGLES'), 36, constant('UNSIGNED_SHORT'), 0);
    expect(state.counters).toEqual({ drawCalls: 4, triangles: 12 + 1000 + 1 });
    expect(calls.map(([name]) => name)).toEqual([
      'drawElements',
      'drawElementsInstanced',
      'drawElementsInstanced',
      'drawArrays',
    ]);
    state.resetCounters();
    expect(state.counters).toEqual({ drawCalls: 0, triangles: 0 });
  });
});

describe('GLState.applyPipeline, once per draw', () => {
  it('sends nothing for a pipeline equal to the last, field by field, and each change alone', () => {
    const { gl, calls, constant } = recordingGl();
    const state = new GLState(gl);
    const offset: [number, number] = [1, 1];
    const pipeline = {
      depthFunc: 'lequal',
      cullFace: 'back',
      polygonOffset: offset,
      blend: { src: 'srcAlpha', dst: 'oneMinusSrcAlpha' },
      stencil: { mode: 'equal', ref: 0 },
    } as const;
    state.applyPipeline(pipeline);
    expect(calls.length).toBeGreaterThan(0);
    calls.length = 0;
    // The same values in new objects (a new blend mode, a new offset pair) change nothing.
    state.applyPipeline({
      ...pipeline,
      polygonOffset: [1, 1],
      blend: { src: 'srcAlpha', dst: 'oneMinusSrcAlpha' },
      stencil: { mode: 'equal', ref: 0 },
    });
    expect(calls).toEqual([]);
    // The offset pair changed in place is a change.
    offset[0] = 2;
    state.applyPipeline(pipeline);
    expect(calls).toEqual([['polygonOffset', 2, 1]]);
    calls.length = 0;
    state.applyPipeline({ ...pipeline, polygonOffset: [2, 3] });
    expect(calls).toEqual([['polygonOffset', 2, 3]]);
    calls.length = 0;
    state.applyPipeline(pipeline);
    calls.length = 0;
    state.applyPipeline({ ...pipeline, polygonOffset: [2, 1], depthFunc: 'less' });
    expect(calls).toEqual([['depthFunc', constant('LESS')]]);
    calls.length = 0;
    state.applyPipeline({ ...pipeline, polygonOffset: [2, 1], stencil: { mode: 'equal', ref: 1 } });
    expect(calls.filter(([name]) => name === 'stencilFunc')).toEqual([
      ['stencilFunc', constant('EQUAL'), 1, 0xff],
    ]);
    calls.length = 0;
    state.applyPipeline({ ...pipeline, polygonOffset: [2, 1], blend: { src: 'one', dst: 'one' } });
    expect(calls).toContainEqual(['blendFunc', constant('ONE'), constant('ONE')]);
    // Then the defaults: every switch the pipeline had turned on goes off.
    calls.length = 0;
    state.applyPipeline();
    for (const capability of ['CULL_FACE', 'POLYGON_OFFSET_FILL', 'BLEND', 'STENCIL_TEST'])
      expect(calls).toContainEqual(['disable', constant(capability)]);
  });

  it('sets the stencil shorthand again after the full two-sided state, and the full state after it', () => {
    const { gl, calls } = recordingGl();
    const state = new GLState(gl);
    const faces = {
      front: { func: 'always', ref: 0, depthFail: 'incrWrap' },
      back: { func: 'always', ref: 0, depthFail: 'decrWrap' },
    } as const;
    state.applyPipeline({ stencil: { mode: 'equal', ref: 0 } });
    state.applyPipeline({ stencil: faces });
    state.applyPipeline({ stencil: { mode: 'equal', ref: 0 } });
    state.applyPipeline({ stencil: faces });
    const names = calls.map(([name]) => name);
    expect(names.filter((n) => n === 'stencilFunc')).toHaveLength(2);
    expect(names.filter((n) => n === 'stencilFuncSeparate')).toHaveLength(4);
  });
});
