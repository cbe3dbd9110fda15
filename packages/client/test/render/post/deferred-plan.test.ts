import { describe, expect, it } from 'vitest';
import { framePassNames } from '../../../src/render/frame-plan';
import {
  forwardBecause,
  gBufferEmissionLocation,
  gBufferTarget,
  stencilOf,
} from '../../../src/render/passes/deferred-pass';
import { sceneBuffers } from '../../../src/render/post/scene-buffers';
import { presetSettings } from '../../../src/settings/presets';

/** A WebGL2 context as far as `forwardBecause` asks: the float extension and the draw buffers. */
function fakeGl(floats: boolean, drawBuffers: number): WebGL2RenderingContext {
  return {
    MAX_DRAW_BUFFERS: 0x8824,
    getExtension: (name: string) => (name === 'EXT_color_buffer_float' && floats ? {} : null),
    getParameter: (p: number) => (p === 0x8824 ? drawBuffers : null),
  } as unknown as WebGL2RenderingContext;
}

describe('deferred shading in the frame plan (book chapter 10, deferred shading)', () => {
  const ten = { ...presetSettings('10'), deferred: true };

  it("puts the G-buffer's pass before the lit pass, and none when it is off", () => {
    const names = framePassNames(ten, 'photographer');
    expect(names.indexOf('deferred')).toBe(names.indexOf('litTextured') - 1);
    expect(framePassNames({ ...ten, deferred: false }, 'photographer')).not.toContain('deferred');
  });

  it('lays the G-buffer out with the velocity only when a step reads it, the emission and position after', () => {
    const still = sceneBuffers(ten);
    expect(gBufferTarget(still).colors).toEqual(['rgba8', 'rgba16f', 'rgba16f', 'rgba32f']);
    expect(gBufferEmissionLocation(still)).toBe(2);
    const moving = sceneBuffers({ ...ten, motionBlur: true });
    expect(gBufferTarget(moving).colors).toEqual(['rgba8', 'rgba16f', 'rg16f', 'rgba16f', 'rgba32f']);
    expect(gBufferEmissionLocation(moving)).toBe(3);
    expect(gBufferTarget(moving).depth).toBe('depth24-stencil8');
    // Every reflection model marks its pixels apart from those where nothing was drawn (0).
    expect([0, 1, 2, 3, 4, 5].map(stencilOf)).toEqual([1, 2, 3, 4, 5, 6]);
  });

  it('stays forward, and says why, where the G-buffer cannot hold what the frame needs', () => {
    const gl = fakeGl(true, 8);
    expect(forwardBecause(ten, false, false, gl)).toBeNull();
    expect(forwardBecause(ten, false, false, fakeGl(false, 8))).toMatch(/EXT_color_buffer_float/);
    expect(forwardBecause({ ...ten, motionBlur: true }, false, false, fakeGl(true, 4))).toMatch(
      /needs 5 draw buffers, this GPU has 4/,
    );
    expect(forwardBecause(ten, false, false, fakeGl(true, 4))).toBeNull();
    expect(forwardBecause({ ...ten, shading: 'gouraud' }, false, false, gl)).toMatch(/gouraud/);
    expect(forwardBecause({ ...ten, reflections: 'dynamic' }, false, false, gl)).toMatch(/reflections/);
    expect(forwardBecause({ ...ten, toon: true }, false, false, gl)).toMatch(/toon/);
    expect(forwardBecause(ten, true, false, gl)).toMatch(/split/);
    expect(forwardBecause(ten, false, true, gl)).toMatch(/volumes/);
  });
});
