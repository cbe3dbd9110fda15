import type { GLContext, Restorable } from '../../gl/context';
import type { Program } from '../../gl/program';
import { EffectEmitters } from './particle-emitters';
import type { ParticleInput } from './particle-input';
import {
  floatsPerParticle,
  gravity,
  kindMotion,
  maxEffectParticles,
  maxRainDrops,
  particleKind,
  rainBox,
  rainDrop,
} from './particle-kinds';
import { rainClock, rainPeriod } from './rain-drops';

/** The effect particles the GPU buffers hold (the rain needs none: rain-drops.ts). */
export const particleCapacity = maxEffectParticles;

/** The longest step (s): a longer frame is cut into steps of at most this. */
const maxStep = 1 / 30;
/** A jump of the clock longer than this (or backwards) starts the particles afresh (setTime, a seek). */
const maxGap = 5;
/** The most simulated time one frame moves the particles: a slow frame (SwiftShader) moves them less
 * than the clock instead of taking many steps. */
const maxFrameStep = 0.25;

/** The wind slanting the rain, m/s (the race format has none: a light breeze). */
export const rainWind: readonly [number, number] = [1.2, 0.5];

/** The GPU names of the three attributes (the update's inputs and, captured, its outputs). */
export const feedbackVaryings = ['vPositionKind', 'vVelocitySeed', 'vAgeLife'] as const;

/** The kinds' motion as the update shader's uniform arrays (the same every step). */
const motionUniform = kindMotion.flatMap((m) => [m.gravityScale, m.buoyancy, m.drag, m.growth]);
const bounceUniform = kindMotion.map((m) => m.bounce);
/** The rain's shape as the particle shader's uniforms (rain-drops.ts). */
const rainUniform = [rainBox.halfWidth, rainBox.height, rainDrop.fallSpeed, rainDrop.splashSeconds] as const;
const rainShapeUniform = [
  rainDrop.size,
  rainDrop.splashSize,
  kindMotion[particleKind.splash].growth,
  rainPeriod,
] as const;

/**
 * The particles on the GPU (chapter 10, particle systems). The rain is a function of the clock: one
 * instanced draw whose vertex shader computes every drop (rain-drops.ts), whatever their number. The
 * effects (smoke, sparks, confetti) are stepped: two buffers of `particleCapacity` particles used in
 * turn; each step is one draw of points with the rasterizer off whose vertex shader reads one buffer and
 * transform feedback writes the other, so thousands of particles cost the CPU one draw call. The CPU
 * only writes the particles the emitters give birth to, into their slots, before the step; while none
 * is alive the effects are neither stepped nor drawn.
 */
export class ParticleSystem implements Restorable {
  private readonly context: GLContext;
  private buffers: WebGLBuffer[] = [];
  private updateArrays: WebGLVertexArrayObject[] = [];
  private drawArrays: WebGLVertexArrayObject[] = [];
  private feedback!: WebGLTransformFeedback;
  /** Which buffer holds the particles now. */
  private current = 0;
  private lastTime: number | null = null;
  private emitters: EffectEmitters | null = null;
  private seed = -1;
  /** The buffer may hold particles the clock says are dead (their steps stopped early): cleared before
   * the next birth, so they do not come back. */
  private stale = false;
  private effectsAlive = false;
  /** Every effect slot dead, made once (what `clearEffects` writes). */
  private deadSlots: Float32Array | null = null;
  /** The clock of the frame, for the rain. */
  private time = 0;
  /** Raindrops falling now (the `rain` setting times the most). */
  rainCount = 0;
  /** Transform-feedback steps of the last frame (0 while paused or without effects). */
  stepsLastFrame = 0;

  constructor(context: GLContext) {
    this.context = context;
    this.restore();
    context.track(this);
  }

  restore(): void {
    const gl = this.context.gl;
    this.buffers = [0, 1].map(() => {
      const buffer = gl.createBuffer();
      gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
      gl.bufferData(gl.ARRAY_BUFFER, particleCapacity * floatsPerParticle * 4, gl.DYNAMIC_COPY);
      return buffer;
    });
    gl.bindBuffer(gl.ARRAY_BUFFER, null);
    this.updateArrays = this.buffers.map((buffer) => this.vertexArray(buffer, 0));
    this.drawArrays = this.buffers.map((buffer) => this.vertexArray(buffer, 1));
    this.feedback = gl.createTransformFeedback();
    // The contents are gone: the next frame starts afresh.
    this.lastTime = null;
  }

  /** Live particles at `time`: the raindrops (a drop and its splash are one) and the effects alive. */
  live(time: number): number {
    return this.rainCount + (this.emitters?.alive(time) ?? 0);
  }

  /**
   * Brings the particles to `input.time`: the emitters' newborn written into their slots, then as
   * many steps as the time since the last frame needs (none while no effect particle is alive).
   */
  advance(input: ParticleInput, update: Program): void {
    this.rainCount = Math.round(Math.min(1, Math.max(0, input.rain)) * maxRainDrops);
    this.time = input.time;
    if (!this.emitters || this.seed !== input.seed) {
      this.emitters = new EffectEmitters(input.seed);
      this.seed = input.seed;
      this.lastTime = null;
    }
    let dt = this.lastTime === null ? Number.NaN : input.time - this.lastTime;
    if (!(dt >= 0 && dt <= maxGap)) {
      this.stale = true;
      this.emitters.reset();
      dt = 0;
    }
    dt = Math.min(dt, maxFrameStep);
    this.lastTime = input.time;
    this.emitters.emit(input.cars, input.playerCarId, input.time, dt);
    this.effectsAlive = this.emitters.anyAlive(input.time);
    this.stepsLastFrame = 0;
    if (!this.effectsAlive) {
      this.emitters.takeBorn();
      this.stale = true;
      return;
    }
    if (this.stale) this.clearEffects();
    this.writeBorn();
    const steps = dt > 0 ? Math.ceil(dt / maxStep - 1e-9) : 0;
    this.stepsLastFrame = steps;
    for (let i = 0; i < steps; i++) this.step(dt / steps, update);
  }

