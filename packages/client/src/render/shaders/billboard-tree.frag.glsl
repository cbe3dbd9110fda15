#version 300 es
precision highp float;
// The tree's picture, alpha tested (a billboard that writes depth cannot blend in any order): texels under
// half covered are discarded; with alpha to coverage on a multisampled target the edge's alpha becomes
// the share of samples written instead. Lit by the sky's ambient and the sun, as the lit pass lights a
// surface facing the light half the time (the picture carries its own shading from the mesh's normals).
uniform sampler2D uPicture;
uniform vec3 uAmbient;
uniform vec3 uSunIrradiance;
in vec2 vUv;
out vec4 outColor;

void main() {
  vec4 texel = texture(uPicture, vUv);
  if (texel.a < 0.5) discard;
  vec3 albedo = texel.rgb / texel.a;
#ifdef SRGB_PICTURE
  albedo = mix(albedo / 12.92, pow((albedo + 0.055) / 1.055, vec3(2.4)), step(0.04045, albedo));
#endif
  outColor = vec4(albedo * (uAmbient + uSunIrradiance * (0.6 / 3.14159265)), texel.a);
}
