// The reflection models of book chapter 6, each f_r(ω_i, ω_r) · cos θ_i for a light from L seen from V
// (unit vectors, view space), selected by the BRDF define (render/lighting/brdf-models.ts lists the
// numbers). A surface's parameters come from its material: the diffuse colour is the base colour less
// what metal takes, the specular colour at normal incidence 0.08 · specular for dielectrics (0.5 → 4 %,
// η = 1.5) rising to the base colour for metals, and every model's sharpness from the roughness.
const float PI = 3.14159265358979;

struct Surface {
  vec3 albedo;
  float roughness;
  float metalness;
  float specular;
};

vec3 diffuseColor(Surface s) {
  return s.albedo * (1.0 - s.metalness);
}

vec3 specularColor(Surface s) {
  return mix(vec3(0.08 * s.specular), s.albedo, s.metalness);
}

// Phong's exponent n_s from the roughness (Beckmann's m = roughness², n_s = 2/m² − 2).
float shininess(float roughness) {
  float m = max(roughness * roughness, 0.03);
  return 2.0 / (m * m) - 2.0;
}

// The Beckmann distribution of micro-facet normals, normalised so ∫ D (N·H) dω = 1 (eq. 6.61 with π).
float beckmann(float NdotH, float m) {
  float c2 = NdotH * NdotH;
  float m2 = m * m;
  return exp((c2 - 1.0) / (c2 * m2)) / (PI * m2 * c2 * c2);
}

// Schlick's approximation of Fresnel (eq. 6.66 with its lost "+": F = ρ + (1 − ρ)(1 − cos)⁵), with the
// cosine between V and H, which the micro-facet seen is lit by (the book writes N·L).
vec3 schlick(vec3 F0, float cosine) {
  return F0 + (1.0 - F0) * pow(1.0 - cosine, 5.0);
}

// Masking and shadowing (eqs. 6.62–6.64), both with their factor 2 (the print drops it from 6.63).
float geometricTerm(float NdotH, float NdotV, float NdotL, float VdotH) {
  return min(1.0, min(2.0 * NdotH * NdotV / VdotH, 2.0 * NdotH * NdotL / VdotH));
}

vec3 reflectedTimesCosine(vec3 N, vec3 V, vec3 L, Surface s) {
  float NdotL = dot(N, L);
  if (NdotL <= 0.0) return vec3(0.0);
  float NdotV = max(dot(N, V), 1e-4);
#if BRDF == 0
  // Lambert: f_r = ρ/π (eq. 6.19).
  return diffuseColor(s) / PI * NdotL;
#elif BRDF == 1
  // Phong, normalised so it keeps energy (the diffuse part keeps what the lobe does not take): the lobe
  // around the mirror direction R = 2N(N·L) − L (6.6).
  vec3 R = 2.0 * NdotL * N - L;
  float n = shininess(s.roughness);
  float lobe = (n + 2.0) / (2.0 * PI) * pow(max(dot(R, V), 0.0), n);
  return (diffuseColor(s) * (1.0 - specularColor(s)) / PI + specularColor(s) * lobe) * NdotL;
#elif BRDF == 2
  // Blinn-Phong: the lobe around the normal of the half vector H.
  vec3 H = normalize(L + V);
  float n = shininess(s.roughness);
  float lobe = (n + 8.0) / (8.0 * PI) * pow(max(dot(N, H), 0.0), n);
  return (diffuseColor(s) * (1.0 - specularColor(s)) / PI + specularColor(s) * lobe) * NdotL;
#elif BRDF == 3
  // Cook–Torrance: D F G / (4 (N·L)(N·V)) (eq. 6.60 divides by (N·L)(N·V) alone; the 4 goes with a D
  // normalised over the hemisphere), over a diffuse base that gets what Fresnel does not reflect.
  vec3 H = normalize(L + V);
  float NdotH = max(dot(N, H), 1e-4);
  float VdotH = max(dot(V, H), 1e-4);
  float m = max(s.roughness * s.roughness, 0.03);
  vec3 F = schlick(specularColor(s), VdotH);
  float D = beckmann(NdotH, m);
  float G = geometricTerm(NdotH, NdotV, NdotL, VdotH);
  vec3 specular = D * G * F / (4.0 * NdotL * NdotV);
  return ((1.0 - F) * diffuseColor(s) / PI + specular) * NdotL;
#elif BRDF == 4
  // Oren–Nayar (qualitative model), σ = the roughness in radians: brighter towards the light (back
  // scattering), and it depends on the azimuth between L and V.
  float sigma2 = s.roughness * s.roughness;
  float A = 1.0 - 0.5 * sigma2 / (sigma2 + 0.33);
  float B = 0.45 * sigma2 / (sigma2 + 0.09);
  vec3 Lt = L - N * NdotL;
  vec3 Vt = V - N * NdotV;
  float lengths = length(Lt) * length(Vt);
  float cosPhi = lengths > 1e-6 ? max(0.0, dot(Lt, Vt) / lengths) : 0.0;
  float thetaI = acos(clamp(NdotL, 0.0, 1.0));
  float thetaR = acos(clamp(NdotV, 0.0, 1.0));
  float alpha = max(thetaI, thetaR);
  float beta = min(thetaI, thetaR);
  return diffuseColor(s) / PI * (A + B * cosPhi * sin(alpha) * tan(beta)) * NdotL;
#else
  // Minnaert (eq. 6.72 without the print's extra N·L): (N·L)^K (N·V)^(K−1), K = 1 − roughness/2 (velvet
  // brightens at grazing views); K = 1 is Lambert.
  float K = 1.0 - 0.5 * s.roughness;
  return diffuseColor(s) / PI * pow(NdotL, K) * pow(NdotV, K - 1.0);
#endif
}
