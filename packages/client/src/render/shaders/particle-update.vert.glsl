// One explicit Euler step of every particle by transform feedback (chapter 10, chapter 10, particle systems;
// WebGL2 writes the outputs into the other buffer, nothing is drawn): the GPU twin of
// render/particles/particle-step.ts, which is the reference the tests check. The motion constants come
// from render/particles/particle-kinds.ts as uniforms.
precision highp float;
layout(location = 0) in vec4 aPositionKind;
layout(location = 1) in vec4 aVelocitySeed;
layout(location = 2) in vec4 aAgeLife;
uniform float uDt;
uniform vec3 uEye;
uniform float uGround;
uniform float uRainCount;
uniform vec2 uWind;
uniform float uGravity;
// Per kind: gravity share, buoyancy, drag, growth; and the bounce.
uniform vec4 uMotion[5];
uniform float uBounce[5];
// The rain: the box's half width and height, the fall speed, a splash's seconds; a splash's and a drop's size.
uniform vec4 uRain;
uniform vec2 uRainSizes;
out vec4 vPositionKind;
out vec4 vVelocitySeed;
out vec4 vAgeLife;

const float kRain = 0.0;
const float kSplash = 4.0;

// The same integer hash as particle-hash.ts (uint arithmetic wraps modulo 2^32 in GLSL ES 3.00).
uint particleHash(uint x) {
  x ^= x >> 16u;
  x *= 0x7feb352du;
  x ^= x >> 15u;
  x *= 0x846ca68bu;
  x ^= x >> 16u;
  return x;
}

vec3 particleRandom3(float seed, float generation) {
  uint a = particleHash(uint(seed) ^ particleHash(uint(generation) + 0x9e3779b9u));
  uint b = particleHash(a);
  uint c = particleHash(b);
  return vec3(float(a & 0xffffffu), float(b & 0xffffffu), float(c & 0xffffffu)) / 16777216.0;
}

float wrapAround(float x, float centre, float half_) {
  return centre - half_ + mod(x - centre + half_, 2.0 * half_);
}

// A drop falling again from the top of the box around the eye (its next generation places it).
void placeDrop(float seed, float generation) {
  vec3 r = particleRandom3(seed, generation);
  vPositionKind = vec4(uEye.x + (r.x * 2.0 - 1.0) * uRain.x, uGround + uRain.y + r.z,
                       uEye.z + (r.y * 2.0 - 1.0) * uRain.x, kRain);
  vVelocitySeed = vec4(uWind.x, -uRain.z, uWind.y, seed);
  vAgeLife = vec4(0.0, 0.0, uRainSizes.y, generation);
}

void main() {
  vec3 p = aPositionKind.xyz;
  float kind = aPositionKind.w;
  vec3 v = aVelocitySeed.xyz;
  float seed = aVelocitySeed.w;
  float age = aAgeLife.x;
  float life = aAgeLife.y;
  float size = aAgeLife.z;
  float generation = aAgeLife.w;
  vPositionKind = aPositionKind;
  vVelocitySeed = aVelocitySeed;
  vAgeLife = aAgeLife;
  if (kind == kRain || kind == kSplash) {
    if (seed >= uRainCount) return;
    if (kind == kSplash) {
      age += uDt;
      size += uMotion[4].w * uDt;
      if (age >= uRain.w) {
        placeDrop(seed, generation + 1.0);
        return;
      }
    } else {
      p.x = wrapAround(p.x + v.x * uDt, uEye.x, uRain.x);
      p.y += v.y * uDt;
      p.z = wrapAround(p.z + v.z * uDt, uEye.z, uRain.x);
      if (p.y <= uGround) {
        p.y = uGround;
        kind = kSplash;
        age = 0.0;
        life = uRain.w;
        size = uRainSizes.x;
        v = vec3(0.0);
      }
    }
  } else if (age < life) {
    vec4 m = uMotion[int(kind + 0.5)];
    v.y += (m.y - m.x * uGravity) * uDt;
    v *= exp(-m.z * uDt);
    p += v * uDt;
    if (p.y < uGround) {
      p.y = uGround;
      v.y = -v.y * uBounce[int(kind + 0.5)];
    }
    age += uDt;
    size += m.w * uDt;
  }
  vPositionKind = vec4(p, kind);
  vVelocitySeed = vec4(v, seed);
  vAgeLife = vec4(age, life, size, generation);
}
