#version 300 es
// Screen-aligned billboards (book chapter 9, 9.2 Billboarding): each sprite a quad given in pixels —
// centre, half-size, a turn about its centre — and a texture rectangle. No vertex buffer: six vertices
// per sprite made from gl_VertexID, the sprite's figures in uniform arrays.
#ifndef MAX_SPRITES
#define MAX_SPRITES 8
#endif
uniform vec4 uRect[MAX_SPRITES];   // centre.xy, halfSize.xy, pixels from the bottom-left corner
uniform vec4 uUvRect[MAX_SPRITES]; // u0, v0, u1, v1
uniform float uAngle[MAX_SPRITES]; // radians, anticlockwise
uniform vec2 uViewport;            // the target's size in pixels
out vec2 vUv;

const vec2 corners[6] = vec2[6](vec2(-1, -1), vec2(1, -1), vec2(1, 1), vec2(-1, -1), vec2(1, 1), vec2(-1, 1));

void main() {
  int sprite = gl_VertexID / 6;
  vec2 corner = corners[gl_VertexID % 6];
  vec4 rect = uRect[sprite];
  float c = cos(uAngle[sprite]);
  float s = sin(uAngle[sprite]);
  vec2 local = corner * rect.zw;
  // Turned in pixels, so a square sprite stays square whatever the canvas's aspect ratio.
  vec2 pixel = rect.xy + vec2(c * local.x - s * local.y, s * local.x + c * local.y);
  gl_Position = vec4(pixel / uViewport * 2.0 - 1.0, 0.0, 1.0);
  vec4 uv = uUvRect[sprite];
  vUv = mix(uv.xy, uv.zw, corner * 0.5 + 0.5);
}
