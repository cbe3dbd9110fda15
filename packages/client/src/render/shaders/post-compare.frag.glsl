// The split screen of `postCompare` (chapter 10's post-processing, not in the book): left of the middle
// the picture before one effect, right of it the picture after, and a thin line between them.
precision highp float;
uniform sampler2D uBefore;
uniform sampler2D uAfter;
uniform float uSplit;
out vec4 oColor;
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec3 c = gl_FragCoord.x < uSplit ? texelFetch(uBefore, p, 0).rgb : texelFetch(uAfter, p, 0).rgb;
  if (abs(gl_FragCoord.x - uSplit) < 0.75) c = vec3(1.0);
  oColor = vec4(c, 1.0);
}
