// The book's sphere map (7.7.1) made from a cube map: each texel (s, t) inside the ball's disc holds the
// environment in the direction the ball reflects the view ray there (reflections/sphere-map.ts), outside
// the disc the direction straight back (the singularity the book warns of, 7.7.1.2 Limitations).
precision highp float;
uniform samplerCube uEnvironment;
in vec2 vUv;
out vec4 oColor;
void main() {
  vec2 xy = vUv * 2.0 - 1.0;
  float rr = dot(xy, xy);
  float z = sqrt(max(0.0, 1.0 - rr));
  vec3 r = rr > 1.0 ? vec3(0.0, 0.0, -1.0) : vec3(2.0 * z * xy, 2.0 * z * z - 1.0);
  oColor = vec4(texture(uEnvironment, r).rgb, 1.0);
}
