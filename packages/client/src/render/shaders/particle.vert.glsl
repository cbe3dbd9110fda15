// Every live particle as a quad, one instance each (chapter 10, particle systems: "billboards, or simply points or
// segments"): raindrops and sparks as segments along their velocity (a streak, the distance moved while
// the shutter is open), a splash flat on the ground, smoke and confetti as billboards facing the eye
// (§9.2 Billboarding, the spherical case for things "with no well-defined shape"). Lit by the sun and the
// sky as a rough scatterer (half the sun's irradiance, all the sky's); sparks glow on their own.
precision highp float;
#ifdef RAIN_DROPS
// The rain (render/particles/rain-drops.ts, the CPU reference): drop gl_InstanceID computed from the
// clock, no attributes. The clock as whole cycles and the seconds into the current one; the eye the box
// moves with; the wind; the box's half width and height, the fall speed, a splash's seconds; a drop's
// size, a splash's size and growth, the period of a cycle.
uniform vec2 uRainClock;
uniform vec3 uEye;
uniform vec2 uWind;
uniform vec4 uRain;
uniform vec4 uRainShape;
#else
layout(location = 0) in vec4 aPositionKind;
layout(location = 1) in vec4 aVelocitySeed;
layout(location = 2) in vec4 aAgeLife;
#endif
uniform mat4 uView;
uniform mat4 uProjection;
uniform vec2 uViewport;
uniform vec3 uSunIrradiance;
uniform vec3 uAmbient;
out vec2 vCorner;
out vec4 vColor;
out float vViewDepth;
flat out int vKind;

const float PI = 3.14159265;

vec3 confettiColour(float seed) {
  int i = int(mod(seed, 5.0));
  if (i == 0) return vec3(0.9, 0.1, 0.15);
  if (i == 1) return vec3(0.1, 0.45, 0.95);
  if (i == 2) return vec3(0.95, 0.8, 0.1);
  if (i == 3) return vec3(0.15, 0.8, 0.3);
  return vec3(0.9, 0.35, 0.8);
}

#ifdef RAIN_DROPS
// The same integer hash as particle-hash.ts (uint arithmetic wraps modulo 2^32 in GLSL ES 3.00).
uint particleHash(uint x) {
  x ^= x >> 16u;
  x *= 0x7feb352du;
  x ^= x >> 15u;
  x *= 0x846ca68bu;
  x ^= x >> 16u;
  return x;
}

vec3 particleRandom3(uint seed, uint generation) {
  uint a = particleHash(seed ^ particleHash(generation + 0x9e3779b9u));
  uint b = particleHash(a);
  uint c = particleHash(b);
  return vec3(float(a & 0xffffffu), float(b & 0xffffffu), float(c & 0xffffffu)) / 16777216.0;
}

float wrapRound(float x, float centre, float half_) {
  return centre - half_ + mod(x - centre + half_, 2.0 * half_);
}

// rainDropAt of rain-drops.ts: the drop's cycle shifted by its phase, its fall then its splash.
void rainDrop(uint index, out vec3 p, out int kind, out vec3 v, out float age, out float life, out float size) {
  float period = uRainShape.w;
  float fall = uRain.y / uRain.z;
  float local = uRainClock.y + float(particleHash(index ^ 0x5bd1e995u) & 0xffffffu) / 16777216.0 * period;
  float generation = uRainClock.x;
  if (local >= period) {
    local -= period;
    generation += 1.0;
  }
  vec3 r = particleRandom3(index, uint(generation));
  bool falling = local < fall;
  float drift = falling ? local : fall;
  float x = wrapRound(r.x * 2.0 * uRain.x + uWind.x * drift, uEye.x, uRain.x);
  float z = wrapRound(r.y * 2.0 * uRain.x + uWind.y * drift, uEye.z, uRain.x);
  if (falling) {
    p = vec3(x, uRain.y - uRain.z * local, z);
    kind = 0;
    v = vec3(uWind.x, -uRain.z, uWind.y);
    age = local;
    life = fall;
    size = uRainShape.x;
  } else {
    p = vec3(x, 0.0, z);
    kind = 4;
    v = vec3(0.0);
    age = local - fall;
    life = uRain.w;
    size = uRainShape.y + uRainShape.z * age;
  }
}
#endif

