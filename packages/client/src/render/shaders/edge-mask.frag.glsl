// Edges (book chapter 10, "Edge detection" and "Upgrade: toon shading", client 10.1) from the scene's
// depth and view-space normal (the normal buffer the book's exercise 10.5.2 #4(b) asks for) instead of
// its colours: 1 where either jumps, 0 elsewhere. The Sobel (10.17) or, with PREWITT, the Prewitt (10.16)
// masks give Δx and Δy; E = √(Δx² + Δy²) is divided by the mask's gain (4 or 3) so it equals the step's
// contrast whatever the mask (render/post/edge-kernels.ts; the book thresholds the raw Sobel at 0.12).
// Depth is compared relatively, Δz / z, with the step a plane seen at this angle makes anyway across
// the mask (2 δ tan θ, δ a pixel's angle, θ between the view ray and the normal) allowed: the ground
// seen at a grazing angle is no edge.
precision highp float;
uniform sampler2D uDepth;
uniform sampler2D uNormals;
uniform mat4 uInverseProjection;
uniform float uPixelAngle;
out vec4 oMask;
#include <linear-depth>

#ifdef PREWITT
const float kDx[9] = float[9](-1.0, 0.0, 1.0, -1.0, 0.0, 1.0, -1.0, 0.0, 1.0);
const float kDy[9] = float[9](1.0, 1.0, 1.0, 0.0, 0.0, 0.0, -1.0, -1.0, -1.0);
const float kGain = 3.0;
#else
const float kDx[9] = float[9](1.0, 0.0, -1.0, 2.0, 0.0, -2.0, 1.0, 0.0, -1.0);
const float kDy[9] = float[9](-1.0, -2.0, -1.0, 0.0, 0.0, 0.0, 1.0, 2.0, 1.0);
const float kGain = 4.0;
#endif
// A normal turning by more than about 29° (|n₁ − n₂| = 2 sin(θ/2) > 0.5) is an edge.
const float kNormalThreshold = 0.5;
// A relative depth step this much above a plane's own is an edge.
const float kDepthThreshold = 0.05;

void main() {
  ivec2 size = textureSize(uDepth, 0);
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec2 fsize = vec2(size);
  float dzx = 0.0;
  float dzy = 0.0;
  vec3 dnx = vec3(0.0);
  vec3 dny = vec3(0.0);
  for (int j = -1; j <= 1; j++)
    for (int i = -1; i <= 1; i++) {
      // The masks' rows run top to bottom: row j + 1 is j pixels below (y grows upward in GL).
      ivec2 q = clamp(p + ivec2(i, -j), ivec2(0), size - 1);
      int k = (j + 1) * 3 + (i + 1);
      float z = eyeDistance(uInverseProjection, (vec2(q) + 0.5) / fsize, texelFetch(uDepth, q, 0).r);
      vec3 n = texelFetch(uNormals, q, 0).xyz;
      dzx += kDx[k] * z;
      dzy += kDy[k] * z;
      dnx += kDx[k] * n;
      dny += kDy[k] * n;
    }
  vec2 uv = (vec2(p) + 0.5) / fsize;
  float windowDepth = texelFetch(uDepth, p, 0).r;
  vec4 eye = uInverseProjection * vec4(uv * 2.0 - 1.0, windowDepth * 2.0 - 1.0, 1.0);
  vec3 P = eye.xyz / eye.w;
  float z = max(-P.z, 1e-4);
  vec4 normal = texelFetch(uNormals, p, 0);
  // Where nothing was drawn (the sky) there is no slope to allow for.
  float c = normal.w > 0.5 ? abs(dot(normal.xyz, normalize(-P))) : 1.0;
  float tanTheta = sqrt(max(1.0 - c * c, 0.0)) / max(c, 0.05);
  float depthEdge = sqrt(dzx * dzx + dzy * dzy) / kGain / z;
  float normalEdge = sqrt(dot(dnx, dnx) + dot(dny, dny)) / kGain;
  bool edge = depthEdge > kDepthThreshold + 3.0 * uPixelAngle * tanTheta || normalEdge > kNormalThreshold;
  oMask = vec4(edge ? 1.0 : 0.0, 0.0, 0.0, 1.0);
}
