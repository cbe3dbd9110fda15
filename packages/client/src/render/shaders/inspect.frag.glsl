// The inspector's picture of one buffer: colour as is (COLOR), depth linearised from near (white) to far
// (black) (DEPTH), one channel in grey (CHANNEL, 0–3), a mask white where set (MASK), a cube map
// unfolded as a cross (CUBE).
precision highp float;
#ifdef CUBE
uniform highp samplerCube uCube;
#else
uniform highp sampler2D uTexture;
#endif
#ifdef DEPTH
uniform mat4 uInverseProjection;
uniform float uNear;
uniform float uFar;
#endif
#ifdef CHANNEL
uniform int uChannel;
#endif
in vec2 vUv;
out vec4 oColor;
#ifdef DEPTH
#include <linear-depth>
#endif
#ifdef CUBE
// The horizontal cross: −x +z +x −z across the middle row, +y above +z, −y below it.
vec3 cubeDirection(vec2 uv, out bool inside) {
  vec2 cell = floor(uv * vec2(4.0, 3.0));
  vec2 f = fract(uv * vec2(4.0, 3.0)) * 2.0 - 1.0;
  inside = true;
  if (cell.y == 1.0) {
    if (cell.x == 0.0) return vec3(-1.0, f.y, f.x);
    if (cell.x == 1.0) return vec3(f.x, f.y, 1.0);
    if (cell.x == 2.0) return vec3(1.0, f.y, -f.x);
    return vec3(-f.x, f.y, -1.0);
  }
  if (cell.x == 1.0 && cell.y == 2.0) return vec3(f.x, 1.0, -f.y);
  if (cell.x == 1.0 && cell.y == 0.0) return vec3(f.x, -1.0, f.y);
  inside = false;
  return vec3(0.0);
}
#endif
void main() {
#ifdef CUBE
  bool inside;
  vec3 direction = cubeDirection(vUv, inside);
  oColor = inside ? vec4(texture(uCube, direction).rgb, 1.0) : vec4(0.0, 0.0, 0.0, 1.0);
#else
  vec4 texel = texture(uTexture, vUv);
#if defined(DEPTH)
  float t = clamp((eyeDistance(uInverseProjection, vUv, texel.r) - uNear) / (uFar - uNear), 0.0, 1.0);
  // The square root spreads the near range; nothing drawn (depth 1) is black.
  oColor = vec4(vec3(texel.r >= 1.0 ? 0.0 : 1.0 - sqrt(t)), 1.0);
#elif defined(MASK)
  oColor = vec4(vec3(texel.r > 0.5 ? 1.0 : 0.0), 1.0);
#elif defined(CHANNEL)
  float v = uChannel == 0 ? texel.r : uChannel == 1 ? texel.g : uChannel == 2 ? texel.b : texel.a;
  oColor = vec4(vec3(v), 1.0);
#else
  oColor = vec4(texel.rgb, 1.0);
#endif
#endif
}
