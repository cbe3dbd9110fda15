import { describe, expect, it } from 'vitest';
import { describeFrame } from '../../src/render/frame-description';

describe('the frame graph as text', () => {
  it('lists the passes in order with what each reads and writes, and where the screen is presented', () => {
    expect(
      describeFrame({
        passNames: ['cockpit-mask', 'flat', 'inspector'],
        accesses: [
          { pass: 0, attachment: 'screen.stencil', kind: 'write', clear: 0 },
          { pass: 1, attachment: 'screen.color', kind: 'write' },
          { pass: 1, attachment: 'screen.depth', kind: 'write' },
          { pass: 1, attachment: 'screen.stencil', kind: 'read' },
          { pass: 2, attachment: 'screen.depth', kind: 'read' },
          { pass: 2, attachment: 'canvas', kind: 'write' },
        ],
      }),
    ).toEqual([
      '1. cockpit-mask: reads nothing; writes screen.stencil',
      '2. flat: reads screen.stencil; writes screen.color, screen.depth',
      '   then the renderer copies screen.color onto the canvas',
      '3. inspector: reads screen.depth; writes canvas',
    ]);
  });
});
