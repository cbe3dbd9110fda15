// A particle's fragment, premultiplied (chapter 10, particle systems: for dense media like smoke the blending
// accumulates alpha, more particles on a pixel are more opaque). It is soft against the scene: the
// scene's own depth is read here (not tested by the depth buffer) and a particle fades out as it nears
// what lies behind it, instead of being cut along a hard line where it crosses a surface.
precision highp float;
uniform sampler2D uDepth;
uniform mat4 uInverseProjection;
uniform vec2 uViewport;
in vec2 vCorner;
in vec4 vColor;
in float vViewDepth;
flat in int vKind;
out vec4 oColor;
#include <linear-depth>

void main() {
  if (vKind < 0) discard;
  vec2 uv = gl_FragCoord.xy / uViewport;
  float scene = eyeDistance(uInverseProjection, uv, texelFetch(uDepth, ivec2(gl_FragCoord.xy), 0).r);
  float gap = scene - vViewDepth;
  float shape;
  float softness;
  if (vKind == 0 || vKind == 2) {
    // Across the streak a soft profile, along it brighter at the head.
    shape = (1.0 - vCorner.x * vCorner.x) * (0.4 + 0.6 * (0.5 - 0.5 * vCorner.y));
    softness = 0.3;
  } else if (vKind == 4) {
    float r = length(vCorner);
    shape = (1.0 - smoothstep(0.8, 1.0, r)) * smoothstep(0.3, 0.7, r);
    softness = 0.0;
  } else if (vKind == 3) {
    shape = 1.0;
    softness = 0.05;
  } else {
    float r = length(vCorner);
    shape = 1.0 - smoothstep(0.2, 1.0, r);
    softness = 0.8;
  }
  float soft = softness > 0.0 ? clamp(gap / softness, 0.0, 1.0) : step(-0.1, gap);
  float a = shape * soft;
  if (a <= 0.0) discard;
  oColor = vColor * a;
}
