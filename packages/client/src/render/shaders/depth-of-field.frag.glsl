// Depth of field (book 10.1.2, client 10.0), one axis of a separable gather. Each pixel's distance comes
// from the scene's depth through the inverse projection (in metres, as the book insists), its circle of
// confusion from the thin lens, c = aperture · |z − f| / z capped at MAX_COC (render/post/
// circle-of-confusion.ts). A sample i pixels away counts when its own circle reaches the pixel, and, if it
// lies behind the pixel, only within the pixel's circle too: a sharp object neither spreads onto the
// blurred background nor is washed over by it (the book's depth-discontinuity artefact).
precision highp float;
uniform sampler2D uSource;
uniform sampler2D uDepth;
uniform mat4 uInverseProjection;
#ifdef AXIS_Y
const ivec2 kAxis = ivec2(0, 1);
#else
const ivec2 kAxis = ivec2(1, 0);
#endif
uniform float uFocusDistance;
uniform float uAperture;
out vec4 oColor;
#include <linear-depth>

float distanceAt(ivec2 p, vec2 size) {
  return eyeDistance(uInverseProjection, (vec2(p) + 0.5) / size, texelFetch(uDepth, p, 0).r);
}

float confusion(float z) {
  return min(float(MAX_COC), uAperture * abs(z - uFocusDistance) / max(z, 1e-4));
}

void main() {
  ivec2 size = textureSize(uSource, 0);
  vec2 sizeF = vec2(size);
  ivec2 p = ivec2(gl_FragCoord.xy);
  float z = distanceAt(p, sizeF);
  float c = confusion(z);
  vec3 sum = texelFetch(uSource, p, 0).rgb;
  float count = 1.0;
  for (int i = -MAX_COC; i <= MAX_COC; i++) {
    if (i == 0) continue;
    ivec2 q = p + i * kAxis;
    if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, size))) continue;
    float zs = distanceAt(q, sizeF);
    float cs = confusion(zs);
    float reach = zs > z ? min(cs, c) : cs;
    if (abs(float(i)) > reach) continue;
    sum += texelFetch(uSource, q, 0).rgb;
    count += 1.0;
  }
  oColor = vec4(sum / count, 1.0);
}
