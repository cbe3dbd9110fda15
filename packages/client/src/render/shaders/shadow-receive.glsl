// The lighting pass's half of shadow mapping (8.2 Shadow Mapping): the point, in view space, projected
// on the sun's map of its cascade, its light depth compared with the depth stored there. Appended to the
// lit fragment shader when shadows are on (lighting.glsl calls sunVisibility for the first directional
// light). Defines: CASCADES (1–4), SHADOW_PACKED with PACK_BASE (8.3.1: depth in RGBA8), SHADOW_COMPARE
// (a depth texture compared in hardware, sampler2DShadow), SHADOW_FILTER 0 one test / 1 PCF / 2 PCSS,
// PCF_TAPS (N: N×N taps), POISSON, CULL_FRONT, SHADOW_DEBUG 1 cascades / 2 depth error.
#ifdef SHADOW_COMPARE
#define SHADOW_SAMPLER highp sampler2DShadow
#else
#define SHADOW_SAMPLER highp sampler2D
#endif
uniform SHADOW_SAMPLER uShadowMap0;
#if CASCADES > 1
uniform SHADOW_SAMPLER uShadowMap1;
#endif
#if CASCADES > 2
uniform SHADOW_SAMPLER uShadowMap2;
#endif
#if CASCADES > 3
uniform SHADOW_SAMPLER uShadowMap3;
#endif
// View space → the cascade's map: xy its texture coordinates, z its depth, both in [0, 1].
uniform mat4 uShadowMatrix[CASCADES];
// Per cascade: x the slice's far distance, y a texel's world size (m), z the depth range (m), w where the
// blend into the next cascade starts.
uniform vec4 uCascade[CASCADES];
// Constant bias, slope bias and normal offset, in texels (8.4.1 Limited Numerical Precision: Surface Acne).
uniform vec3 uShadowBias;
uniform float uShadowTexel;

#ifndef SHADOW_COMPARE
// The depth stored in a texel: unpacked from its four bytes (8.3.1) or read from the depth texture.
float storedDepth(SHADOW_SAMPLER map, vec2 uv) {
#ifdef SHADOW_PACKED
  const float B = float(PACK_BASE);
  return dot(texture(map, uv), vec4(1.0, 1.0 / B, 1.0 / (B * B), 1.0 / (B * B * B)));
#else
  return texture(map, uv).r;
#endif
}
#endif

// One test: 1 lit, 0 in shadow (the book's S_z < F_z). In hardware, bilinear filtering of the four
// nearest tests when the map's filter is linear.
float shadowTest(SHADOW_SAMPLER map, vec3 coord) {
#ifdef SHADOW_COMPARE
  return texture(map, coord);
#elif defined(ONE_BIT)
  // Exercise 8.6.2 #1: no depth to compare, only whether a caster covers the texel (filtered).
  return texture(map, coord.xy).r;
#else
  return coord.z <= storedDepth(map, coord.xy) ? 1.0 : 0.0;
#endif
}

const vec2 poissonDisc[16] = vec2[16](
  vec2(-0.94201624, -0.39906216), vec2(0.94558609, -0.76890725), vec2(-0.09418410, -0.92938870),
  vec2(0.34495938, 0.29387760), vec2(-0.91588581, 0.45771432), vec2(-0.81544232, -0.87912464),
  vec2(-0.38277543, 0.27676845), vec2(0.97484398, 0.75648379), vec2(0.44323325, -0.97511554),
  vec2(0.53742981, -0.47373420), vec2(-0.26496911, -0.41893023), vec2(0.79197514, 0.19090188),
  vec2(-0.24188840, 0.99706507), vec2(-0.81409955, 0.91437590), vec2(0.19984126, 0.78641367),
  vec2(0.14383161, -0.14100790));

