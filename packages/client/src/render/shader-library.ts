import areaLights from './shaders/area-lights.glsl?raw';
import brdf from './shaders/brdf.glsl?raw';
import faceNormal from './shaders/face-normal.glsl?raw';
import lighting from './shaders/lighting.glsl?raw';
import linearDepth from './shaders/linear-depth.glsl?raw';

/**
 * GLSL shared between programs (three.js's shader chunks, STYLE.md "The frame graph, by example"):
 * a source writes `#include <face-normal>` and gets the chunk's text there, so lighting, shadow
 * lookups and tone mapping are written once.
 */
export const shaderChunks: Readonly<Record<string, string>> = {
  'area-lights': areaLights,
  brdf,
  'face-normal': faceNormal,
  lighting,
  'linear-depth': linearDepth,
};

/** `#define`s of a program variant: true defines the name, false leaves it out, a number gives its value. */
export type ShaderDefines = Readonly<Record<string, boolean | number>>;

/**
 * The source GL compiles: `#version 300 es` first (GLSL ES 3.00 wants nothing before it), then one
 * `#define` per switched-on define, then the source with its `#include <chunk>` lines replaced by the
 * chunks (each chunk at most once per source). An unknown chunk is an error naming the shader.
 */
export function composeShader(
  name: string,
  source: string,
  defines: ShaderDefines = {},
  chunks: Readonly<Record<string, string>> = shaderChunks,
): string {
  const body = source.replace(/^\s*#version\s+300\s+es\s*\n/, '');
  if (/^\s*#version/m.test(body))
    throw new Error(`render: shader "${name}": only GLSL ES 3.00 (#version 300 es) is supported`);
  const included = new Set<string>();
  const expand = (text: string, depth: number): string =>
    text.replace(/^[ \t]*#include\s+<([\w-]+)>[ \t]*$/gm, (_line, chunk: string) => {
      if (!(chunk in chunks))
        throw new Error(
          `render: shader "${name}" includes <${chunk}>, which is not a chunk (chunks: ${Object.keys(chunks).join(', ')})`,
        );
      if (depth > 8) throw new Error(`render: shader "${name}": chunks include each other in a loop`);
      if (included.has(chunk)) return '';
      included.add(chunk);
      return expand(chunks[chunk], depth + 1);
    });
  const lines = ['#version 300 es'];
  for (const key of Object.keys(defines).sort()) {
    if (!/^[A-Z_][A-Z0-9_]*$/.test(key))
      throw new Error(`render: shader "${name}": define "${key}" must be UPPER_CASE`);
    const value = defines[key];
    if (value === false) continue;
    if (typeof value === 'number' && !Number.isFinite(value))
      throw new Error(`render: shader "${name}": define ${key} = ${value} is not a finite number`);
    lines.push(value === true ? `#define ${key}` : `#define ${key} ${value}`);
  }
  return `${lines.join('\n')}\n${expand(body, 0)}`;
}

/** The cache key of a variant: the program's name and its switched-on defines, sorted. */
export function variantKey(name: string, defines: ShaderDefines = {}): string {
  const on = Object.keys(defines)
    .filter((key) => defines[key] !== false)
    .sort()
    .map((key) => (defines[key] === true ? key : `${key}=${defines[key]}`));
  return on.length > 0 ? `${name}[${on.join(',')}]` : name;
}
