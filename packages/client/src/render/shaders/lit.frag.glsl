// The lit scene's fragment shader (book chapter 6), writing linear radiance into the half-float scene
// target: FLAT lights each fragment with its face's normal (from the screen-space derivatives of the
// view position), GOURAUD takes the colour the vertices computed, and otherwise (Phong shading, 6.9.2)
// the interpolated normal is renormalised and every light evaluated per pixel. The material's emission
// is added (the lamps' heads glow at night).
precision highp float;
// The material's constants: the book's uniforms as one WebGL2 uniform block, a slot per drawn item bound
// with one call (render/lighting/material-block.ts packs them at these std140 offsets; lit.vert.glsl
// declares the same block, member for member).
layout(std140) uniform Material {
  vec3 uBaseColor;
  // 1 for opaque surfaces; glass's opacity, blended over what is behind it.
  float uOpacity;
  vec3 uEmission;
  float uRoughness;
  float uMetalness;
  float uSpecular;
  // How much of the environment the surface reflects head-on (read with REFLECTIONS).
  float uReflectance;
};
in vec3 vViewPosition;
in vec3 vViewNormal;
#ifdef BAKED_LIGHT
in vec3 vBaked;
#endif
#ifdef GOURAUD
in vec3 vRadiance;
#else
#include <lighting>
#endif
#ifdef REFLECTIONS
// Chapter 7's reflections on the cars (book 7.7.4, Listing 7.8): the view ray reflected about the normal,
// turned to world space, looks up the environment — a cube map (the sky, or the cube drawn round the car)
// or with SPHERE_MAP the book's sphere map (7.7.1) — mixed in by Schlick's Fresnel from uReflectance.
uniform mat3 uWorldFromView;
#ifdef SPHERE_MAP
uniform sampler2D uSphereMap;
#else
uniform samplerCube uEnvironment;
#endif
vec3 reflectEnvironment(vec3 radiance, vec3 N, vec3 V) {
  if (uReflectance <= 0.0) return radiance;
  vec3 r = uWorldFromView * reflect(-V, N);
#ifdef SPHERE_MAP
  float m = 2.0 * sqrt(r.x * r.x + r.y * r.y + (r.z + 1.0) * (r.z + 1.0));
  vec3 environment = texture(uSphereMap, r.xy / max(m, 1e-6) + 0.5).rgb;
#else
  vec3 environment = texture(uEnvironment, r).rgb;
#endif
  float f = uReflectance + (1.0 - uReflectance) * pow(1.0 - max(dot(N, V), 0.0), 5.0);
  return mix(radiance, environment, f);
}
#endif
#ifdef COVERAGE
// Exercise 8.6.2 #2's glass panel: where its picture's alpha is 1 the picture is printed on the glass
// (nearly opaque; an sRGB texture, read linear), where it is 0 the glass is clear (uOpacity) — the holes
// its shadow has too.
uniform sampler2D uCoverage;
in vec2 vCoverageUv;
#endif
#ifndef TEXTURED
void surfaceHook(inout vec3 c, inout vec3 n) {}
void finishHook(inout vec3 r, inout vec3 e) {}
#endif
layout(location = 0) out vec4 oColor;
// Chapter 10's screen-space buffers, written with the colour through MRT when a post step needs them:
// the view-space normal (edges, ambient occlusion) and the screen velocity (motion blur).
#ifdef NORMAL_BUFFER
layout(location = 1) out vec4 oNormal;
#endif
#ifdef VELOCITY_BUFFER
in vec4 vCurrentClip;
in vec4 vPreviousClip;
layout(location = 2) out vec2 oVelocity;
#endif
#ifdef GBUFFER
// Deferred shading (chapter 10): the G-buffer pass writes the surface, not its light: the base colour's
// square root and the metalness at 0 (rgba8), the normal and the roughness at 1 (NORMAL_BUFFER), the
// emission and the specular at GBUFFER, the view-space position at GBUFFER_POSITION (render/passes/
// deferred-pass.ts lights it).
layout(location = GBUFFER) out vec4 oEmission;
layout(location = GBUFFER_POSITION) out vec4 oPosition;
#endif
#ifdef AMBIENT_BUFFER
// The ambient light's share of the radiance, which SSAO darkens (render/passes/ssao-apply-pass.ts).
layout(location = AMBIENT_BUFFER) out vec4 oAmbient;
#endif
#ifdef TOON
// Toon shading (book chapter 10, "Upgrade: toon shading", client 10.1): three levels, dark, normal and
// light (the book's 0.3, 0.7, 0.9, switching at 0.3 and 0.7), of the light the surface gets as a fraction
// of what the sun and the sky give a surface facing the sun. The book quantises the image's intensity in
// a post pass; quantising the lighting here keeps a dark paint dark.
vec3 toonRadiance(vec3 radiance, vec3 baseColor) {
  const vec3 kLuminance = vec3(0.2126, 0.7152, 0.0722);
  float full = max((uDirectionalCount > 0 ? dot(uDirectionalIrradiance[0], kLuminance) : 0.0) +
    dot(uAmbient, kLuminance), 1e-4) / PI;
  float lit = dot(radiance, kLuminance) / max(dot(baseColor, kLuminance) * full, 1e-6);
  float level = lit < 0.3 ? 0.3 : lit > 0.7 ? 0.9 : 0.7;
  return baseColor * full * level;
}
#endif
void main() {
  float opacity = uOpacity;
#ifdef COVERAGE
  vec4 picture = texture(uCoverage, vCoverageUv);
  float printed = step(0.5, picture.a);
  opacity = mix(uOpacity, 0.9, printed);
#endif
  vec3 toonBase = uBaseColor;
  vec3 ambientShare = vec3(0.0);
#ifdef GOURAUD
  vec3 radiance = vRadiance;
  vec3 N = normalize(vViewNormal);
#else
  vec3 V = normalize(-vViewPosition);
#ifdef FLAT
  vec3 N = normalize(cross(dFdx(vViewPosition), dFdy(vViewPosition)));
#else
  vec3 N = vViewNormal;
  float l = length(N);
  // A mesh without normals (or a degenerate one) falls back on its face's normal.
  N = l > 1e-6 ? N / l : normalize(cross(dFdx(vViewPosition), dFdy(vViewPosition)));
  // Seen from behind (a two-sided leaf, an open mesh), the surface turns its normal to the eye.
  if (!gl_FrontFacing) N = -N;
#endif
  vec3 baseColor = uBaseColor;
  surfaceHook(baseColor, N);
#ifdef COVERAGE
  baseColor = mix(baseColor, picture.rgb, printed);
#endif
  Surface s = Surface(baseColor, uRoughness, uMetalness, uSpecular);
  toonBase = baseColor;
#ifdef GBUFFER
  vec3 radiance = vec3(0.0);
#else
  vec3 radiance = reflectedRadiance(vViewPosition, N, V, s, gl_FragCoord.xy);
#endif
#if defined(AMBIENT_BUFFER) && !defined(SUN_ONLY)
  ambientShare = ambientRadiance(N, V, s);
#endif
#ifdef REFLECTIONS
  radiance = reflectEnvironment(radiance, N, V);
#endif
#ifdef SHADOW_DEBUG
  radiance = shadowDebug(vViewPosition, N, radiance);
#endif
#endif
#ifdef TOON
  radiance = toonRadiance(radiance, toonBase);
#endif
  vec3 emission = uEmission;
  finishHook(radiance, emission);
#ifdef RADIOSITY_VIEW
  // The radiosity B/π alone.
  radiance = vBaked;
  emission = vec3(0.0);
#endif
#ifdef SUN_ONLY
  // Shadow volumes' sun pass (8.5) adds the sun alone: the emission is in the scene already.
  emission = vec3(0.0);
#endif
#ifdef GBUFFER
  oColor = vec4(sqrt(clamp(baseColor, 0.0, 1.0)), uMetalness);
  oEmission = vec4(emission, uSpecular);
  // w: 1 + the relief's occlusion (0 where nothing was drawn).
  oPosition = vec4(vViewPosition, 1.0 + surfaceOcclusion);
  oNormal = vec4(N, uRoughness);
#else
  oColor = vec4(radiance + emission, opacity);
#ifdef NORMAL_BUFFER
  oNormal = vec4(N, 1.0);
#endif
#endif
#ifdef AMBIENT_BUFFER
  oAmbient = vec4(ambientShare, opacity);
#endif
#ifdef VELOCITY_BUFFER
  // How far the point moved on the screen since the last frame, in texture units (half the NDC
  // difference: the book's client uses the NDC difference itself, twice the motion).
  oVelocity = 0.5 * (vCurrentClip.xy / vCurrentClip.w - vPreviousClip.xy / vPreviousClip.w);
#endif
}