// A rotation per pixel, so the Poisson pattern's banding turns into fine noise.
mat2 discRotation() {
  float a = 6.2831853 * fract(sin(dot(gl_FragCoord.xy, vec2(12.9898, 78.233))) * 43758.5453);
  float c = cos(a);
  float s = sin(a);
  return mat2(c, s, -s, c);
}

// Percentage closer filtering (8.4.2.1): the tests of the texels round the point averaged — never the
// depths (an average depth is a surface that does not exist). `radius` in texels.
float percentageCloser(SHADOW_SAMPLER map, vec3 coord, float radius) {
#if defined(POISSON) || SHADOW_FILTER == 2
  mat2 turn = discRotation();
  int taps = min(PCF_TAPS * PCF_TAPS, 16);
#if SHADOW_FILTER == 2
  taps = 16;
#endif
  float sum = 0.0;
  for (int i = 0; i < taps; i++)
    sum += shadowTest(map, vec3(coord.xy + turn * poissonDisc[i] * radius * uShadowTexel, coord.z));
  return sum / float(taps);
#else
  float sum = 0.0;
  float centre = 0.5 * float(PCF_TAPS - 1);
  for (int y = 0; y < PCF_TAPS; y++)
    for (int x = 0; x < PCF_TAPS; x++)
      sum += shadowTest(map, vec3(coord.xy + (vec2(x, y) - centre) * uShadowTexel, coord.z));
  return sum / float(PCF_TAPS * PCF_TAPS);
#endif
}

// The sun seen from the ground is a disc (here 1.5° wide, softer than the real 0.5°): a blocker at
// height h over the receiver casts a penumbra about h · tan(angle) wide.
const float sunAngleTan = 0.026;

float filteredVisibility(SHADOW_SAMPLER map, vec3 coord, vec4 cascade) {
#if SHADOW_FILTER == 0
  return shadowTest(map, coord);
#elif SHADOW_FILTER == 1
  return percentageCloser(map, coord, 0.5 * float(PCF_TAPS));
#else
  // PCSS: the mean depth of the blockers round the point (searched as wide as a blocker 30 m above could
  // spread its penumbra), then PCF as wide as the penumbra that blocker distance gives.
  float search = clamp(30.0 * sunAngleTan / cascade.y, 2.0, 24.0);
  mat2 turn = discRotation();
  float blockers = 0.0;
  float depthSum = 0.0;
  for (int i = 0; i < 16; i++) {
    float d = storedDepth(map, coord.xy + turn * poissonDisc[i] * search * uShadowTexel);
    if (d < coord.z) {
      blockers += 1.0;
      depthSum += d;
    }
  }
  if (blockers == 0.0) return 1.0;
  float metres = (coord.z - depthSum / blockers) * cascade.z;
  float penumbra = clamp(metres * sunAngleTan / cascade.y, 1.0, 24.0);
  return percentageCloser(map, coord, penumbra);
#endif
}

// The point on cascade c's map, biased: moved along its normal (normal offset), its depth pulled towards
// the light by the constant and the slope-scaled bias (∝ tan θ, θ between the normal and the sun).
vec3 shadowCoord(int c, vec3 P, vec3 N, float cosTheta) {
  vec4 cascade = uCascade[c];
  vec4 s = uShadowMatrix[c] * vec4(P + N * (uShadowBias.z * cascade.y), 1.0);
  float tanTheta = sqrt(max(1.0 - cosTheta * cosTheta, 0.0)) / max(cosTheta, 0.1);
  float bias = (uShadowBias.x + uShadowBias.y * tanTheta) * cascade.y / cascade.z;
  return vec3(s.xy / s.w, s.z / s.w - bias);
}

