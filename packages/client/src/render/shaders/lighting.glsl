// Every light of the frame on a surface point, view space (book chapter 6: the clients evaluate lights in
// view space). Point lights (the lamps, the samples of the area lights) are read from a float texture,
// three texels each: position and range; colour·intensity and one-sidedness; the emitting side's normal
// and the book's distance factor. With TILED a fragment loops only over its screen tile's list
// (render/lighting/light-tiles.ts); the vertex shader (Gouraud) loops over all of them.
#include <brdf>
#ifdef AREA_LTC
#include <area-lights>
#endif
// The view's lights, one uniform block for every program (render/lighting/lights-block.ts packs them at
// these std140 offsets): the spotlights and their projectors, the sun and the moon, the hemisphere light.
layout(std140) uniform Lights {
  vec4 uSpotPosition[MAX_SPOTS];
  vec4 uSpotAxis[MAX_SPOTS];
  vec4 uSpotColor[MAX_SPOTS];
  mat4 uSpotProjector[MAX_PROJECTED];
  vec3 uDirectionalDirection[2];
  vec3 uDirectionalIrradiance[2];
  vec3 uAmbient;
  highp int uDirectionalCount;
  vec3 uAmbientGround;
  highp int uPointCount;
  vec3 uUp;
  highp int uSpotCount;
};
uniform highp sampler2D uPointLights;
#if defined(TILED) && !defined(VERTEX_LIGHTING)
uniform highp sampler2D uLightTiles;
uniform int uTileSize;
uniform int uTileColumns;
#endif
#if defined(PROJECTIVE_HEADLIGHTS) && !defined(VERTEX_LIGHTING)
// Chapter 7's projective headlights (7.7.5, projective texture mapping): each spotlight's view-projection
// (render/lighting/spot-projectors.ts) takes the point to the light's clip space, where the pattern's
// picture (render/lighting/headlight-pattern.ts) is looked up like a slide in a projector.
// The first MAX_PROJECTED spots only (the player's car first): a matrix each costs four vectors of the
// Lights block.
uniform sampler2D uHeadlightPattern;
float projectedPattern(int i, vec3 P) {
  vec4 clip = uSpotProjector[i] * vec4(P, 1.0);
  if (clip.w <= 0.0) return 0.0;
  vec2 uv = clip.xy / clip.w * 0.5 + 0.5;
  if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0)))) return 0.0;
  return texture(uHeadlightPattern, uv).r;
}
#endif
#if defined(SHADOWS) && !defined(VERTEX_LIGHTING)
// The sun's shadow (chapter 8; shadow-receive.glsl, appended to the fragment shader).
float sunVisibility(vec3 P, vec3 N);
vec3 shadowDebug(vec3 P, vec3 N, vec3 radiance);
#endif
#if defined(LOCAL_SHADOWS) && !defined(VERTEX_LIGHTING)
// The headlights' and the lamps' shadow maps (chapter 8; local-shadow-receive.glsl, appended).
float spotVisibility(int i, vec3 P, vec3 N);
float lampVisibility(int light, vec3 P, vec3 N);
#endif

#if defined(IBL) && BRDF == 3 && !defined(VERTEX_LIGHTING)
// Image-based lighting (chapter 7 beyond the book; render/ibl/ibl-pass.ts) for Cook–Torrance: the sky's
// irradiance from nine spherical harmonics (each already times its band's cosine lobe, so E(n) is their
// polynomial) and the specular from the pre-filtered cube, one roughness per level, times the split-sum
// table's F0·A + B. Directions are world space (uIblWorldFromView).
uniform vec3 uIblIrradiance[9];
uniform samplerCube uIblSpecular;
uniform sampler2D uIblBrdf;
uniform float uIblMaxLevel;
uniform mat3 uIblWorldFromView;

vec3 iblIrradiance(vec3 n) {
  return uIblIrradiance[0] * 0.282094792 + uIblIrradiance[1] * (0.488602512 * n.y) +
    uIblIrradiance[2] * (0.488602512 * n.z) + uIblIrradiance[3] * (0.488602512 * n.x) +
    uIblIrradiance[4] * (1.092548431 * n.x * n.y) + uIblIrradiance[5] * (1.092548431 * n.y * n.z) +
    uIblIrradiance[6] * (0.315391565 * (3.0 * n.z * n.z - 1.0)) +
    uIblIrradiance[7] * (1.092548431 * n.x * n.z) + uIblIrradiance[8] * (0.546274215 * (n.x * n.x - n.y * n.y));
}

