// The picture under rain (chapter 10, the particles' weather): an overcast grade of the lit scene before
// the drops are drawn over it, greyer and darker as it rains harder (uWet, 0–1). A cheap stand-in for
// wet materials and a cloudy sky: the whole picture loses a third of its saturation and a quarter of its light.
precision highp float;
uniform sampler2D uSource;
uniform float uWet;
out vec4 oColor;
void main() {
  vec3 c = texelFetch(uSource, ivec2(gl_FragCoord.xy), 0).rgb;
  float luminance = dot(c, vec3(0.2126, 0.7152, 0.0722));
  oColor = vec4(mix(c, vec3(luminance), 0.35 * uWet) * (1.0 - 0.25 * uWet), 1.0);
}