float cascadeVisibility(int c, vec3 P, vec3 N, float cosTheta) {
  vec3 coord = shadowCoord(c, P, N, cosTheta);
  // Outside the map (or beyond its far plane) nothing was stored: lit.
  if (any(lessThan(coord, vec3(0.0))) || any(greaterThan(coord, vec3(1.0)))) return 1.0;
  vec4 cascade = uCascade[c];
  if (c == 0) return filteredVisibility(uShadowMap0, coord, cascade);
#if CASCADES > 1
  if (c == 1) return filteredVisibility(uShadowMap1, coord, cascade);
#endif
#if CASCADES > 2
  if (c == 2) return filteredVisibility(uShadowMap2, coord, cascade);
#endif
#if CASCADES > 3
  if (c == 3) return filteredVisibility(uShadowMap3, coord, cascade);
#endif
  return 1.0;
}

// The cascade whose slice holds the point (by its distance along the view direction), or CASCADES.
int cascadeOf(vec3 P) {
  for (int c = 0; c < CASCADES; c++)
    if (-P.z < uCascade[c].x) return c;
  return CASCADES;
}

// How much of the sun reaches P (0–1), blended into the next cascade near the end of a slice.
#ifdef ONE_BIT
// 0 for the 1-bit map's own casters (the cars), which it cannot tell from what they shadow.
uniform float uShadowReceiver;
#endif
float sunVisibility(vec3 P, vec3 N) {
#ifdef ONE_BIT
  if (uShadowReceiver < 0.5) return 1.0;
#endif
  float cosTheta = dot(N, uDirectionalDirection[0]);
#ifdef CULL_FRONT
  // With back faces in the map, a surface turned from the sun would read itself as lit (8.4.1.1):
  // whatever faces away from the light is unlit.
  if (cosTheta <= 0.0) return 0.0;
#endif
  int c = cascadeOf(P);
  if (c >= CASCADES) return 1.0;
  float v = cascadeVisibility(c, P, N, cosTheta);
  float blendStart = uCascade[c].w;
  if (c + 1 < CASCADES && -P.z > blendStart)
    v = mix(v, cascadeVisibility(c + 1, P, N, cosTheta), (-P.z - blendStart) / (uCascade[c].x - blendStart));
  return v;
}

#ifdef SHADOW_DEBUG
// SHADOW_DEBUG 1: each cascade's pixels tinted (red, green, blue, yellow). 2: the map's depth error at the
// point, |stored − own light depth| in metres, on a log scale from 0.1 mm (blue) to 1 m (red) — the
// precision of the packing (8.3.1) and of the map's resolution (8.4.2) where a surface sees the sun.
vec3 shadowDebug(vec3 P, vec3 N, vec3 radiance) {
  int c = cascadeOf(P);
  if (c >= CASCADES) return radiance;
#if SHADOW_DEBUG == 1
  vec3 tints[4] = vec3[4](vec3(1.0, 0.3, 0.3), vec3(0.3, 1.0, 0.3), vec3(0.3, 0.4, 1.0), vec3(1.0, 1.0, 0.3));
  return radiance * tints[c];
#else
  vec4 s = uShadowMatrix[c] * vec4(P, 1.0);
  vec3 coord = s.xyz / s.w;
  float stored = 1.0;
  if (c == 0) stored = storedDepth(uShadowMap0, coord.xy);
#if CASCADES > 1
  if (c == 1) stored = storedDepth(uShadowMap1, coord.xy);
#endif
#if CASCADES > 2
  if (c == 2) stored = storedDepth(uShadowMap2, coord.xy);
#endif
#if CASCADES > 3
  if (c == 3) stored = storedDepth(uShadowMap3, coord.xy);
#endif
  float metres = abs(stored - coord.z) * uCascade[c].z;
  float t = clamp((log(max(metres, 1e-6)) / log(10.0) + 4.0) / 4.0, 0.0, 1.0);
  return t < 0.5 ? mix(vec3(0.0, 0.1, 1.0), vec3(0.0, 1.0, 0.1), 2.0 * t)
                 : mix(vec3(0.0, 1.0, 0.1), vec3(1.0, 0.05, 0.0), 2.0 * t - 1.0);
#endif
}
#endif
