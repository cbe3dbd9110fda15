#version 300 es
// The car's billboard cloud (book chapter 9, 9.4.2 #2): five quads on the faces of the car's box, in the
// car's space (render/impostors/car-cloud.ts), carried by the car's body matrix, one car a draw.
layout(location = 0) in vec3 aPosition;
layout(location = 6) in vec2 aUv;
uniform mat4 uViewProjection;
uniform mat4 uModel;
out vec2 vUv;

void main() {
  gl_Position = uViewProjection * (uModel * vec4(aPosition, 1.0));
  vUv = aUv;
}
