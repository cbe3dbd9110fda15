// Shapes drawn straight in clip space (the cockpit of book client 5.0): no camera, no depth.
layout(location = 0) in vec2 aPosition;
void main() {
  gl_Position = vec4(aPosition, 0.0, 1.0);
}