vec3 imageBasedAmbient(vec3 N, vec3 V, Surface s) {
  float NdotV = clamp(dot(N, V), 1e-4, 1.0);
  vec3 F0 = specularColor(s);
  vec2 ab = texture(uIblBrdf, vec2(NdotV, s.roughness)).rg;
  vec3 specularPart = F0 * ab.x + ab.y;
  vec3 R = uIblWorldFromView * reflect(-V, N);
  vec3 prefiltered = textureLod(uIblSpecular, R, s.roughness * uIblMaxLevel).rgb;
  vec3 E = max(iblIrradiance(uIblWorldFromView * N), vec3(0.0));
  // The diffuse base gets what the specular lobe does not reflect, as in reflectedTimesCosine.
  return (1.0 - specularPart) * diffuseColor(s) * E / PI + specularPart * prefiltered;
}
#endif

// The share of the sky a surface point sees by its own relief (chapter 10's exercise, the AO map baked
// from the street's height into its normal map's alpha; texturing.frag.glsl's surfaceHook sets it):
// the ambient light is multiplied by it, 1 where nothing says otherwise.
float surfaceOcclusion = 1.0;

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
  vec3 e = colour.rgb * distanceFalloff(d, place.w, side.w) * reflectedTimesCosine(N, V, L, s);
#if defined(LOCAL_SHADOWS) && !defined(VERTEX_LIGHTING)
  e *= lampVisibility(i, P, N);
#endif
  return e;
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
  float shape = pow(cosAlpha, colour.w);
#if defined(PROJECTIVE_HEADLIGHTS) && !defined(VERTEX_LIGHTING)
  // The projected picture shapes the beam instead of the smooth fall-off (twice as bright at its core:
  // the pattern puts the light where the road is).
  if (i < MAX_PROJECTED) shape = 2.0 * projectedPattern(i, P);
#endif
  vec3 e = colour.rgb * shape * distanceFalloff(d, place.w, 0.009) * reflectedTimesCosine(N, V, L, s);
#if defined(LOCAL_SHADOWS) && !defined(VERTEX_LIGHTING)
  e *= spotVisibility(i, P, N);
#endif
  return e;
}

// The radiance a point reflects towards the eye: the hemisphere light (the sky's colour from above, the
// ground's bounce from below, mixed by how far N faces up: the car's flanks and the walls are not black
// at night), the sun (and moon), every point light that may reach it, every spotlight. `pixel` is
// gl_FragCoord.xy (the tile it falls in).
// The ambient light's share of the radiance (what ambient occlusion darkens, chapter 10's SSAO): the
// sky's image-based light (chapter 7, Cook–Torrance), the baked radiosity (chapter 11), or the hemisphere.
vec3 ambientRadiance(vec3 N, vec3 V, Surface s) {
#if defined(IBL) && BRDF == 3 && !defined(VERTEX_LIGHTING) && !defined(BAKED_LIGHT)
  return surfaceOcclusion * imageBasedAmbient(N, V, s);
#else
#if defined(BAKED_LIGHT) && !defined(VERTEX_LIGHTING)
  // Chapter 11: the baked radiosity's sky and bounced light (radiosity/baked-light.ts).
  vec3 ambient = vBaked;
#else
  vec3 ambient = mix(uAmbientGround, uAmbient, 0.5 + 0.5 * dot(N, uUp));
#endif
  return surfaceOcclusion * ambient * (diffuseColor(s) + 0.5 * specularColor(s)) / PI;
#endif
}

vec3 reflectedRadiance(vec3 P, vec3 N, vec3 V, Surface s, vec2 pixel) {
#ifdef SUN_ONLY
  // Shadow volumes (8.5): the sun's share alone, added where the stencil says no volume covers the point.
  return uDirectionalIrradiance[0] * reflectedTimesCosine(N, V, uDirectionalDirection[0], s);
#endif
  vec3 sum = ambientRadiance(N, V, s);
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
