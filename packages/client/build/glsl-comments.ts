import { readFile } from 'node:fs/promises';
import type { Plugin } from 'vite';

/**
 * Drops the comments of the shaders imported as text (`*.glsl?raw`) from the bundle. Our GLSL explains
 * itself at length (book sections, why each term is there): a third of its bytes, which every player would
 * download before the first frame. The source files keep them; the preprocessor's lines and the code stay
 * line for line, less their indentation (GLSL has no string literals, so `//` and `/*` always open a
 * comment, and leading blanks mean nothing to it).
 */
export function stripGlslComments(source: string): string {
  const withoutBlocks = source.replace(/\/\*[\s\S]*?\*\//g, (block) => block.replace(/[^\n]/g, ''));
  return withoutBlocks
    .split('\n')
    .map((line) => line.replace(/\/\/.*$/, '').trim())
    .filter((line) => line.length > 0)
    .join('\n')
    .concat('\n');
}

/** The Vite plug-in: loads `*.glsl?raw` itself, as the text less its comments. */
export function glslWithoutComments(): Plugin {
  return {
    name: 'nvmc-glsl-without-comments',
    enforce: 'pre',
    async load(id) {
      const [path, query] = id.split('?');
      if (!path.endsWith('.glsl') || query !== 'raw') return null;
      const source = await readFile(path, 'utf8');
      return `export default ${JSON.stringify(stripGlslComments(source))};`;
    },
  };
}
