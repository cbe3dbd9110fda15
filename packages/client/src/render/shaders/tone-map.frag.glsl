// From the linear scene to the display (not in the book; the book's clients work in display space):
// exposure, a tone-mapping curve (TONE_MAPPING: 0 none, 1 Reinhard, 2 ACES, 3 AgX-like), then the sRGB
// encoding. DISPLAY_SPACE passes the values through as the book's clients do (clamped to [0, 1]).
precision highp float;
uniform sampler2D uScene;
uniform float uExposure;
in vec2 vUv;
out vec4 oColor;

// Reinhard's x / (1 + x), per channel.
vec3 reinhard(vec3 x) {
  return x / (1.0 + x);
}

// Narkowicz's fit of the ACES filmic curve (a rational function of x).
vec3 aces(vec3 x) {
  return clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
}

// An AgX-style curve of our own (the idea of Sobotka's AgX, not its fitted tables): the colour is pulled
// a little towards its luminance so bright saturated lights go towards white, then each channel's log2
// exposure over [−10, +6.5] EV runs through a smooth S-curve, and the result is taken back to linear.
vec3 agx(vec3 x) {
  float luminance = dot(x, vec3(0.2126, 0.7152, 0.0722));
  vec3 inset = mix(x, vec3(luminance), 0.12);
  vec3 ev = clamp((log2(max(inset, 1e-10)) + 10.0) / 16.5, 0.0, 1.0);
  vec3 curve = ev * ev * ev * (ev * (6.0 * ev - 15.0) + 10.0);
  // The curve gives display values; sRGB decoding makes them linear again for the common encoder.
  return pow(curve, vec3(2.2));
}

vec3 srgbEncode(vec3 linear) {
  vec3 c = clamp(linear, 0.0, 1.0);
  return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(0.0031308, c));
}

void main() {
  vec3 radiance = texture(uScene, vUv).rgb;
#ifdef DISPLAY_SPACE
  oColor = vec4(clamp(radiance, 0.0, 1.0), 1.0);
#else
  vec3 x = radiance * uExposure;
#if TONE_MAPPING == 1
  x = reinhard(x);
#elif TONE_MAPPING == 2
  x = aces(x);
#elif TONE_MAPPING == 3
  x = agx(x);
#endif
  oColor = vec4(srgbEncode(x), 1.0);
#endif
}
