#version 300 es
// The lens flares of book client 9.1 (chapter 9, the lens flare, 9.2.4): one quad per flare, six vertices
// each from gl_VertexID. The sun's visibility is found here, from the scene's depth (no extra pass, no
// read-back: the exercise of the book): a grid of depth samples around the sun's pixel, the fraction that
// sees the sky (nothing drawn: the depth still at its clear value, 1) fades every flare. The book tests one
// sample per fragment, so its flares pop on and off as the sun passes behind an edge.
#ifndef MAX_FLARES
#define MAX_FLARES 8
#endif
#define GRID 7
uniform vec4 uRect[MAX_FLARES];  // centre.xy, half-size (pixels), kind
uniform vec3 uTint[MAX_FLARES];
uniform vec2 uViewport;
uniform vec2 uSunPixel;          // the sun on the screen, pixels from the bottom-left corner
uniform float uSampleRadius;     // pixels
uniform highp sampler2D uDepth;  // the scene's depth
out vec2 vLocal;
flat out vec3 vColor;
flat out int vKind;

const vec2 corners[6] = vec2[6](vec2(-1, -1), vec2(1, -1), vec2(1, 1), vec2(-1, -1), vec2(1, 1), vec2(-1, 1));

float sunVisibleFraction() {
  ivec2 size = textureSize(uDepth, 0);
  float visible = 0.0;
  for (int j = 0; j < GRID; j++)
    for (int i = 0; i < GRID; i++) {
      vec2 offset = (vec2(i, j) / float(GRID - 1) * 2.0 - 1.0) * uSampleRadius;
      ivec2 texel = ivec2(floor(uSunPixel + offset));
      // Off the screen counts as hidden: the flares fade as the sun leaves the frame.
      if (any(lessThan(texel, ivec2(0))) || any(greaterThanEqual(texel, size))) continue;
      if (texelFetch(uDepth, texel, 0).r >= 1.0) visible += 1.0;
    }
  return visible / float(GRID * GRID);
}

void main() {
  int flare = gl_VertexID / 6;
  vec2 corner = corners[gl_VertexID % 6];
  vec4 rect = uRect[flare];
  float visible = sunVisibleFraction();
  vec2 pixel = rect.xy + corner * rect.z;
  // A hidden sun collapses every quad to a point: nothing is rasterised, the frame is left as it was.
  gl_Position = visible > 0.0 ? vec4(pixel / uViewport * 2.0 - 1.0, 0.0, 1.0) : vec4(2.0, 2.0, 2.0, 1.0);
  vLocal = corner;
  vColor = uTint[flare] * visible;
  vKind = int(rect.w + 0.5);
}
