// The lit scene's fragment shader (book chapter 6), writing linear radiance into the half-float scene
// target: FLAT lights each fragment with its face's normal (from the screen-space derivatives of the
// view position), GOURAUD takes the colour the vertices computed, and otherwise (Phong shading, 6.9.2)
// the interpolated normal is renormalised and every light evaluated per pixel. The material's emission
// is added (the lamps' heads glow at night).
precision highp float;
uniform vec3 uBaseColor;
uniform float uRoughness;
uniform float uMetalness;
uniform float uSpecular;
uniform vec3 uEmission;
// 1 for opaque surfaces; glass's opacity, blended over what is behind it.
uniform float uOpacity;
in vec3 vViewPosition;
in vec3 vViewNormal;
#ifdef GOURAUD
in vec3 vRadiance;
#else
#include <lighting>
#endif
#ifndef TEXTURED
void surfaceHook(inout vec3 c, inout vec3 n) {}
void finishHook(inout vec3 r, inout vec3 e) {}
#endif
out vec4 oColor;
void main() {
#ifdef GOURAUD
  vec3 radiance = vRadiance;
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
  Surface s = Surface(baseColor, uRoughness, uMetalness, uSpecular);
  vec3 radiance = reflectedRadiance(vViewPosition, N, V, s, gl_FragCoord.xy);
#ifdef SHADOW_DEBUG
  radiance = shadowDebug(vViewPosition, N, radiance);
#endif
#endif
  vec3 emission = uEmission;
  finishHook(radiance, emission);
#ifdef SUN_ONLY
  // Shadow volumes' sun pass (8.5) adds the sun alone: the emission is in the scene already.
  emission = vec3(0.0);
#endif
  oColor = vec4(radiance + emission, uOpacity);
}
