import { describe, expect, it } from 'vitest';
import type { Pass, PassBuilder } from '../../src/render/frame';
import { Renderer } from '../../src/render/renderer';
import { presetSettings } from '../../src/settings/presets';
import { recordingContext } from '../helpers/recording-gl';

/** A pass that declares with `setup` and notes in `calls` when it executes. */
function pass(name: string, calls: unknown[][], setup: (b: PassBuilder) => void, tool = false): Pass {
  return { name, tool, setup: (b) => setup(b), execute: () => void calls.push(['execute', name]) };
}

const input = {
  width: 64,
  height: 32,
  settings: presetSettings('4'),
  clearColor: [0.1, 0.2, 0.3] as const,
  views: [],
  culler: null,
};

describe('the renderer runs a frame graph', () => {
  it('clears each attachment before its first writer, runs the passes in order and presents the screen after the last', () => {
    const { context, calls, count } = recordingContext();
    const renderer = new Renderer(context);
    const mask = pass('mask', calls, (b) => void b.write('screen.stencil', { clear: 0 }));
    const scene = pass('scene', calls, (b) => {
      b.read('screen.stencil');
      b.write('screen.color', { clear: [0.1, 0.2, 0.3] });
      b.write('screen.depth', { clear: 1 });
    });
    const overlay = pass('overlay', calls, (b) => void b.write('canvas'), true);
    renderer.render(input, [mask, scene, overlay]);
    const names = calls.map(([name, arg]) => (name === 'execute' ? `execute ${arg}` : name));
    const at = (name: string) => names.indexOf(name);
    expect(at('clearStencil')).toBeLessThan(at('execute mask'));
    expect(at('clearDepth')).toBeGreaterThan(at('execute mask'));
    expect(at('clearDepth')).toBeLessThan(at('execute scene'));
    expect(at('blitFramebuffer')).toBeGreaterThan(at('execute scene'));
    expect(at('blitFramebuffer')).toBeLessThan(at('execute overlay'));
    expect(calls).toContainEqual(['clearColor', 0.1, 0.2, 0.3, 1]);
    expect(count('clear')).toBe(2);
    expect(renderer.lastFrame.targets).toEqual([
      {
        name: 'screen',
        width: 64,
        height: 32,
        formats: ['rgba8', 'depth24-stencil8'],
        kind: '2d',
        samples: 0,
      },
    ]);
    // The next frame reuses the screen target: no new texture.
    const textures = count('createTexture');
    renderer.render(input, [mask, scene, overlay]);
    expect(count('createTexture')).toBe(textures);
  });

  it('draws nothing and names both passes when one reads what a later one writes', () => {
    const { context, calls } = recordingContext();
    const renderer = new Renderer(context);
    const reader = pass('wireframe', calls, (b) => {
      b.read('screen.depth');
      b.write('screen.color');
    });
    const writer = pass('flat', calls, (b) => void b.write('screen.depth', { clear: 1 }));
    expect(() => renderer.render(input, [reader, writer])).toThrow(
      'render: pass "wireframe" reads screen.depth before pass "flat" writes it',
    );
    expect(calls.filter(([name]) => name === 'execute' || name === 'clear')).toEqual([]);
  });
});
