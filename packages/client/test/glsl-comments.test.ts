import { describe, expect, it } from 'vitest';
import { stripGlslComments } from '../build/glsl-comments';

describe('stripGlslComments (the bundle ships the shaders without their comments)', () => {
  it('drops line and block comments, empty lines and indentation, keeps the code and the preprocessor lines', () => {
    const source = [
      '#version 300 es',
      '// Book 6.2: why this is here.',
      'precision highp float;',
      '',
      '/* a block',
      '   over lines */',
      '#ifdef SHADOWS // the sun only',
      'uniform float uBias; /* inline */ uniform float uTexel;',
      '  float x = 1.0;',
      '#endif',
    ].join('\n');
    expect(stripGlslComments(source)).toBe(
      [
        '#version 300 es',
        'precision highp float;',
        '#ifdef SHADOWS',
        'uniform float uBias;  uniform float uTexel;',
        'float x = 1.0;',
        '#endif',
        '',
      ].join('\n'),
    );
  });
});
