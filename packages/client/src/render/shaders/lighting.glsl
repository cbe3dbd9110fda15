// Every light of the frame on a surface point, view space (book chapter 6: the clients evaluate lights in
// view space). Point lights (the lamps, the samples of the area lights) are read from a float texture,
// three texels each: position and range; colour·intensity and one-sidedness; the emitting side's normal
// and the book's distance factor. With TILED a fragment loops only over its screen tile's list
// (render/lighting/light-tiles.ts); the vertex shader (Gouraud) loops over all of them.
#include <brdf>
#ifdef AREA_LTC
#include <area-lights>
#endif
uniform vec3 uDirectionalDirection[2];
uniform vec3 uDirectionalIrradiance[2];
uniform int uDirectionalCount;
uniform vec3 uAmbient;
uniform vec3 uAmbientGround;
uniform vec3 uUp;
uniform highp sampler2D uPointLights;
uniform int uPointCount;
#if defined(TILED) && !defined(VERTEX_LIGHTING)
uniform highp sampler2D uLightTiles;
uniform int uTileSize;
uniform int uTileColumns;
#endif
uniform vec4 uSpotPosition[MAX_SPOTS];
uniform vec4 uSpotAxis[MAX_SPOTS];
uniform vec4 uSpotColor[MAX_SPOTS];
uniform int uSpotCount;
#if defined(SHADOWS) && !defined(VERTEX_LIGHTING)
// The sun's shadow (chapter 8; shadow-receive.glsl, appended to the fragment shader).
float sunVisibility(vec3 P, vec3 N);
vec3 shadowDebug(vec3 P, vec3 N, vec3 radiance);
#endif

vec4 texelAt(highp sampler2D data, int i) {
  return texelFetch(data, ivec2(i % 1024, i / 1024), 0);
}

// Irradiance per unit intensity at distance d: 1/r² (eq. 6.37) faded to 0 at the light's range, or the
// book clients' 1/(k · 3.14² · r²).
float distanceFalloff(float d, float range, float bookFactor) {
#ifdef BOOK_ATTENUATION
  return 1.0 / (bookFactor * 3.14 * 3.14 * d * d);
#else
  float x = d / range;
  float fade = clamp(1.0 - x * x * x * x, 0.0, 1.0);
  return fade * fade / max(d * d, 1e-4);
#endif
}

vec3 pointLight(int i, vec3 P, vec3 N, vec3 V, Surface s) {
  vec4 place = texelAt(uPointLights, 3 * i);
  vec3 toLight = place.xyz - P;
  float d = length(toLight);
  // Out of range: the light's other two texels are not even read.
  if (d >= place.w) return vec3(0.0);
  vec4 colour = texelAt(uPointLights, 3 * i + 1);
  vec4 side = texelAt(uPointLights, 3 * i + 2);
  vec3 L = toLight / d;
  // One-sided: a lamp lights only the half space below it, an area light's sample only its front.
  if (colour.w > 0.5 && dot(-L, side.xyz) <= 0.0) return vec3(0.0);
  return colour.rgb * distanceFalloff(d, place.w, side.w) * reflectedTimesCosine(N, V, L, s);
}

// A spotlight (6.7.5): I_0 (cos α)^f inside the cut-off (eq. 6.41), nothing outside it.
vec3 spotLight(int i, vec3 P, vec3 N, vec3 V, Surface s) {
  vec4 place = uSpotPosition[i];
  vec4 axis = uSpotAxis[i];
  vec4 colour = uSpotColor[i];
  vec3 toLight = place.xyz - P;
  float d = length(toLight);
  if (d >= place.w) return vec3(0.0);
  vec3 L = toLight / d;
  float cosAlpha = dot(axis.xyz, -L);
  if (cosAlpha <= axis.w) return vec3(0.0);
  return colour.rgb * pow(cosAlpha, colour.w) * distanceFalloff(d, place.w, 0.009) *
    reflectedTimesCosine(N, V, L, s);
}

// The radiance a point reflects towards the eye: the hemisphere light (the sky's colour from above, the
// ground's bounce from below, mixed by how far N faces up: the car's flanks and the walls are not black
// at night), the sun (and moon), every point light that may reach it, every spotlight. `pixel` is
// gl_FragCoord.xy (the tile it falls in).
// The hemisphere light's share of the radiance (what ambient occlusion darkens, chapter 10's SSAO).
vec3 ambientRadiance(vec3 N, Surface s) {
  vec3 ambient = mix(uAmbientGround, uAmbient, 0.5 + 0.5 * dot(N, uUp));
  return ambient * (diffuseColor(s) + 0.5 * specularColor(s)) / PI;
}

vec3 reflectedRadiance(vec3 P, vec3 N, vec3 V, Surface s, vec2 pixel) {
#ifdef SUN_ONLY
  // Shadow volumes (8.5): the sun's share alone, added where the stencil says no volume covers the point.
  return uDirectionalIrradiance[0] * reflectedTimesCosine(N, V, uDirectionalDirection[0], s);
#endif
  vec3 sum = ambientRadiance(N, s);
  for (int i = 0; i < uDirectionalCount; i++) {
    vec3 e = uDirectionalIrradiance[i] * reflectedTimesCosine(N, V, uDirectionalDirection[i], s);
#if defined(SHADOWS) && !defined(VERTEX_LIGHTING)
    if (i == 0) e *= sunVisibility(P, N);
#endif
    sum += e;
  }
#if defined(TILED) && !defined(VERTEX_LIGHTING)
  ivec2 tile = ivec2(pixel) / uTileSize;
  int start = int(texelAt(uLightTiles, tile.y * uTileColumns + tile.x).r);
  int count = int(texelAt(uLightTiles, start).r);
  for (int k = 0; k < count; k++) sum += pointLight(int(texelAt(uLightTiles, start + 1 + k).r), P, N, V, s);
#else
  for (int i = 0; i < uPointCount; i++) sum += pointLight(i, P, N, V, s);
#endif
  for (int i = 0; i < uSpotCount; i++) sum += spotLight(i, P, N, V, s);
#ifdef AREA_LTC
  for (int i = 0; i < uAreaCount; i++) sum += areaLight(i, P, N, V, s);
#endif
  return sum;
}
