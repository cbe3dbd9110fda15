// The shadow pass (8.2 Shadow Mapping: the scene drawn from the light camera, only its depth kept).
// WebGL 1, the book's target, could not sample a depth buffer, so its client 8.0 packs gl_FragCoord.z
// into the four bytes of an RGBA8 texel (8.3.1 Encoding the Depth Value in an RGBA Texture, eq. 8.2):
// channel i holds the i-th digit of the depth in base PACK_BASE — "shift" with fract(d · Bⁱ), "mask" by
// taking the next digit's share off. The book's base is 256; an 8-bit channel stores k/255, so 255 is
// the base that round-trips (render/shadows/depth-packing.ts has the numbers). Without PACKED only the
// depth attachment is written: WebGL2 samples it directly.
precision highp float;
#ifdef PACKED
out vec4 oColor;
vec4 packDepth(float d) {
  const float B = float(PACK_BASE);
  vec4 shifted = fract(min(d, 0.9999999) * vec4(1.0, B, B * B, B * B * B));
  return shifted - shifted.yzww * vec4(1.0 / B, 1.0 / B, 1.0 / B, 0.0);
}
#endif
#ifdef ONE_BIT
// Exercise 8.6.2 #1: a caster covers the texel (0), the clear colour (1) is "nothing between it and the sun".
out vec4 oColor;
#endif
#ifdef ALPHA_TEST
// Exercise 8.6.2 #2 ("account for the transparency in the shadow pass"): a cut-out caster's texels under
// half covered are not in the map, so the light passes its picture's holes and its shadow has them too.
uniform sampler2D uCoverage;
in vec2 vUv;
#endif
void main() {
#ifdef ALPHA_TEST
  if (texture(uCoverage, vUv).a < 0.5) discard;
#endif
#ifdef PACKED
  oColor = packDepth(gl_FragCoord.z);
#endif
#ifdef ONE_BIT
  oColor = vec4(0.0);
#endif
}
