import { GLContext } from '../../src/gl/context';

/**
 * A WebGL2 context for unit tests that records every call: upper-case names are distinct constants,
 * `create*` returns a new object, status queries answer "fine", `getParameter` answers 8 (enough
 * attachments and bindings), everything else appends [name, ...args] to `calls`. It checks nothing
 * GL would check: the code under test is ours (caching, allocation, declarations), not the driver's.
 */
export function recordingContext(): {
  context: GLContext;
  calls: unknown[][];
  count: (name: string) => number;
} {
  const calls: unknown[][] = [];
  const constants = new Map<string, number>();
  const gl = new Proxy(
    {},
    {
      get(_target, name: string | symbol) {
        // Symbols (what a test's failure message asks of an object) are not GL.
        if (typeof name !== 'string') return undefined;
        if (/^[A-Z0-9_]+$/.test(name)) {
          if (!constants.has(name)) constants.set(name, 0x1000 + constants.size);
          return constants.get(name);
        }
        return (...args: unknown[]) => {
          calls.push([name, ...args]);
          if (name.startsWith('create')) return { created: name, id: calls.length };
          if (name === 'checkFramebufferStatus')
            return constants.get('FRAMEBUFFER_COMPLETE') ?? gl.FRAMEBUFFER_COMPLETE;
          if (name === 'getShaderParameter' || name === 'getProgramParameter') return true;
          if (name === 'getParameter') return 8;
          if (name === 'getUniformLocation') return { uniform: args[1] };
          if (name === 'getExtension' || name === 'isContextLost') return null;
          return undefined;
        };
      },
    },
  ) as WebGL2RenderingContext;
  const canvas = { getContext: () => gl, addEventListener: () => {} } as unknown as HTMLCanvasElement;
  return { context: new GLContext(canvas), calls, count: (name) => calls.filter(([n]) => n === name).length };
}
