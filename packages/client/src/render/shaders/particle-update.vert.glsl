// One explicit Euler step of every effect particle by transform feedback (chapter 10, particle systems;
// WebGL2 writes the outputs into the other buffer, nothing is drawn): the GPU twin of
// render/particles/particle-step.ts, which is the reference the tests check. The motion constants come
// from render/particles/particle-kinds.ts as uniforms. The rain is not stepped: particle.vert.glsl
// computes each drop from the clock (RAIN_DROPS).
precision highp float;
layout(location = 0) in vec4 aPositionKind;
layout(location = 1) in vec4 aVelocitySeed;
layout(location = 2) in vec4 aAgeLife;
uniform float uDt;
uniform float uGround;
uniform float uGravity;
// Per kind: gravity share, buoyancy, drag, growth; and the bounce.
uniform vec4 uMotion[5];
uniform float uBounce[5];
out vec4 vPositionKind;
out vec4 vVelocitySeed;
out vec4 vAgeLife;

void main() {
  vec3 p = aPositionKind.xyz;
  float kind = aPositionKind.w;
  vec3 v = aVelocitySeed.xyz;
  float age = aAgeLife.x;
  float life = aAgeLife.y;
  float size = aAgeLife.z;
  if (age < life) {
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
  vVelocitySeed = vec4(v, aVelocitySeed.w);
  vAgeLife = vec4(age, life, size, aAgeLife.w);
}
