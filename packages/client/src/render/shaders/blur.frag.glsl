// One pass of a separable blur (book 10.1.1 Blurring, eq. 10.1 with a kernel w(i)·w(j)): the weighted
// sum of the 2N + 1 texels along kAxis (AXIS_Y: the vertical pass). The weights (box or Gaussian, summing to 1) come from
// render/post/blur-kernels.ts (at most 2·MAX_RADIUS + 1 of them).
precision highp float;
uniform sampler2D uSource;
#ifdef AXIS_Y
const ivec2 kAxis = ivec2(0, 1);
#else
const ivec2 kAxis = ivec2(1, 0);
#endif
uniform int uRadius;
uniform float uWeights[2 * MAX_RADIUS + 1];
out vec4 oColor;
void main() {
  ivec2 size = textureSize(uSource, 0);
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec3 sum = vec3(0.0);
  // GLSL ES 3.00 allows a uniform loop bound (the book's GLSL ES 1.0 needed a constant one and skipped
  // the taps outside the radius, paying for all of them).
  for (int i = -uRadius; i <= uRadius; i++) {
    ivec2 q = clamp(p + i * kAxis, ivec2(0), size - 1);
    sum += uWeights[i + uRadius] * texelFetch(uSource, q, 0).rgb;
  }
  oColor = vec4(sum, 1.0);
}
