#version 300 es
// Billboard-cloud trees (book client 9.3; chapter 9, 9.2 Billboarding, "even better trees"): the cloud's
// planes are fixed quads in the unit tree's space (render/impostors/tree-cloud.ts), carried to each tree by
// its instance matrix, like its mesh would be; the fragment shader is the billboard's.
layout(location = 0) in vec3 aPosition;
layout(location = 2) in mat4 aInstanceMatrix;
layout(location = 6) in vec2 aUv;
uniform mat4 uViewProjection;
out vec2 vUv;

void main() {
  gl_Position = uViewProjection * (aInstanceMatrix * vec4(aPosition, 1.0));
  vUv = aUv;
}
