#version 300 es
precision highp float;
// The car's billboard cloud: alpha 0 is empty (discarded), 128 the paint (its shade, tinted with the car's
// own paint), 255 any other piece (its colour). The picture is sRGB-encoded; lit by the sky's ambient and
// the sun as the tree billboards are. DEBUG_TINT: the debug colour, so the switch distance shows.
uniform sampler2D uPicture;
uniform vec3 uPaint;
uniform vec3 uAmbient;
uniform vec3 uSunIrradiance;
in vec2 vUv;
out vec4 outColor;

void main() {
  vec4 texel = texture(uPicture, vUv);
  if (texel.a < 0.25) discard;
  vec3 colour = mix(texel.rgb / 12.92, pow((texel.rgb + 0.055) / 1.055, vec3(2.4)), step(0.04045, texel.rgb));
  if (texel.a < 0.75) colour *= uPaint;
#ifdef DEBUG_TINT
  colour = mix(colour, vec3(1.0, 0.0, 1.0), 0.6);
#endif
  outColor = vec4(colour * (uAmbient + uSunIrradiance * (0.6 / 3.14159265)), 1.0);
}
