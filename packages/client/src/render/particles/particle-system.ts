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
import { placeDrop } from './particle-step';

/** Every particle: the raindrops first, then the ring of the effects. */
export const particleCapacity = maxRainDrops + maxEffectParticles;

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

/**
 * The particles on the GPU (chapter 10, chapter 10, particle systems): two buffers of `particleCapacity` particles used in turn;
 * each step is one draw of points with the rasterizer off whose vertex shader reads one buffer and
 * transform feedback writes the other, so thousands of particles cost the CPU one draw call. The CPU
 * only writes the particles the emitters give birth to, into their slots, before the step.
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
  /** Raindrops falling now (the `rain` setting times the most). */
  rainCount = 0;
  /** Transform-feedback steps of the last frame (0 while paused). */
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
   * many steps as the time since the last frame needs. `eye` is the camera's world position.
   */
  advance(input: ParticleInput, eye: readonly [number, number, number], update: Program): void {
    this.rainCount = Math.round(Math.min(1, Math.max(0, input.rain)) * maxRainDrops);
    if (!this.emitters || this.seed !== input.seed) {
      this.emitters = new EffectEmitters(input.seed);
      this.seed = input.seed;
      this.lastTime = null;
    }
    let dt = this.lastTime === null ? Number.NaN : input.time - this.lastTime;
    if (!(dt >= 0 && dt <= maxGap)) {
      this.fill(eye);
      this.emitters.reset();
      dt = 0;
    }
    dt = Math.min(dt, maxFrameStep);
    this.lastTime = input.time;
    this.emitters.emit(input.cars, input.playerCarId, input.time, dt);
    this.writeBorn();
    const steps = dt > 0 ? Math.ceil(dt / maxStep - 1e-9) : 0;
    this.stepsLastFrame = steps;
    for (let i = 0; i < steps; i++) this.step(dt / steps, eye, update);
  }

  /** Draws every particle of the current buffer as instanced quads with the program in use. */
  draw(): number {
    const { gl, state } = this.context;
    state.bindVertexArray(this.drawArrays[this.current]);
    gl.drawArraysInstanced(gl.TRIANGLE_STRIP, 0, 4, particleCapacity);
    state.counters.drawCalls++;
    state.counters.triangles += 2 * particleCapacity;
    state.bindVertexArray(null);
    return particleCapacity;
  }

  /** One transform-feedback step from the current buffer into the other. */
  private step(dt: number, eye: readonly [number, number, number], program: Program): void {
    const { gl, state } = this.context;
    program.use();
    program.setFloat('uDt', dt);
    program.setVec3('uEye', eye);
    program.setFloat('uGround', 0);
    program.setFloat('uRainCount', this.rainCount);
    program.setVec2('uWind', rainWind);
    program.setFloat('uGravity', gravity);
    program.setFloatArray(
      'uMotion',
      kindMotion.flatMap((m) => [m.gravityScale, m.buoyancy, m.drag, m.growth]),
      4,
    );
    program.setFloatArray(
      'uBounce',
      kindMotion.map((m) => m.bounce),
      1,
    );
    program.setVec4('uRain', [rainBox.halfWidth, rainBox.height, rainDrop.fallSpeed, rainDrop.splashSeconds]);
    program.setVec2('uRainSizes', [rainDrop.splashSize, rainDrop.size]);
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

  /** Every raindrop anywhere in the box around the eye, every effect slot dead. */
  private fill(eye: readonly [number, number, number]): void {
    const data = new Float32Array(particleCapacity * floatsPerParticle);
    const env = { eye, ground: 0, wind: rainWind };
    for (let i = 0; i < maxRainDrops; i++) placeDrop(data, i * floatsPerParticle, i, 0, env, false);
    for (let i = maxRainDrops; i < particleCapacity; i++)
      data[i * floatsPerParticle + 3] = particleKind.smoke;
    const gl = this.context.gl;
    gl.bindBuffer(gl.ARRAY_BUFFER, this.buffers[this.current]);
    gl.bufferSubData(gl.ARRAY_BUFFER, 0, data);
    gl.bindBuffer(gl.ARRAY_BUFFER, null);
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
      gl.bufferSubData(gl.ARRAY_BUFFER, (maxRainDrops + born[start].slot) * floatsPerParticle * 4, run);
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
