// One colour with its alpha over the whole viewport (the inspector's stencil capture).
precision highp float;
uniform vec4 uColor;
out vec4 oColor;
void main() {
  oColor = uColor;
}
