import { describe, expect, it } from 'vitest';
import { Program } from '../../src/gl/program';
import { ProgramCache } from '../../src/render/program-cache';
import { composeShader, variantKey } from '../../src/render/shader-library';
import { recordingContext } from '../helpers/recording-gl';

const vertex = `#version 300 es
layout(location = 0) in vec3 aPosition;
#ifdef INSTANCED
layout(location = 2) in mat4 aInstanceMatrix;
#endif
uniform mat4 uViewProjectionMatrix;
void main() { gl_Position = uViewProjectionMatrix * vec4(aPosition, 1.0); }
`;
const fragment = `#version 300 es
precision highp float;
uniform vec3 uColor;
uniform vec3 uLights[4];
uniform Lights { vec4 sun; };
#include <shade>
out vec4 oColor;
void main() { oColor = vec4(shade(uColor), 1.0); }
`;
const chunks = { shade: 'vec3 shade(vec3 c) { return c * 0.5; }' };

describe('the shader library and the program cache', () => {
  it('puts the defines right after #version and the chunks where they are included', () => {
    const source = composeShader('x', fragment, { INSTANCED: true, LIGHTS: 4, FOG: false }, chunks);
    const lines = source.split('\n');
    expect(lines.slice(0, 3)).toEqual(['#version 300 es', '#define INSTANCED', '#define LIGHTS 4']);
    expect(source).toContain('vec3 shade(vec3 c) { return c * 0.5; }');
    expect(source).not.toContain('#include');
    expect(() => composeShader('x', '#version 300 es\n#include <nothing>\n', {}, chunks)).toThrow(
      'render: shader "x" includes <nothing>, which is not a chunk (chunks: shade)',
    );
    expect(variantKey('flat', { INSTANCED: true, DIRECTIONAL_LIGHT: false })).toBe('flat[INSTANCED]');
  });

  it('compiles a variant once, on first use, and another variant separately', () => {
    const { context, count } = recordingContext();
    const cache = new ProgramCache(context, chunks);
    expect(count('createProgram')).toBe(0);
    const spec = { name: 'flat', vertex, fragment, defines: { INSTANCED: true } };
    const first = cache.get(spec);
    expect(cache.get({ ...spec, defines: { INSTANCED: true } })).toBe(first);
    expect(count('createProgram')).toBe(1);
    expect(count('compileShader')).toBe(2);
    const plain = cache.get({ ...spec, defines: {} });
    expect(plain).not.toBe(first);
    expect(count('createProgram')).toBe(2);
    expect(cache.compiled()).toEqual(['flat[INSTANCED]', 'flat']);
  });

  it("takes a spec's own chunks beside the library's (cube-face-draw.ts's, kept out of the start bundle)", () => {
    const { context, calls } = recordingContext();
    const cache = new ProgramCache(context, chunks);
    const own = { tint: 'vec3 tint(vec3 c) { return shade(c) * 2.0; }' };
    const source = fragment.replace('#include <shade>', '#include <shade>\n#include <tint>');
    cache.get({ name: 'tinted', vertex, fragment: source, chunks: own });
    const sources = calls.filter((call) => call[0] === 'shaderSource').map((call) => String(call[2]));
    expect(sources.some((text) => text.includes(own.tint) && text.includes(chunks.shade))).toBe(true);
    // The spec's chunks are its own: another program cannot include them.
    expect(() => cache.get({ name: 'other', vertex, fragment: source })).toThrow(
      'render: shader "other (fragment)" includes <tint>, which is not a chunk (chunks: shade)',
    );
  });

  it('throws on a uniform, block or attribute the sources do not declare, naming the program', () => {
    const { context } = recordingContext();
    const program = new Program(context, {
      name: 'flat',
      vertex: composeShader('v', vertex),
      fragment: composeShader('f', fragment, {}, chunks),
    });
    expect(program.strict).toBe(true); // development build (the tests)
    program.setVec3('uColor', [1, 0, 0]);
    program.setFloatArray('uLights', new Float32Array(12), 3);
    program.setVec3('uLights[2]', [0, 1, 0]);
    program.bindBlock('Lights', 0);
    expect(() => program.setVec3('uColour', [1, 0, 0])).toThrow(
      'gl: program "flat" has no uniform "uColour" (it declares uViewProjectionMatrix, uColor, uLights)',
    );
    expect(() => program.bindBlock('Light', 0)).toThrow('gl: program "flat" has no uniform block "Light"');
    expect(program.attributeLocation('aPosition')).toBe(0);
    // aInstanceMatrix is declared only in the INSTANCED variant.
    expect(() => program.attributeLocation('aInstanceMatrix')).toThrow(
      'gl: program "flat" has no attribute "aInstanceMatrix"',
    );
    const lenient = new Program(context, {
      name: 'prod',
      vertex,
      fragment: composeShader('f', fragment, {}, chunks),
      strict: false,
    });
    expect(() => lenient.setVec3('uColour', [1, 0, 0])).not.toThrow();
  });
});
