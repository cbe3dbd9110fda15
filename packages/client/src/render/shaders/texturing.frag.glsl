// Chapter 7's surface hooks of the lit scene (lit.frag's <surface-hooks>, pasted in by the textured lit
// pass, so none of it is in the start bundle). Every item of the textured frame runs them: uTextured is
// off for those without textures (trees, lamps, cars).
uniform bool uTextured;
uniform bool uHasNormalMap;
// The book's object-space normal map (7.8.2.1, Listing 7.10 of 7.8.3): the map's normal is the street's own,
// in its object frame (the world's: the road's model matrix is the identity), turned into view space.
uniform bool uObjectSpaceNormals;
uniform mat3 uViewRotation;
uniform bool uHasEmissiveMap;
// Chapter 10's exercise: the normal map's alpha is the AO baked from the street's height (`occlusionMap`).
uniform bool uHasOcclusionMap;
uniform sampler2D uAlbedoMap;
uniform sampler2D uNormalMap;
uniform sampler2D uEmissiveMap;
// Texels of the albedo map's level 0, for the mip-level view.
uniform vec2 uAlbedoSize;
uniform vec3 uEmissiveStrength;
#ifdef AFFINE
in vec3 vUvW;
#else
in vec2 vUv;
#endif
in vec4 vViewTangent;
#ifdef DETAIL_NOISE
// The ground's detail noise (book 7.10 3D Textures and Their Use, the chapter's exercise): a tileable 3D noise sampled
// at the point's position in space (a solid texture) at two scales that are not multiples of the grass's
// 8 m tile, so the tile's repeats no longer line up (texturing/detail-noise.ts).
uniform highp sampler3D uDetailNoise;
in vec3 vDetailPosition;
float detailNoise() {
  float coarse = texture(uDetailNoise, vDetailPosition / 37.0).r;
  float fine = texture(uDetailNoise, vDetailPosition.zyx / 11.3).r;
  return 0.7 * coarse + 0.3 * fine;
}
#endif

// The texture coordinates at this fragment. AFFINE (book 7.4 Perspective Correct Interpolation, as a
// switch): GLSL ES 3.00 has no `noperspective`, so the vertex shader wrote (uv·w, w) and the hardware's
// hyperbolic interpolation of both, divided here, leaves uv interpolated linearly on the screen.
vec2 surfaceUv() {
#ifdef AFFINE
  return vUvW.xy / vUvW.z;
#else
  return vUv;
#endif
}

#ifdef RELIEF
// Chapter 9's relief mapping (ray-traced impostors, Figure 9.12), on the items whose material names a
// relief map (uHasRelief): the map is bound as the normal map and holds the height in alpha, h = 1 the
// polygon and h = 0 uReliefDepth metres below it; uReliefTile is the metres one texture unit spans along
// u and v. texture/relief-march.ts is the CPU reference of reliefUv, step for step.
uniform bool uHasRelief;
uniform float uReliefDepth;
uniform vec2 uReliefTile;

// The relief map's alpha back to h (scripts/assets/textures/canvas.ts's reliefAlpha: 128 + 127 h).
float reliefHeight(vec2 uv, vec2 dx, vec2 dy) {
  return clamp((textureGrad(uNormalMap, uv, dx, dy).a * 255.0 - 128.0) / 127.0, 0.0, 1.0);
}

// The texture coordinates the relief shows at uv, for toEye (the unit direction to the eye in the tangent
// frame: x along u, y along v, z out of the surface). RELIEF_PARALLAX: parallax mapping with offset
// limiting (the shift by the depth read at uv, not divided by the cosine, so it stays bounded at grazing
// angles). RELIEF_POM: parallax occlusion mapping, the view ray marched down in equal steps of depth (more
// as it flattens) until it is under the height field, then the crossing refined by halving the last step.
// The gradients are taken once, outside the loop, where they are defined.
vec2 reliefUv(vec2 uv, vec3 toEye) {
  vec2 dx = dFdx(uv);
  vec2 dy = dFdy(uv);
#ifdef RELIEF_PARALLAX
  float below = 1.0 - reliefHeight(uv, dx, dy);
  return uv - toEye.xy * uReliefDepth * below / uReliefTile;
#else
  // Texture units the ray moves per unit of depth fraction (0 at the surface, 1 at the bottom).
  vec2 across = -toEye.xy / max(toEye.z, 0.08) * uReliefDepth / uReliefTile;
  // relief-march.ts's reliefMarch: 8 steps along the normal to 32 at grazing incidence, 6 halvings.
  int steps = int(floor(32.0 + (8.0 - 32.0) * abs(toEye.z) + 0.5));
  float stepSize = 1.0 / float(steps);
  float d = 0.0;
  for (int i = 0; i < 32; i++) {
    if (i >= steps || d >= 1.0 - reliefHeight(uv + across * d, dx, dy)) break;
    d += stepSize;
  }
  d = min(d, 1.0);
  float above = max(0.0, d - stepSize);
  float under = d;
  if (d > 0.0) {
    for (int i = 0; i < 6; i++) {
      float middle = 0.5 * (above + under);
      if (middle >= 1.0 - reliefHeight(uv + across * middle, dx, dy)) under = middle;
      else above = middle;
    }
  }
  return uv + across * under;
#endif
}

