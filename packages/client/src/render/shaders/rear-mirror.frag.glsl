// The rear mirror's picture (tone mapped already, display values) on its glass, or the frame round it.
precision highp float;
uniform sampler2D uMirror;
uniform bool uFrame;
uniform vec3 uFrameColor;
in vec3 vUvq;
out vec4 oColor;
void main() {
  oColor = uFrame ? vec4(uFrameColor, 1.0) : vec4(texture(uMirror, vUvq.xy / vUvq.z).rgb, 1.0);
}
