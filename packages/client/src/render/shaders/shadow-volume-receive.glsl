// The lit pass's half of shadow volumes (8.5 Shadow Volumes), appended to the lit fragment shader like
// shadow-receive.glsl: the scene is first drawn without the sun (visibility 0); the sun's share is added
// afterwards where the stencil count is 0 (render/shadows/shadow-volume-pass.ts).
float sunVisibility(vec3 P, vec3 N) {
  return 0.0;
}
