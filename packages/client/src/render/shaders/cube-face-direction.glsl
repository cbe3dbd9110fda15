// The direction through a point of a cube map's face (GL's face order +x −x +y −y +z −z, uv in [0, 1]
// across the face, row 0 first): the GPU's twin of sky/preetham.ts's cubeTexelDirection, for the
// programs that draw a cube's six faces from a full-screen triangle (book 7.7.2, cube mapping).
vec3 cubeFaceDirection(int face, vec2 uv) {
  float s = 2.0 * uv.x - 1.0;
  float t = 2.0 * uv.y - 1.0;
  if (face == 0) return vec3(1.0, -t, -s);
  if (face == 1) return vec3(-1.0, -t, s);
  if (face == 2) return vec3(s, 1.0, t);
  if (face == 3) return vec3(s, -1.0, -t);
  if (face == 4) return vec3(s, -t, 1.0);
  return vec3(-s, -t, -1.0);
}
