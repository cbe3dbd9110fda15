// Bloom (beyond the book; chapter 10's post-processing on the half-float scene): the light brighter than
// a threshold is taken from the picture, halved again and again into a chain of smaller targets, and
// added back up the chain, each level smoothed by a tent filter on the way, so a lamp glows over a wide
// soft halo at the cost of a few small passes. STEP picks the shader's job:
//   0 bright  — the source's light above uThreshold (after the exposure) at half size (4 bilinear taps);
//   1 down    — the level below at half size again (4 bilinear taps, a 4×4 box);
//   2 up      — this level plus the smaller one enlarged by a 3×3 tent;
//   3 combine — the picture plus uIntensity times the glow.
precision highp float;
uniform sampler2D uSource;
uniform sampler2D uSmaller;
uniform float uThreshold;
uniform float uExposure;
uniform float uIntensity;
in vec2 vUv;
out vec4 oColor;

vec3 box4(sampler2D image, vec2 uv) {
  vec2 t = 1.0 / vec2(textureSize(image, 0));
  return 0.25 * (texture(image, uv + t * vec2(-0.5, -0.5)).rgb + texture(image, uv + t * vec2(0.5, -0.5)).rgb +
                 texture(image, uv + t * vec2(-0.5, 0.5)).rgb + texture(image, uv + t * vec2(0.5, 0.5)).rgb);
}

vec3 tent9(sampler2D image, vec2 uv) {
  vec2 t = 1.0 / vec2(textureSize(image, 0));
  vec3 sum = 4.0 * texture(image, uv).rgb;
  sum += 2.0 * (texture(image, uv + vec2(t.x, 0.0)).rgb + texture(image, uv - vec2(t.x, 0.0)).rgb +
                texture(image, uv + vec2(0.0, t.y)).rgb + texture(image, uv - vec2(0.0, t.y)).rgb);
  sum += texture(image, uv + t).rgb + texture(image, uv - t).rgb + texture(image, uv + vec2(t.x, -t.y)).rgb +
         texture(image, uv + vec2(-t.x, t.y)).rgb;
  return sum / 16.0;
}

void main() {
#if STEP == 0
  vec3 c = box4(uSource, vUv) * uExposure;
  // A soft knee: the light over the threshold, faded in over half a unit so the edge of the glow has no seam.
  float brightness = max(c.r, max(c.g, c.b));
  float over = clamp(brightness - uThreshold + 0.25, 0.0, 0.5);
  float knee = over * over / 0.5;
  float weight = max(knee, brightness - uThreshold) / max(brightness, 1e-4);
  oColor = vec4(c * weight / uExposure, 1.0);
#elif STEP == 1
  oColor = vec4(box4(uSource, vUv), 1.0);
#elif STEP == 2
  oColor = vec4(texture(uSource, vUv).rgb + tent9(uSmaller, vUv), 1.0);
#else
  oColor = vec4(texelFetch(uSource, ivec2(gl_FragCoord.xy), 0).rgb + uIntensity * tent9(uSmaller, vUv), 1.0);
#endif
}
