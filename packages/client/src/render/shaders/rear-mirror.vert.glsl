// The rear mirror's glass on the screen (book 7.6): each corner's clip position, and its texture
// coordinates t = T P V' p as (s, t, q), interpolated as they are and divided per fragment (projective
// texturing, 7.7.5), so the mirror's picture lies on the glass however it is seen.
layout(location = 0) in vec4 aClip;
layout(location = 1) in vec3 aUvq;
out vec3 vUvq;
void main() {
  vUvq = aUvq;
  gl_Position = aClip;
}
