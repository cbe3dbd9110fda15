// One colour for every fragment (the wireframe's edges, the cockpit).
precision highp float;
uniform vec3 uColor;
out vec4 oColor;
void main() {
  oColor = vec4(uColor, 1.0);
}