// The view direction in the surface's tangent frame (the same frame as normalMapped's).
vec3 tangentToEye(vec3 N) {
  vec3 T = vViewTangent.xyz - N * dot(N, vViewTangent.xyz);
  float l = length(T);
  if (l < 1e-6) return vec3(0.0, 0.0, 1.0);
  T /= l;
  vec3 B = cross(N, T) * (vViewTangent.w < 0.0 ? -1.0 : 1.0);
  vec3 V = normalize(-vViewPosition);
  return vec3(dot(V, T), dot(V, B), dot(V, N));
}
#endif

// The texture coordinates this fragment shows: the surface's, or with relief mapping where the view ray
// meets the height field (set by surfaceHook, read again by finishHook for the night map).
vec2 shownUv;

// The normal with the tangent-space normal map applied (book 7.8.4 Tangent Space Normal Mapping, tangents from
// @nvmc/scene): the map's (r, g, b) mapped from [0, 1] to [-1, 1] in the frame (T, B, N), T made
// perpendicular to the interpolated N (Gram-Schmidt) and B = N × T times the handedness.
vec3 normalMapped(vec3 N, vec2 uv) {
  vec3 T = vViewTangent.xyz - N * dot(N, vViewTangent.xyz);
  float l = length(T);
  if (l < 1e-6) return N;
  T /= l;
  vec3 B = cross(N, T) * (vViewTangent.w < 0.0 ? -1.0 : 1.0);
  vec3 n = texture(uNormalMap, uv).xyz * 2.0 - 1.0;
  return normalize(T * n.x + B * n.y + N * n.z);
}

// Book 7.8.3 (Listing 7.10): the street lies in the xz plane, so the map's blue "up" is the world's y:
// N = (n.x, n.z, n.y). It ignores the road's own slope and banking (the book's street is flat).
vec3 objectSpaceNormal(vec2 uv) {
  vec3 n = texture(uNormalMap, uv).xyz * 2.0 - 1.0;
  return normalize(uViewRotation * vec3(n.x, n.z, n.y));
}

// Book Figure 7.9's false-colour mip levels: the level L = log2 rho, rho the texels a pixel covers along
// its longer screen axis (from the derivatives of uv), coloured 0 red, 1 yellow, 2 green, 3 cyan, 4 blue,
// 5 magenta, and on; fractional levels blend between neighbours.
vec3 mipLevelColour(vec2 uv) {
  vec2 texels = uv * uAlbedoSize;
  float rho = max(length(dFdx(texels)), length(dFdy(texels)));
  float level = clamp(log2(max(rho, 1e-6)), 0.0, 8.0);
  const vec3 colours[7] = vec3[7](
    vec3(1, 0, 0), vec3(1, 1, 0), vec3(0, 1, 0), vec3(0, 1, 1), vec3(0, 0, 1), vec3(1, 0, 1), vec3(1, 1, 1));
  int i = int(floor(level));
  return mix(colours[min(i, 6)], colours[min(i + 1, 6)], fract(level));
}

// Before lighting: the albedo map's colour as the base colour (or the mip level's false colour), the
// normal map applied.
void surfaceHook(inout vec3 baseColor, inout vec3 N) {
  if (!uTextured) return;
  vec2 uv = surfaceUv();
#ifdef RELIEF
  if (uHasRelief) uv = reliefUv(uv, tangentToEye(N));
#endif
  shownUv = uv;
  baseColor = texture(uAlbedoMap, uv).rgb;
#ifdef DETAIL_NOISE
  // Brighter and darker patches round the tile's own colour (the noise's mean is about 1/2).
  baseColor *= 0.5 + detailNoise();
#endif
#ifdef MIP_LEVELS
  baseColor = mipLevelColour(uv) * (0.35 + 0.65 * dot(baseColor, vec3(0.3, 0.59, 0.11)));
#endif
#ifndef FLAT
  if (uHasNormalMap) N = uObjectSpaceNormals ? objectSpaceNormal(uv) : normalMapped(N, uv);
#endif
#ifndef GOURAUD
  if (uHasOcclusionMap) surfaceOcclusion = texture(uNormalMap, uv).a;
#endif
}

// After lighting: a surface lit per vertex (GOURAUD, lit white) modulated by its albedo; the night map's
// lit windows added to the emission.
void finishHook(inout vec3 radiance, inout vec3 emission) {
  if (!uTextured) return;
#ifdef GOURAUD
  vec2 uv = surfaceUv();
#else
  vec2 uv = shownUv;
#endif
#ifdef GOURAUD
  vec3 albedo = texture(uAlbedoMap, uv).rgb;
#ifdef MIP_LEVELS
  albedo = mipLevelColour(uv);
#endif
  radiance *= albedo;
#endif
  if (uHasEmissiveMap) emission += texture(uEmissiveMap, uv).rgb * uEmissiveStrength;
}
