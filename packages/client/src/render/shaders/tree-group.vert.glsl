#version 300 es
// On-the-fly impostors of far tree groups (book chapter 9, on-the-fly billboarding): one quad a group, six
// vertices from gl_VertexID, through the group's centre, across the direction its picture was taken
// from, as big as the picture's frustum is there: seen from where it was taken, it covers the pixels
// the trees did. Its corners and its tile of the atlas come as uniforms.
uniform mat4 uViewProjection;
uniform vec3 uCentre;
uniform vec3 uAxisX; // half the quad's width along the picture's right
uniform vec3 uAxisY; // half its height along the picture's up
uniform vec4 uTile; // u0, v0, u1, v1 in the atlas
out vec2 vUv;

const vec2 corners[6] = vec2[6](vec2(-1, -1), vec2(1, -1), vec2(1, 1), vec2(-1, -1), vec2(1, 1), vec2(-1, 1));

void main() {
  vec2 corner = corners[gl_VertexID % 6];
  gl_Position = uViewProjection * vec4(uCentre + uAxisX * corner.x + uAxisY * corner.y, 1.0);
  vUv = mix(uTile.xy, uTile.zw, corner * 0.5 + 0.5);
}
