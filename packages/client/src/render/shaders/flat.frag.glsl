// One colour per object (book clients 3.0–5.0); with DIRECTIONAL_LIGHT each face is shaded by a fixed
// light, either side lit alike, so the sides of buildings and cars read in perspective views.
precision highp float;
uniform vec3 uColor;
#ifdef DIRECTIONAL_LIGHT
uniform vec3 uLightDirection;
#endif
in vec3 vWorldPosition;
out vec4 oColor;
#include <face-normal>
void main() {
#ifdef DIRECTIONAL_LIGHT
  float diffuse = abs(dot(faceNormal(vWorldPosition), uLightDirection));
  float shade = 0.45 + 0.55 * diffuse;
#else
  float shade = 1.0;
#endif
  oColor = vec4(uColor * shade, 1.0);
}
