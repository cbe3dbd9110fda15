// Horizon-based ambient occlusion (book chapter 10, "Ambient occlusion and screen-space AO"; no client in
// the book), the shader twin of render/post/horizon-occlusion.ts. Every pixel's view-space point comes
// from the scene's depth through the inverse projection, its normal from the normal buffer (MRT); in
// DIRECTIONS screen directions (turned per pixel by a 4×4 pattern the blur then smooths) the depth
// buffer is marched in STEPS samples out to the radius R projected at the point's depth, and each rise of
// the horizon above the tangent plane adds W(r) = 1 − r²/R² times the rise of its sine (10.23–10.25,
// measured in the tangent frame). A = the mean over the directions; the buffer holds the ambient factor
// 1 − intensity · A (1 on open ground, darker in corners), and 1 where nothing was drawn (the sky).
precision highp float;
uniform sampler2D uDepth;
uniform sampler2D uNormals;
uniform mat4 uInverseProjection;
// Pixels per metre at unit distance (P[5] · height / 2): R / z · this is R on the screen.
uniform float uPixelsPerMetre;
uniform float uRadius;
uniform float uIntensity;
uniform float uMaxRadiusPixels;
out vec4 oAmbient;
#include <linear-depth>

const float kPi = 3.14159265358979;
// A horizon must rise above the tangent plane by this sine before it counts (hides depth-buffer steps).
const float kBias = 0.1;

vec3 viewPosition(ivec2 p, vec2 size) {
  vec2 uv = (vec2(p) + 0.5) / size;
  vec4 eye = uInverseProjection * vec4(uv * 2.0 - 1.0, texelFetch(uDepth, p, 0).r * 2.0 - 1.0, 1.0);
  return eye.xyz / eye.w;
}

void main() {
  ivec2 size = textureSize(uDepth, 0);
  vec2 sizeF = vec2(size);
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec4 normal = texelFetch(uNormals, p, 0);
  if (normal.w < 0.5 || texelFetch(uDepth, p, 0).r >= 1.0) {
    oAmbient = vec4(1.0);
    return;
  }
  vec3 N = normalize(normal.xyz);
  vec3 P = viewPosition(p, sizeF);
  float radiusPixels = min(uMaxRadiusPixels, uRadius * uPixelsPerMetre / max(-P.z, 1e-4));
  if (radiusPixels < 1.0) {
    oAmbient = vec4(1.0);
    return;
  }
  // A 4×4 ordered pattern of rotations and sample offsets, different for neighbouring pixels.
  int cell = (p.x & 3) + 4 * (p.y & 3);
  const float kOrder[16] = float[16](0.0, 8.0, 2.0, 10.0, 12.0, 4.0, 14.0, 6.0, 3.0, 11.0, 1.0, 9.0, 15.0,
    7.0, 13.0, 5.0);
  float rotation = (kOrder[cell] + 0.5) / 16.0;
  float jitter = fract(rotation * 7.0 + 0.25);
  float occlusion = 0.0;
  for (int i = 0; i < DIRECTIONS; i++) {
    float angle = 2.0 * kPi * (float(i) + rotation) / float(DIRECTIONS);
    vec2 direction = vec2(cos(angle), sin(angle));
    float sinHorizon = kBias;
    float rise = 0.0;
    for (int j = 0; j < STEPS; j++) {
      float r = radiusPixels * (float(j) + jitter) / float(STEPS);
      ivec2 q = p + ivec2(round(direction * r));
      if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, size))) break;
      if (texelFetch(uDepth, q, 0).r >= 1.0) continue;
      vec3 d = viewPosition(q, sizeF) - P;
      float dist = length(d);
      if (dist < 1e-6 || dist > uRadius) continue;
      float sinElevation = dot(d, N) / dist;
      if (sinElevation <= sinHorizon) continue;
      rise += (1.0 - dist * dist / (uRadius * uRadius)) * (sinElevation - sinHorizon);
      sinHorizon = sinElevation;
    }
    occlusion += rise / (1.0 - kBias);
  }
  occlusion /= float(DIRECTIONS);
  oAmbient = vec4(clamp(1.0 - uIntensity * occlusion, 0.0, 1.0), 0.0, 0.0, 1.0);
}