void hide() {
  gl_Position = vec4(2.0, 2.0, 2.0, 1.0);
  vKind = -1;
}

void main() {
  vec2 corner = vec2(float(gl_VertexID & 1), float((gl_VertexID >> 1) & 1)) * 2.0 - 1.0;
  vCorner = corner;
  vec3 p;
  int kind;
  vec3 v;
  float age;
  float life;
  float size;
#ifdef RAIN_DROPS
  rainDrop(uint(gl_InstanceID), p, kind, v, age, life, size);
  float seed = float(gl_InstanceID);
#else
  p = aPositionKind.xyz;
  kind = int(aPositionKind.w + 0.5);
  v = aVelocitySeed.xyz;
  float seed = aVelocitySeed.w;
  age = aAgeLife.x;
  life = aAgeLife.y;
  size = aAgeLife.z;
  // A dead effect particle (its slot waits for the emitters).
  if (age >= life) {
    hide();
    return;
  }
#endif
  vKind = kind;
  vec3 lit = (uAmbient + 0.5 * uSunIrradiance) / PI;
  vec4 eye;
  if (kind == 0 || kind == 2) {
    // A segment from where the particle is back along its motion, widened across the line of sight,
    // never thinner than a pixel (a thinner streak would flicker; it is made fainter instead).
    float shutter = kind == 0 ? 0.07 : 0.05;
    vec3 a = (uView * vec4(p, 1.0)).xyz;
    vec3 b = (uView * vec4(p - v * shutter, 1.0)).xyz;
    // A drop within a metre of the lens would fill the screen (and its tail could pass behind the eye).
    if (-a.z < 1.0 || -b.z < 0.5) {
      hide();
      return;
    }
    vec3 axis = b - a;
    vec3 side = cross(axis, a);
    side = length(side) > 1e-8 ? normalize(side) : vec3(1.0, 0.0, 0.0);
    float metresPerPixel = 2.0 * max(-a.z, 0.05) / (uProjection[1][1] * uViewport.y);
    float width = max(size, 0.9 * metresPerPixel);
    vec3 centre = corner.y < 0.0 ? a : b;
    eye = vec4(centre + side * corner.x * width, 1.0);
    float fade = size / width;
    if (kind == 0) vColor = vec4(vec3(0.7, 0.75, 0.8) * lit, 1.0) * 0.6 * fade;
    else {
      // Emissive and additive (alpha 0 under premultiplied blending), cooling as it ages.
      float heat = 1.0 - age / life;
      vColor = vec4(vec3(8.0, 3.5, 1.0) * heat * heat, 0.0);
    }
  } else if (kind == 4) {
    // The splash: a ring on the ground, growing while it lasts, a hair above the road.
    eye = uView * vec4(p + vec3(corner.x * size, 0.02, corner.y * size), 1.0);
    vColor = vec4(vec3(0.6, 0.65, 0.7) * lit, 1.0) * 0.5 * (1.0 - age / life);
  } else {
    vec3 centre = (uView * vec4(p, 1.0)).xyz;
    vec2 offset = corner * size;
    if (kind == 3) {
      // Confetti spins about the line of sight and flutters (its face turns edge-on and back).
      float angle = age * 6.0 + seed;
      offset = mat2(cos(angle), sin(angle), -sin(angle), cos(angle)) * vec2(offset.x, offset.y * cos(age * 9.0 + seed));
      vColor = vec4(confettiColour(seed) * lit, 1.0);
    } else {
      float t = age / life;
      vColor = vec4(vec3(0.75) * lit, 1.0) * 0.32 * (1.0 - t) * min(1.0, age * 8.0);
    }
    eye = vec4(centre + vec3(offset, 0.0), 1.0);
  }
  vViewDepth = -eye.z;
  gl_Position = uProjection * eye;
}
