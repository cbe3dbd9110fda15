// Window depth back to the distance from the eye through the inverse projection (chapter 5, "Turning
// Vertices into Pixels", the depth buffer: a perspective depth buffer crowds its values near 1, so it is
// shown linearised).
float eyeDistance(mat4 inverseProjection, vec2 uv, float windowDepth) {
  vec4 eye = inverseProjection * vec4(uv * 2.0 - 1.0, windowDepth * 2.0 - 1.0, 1.0);
  return -eye.z / eye.w;
}
