import { describe, expect, it } from 'vitest';
import type { Pass, PassBuilder } from '../../src/render/frame';
import { declare, PingPong } from '../../src/render/frame-graph';
import { screenTarget } from '../../src/render/renderer';

/** A pass that only declares (its setup is the given function). */
function pass(name: string, setup: (b: PassBuilder) => void): Pass {
  return { name, setup: (b) => setup(b), execute: () => {} };
}

const imports = new Map([['screen', screenTarget]]);
const flat = pass('flat', (b) => {
  b.write('screen.color', { clear: [0, 0, 0] });
  b.write('screen.depth', { clear: 1 });
});
const wireframe = pass('wireframe', (b) => {
  b.read('screen.depth');
  b.write('screen.color');
});

describe('the frame graph: what passes declare, in order', () => {
  it('accepts flat then wireframe: the wireframe reads the depth the flat pass wrote', () => {
    expect(declare([flat, wireframe], {}, imports, []).problems).toEqual([]);
  });

  it('names both passes when one reads what the other writes only later', () => {
    expect(declare([wireframe, flat], {}, imports, []).problems).toEqual([
      'render: pass "wireframe" reads screen.depth before pass "flat" writes it',
    ]);
    expect(declare([wireframe], {}, imports, []).problems).toEqual([
      'render: pass "wireframe" reads screen.depth, which no pass writes before it',
    ]);
    expect(declare([flat, flat], {}, imports, []).problems).toEqual([
      'render: pass "flat" appears twice in the frame',
    ]);
  });

  it('knows the attachments of created targets (MRT, depth, stencil) and refuses unknown ones', () => {
    const gbuffer = pass('gbuffer', (b) => {
      b.create(
        'gbuffer',
        { colors: ['rgba8', 'rg16f', 'r32f'], depth: 'depth24' },
        { color: [0, 0, 0, 0], depth: 1 },
      );
    });
    const lighting = pass('lighting', (b) => {
      b.read('gbuffer.color1');
      b.read('gbuffer.depth');
      b.read('gbuffer.stencil');
      b.read('shadow.sun.depth');
      b.view('sun');
      b.write('screen.color');
    });
    const { problems, declarations } = declare([gbuffer, lighting], {}, imports, ['camera']);
    expect(problems).toEqual([
      'render: pass "lighting" uses "gbuffer.stencil": target "gbuffer" has gbuffer.color0, gbuffer.color1, gbuffer.color2, gbuffer.depth',
      'render: pass "lighting" uses "shadow.sun.depth", which no earlier pass creates',
      'render: pass "lighting" asks for view "sun", which this frame does not define (views: camera)',
    ]);
    // The creator writes every attachment, with the clears it declared.
    expect(declarations.accesses.filter((a) => a.pass === 0)).toEqual([
      { pass: 0, attachment: 'gbuffer.color0', kind: 'write', clear: [0, 0, 0, 0] },
      { pass: 0, attachment: 'gbuffer.color1', kind: 'write', clear: [0, 0, 0, 0] },
      { pass: 0, attachment: 'gbuffer.color2', kind: 'write', clear: [0, 0, 0, 0] },
      { pass: 0, attachment: 'gbuffer.depth', kind: 'write', clear: 1 },
    ]);
  });

  it('refuses a target created twice and a pass drawing on the canvas before the screen is finished', () => {
    const shadow = (name: string) =>
      pass(name, (b) => void b.create('shadow', { size: [512, 512], depth: 'depth32f' }));
    expect(declare([shadow('a'), shadow('b')], {}, imports, []).problems).toEqual([
      'render: pass "b" creates "shadow", which pass "a" already creates',
    ]);
    const early = pass('overlay', (b) => void b.write('canvas'));
    expect(declare([early, flat], {}, imports, []).problems).toEqual([
      'render: pass "overlay" draws on the canvas before pass "flat" finishes the screen',
    ]);
  });

  it('chains ping-pong targets: each step reads what the previous one wrote', () => {
    const chain = new PingPong('blur');
    const steps = [
      pass('blur.0', (b) => {
        chain.create(b, { size: { canvasFraction: 0.5 }, colors: ['rgba16f'] });
        const { source } = chain.next();
        expect(source).toBe('blur.ping');
      }),
      pass('blur.1', (b) => {
        const { source, destination } = chain.next();
        b.read(source);
        b.write(destination);
      }),
    ];
    const { problems } = declare(steps, {}, imports, []);
    expect(problems).toEqual([]);
  });
});
