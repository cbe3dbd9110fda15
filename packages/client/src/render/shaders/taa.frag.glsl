// Temporal antialiasing (beyond the book; chapter 5's aliasing, chapter 10's velocity buffer): this
// frame, drawn with a sub-pixel jitter, blended into the history of the frames before, found where this
// pixel's surface was last frame (the velocity less the change of jitter; the camera's own motion where
// no surface wrote a velocity, as motion blur does). The history is clamped to the range of this pixel's
// 3×3 neighbourhood so a surface uncovered or changed since does not ghost.
precision highp float;
uniform sampler2D uImage;
uniform sampler2D uHistory;
uniform sampler2D uVelocity;
uniform sampler2D uDepth;
uniform mat4 uReprojection;
// The jitter's change since the last frame, texture units (velocities include it).
uniform vec2 uJitterDelta;
// This frame's share of the result (1: no history yet).
uniform float uCurrentWeight;
out vec4 oColor;

vec2 velocityAt(ivec2 q, vec2 size) {
  vec2 v = texelFetch(uVelocity, q, 0).xy;
  if (v.x < 0.5 * float(UNWRITTEN)) return v;
  vec4 ndc = vec4((vec2(q) + 0.5) / size * 2.0 - 1.0, texelFetch(uDepth, q, 0).r * 2.0 - 1.0, 1.0);
  vec4 before = uReprojection * ndc;
  return 0.5 * (ndc.xy - before.xy / before.w);
}

void main() {
  ivec2 size = textureSize(uImage, 0);
  vec2 fsize = vec2(size);
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec3 current = texelFetch(uImage, p, 0).rgb;
  vec3 low = current;
  vec3 high = current;
  for (int j = -1; j <= 1; j++)
    for (int i = -1; i <= 1; i++) {
      vec3 c = texelFetch(uImage, clamp(p + ivec2(i, j), ivec2(0), size - 1), 0).rgb;
      low = min(low, c);
      high = max(high, c);
    }
  vec2 before = (vec2(p) + 0.5) / fsize - (velocityAt(p, fsize) - uJitterDelta);
  float weight = uCurrentWeight;
  if (any(lessThan(before, vec2(0.0))) || any(greaterThan(before, vec2(1.0)))) weight = 1.0;
  vec3 history = clamp(texture(uHistory, before).rgb, low, high);
  oColor = vec4(mix(history, current, weight), 1.0);
}
