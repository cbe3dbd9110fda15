// The skybox as one full-screen triangle at the far plane (z = w, depth 1): drawn after the scene with
// the depth test LEQUAL and no depth writes, it fills only what the scene left (book 7.7.3 draws its cube
// first with depthMask(false); the picture is the same). vDirection is the view ray in view space.
uniform mat4 uInverseProjection;
out vec3 vDirection;
void main() {
  vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2)) * 2.0 - 1.0;
  vec4 far = uInverseProjection * vec4(corner, 1.0, 1.0);
  vDirection = far.xyz / far.w;
  gl_Position = vec4(corner, 1.0, 1.0);
}
