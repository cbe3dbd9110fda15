// One face of one mip level of the pre-filtered specular cube map (image-based lighting, beyond the book
// 7.7.4: Karis's split sum, render/ibl/split-sum.ts): each texel holds the environment seen through GGX's
// lobe for the level's roughness, with the normal and the view both along the texel's direction, from
// uSamples half vectors of the Hammersley set, each weighted by n·l.
precision highp float;
uniform samplerCube uEnvironment;
uniform int uFace;
uniform float uRoughness;
uniform int uSamples;
in vec2 vUv;
out vec4 oColor;
const float PI = 3.14159265358979;

#include <cube-face-direction>

vec2 hammersley(uint i, uint n) {
  uint bits = i;
  bits = (bits << 16u) | (bits >> 16u);
  bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
  bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
  bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
  bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
  return vec2(float(i) / float(n), float(bits) * 2.3283064365386963e-10);
}

void main() {
  vec3 N = normalize(cubeFaceDirection(uFace, vUv));
  vec3 up = abs(N.y) < 0.999 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
  vec3 tangent = normalize(cross(up, N));
  vec3 bitangent = cross(N, tangent);
  float alpha = uRoughness * uRoughness;
  vec3 sum = vec3(0.0);
  float weight = 0.0;
  uint n = uint(uSamples);
  for (uint i = 0u; i < n; i++) {
    vec2 u = hammersley(i, n);
    float phi = 2.0 * PI * u.x;
    float cosH = sqrt((1.0 - u.y) / (1.0 + (alpha * alpha - 1.0) * u.y));
    float sinH = sqrt(1.0 - cosH * cosH);
    vec3 H = tangent * (sinH * cos(phi)) + bitangent * (sinH * sin(phi)) + N * cosH;
    vec3 L = 2.0 * dot(N, H) * H - N;
    float NdotL = dot(N, L);
    if (NdotL <= 0.0) continue;
    sum += texture(uEnvironment, L).rgb * NdotL;
    weight += NdotL;
  }
  oColor = vec4(sum / max(weight, 1e-6), 1.0);
}
