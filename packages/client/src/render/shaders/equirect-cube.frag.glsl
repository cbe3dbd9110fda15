// One face of an HDR sky's cube map from its equirectangular panorama (chapter 7's skybox, 7.7.3, from a
// photograph): the texel's direction (GL's cube faces, cube-face-direction.glsl) to the panorama's
// u = 1/2 + atan(x, -z)/2pi, v = acos(y)/pi (render/sky/equirect.ts). The panorama's row 0 is the
// zenith and is uploaded first, so the texture's t is v.
precision highp float;
uniform sampler2D uPanorama;
uniform int uFace;
in vec2 vUv;
out vec4 oColor;
const float PI = 3.14159265358979;

#include <cube-face-direction>

void main() {
  vec3 d = normalize(cubeFaceDirection(uFace, vUv));
  vec2 uv = vec2(0.5 + atan(d.x, -d.z) / (2.0 * PI), acos(clamp(d.y, -1.0, 1.0)) / PI);
  oColor = vec4(textureLod(uPanorama, uv, 0.0).rgb, 1.0);
}
