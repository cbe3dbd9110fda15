#version 300 es
// Tree billboards (book client 9.2; chapter 9, 9.2 Billboarding): one quad per tree, six vertices each
// from gl_VertexID, the tree's place and frame B (computed on the CPU per the billboard mode) in a uniform
// array, three vec4s a tree: origin + height, x_B, y_B; up to 64 trees a draw.
uniform vec4 uTrees[3 * 64];
uniform mat4 uViewProjection;
uniform float uHalfWidth; // of the unit tree's picture
out vec2 vUv;

const vec2 corners[6] = vec2[6](vec2(-1, 0), vec2(1, 0), vec2(1, 1), vec2(-1, 0), vec2(1, 1), vec2(-1, 1));

void main() {
  int tree = gl_VertexID / 6;
  vec2 corner = corners[gl_VertexID % 6];
  vec4 origin = uTrees[3 * tree];
  vec3 xAxis = uTrees[3 * tree + 1].xyz;
  vec3 yAxis = uTrees[3 * tree + 2].xyz;
  float height = origin.w;
  // Turned about the tree's middle, so a spherical billboard seen from above stays over its tree.
  vec3 middle = origin.xyz + vec3(0.0, 0.5 * height, 0.0);
  vec3 world = middle + xAxis * (corner.x * uHalfWidth * height) + yAxis * ((corner.y - 0.5) * height);
  gl_Position = uViewProjection * vec4(world, 1.0);
  vUv = vec2(corner.x * 0.5 + 0.5, corner.y);
}
