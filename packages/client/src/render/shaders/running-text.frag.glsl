// The running text (book 7.11.2, Self-Exercises: Client): the sign's texture shifted along u by the scroll offset (wrapping), its
// sRGB texels turned linear and made to glow a little (it is a lit sign), blended over the scene.
precision highp float;
uniform sampler2D uText;
uniform float uScroll;
// How much of the strip the sign shows at once (its aspect over the strip's).
uniform float uWindow;
uniform float uGlow;
in vec2 vUv;
out vec4 oColor;
void main() {
  vec4 texel = texture(uText, vec2(fract(vUv.x * uWindow + uScroll), vUv.y));
  oColor = vec4(pow(texel.rgb, vec3(2.2)) * uGlow, texel.a);
}