  /** Sets the rain's clock and eye on the rain's program (in use); `eye` is the camera's world position. */
  setRainUniforms(program: Program, eye: readonly [number, number, number]): void {
    const clock = rainClock(this.time);
    program.setVec2('uRainClock', [clock.cycle, clock.seconds]);
    program.setVec3('uEye', eye);
    program.setVec2('uWind', rainWind);
    program.setVec4('uRain', rainUniform);
    program.setVec4('uRainShape', rainShapeUniform);
  }

  /** Draws the raindrops as instanced quads with the rain's program in use; the quads drawn. */
  drawRain(): number {
    if (this.rainCount === 0) return 0;
    const { gl, state } = this.context;
    state.bindVertexArray(null);
    gl.drawArraysInstanced(gl.TRIANGLE_STRIP, 0, 4, this.rainCount);
    state.counters.drawCalls++;
    state.counters.triangles += 2 * this.rainCount;
    return this.rainCount;
  }

  /** True when the effects have particles alive this frame (else `drawEffects` draws nothing). */
  get hasEffects(): boolean {
    return this.effectsAlive;
  }

  /** Draws every effect slot of the current buffer as instanced quads with the program in use. */
  drawEffects(): number {
    if (!this.effectsAlive) return 0;
    const { gl, state } = this.context;
    state.bindVertexArray(this.drawArrays[this.current]);
    gl.drawArraysInstanced(gl.TRIANGLE_STRIP, 0, 4, particleCapacity);
    state.counters.drawCalls++;
    state.counters.triangles += 2 * particleCapacity;
    state.bindVertexArray(null);
    return particleCapacity;
  }

  /** One transform-feedback step from the current buffer into the other. */
  private step(dt: number, program: Program): void {
    const { gl, state } = this.context;
    program.use();
    program.setFloat('uDt', dt);
    program.setFloat('uGround', 0);
    program.setFloat('uGravity', gravity);
    program.setFloatArray('uMotion', motionUniform, 4);
    program.setFloatArray('uBounce', bounceUniform, 1);
    const next = 1 - this.current;
    state.bindVertexArray(this.updateArrays[this.current]);
    gl.enable(gl.RASTERIZER_DISCARD);
    gl.bindTransformFeedback(gl.TRANSFORM_FEEDBACK, this.feedback);
    gl.bindBufferBase(gl.TRANSFORM_FEEDBACK_BUFFER, 0, this.buffers[next]);
    gl.beginTransformFeedback(gl.POINTS);
    gl.drawArrays(gl.POINTS, 0, particleCapacity);
    gl.endTransformFeedback();
    gl.bindBufferBase(gl.TRANSFORM_FEEDBACK_BUFFER, 0, null);
    gl.bindTransformFeedback(gl.TRANSFORM_FEEDBACK, null);
    gl.disable(gl.RASTERIZER_DISCARD);
    state.bindVertexArray(null);
    state.counters.drawCalls++;
    this.current = next;
  }

  /** Every effect slot of the current buffer dead (age 0 of a life of 0). */
  private clearEffects(): void {
    if (!this.deadSlots) {
      this.deadSlots = new Float32Array(particleCapacity * floatsPerParticle);
      for (let i = 0; i < particleCapacity; i++)
        this.deadSlots[i * floatsPerParticle + 3] = particleKind.smoke;
    }
    const data = this.deadSlots;
    const gl = this.context.gl;
    gl.bindBuffer(gl.ARRAY_BUFFER, this.buffers[this.current]);
    gl.bufferSubData(gl.ARRAY_BUFFER, 0, data);
    gl.bindBuffer(gl.ARRAY_BUFFER, null);
    this.stale = false;
  }

  /** The emitters' newborn into their slots of the current buffer, one write per run of slots. */
  private writeBorn(): void {
    const born = this.emitters!.takeBorn();
    if (born.length === 0) return;
    const gl = this.context.gl;
    gl.bindBuffer(gl.ARRAY_BUFFER, this.buffers[this.current]);
    let start = 0;
    while (start < born.length) {
      let end = start + 1;
      while (end < born.length && born[end].slot === born[end - 1].slot + 1) end++;
      const run = new Float32Array((end - start) * floatsPerParticle);
      for (let i = start; i < end; i++) run.set(born[i].data, (i - start) * floatsPerParticle);
      gl.bufferSubData(gl.ARRAY_BUFFER, born[start].slot * floatsPerParticle * 4, run);
      start = end;
    }
    gl.bindBuffer(gl.ARRAY_BUFFER, null);
  }

  /** The three vec4 attributes of a buffer; per vertex for the update, per instance (divisor 1) for drawing. */
  private vertexArray(buffer: WebGLBuffer, divisor: number): WebGLVertexArrayObject {
    const { gl, state } = this.context;
    const array = gl.createVertexArray();
    state.bindVertexArray(array);
    gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
    for (let i = 0; i < 3; i++) {
      gl.enableVertexAttribArray(i);
      gl.vertexAttribPointer(i, 4, gl.FLOAT, false, floatsPerParticle * 4, i * 16);
      gl.vertexAttribDivisor(i, divisor);
    }
    state.bindVertexArray(null);
    gl.bindBuffer(gl.ARRAY_BUFFER, null);
    return array;
  }
}
