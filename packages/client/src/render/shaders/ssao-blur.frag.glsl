// The AO buffer's bilateral blur, one axis of two (book chapter 10, screen-space AO: the occlusion is
// noisy, a few directions per pixel, and is blurred so that it does not cross depth edges): a Gaussian of
// RADIUS taps a side, each weighted again by how close its depth is to the pixel's, relative to the
// pixel's distance (render/post/horizon-occlusion.ts, `bilateralWeight`), so the contact shadow at a
// building's foot does not leak onto the sky or a car in front of it.
precision highp float;
uniform sampler2D uAmbient;
uniform sampler2D uDepth;
uniform mat4 uInverseProjection;
uniform float uSigma;
uniform float uDepthSharpness;
#ifdef AXIS_Y
const ivec2 kAxis = ivec2(0, 1);
#else
const ivec2 kAxis = ivec2(1, 0);
#endif
out vec4 oAmbient;
#include <linear-depth>

float distanceAt(ivec2 p, vec2 size) {
  return eyeDistance(uInverseProjection, (vec2(p) + 0.5) / size, texelFetch(uDepth, p, 0).r);
}

void main() {
  ivec2 size = textureSize(uAmbient, 0);
  vec2 sizeF = vec2(size);
  ivec2 p = ivec2(gl_FragCoord.xy);
  // Nothing drawn (the sky): nothing occluded, and no distance to compare with.
  if (texelFetch(uDepth, p, 0).r >= 1.0) {
    oAmbient = vec4(1.0);
    return;
  }
  float z = distanceAt(p, sizeF);
  float sum = 0.0;
  float weights = 0.0;
  for (int i = -RADIUS; i <= RADIUS; i++) {
    ivec2 q = p + i * kAxis;
    if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, size))) continue;
    float relative = (distanceAt(q, sizeF) - z) / max(z, 1e-4);
    float w = exp(-float(i * i) / (2.0 * uSigma * uSigma)) *
      exp(-relative * relative * uDepthSharpness * uDepthSharpness);
    sum += w * texelFetch(uAmbient, q, 0).r;
    weights += w;
  }
  oAmbient = vec4(sum / weights, 0.0, 0.0, 1.0);
}
