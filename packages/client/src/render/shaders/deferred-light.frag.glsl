// Deferred shading's light pass (book chapter 10, deferred shading): every light of the frame on the
// surface the G-buffer holds at this pixel, with the lit pass's own lighting chunk (the same BRDFs, the
// tiles' light lists, the sun's shadow cascades appended like the lit pass's). Drawn once per reflection
// model, where the stencil holds that model (render/passes/deferred-pass.ts). Where nothing was drawn
// the scene keeps its clear values.
precision highp float;
#include <lighting>
uniform sampler2D uGAlbedo;
uniform highp sampler2D uGNormal;
uniform highp sampler2D uGEmission;
uniform highp sampler2D uGPosition;
// Set with the lights for every lit program (lit-pass.ts, setLights).
uniform mat4 uViewMatrix;
uniform mat4 uProjectionMatrix;
in vec2 vUv;
layout(location = 0) out vec4 oColor;
#ifdef NORMAL_BUFFER
layout(location = 1) out vec4 oNormal;
#endif
#ifdef AMBIENT_BUFFER
layout(location = AMBIENT_BUFFER) out vec4 oAmbient;
#endif
void main() {
  ivec2 texel = ivec2(gl_FragCoord.xy);
  // The view-space point as the G-buffer pass interpolated it (w = 0: nothing drawn). Taken back from
  // the depth instead, it would carry the polygon offset the items draw with: far ground seen at a
  // grazing angle lands metres behind itself, out of its lamps' reach.
  vec4 position = texelFetch(uGPosition, texel, 0);
  if (position.w == 0.0) discard;
  vec3 P = position.xyz;
  surfaceOcclusion = position.w - 1.0;
  vec4 albedo = texelFetch(uGAlbedo, texel, 0);
  vec4 normal = texelFetch(uGNormal, texel, 0);
  vec4 emission = texelFetch(uGEmission, texel, 0);
  vec3 N = normalize(normal.xyz);
  vec3 V = normalize(-P);
  Surface s = Surface(albedo.rgb * albedo.rgb, normal.w, albedo.a, emission.a);
  vec3 radiance = reflectedRadiance(P, N, V, s, gl_FragCoord.xy);
  oColor = vec4(radiance + emission.rgb, 1.0);
#ifdef NORMAL_BUFFER
  oNormal = vec4(N, 1.0);
#endif
#ifdef AMBIENT_BUFFER
  oAmbient = vec4(ambientRadiance(N, V, s), 1.0);
#endif
}
