// A caster's shadow volume (8.5 Shadow Volumes), extruded here from the geometry of
// render/shadows/shadow-volume-mesh.ts: each vertex carries the normal of its triangle; the vertices of
// the triangles facing the sun move away from it down to the plane y = uFloor (below the ground, at most
// uMaxLength), the others move uNearOffset: the volume starts just behind the caster's unlit side, so
// its lit surfaces are never inside their own volume. Quads between a moving and a staying triangle —
// the silhouette edges — stretch into the volume's sides.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aFaceNormal;
uniform mat4 uModelMatrix;
uniform mat4 uViewProjectionMatrix;
uniform vec3 uTowardsSun;
uniform float uFloor;
uniform float uMaxLength;
uniform float uNearOffset;
void main() {
  vec4 world = uModelMatrix * vec4(aPosition, 1.0);
  // Normals go by the inverse transpose (eq. 6.29): a scaled caster keeps its lit side.
  vec3 n = transpose(inverse(mat3(uModelMatrix))) * aFaceNormal;
  float along = uNearOffset;
  if (dot(n, uTowardsSun) > 0.0)
    along = max(2.0 * uNearOffset, min(uMaxLength, (world.y - uFloor) / max(uTowardsSun.y, 1e-3)));
  world.xyz -= uTowardsSun * along;
  gl_Position = uViewProjectionMatrix * world;
}
