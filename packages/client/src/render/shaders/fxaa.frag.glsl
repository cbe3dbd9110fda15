// Fast approximate antialiasing (beyond the book; chapter 5's aliasing of the rasterised edge, fixed after
// the fact on the finished picture, since the off-screen scene has no MSAA): where the luma's contrast
// around a pixel is high, find whether the edge runs across or along, walk along it both ways until its
// contrast ends, and take the pixel's colour from a little across the edge, the more the nearer the
// pixel lies to the end of its step of the staircase. Pixels of one-pixel detail blend with their
// neighbours (the subpixel term). The source is the tone-mapped picture, filtered linearly.
precision highp float;
uniform sampler2D uSource;
// Left of this x the picture is left as it is (the postCompare split); −1: everywhere antialiased.
uniform float uSplit;
out vec4 oColor;

const float kContrastMin = 0.0312;
const float kContrastRelative = 0.125;
const float kSubpixel = 0.75;
const int kSteps = 12;
const float kStride[12] = float[12](1.0, 1.0, 1.0, 1.0, 1.0, 1.5, 2.0, 2.0, 2.0, 2.0, 4.0, 8.0);

float luma(vec2 uv) {
  return dot(texture(uSource, uv).rgb, vec3(0.299, 0.587, 0.114));
}

void main() {
  vec2 texel = 1.0 / vec2(textureSize(uSource, 0));
  vec2 uv = gl_FragCoord.xy * texel;
  vec3 centre = texture(uSource, uv).rgb;
  if (gl_FragCoord.x < uSplit) {
    oColor = vec4(abs(gl_FragCoord.x - uSplit) < 1.0 ? vec3(1.0) : centre, 1.0);
    return;
  }
  float m = dot(centre, vec3(0.299, 0.587, 0.114));
  float n = luma(uv + vec2(0.0, texel.y));
  float s = luma(uv - vec2(0.0, texel.y));
  float e = luma(uv + vec2(texel.x, 0.0));
  float w = luma(uv - vec2(texel.x, 0.0));
  float lo = min(m, min(min(n, s), min(e, w)));
  float hi = max(m, max(max(n, s), max(e, w)));
  float range = hi - lo;
  if (range < max(kContrastMin, hi * kContrastRelative)) {
    oColor = vec4(centre, 1.0);
    return;
  }
  float ne = luma(uv + texel);
  float sw = luma(uv - texel);
  float nw = luma(uv + vec2(-texel.x, texel.y));
  float se = luma(uv + vec2(texel.x, -texel.y));
  // An edge running along x changes the luma along y (second differences down each column), and back.
  float alongX = abs(nw + sw - 2.0 * w) + 2.0 * abs(n + s - 2.0 * m) + abs(ne + se - 2.0 * e);
  float alongY = abs(nw + ne - 2.0 * n) + 2.0 * abs(w + e - 2.0 * m) + abs(sw + se - 2.0 * s);
  bool horizontal = alongX >= alongY;
  // Which side of the pixel the edge is on: the neighbour across it with the larger step.
  float before = horizontal ? s : w;
  float after = horizontal ? n : e;
  float gradientBefore = abs(before - m);
  float gradientAfter = abs(after - m);
  float across = horizontal ? texel.y : texel.x;
  float sideLuma;
  if (gradientBefore >= gradientAfter) {
    across = -across;
    sideLuma = 0.5 * (before + m);
  } else sideLuma = 0.5 * (after + m);
  float threshold = 0.25 * max(gradientBefore, gradientAfter);
  // Walk along the edge, on its line half a pixel across, until the luma leaves the edge's average.
  vec2 onEdge = uv + (horizontal ? vec2(0.0, 0.5 * across) : vec2(0.5 * across, 0.0));
  vec2 along = horizontal ? vec2(texel.x, 0.0) : vec2(0.0, texel.y);
  vec2 end1 = onEdge - along;
  vec2 end2 = onEdge + along;
  float delta1 = luma(end1) - sideLuma;
  float delta2 = luma(end2) - sideLuma;
  bool done1 = abs(delta1) >= threshold;
  bool done2 = abs(delta2) >= threshold;
  for (int i = 1; i < kSteps && !(done1 && done2); i++) {
    if (!done1) {
      end1 -= along * kStride[i];
      delta1 = luma(end1) - sideLuma;
      done1 = abs(delta1) >= threshold;
    }
    if (!done2) {
      end2 += along * kStride[i];
      delta2 = luma(end2) - sideLuma;
      done2 = abs(delta2) >= threshold;
    }
  }
  float distance1 = horizontal ? uv.x - end1.x : uv.y - end1.y;
  float distance2 = horizontal ? end2.x - uv.x : end2.y - uv.y;
  bool nearer1 = distance1 < distance2;
  float nearest = min(distance1, distance2);
  float offset = 0.5 - nearest / (distance1 + distance2);
  // Only when the luma at the nearer end moves the way the pixel's own does (it is on the step's low side).
  bool consistent = ((nearer1 ? delta1 : delta2) < 0.0) != (m < sideLuma);
  offset = consistent ? offset : 0.0;
  float average = (2.0 * (n + s + e + w) + ne + nw + se + sw) / 12.0;
  float sub = clamp(abs(average - m) / range, 0.0, 1.0);
  sub = (3.0 - 2.0 * sub) * sub * sub;
  offset = max(offset, sub * sub * kSubpixel);
  vec2 at = uv + (horizontal ? vec2(0.0, offset * across) : vec2(offset * across, 0.0));
  oColor = vec4(texture(uSource, at).rgb, 1.0);
}
