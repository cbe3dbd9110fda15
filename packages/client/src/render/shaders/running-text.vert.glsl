// The running text's floating polygon (book 7.11.2, Self-Exercises: Client, the exercise): a quad over the player's car, turned
// about the vertical to face the camera, its six corners made from gl_VertexID.
uniform mat4 uViewProjection;
uniform vec3 uCenter;
uniform vec3 uRight;
uniform vec2 uHalfSize;
out vec2 vUv;
void main() {
  const vec2 corners[6] = vec2[6](vec2(0, 0), vec2(1, 0), vec2(1, 1), vec2(0, 0), vec2(1, 1), vec2(0, 1));
  vec2 c = corners[gl_VertexID];
  vUv = c;
  vec3 p = uCenter + uRight * ((2.0 * c.x - 1.0) * uHalfSize.x) + vec3(0.0, 1.0, 0.0) * ((2.0 * c.y - 1.0) * uHalfSize.y);
  gl_Position = uViewProjection * vec4(p, 1.0);
}
