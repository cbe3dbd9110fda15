// The face's normal from how the world position changes across the screen (§6.6 "Computing the surface
// normal":
// flat shading needs one normal per face, and the screen-space derivatives give it without normals).
vec3 faceNormal(vec3 worldPosition) {
  return normalize(cross(dFdx(worldPosition), dFdy(worldPosition)));
}
