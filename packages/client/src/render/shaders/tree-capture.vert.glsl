#version 300 es
// The trees of a group drawn into their picture (on-the-fly billboarding, chapter 9): each tree's mesh
// carried by its instance matrix, seen through the capture camera.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in mat4 aInstanceMatrix;
uniform mat4 uCapture; // the capture camera's projection · view
out vec3 vNormal;

void main() {
  gl_Position = uCapture * (aInstanceMatrix * vec4(aPosition, 1.0));
  // The instances scale uniformly (a tree's height): the normal turns with the matrix.
  vNormal = mat3(aInstanceMatrix) * aNormal;
}
