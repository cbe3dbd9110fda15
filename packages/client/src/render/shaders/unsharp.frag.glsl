// Unsharp masking (book chapter 10, "Sharpen"): I + λ (I − I_smooth), the detail the blur took away
// added back λ times. Negative results (an overshoot below black) are clamped at 0.
precision highp float;
uniform sampler2D uImage;
uniform sampler2D uSmooth;
uniform float uAmount;
out vec4 oColor;
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec3 image = texelFetch(uImage, p, 0).rgb;
  vec3 smoothed = texelFetch(uSmooth, p, 0).rgb;
  oColor = vec4(max(image + uAmount * (image - smoothed), 0.0), 1.0);
}
