// The race's area lights as true rectangles (beyond the book, which samples each by a 3 × 2 grid of point
// lights, chapter 6 "area lights"): linearly transformed cosines (Heitz, Dupuy, Hill and Neubelt 2016).
// The integral of eq. 6.48 over the rectangle becomes the cosine integral of a polygon — Lambert's form
// factor, exact for the diffuse part — and the glossy lobe the same integral over the rectangle pushed
// through the table's M⁻¹ (fitted to our Cook–Torrance lobe, scripts/assets/make-ltc-table.ts). The CPU
// form, kept side by side with this one, is @nvmc/scene's area-light/ltc-evaluate.ts.
uniform vec3 uAreaCorners[4 * MAX_AREA_LIGHTS];
// The emitting side's unit normal and the light's range (view space).
uniform vec4 uAreaSide[MAX_AREA_LIGHTS];
uniform vec3 uAreaRadiance[MAX_AREA_LIGHTS];
uniform int uAreaCount;
// 2·size × size texels: row j (view angle), columns 2i (M⁻¹'s a, b, c, d) and 2i + 1 (the lobe's n, f).
uniform highp sampler2D uLtcTable;
uniform int uLtcSize;

// One edge's θ · n_z, with θ from atan(|a × b|, a · b): accurate where acos of a dot near 1 is not.
float ltcEdge(vec3 a, vec3 b) {
  vec3 c = cross(a, b);
  float s = length(c);
  if (s < 1e-7) return 0.0;
  return atan(s, dot(a, b)) / s * c.z;
}

// ∫ cos θ / π dω over the quadrilateral q (relative to the point, normal +z) cut to z ≥ 0.
float polygonCosine(vec3 q[4]) {
  vec3 p[5];
  int n = 0;
  for (int i = 0; i < 4; i++) {
    vec3 a = q[i];
    vec3 b = q[(i + 1) % 4];
    if (a.z >= 0.0) p[n++] = a;
    if ((a.z >= 0.0) != (b.z >= 0.0)) p[n++] = vec3(mix(a.xy, b.xy, a.z / (a.z - b.z)), 0.0);
  }
  if (n < 3) return 0.0;
  float sum = 0.0;
  for (int i = 0; i < n; i++) sum += ltcEdge(normalize(p[i]), normalize(p[(i + 1) % n]));
  return abs(sum) / (2.0 * PI);
}

vec4 ltcTexel(ivec2 cell, int k) {
  return texelFetch(uLtcTable, ivec2(2 * cell.x + k, cell.y), 0);
}

// The table at (roughness, √(1 − cos θ_v)), bilinear between the cells' centres (no float filtering needed).
void ltcLookup(float roughness, float cosTheta, out vec4 inverse, out vec4 lobe) {
  float c = clamp(cosTheta, 0.02, 1.0);
  vec2 at = vec2(clamp(roughness, 0.0, 1.0), sqrt(1.0 - c)) * float(uLtcSize - 1);
  ivec2 c0 = min(ivec2(floor(at)), ivec2(uLtcSize - 2));
  vec2 f = at - vec2(c0);
  ivec2 dx = ivec2(1, 0);
  ivec2 dy = ivec2(0, 1);
  for (int k = 0; k < 2; k++) {
    vec4 v = mix(mix(ltcTexel(c0, k), ltcTexel(c0 + dx, k), f.x),
      mix(ltcTexel(c0 + dy, k), ltcTexel(c0 + dx + dy, k), f.x), f.y);
    if (k == 0) inverse = v;
    else lobe = v;
  }
}

vec3 areaLight(int i, vec3 P, vec3 N, vec3 V, Surface s) {
  vec4 side = uAreaSide[i];
  vec3 c0 = uAreaCorners[4 * i];
  // One-sided: only what is in front of the emitting side.
  if (dot(P - c0, side.xyz) <= 0.0) return vec3(0.0);
  vec3 centre = 0.25 * (c0 + uAreaCorners[4 * i + 1] + uAreaCorners[4 * i + 2] + uAreaCorners[4 * i + 3]);
  float x = length(centre - P) / side.w;
  if (x >= 1.0) return vec3(0.0);
  float fade = clamp(1.0 - x * x * x * x, 0.0, 1.0);
  // The shading frame: N up, V in the xz plane.
  vec3 t = V - N * dot(N, V);
  if (length(t) < 1e-6) t = abs(N.x) < 0.9 ? cross(N, vec3(1.0, 0.0, 0.0)) : cross(N, vec3(0.0, 1.0, 0.0));
  vec3 tx = normalize(t);
  mat3 toFrame = transpose(mat3(tx, cross(N, tx), N));
  vec3 q[4];
  for (int k = 0; k < 4; k++) q[k] = toFrame * (uAreaCorners[4 * i + k] - P);
  vec3 reflected = diffuseColor(s) * polygonCosine(q);
#if BRDF == 1 || BRDF == 2 || BRDF == 3
  float NdotV = max(dot(N, V), 1e-4);
  vec4 inverse;
  vec4 lobe;
  ltcLookup(s.roughness, NdotV, inverse, lobe);
  mat3 Minv = mat3(vec3(inverse.x, 0.0, inverse.z), vec3(0.0, 1.0, 0.0), vec3(inverse.y, 0.0, inverse.w));
  for (int k = 0; k < 4; k++) q[k] = Minv * q[k];
  vec3 F0 = specularColor(s);
  // What Fresnel reflects at the eye's angle does not enter the diffuse base.
  reflected = (1.0 - schlick(F0, NdotV)) * reflected + (F0 * (lobe.x - lobe.y) + lobe.y) * polygonCosine(q);
#endif
  return uAreaRadiance[i] * fade * fade * reflected;
}
