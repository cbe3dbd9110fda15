import { describe, expect, it } from 'vitest';
import { attachmentNames, resolveSize, TargetPool } from '../../src/render/frame-resources';
import { recordingContext } from '../helpers/recording-gl';

describe('frame resources: targets allocated, resized and reused', () => {
  it('sizes a target absolutely or as a fraction of the canvas', () => {
    expect(resolveSize(undefined, 640, 360)).toEqual([640, 360]);
    expect(resolveSize({ canvasFraction: 0.5 }, 640, 361)).toEqual([320, 181]);
    expect(resolveSize([1024, 1024], 640, 360)).toEqual([1024, 1024]);
    expect(() => resolveSize([0, 10], 640, 360)).toThrow('render: target size 0×10 must be integers ≥ 1');
  });

  it('names attachments as passes use them', () => {
    expect(attachmentNames('screen', { colors: ['rgba8'], depth: 'depth24-stencil8' })).toEqual([
      'screen.color',
      'screen.depth',
      'screen.stencil',
    ]);
    expect(attachmentNames('g', { colors: ['rgba8', 'rg16f'] })).toEqual(['g.color0', 'g.color1']);
  });

  it('reuses a target asked for again, resizes it with the canvas, remakes it for a new description', () => {
    const { context, count } = recordingContext();
    const pool = new TargetPool(context);
    const half = { size: { canvasFraction: 0.5 }, colors: ['rgba8'] as const, depth: 'depth24' as const };
    const first = pool.acquire('half', half, 640, 360);
    expect(first.figures()).toEqual({
      name: 'half',
      width: 320,
      height: 180,
      formats: ['rgba8', 'depth24'],
      kind: '2d',
      samples: 0,
    });
    first.bind();
    const textures = count('createTexture');
    expect(textures).toBe(2);
    // The same description next frame: the same target, nothing allocated.
    expect(pool.acquire('half', { ...half }, 640, 360)).toBe(first);
    expect(count('createTexture')).toBe(textures);
    const images = count('texImage2D');
    // The canvas grows: the same target, its images reallocated at the new size.
    expect(pool.acquire('half', half, 1280, 720)).toBe(first);
    expect([first.width, first.height]).toEqual([640, 360]);
    expect(count('texImage2D')).toBe(images + 2);
    expect(count('createTexture')).toBe(textures);
    // Another description: a new target, the old one freed.
    const remade = pool.acquire('half', { ...half, colors: ['rgba16f'] }, 1280, 720);
    expect(remade).not.toBe(first);
    expect(count('deleteTexture')).toBe(2);
    expect(pool.allocations).toBe(2);
    // No float rendering here (no EXT_color_buffer_float): rgba16f falls back to rgba8, and says so.
    expect(remade.formats).toEqual(['rgba8 (for rgba16f)', 'depth24']);
    // A target no pass asked for this frame is freed.
    pool.releaseExcept(new Set());
    expect(pool.all()).toEqual([]);
  });

  it('makes cube and array targets with one framebuffer per face or layer and mip level', () => {
    const { context, calls } = recordingContext();
    const pool = new TargetPool(context);
    const cube = pool.acquire(
      'env',
      { size: [64, 64], colors: ['rgba8'], kind: 'cube', mipLevels: 3 },
      640,
      360,
    );
    cube.bind(4, 1);
    expect(cube.framebuffer(4, 1)).toBe(cube.framebuffer(4, 1));
    const attached = calls.filter(([name]) => name === 'framebufferTexture2D');
    expect(attached.at(-1)?.[5]).toBe(1); // level 1 of face 4 (−z)
    const array = pool.acquire(
      'cascades',
      { size: [256, 256], depth: 'depth32f', kind: 'array', layers: 4 },
      640,
      360,
    );
    array.bind(3);
    expect(calls.some(([name, , , , , layer]) => name === 'framebufferTextureLayer' && layer === 3)).toBe(
      true,
    );
    expect(() => pool.acquire('bad', { colors: ['depth24' as never] }, 640, 360)).toThrow(
      'render: target "bad": depth24 is a depth format, not a colour',
    );
  });
});
