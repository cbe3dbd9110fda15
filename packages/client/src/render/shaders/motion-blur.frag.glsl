// Motion blur (book chapter 10, "Motion blur", client 10.2, Listing 10.8): each pixel averages the
// picture along its own velocity, backwards, where its surface was during the exposure. The velocity is
// the lit pass's half-float buffer (texture units per frame, the NDC difference halved: the book's client
// offsets by the NDC difference itself, twice the motion, and saturates its 8-bit store at ±1); where no
// surface wrote one (the sky, the billboards) it is the camera's own motion, the pixel's depth
// reprojected with the last frame's view-projection. Only samples of the same moving surface count (the
// book's test on the velocity difference, here relative to the motion in pixels), so a moving car blurs
// within itself and a still background stays sharp around it. A motion under half a pixel is none.
precision highp float;
uniform sampler2D uImage;
uniform sampler2D uVelocity;
uniform sampler2D uDepth;
// The last frame's view-projection times the inverse of this frame's: this frame's NDC to the last's.
uniform mat4 uReprojection;
uniform float uShutter;
out vec4 oColor;

vec2 velocityAt(ivec2 q, vec2 size) {
  vec2 v = texelFetch(uVelocity, q, 0).xy;
  if (v.x < 0.5 * float(UNWRITTEN)) return v * uShutter;
  vec4 ndc = vec4((vec2(q) + 0.5) / size * 2.0 - 1.0, texelFetch(uDepth, q, 0).r * 2.0 - 1.0, 1.0);
  vec4 before = uReprojection * ndc;
  return 0.5 * (ndc.xy - before.xy / before.w) * uShutter;
}

void main() {
  ivec2 size = textureSize(uImage, 0);
  vec2 fsize = vec2(size);
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec3 centre = texelFetch(uImage, p, 0).rgb;
  vec2 velocity = velocityAt(p, fsize);
  float pixels = length(velocity * fsize);
  if (pixels < 0.5) {
    oColor = vec4(centre, 1.0);
    return;
  }
  vec3 sum = centre;
  float count = 1.0;
  float tolerance = max(1.0, 0.25 * pixels);
  for (int i = 1; i <= STEPS; i++) {
    vec2 uv = (vec2(p) + 0.5) / fsize - velocity * float(i) / float(STEPS);
    if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0)))) break;
    ivec2 q = ivec2(uv * fsize);
    if (length((velocityAt(q, fsize) - velocity) * fsize) >= tolerance) continue;
    sum += texelFetch(uImage, q, 0).rgb;
    count += 1.0;
  }
  oColor = vec4(sum / count, 1.0);
}
