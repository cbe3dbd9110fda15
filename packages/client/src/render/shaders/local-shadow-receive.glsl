// The lighting pass's half of the headlights' and street lamps' shadow maps (8.2 Shadow Mapping, for a
// spotlight and for a point light): appended to the lit fragment shader when `headlightShadows` or
// `lampShadows` is on (lighting.glsl calls spotVisibility for a spotlight and lampVisibility for a lamp
// chosen this frame). Both atlases hold depth textures compared in hardware (sampler2DShadow, linear: the
// four nearest tests filtered). Defines: LOCAL_SHADOWS, MAX_SPOT_SHADOWS, MAX_LAMP_SHADOWS.
uniform highp sampler2DShadow uSpotShadowAtlas;
uniform highp sampler2DShadow uLampShadowAtlas;
// Spotlight i's map: view space → its light camera's [0, 1]³; the atlas's tiles are SPOT_COLUMNS wide.
uniform mat4 uSpotShadowMatrix[MAX_SPOT_SHADOWS];
// Per spotlight with a map: x the tangent of its half angle (a texel's size per metre of distance).
uniform vec4 uSpotShadowShape[MAX_SPOT_SHADOWS];
uniform int uSpotShadowCount;
uniform vec2 uSpotAtlasTiles;
// Per chosen lamp: its position in view space and, in w, its index among the point lights; its near and
// far planes in uLampShadowRange.
uniform vec4 uLampShadow[MAX_LAMP_SHADOWS];
uniform vec2 uLampShadowRange[MAX_LAMP_SHADOWS];
uniform int uLampShadowCount;
uniform vec2 uLampAtlasTiles;
// View space → world (the cube's faces are the world's axes), and world → each face's eye space.
uniform mat4 uLocalWorldFromView;
uniform mat4 uLampFaceRotation[6];
// Texels per side of a spotlight's map and of a lamp's face; the receiver's offset along its normal in
// texels of the map at its distance (the normal-offset remedy of the sun's maps, 8.4.1).
uniform vec2 uLocalTexels;
const float localNormalOffset = 1.5;

// One hardware-filtered test in tile `tile` (column, row) of an atlas of `tiles` tiles, `uv` in the tile,
// kept half a texel inside it so the filter never reads the neighbour.
float atlasTest(highp sampler2DShadow atlas, vec2 tiles, vec2 tile, vec2 uv, float depth, float texels) {
  vec2 inside = clamp(uv, vec2(0.5 / texels), vec2(1.0 - 0.5 / texels));
  return texture(atlas, vec3((tile + inside) / tiles, depth));
}

// How much of spotlight i reaches P (1 outside its map: beyond the cone it covers the light is too faint).
float spotVisibility(int i, vec3 P, vec3 N) {
  if (i >= uSpotShadowCount) return 1.0;
  vec3 toLight = uSpotPosition[i].xyz - P;
  float texel = 2.0 * length(toLight) * uSpotShadowShape[i].x / uLocalTexels.x;
  vec4 s = uSpotShadowMatrix[i] * vec4(P + N * localNormalOffset * texel, 1.0);
  vec3 coord = s.xyz / s.w;
  if (s.w <= 0.0 || any(lessThan(coord, vec3(0.0))) || any(greaterThan(coord, vec3(1.0)))) return 1.0;
  float column = mod(float(i), uSpotAtlasTiles.x);
  float row = floor(float(i) / uSpotAtlasTiles.x);
  return atlasTest(uSpotShadowAtlas, uSpotAtlasTiles, vec2(column, row), coord.xy, coord.z, uLocalTexels.x);
}

// How much of point light `light` reaches P: 1 unless it is a lamp with a cube map this frame. The face
// is the one of the direction's major axis (as GL's cube-map lookup picks it); its depth is the
// perspective depth of the face's camera, 90° wide.
float lampVisibility(int light, vec3 P, vec3 N) {
  for (int k = 0; k < MAX_LAMP_SHADOWS; k++) {
    if (k >= uLampShadowCount) break;
    if (int(uLampShadow[k].w) != light) continue;
    vec3 fromLamp = P - uLampShadow[k].xyz;
    float texel = 2.0 * length(fromLamp) / uLocalTexels.y;
    vec3 d = mat3(uLocalWorldFromView) * (fromLamp + N * localNormalOffset * texel);
    vec3 a = abs(d);
    int face = a.x >= a.y && a.x >= a.z ? (d.x > 0.0 ? 0 : 1) : a.y >= a.z ? (d.y > 0.0 ? 2 : 3) : (d.z > 0.0 ? 4 : 5);
    // Above the light (which lights only below it: never asked): the +y face is not drawn.
    if (face == 2) return 1.0;
    vec3 e = mat3(uLampFaceRotation[face]) * d;
    float n = uLampShadowRange[k].x;
    float f = uLampShadowRange[k].y;
    float z = -e.z;
    if (z >= f) return 1.0;
    // gl-matrix's perspective: clip z = (f + n)/(n − f) · e.z + 2fn/(n − f), clip w = −e.z.
    float ndcZ = ((f + n) / (n - f) * e.z + 2.0 * f * n / (n - f)) / z;
    vec2 uv = 0.5 * e.xy / z + 0.5;
    return atlasTest(uLampShadowAtlas, uLampAtlasTiles, vec2(float(face), float(k)), uv, 0.5 * ndcZ + 0.5, uLocalTexels.y);
  }
  return 1.0;
}
