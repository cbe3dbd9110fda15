// Black edges over the picture (book chapter 10, "Upgrade: toon shading": "if it is on a strong edge
// output black"), made bold as exercise 10.5.2 #5 asks: the edge mask expanded by uRadius pixels in
// every direction (the maximum over a (2r + 1)² square), so an outline of width w grows to w + 2r.
precision highp float;
uniform sampler2D uImage;
uniform sampler2D uMask;
uniform int uRadius;
out vec4 oColor;

void main() {
  ivec2 size = textureSize(uMask, 0);
  ivec2 p = ivec2(gl_FragCoord.xy);
  float edge = 0.0;
  for (int j = -MAX_RADIUS; j <= MAX_RADIUS; j++)
    for (int i = -MAX_RADIUS; i <= MAX_RADIUS; i++) {
      if (abs(i) > uRadius || abs(j) > uRadius) continue;
      ivec2 q = clamp(p + ivec2(i, j), ivec2(0), size - 1);
      edge = max(edge, texelFetch(uMask, q, 0).r);
    }
  oColor = vec4(texelFetch(uImage, p, 0).rgb * (1.0 - edge), 1.0);
}
