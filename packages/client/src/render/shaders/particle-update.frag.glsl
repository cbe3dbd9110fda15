// The update draws nothing (RASTERIZER_DISCARD): transform feedback keeps the vertex outputs.
precision highp float;
out vec4 oColor;
void main() {
  oColor = vec4(0.0);
}
