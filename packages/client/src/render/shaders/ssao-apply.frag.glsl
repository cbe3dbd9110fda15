// Ambient occlusion applied to the ambient term only (book chapter 10, screen-space AO; chapter 6's
// hemisphere light): the lit pass wrote the ambient light's share of each pixel's radiance beside the
// colour (MRT), so the picture loses (1 − factor) of that share and keeps its sun, lamps and emission.
precision highp float;
uniform sampler2D uImage;
uniform sampler2D uAmbientShare;
uniform sampler2D uFactor;
out vec4 oColor;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec4 image = texelFetch(uImage, p, 0);
  vec3 share = texelFetch(uAmbientShare, p, 0).rgb;
  float factor = texelFetch(uFactor, p, 0).r;
  oColor = vec4(image.rgb - (1.0 - factor) * share, image.a);
}
