precision highp float;
uniform vec3 uColor;
in float vAlpha;
out vec4 oColor;
void main() {
  oColor = vec4(uColor, vAlpha);
}
