import { describe, expect, it } from 'vitest';
import { Program } from '../../src/gl/program';
import { recordingContext } from '../helpers/recording-gl';

const vertex = `#version 300 es
uniform mat4 uModelMatrix;
uniform float uRoughness;
void main() { gl_Position = uModelMatrix * vec4(uRoughness); }`;
const fragment = `#version 300 es
precision highp float;
uniform vec3 uBaseColor;
uniform int uCount;
uniform vec4 uSpots[2];
out vec4 colour;
void main() { colour = vec4(uBaseColor, float(uCount)) + uSpots[1]; }`;

function program() {
  const recording = recordingContext();
  const made = new Program(recording.context, { name: 'test', vertex, fragment, strict: true });
  recording.calls.length = 0;
  return { ...recording, program: made };
}

describe("a program's uniforms, sent only when they change", () => {
  it('skips a value the program already holds and sends a changed one', () => {
    const { program: p, calls } = program();
    p.setFloat('uRoughness', 0.5);
    p.setFloat('uRoughness', 0.5);
    p.setVec3('uBaseColor', [1, 0.5, 0.25]);
    p.setVec3('uBaseColor', new Float32Array([1, 0.5, 0.25]));
    p.setInt('uCount', 3);
    p.setInt('uCount', 3);
    expect(calls.map(([name]) => name)).toEqual([
      'getUniformLocation',
      'uniform1f',
      'getUniformLocation',
      'uniform3f',
      'getUniformLocation',
      'uniform1i',
    ]);
    calls.length = 0;
    p.setFloat('uRoughness', 0.75);
    // One component of three changed: the whole vector is sent.
    p.setVec3('uBaseColor', [1, 0.5, 0.3]);
    p.setInt('uCount', 4);
    expect(calls).toEqual([
      ['uniform1f', { uniform: 'uRoughness' }, 0.75],
      ['uniform3f', { uniform: 'uBaseColor' }, 1, 0.5, 0.3],
      ['uniform1i', { uniform: 'uCount' }, 4],
    ]);
  });

  it('compares matrices and arrays element by element, the last one too', () => {
    const { program: p, calls, count } = program();
    const model = new Float32Array(16);
    model[0] = 1;
    p.setMat4('uModelMatrix', model);
    // The same array changed in place is a new value.
    model[15] = 2;
    p.setMat4('uModelMatrix', model);
    p.setMat4('uModelMatrix', model.slice());
    expect(count('uniformMatrix4fv')).toBe(2);
    p.setFloatArray('uSpots', [1, 2, 3, 4, 5, 6, 7, 8], 4);
    p.setFloatArray('uSpots', [1, 2, 3, 4, 5, 6, 7, 8], 4);
    p.setFloatArray('uSpots', [1, 2, 3, 4, 5, 6, 7, 9], 4);
    // Fewer values are another value, even where they agree.
    p.setFloatArray('uSpots', [1, 2, 3, 4], 4);
    expect(count('uniform4fv')).toBe(3);
    expect(calls.length).toBeGreaterThan(0);
  });

  it('sends every value again after the program is linked anew (context restored)', () => {
    const { program: p, count } = program();
    p.setFloat('uRoughness', 0.5);
    p.restore();
    p.setFloat('uRoughness', 0.5);
    expect(count('uniform1f')).toBe(2);
  });

  it('keeps each program its own values: the same name on two programs is two uniforms', () => {
    const recording = recordingContext();
    const a = new Program(recording.context, { name: 'a', vertex, fragment, strict: true });
    const b = new Program(recording.context, { name: 'b', vertex, fragment, strict: true });
    a.setFloat('uRoughness', 0.5);
    b.setFloat('uRoughness', 0.5);
    expect(recording.count('uniform1f')).toBe(2);
  });
});
