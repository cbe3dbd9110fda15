import { mat4 } from 'gl-matrix';
import type { GLContext } from '../../gl/context';
import { blendModes, type PipelineState } from '../../gl/gl-state';
import type { Program } from '../../gl/program';
import type { CameraMatrices, Frame, Pass, PassBuilder } from '../frame';
import { latestImage, type TargetRef, type ViewRef } from '../frame-graph';
import { useFullScreenProgram } from '../full-screen-triangle';
import { feedbackVaryings, ParticleSystem } from '../particles/particle-system';
import { postTarget } from '../post/post-chain';
import overcastFragment from '../shaders/overcast.frag.glsl?raw';
import particleFragment from '../shaders/particle.frag.glsl?raw';
import particleVertex from '../shaders/particle.vert.glsl?raw';
import updateFragment from '../shaders/particle-update.frag.glsl?raw';
import updateVertex from '../shaders/particle-update.vert.glsl?raw';

interface Resources {
  source: TargetRef;
  scene: TargetRef;
  output: TargetRef;
  camera: ViewRef;
}

/**
 * The race's particles over the lit scene (chapter 10, chapter 10, particle systems): rain from the
 * `rain` setting or the race's weather, with splashes, tyre smoke, sparks and the finish's confetti
 * (render/particles/). The picture so far is copied into `post-particles`; the rain is computed from the
 * clock in the vertex shader, the effects are moved on the GPU by transform feedback (only while some
 * are alive); both are drawn over the picture, blended, each fragment tested against the scene's
 * depth by hand so it can fade out softly near a surface (the depth texture is read, not bound for
 * testing: a texture cannot be read and attached at once).
 */
export class ParticlePass implements Pass<Resources> {
  readonly name = 'particles';
  private readonly system: ParticleSystem;
  private readonly inverse = mat4.create();
  private readonly eyeFromView = mat4.create();
  private readonly eye: [number, number, number] = [0, 0, 0];
  private readonly viewport: [number, number] = [0, 0];
  /** Particles alive in the last frame (state().render.particles). */
  liveParticles = 0;

  constructor(context: GLContext) {
    this.system = new ParticleSystem(context);
  }

  /** Transform-feedback steps of the last frame. */
  get stepsLastFrame(): number {
    return this.system.stepsLastFrame;
  }

  setup(b: PassBuilder): Resources {
    const source = b.read(`${latestImage(b)}.color`);
    const scene = b.read('scene.depth');
    const output = b.create('post-particles', postTarget);
    return { source, scene, output, camera: b.view('camera') };
  }

  execute(frame: Frame, { source, scene, output, camera }: Resources): void {
    const { state } = frame.context;
    const input = frame.effects;
    // The picture so far, greyer and darker under rain (the overcast grade), as the particles' backdrop.
    const copy = useFullScreenProgram(frame, {
      name: 'overcast',
      fragment: overcastFragment,
    });
    source.target.colors[0].bind(0);
    copy.setInt('uSource', 0);
    copy.setFloat('uWet', Math.min(1, Math.max(0, input?.rain ?? 0)));
    frame.fullScreen.draw();
    if (!input) {
      this.liveParticles = 0;
      return;
    }
    const matrices = camera.view.camera;
    const update = frame.programs.get({
      name: 'particle-update',
      vertex: updateVertex,
      fragment: updateFragment,
      transformFeedback: feedbackVaryings,
    });
    this.system.advance(input, update);
    this.liveParticles = this.system.live(input.time);
    if (this.system.rainCount === 0 && !this.system.hasEffects) return;

    output.target.bind();
    state.applyPipeline(particlePipeline);
    const depth = scene.target.depth;
    if (!depth) throw new Error('render: pass "particles" needs the scene\'s depth texture');
    depth.bind(0);
    mat4.invert(this.inverse, matrices.projection);
    if (this.system.rainCount > 0) {
      const rain = this.use(frame, matrices, true);
      mat4.invert(this.eyeFromView, matrices.view);
      this.eye[0] = this.eyeFromView[12];
      this.eye[1] = this.eyeFromView[13];
      this.eye[2] = this.eyeFromView[14];
      this.system.setRainUniforms(rain, this.eye);
      this.system.drawRain();
    }
    if (this.system.hasEffects) {
      this.use(frame, matrices, false);
      this.system.drawEffects();
    }
  }

  /** The particles' program for the rain (drops from the clock) or the effects (from the buffer), in
   * use with the frame's camera, lights and the scene's depth on unit 0. */
  private use(frame: Frame, matrices: CameraMatrices, rain: boolean): Program {
    const program = frame.programs.get({
      name: 'particles',
      vertex: particleVertex,
      fragment: particleFragment,
      defines: { RAIN_DROPS: rain },
    });
    program.use();
    program.setMat4('uView', matrices.view as Float32Array);
    program.setMat4('uProjection', matrices.projection as Float32Array);
    program.setMat4('uInverseProjection', this.inverse as Float32Array);
    this.viewport[0] = frame.width;
    this.viewport[1] = frame.height;
    program.setVec2('uViewport', this.viewport);
    const lights = frame.lights;
    const sun = lights?.directional[0];
    program.setVec3('uSunIrradiance', sun?.irradiance ?? noLight);
    program.setVec3('uAmbient', lights?.ambient ?? greyAmbient);
    program.setInt('uDepth', 0);
    return program;
  }
}

/** Over the picture, blended, no depth test (each fragment reads the scene's depth itself). */
const particlePipeline: PipelineState = {
  depthTest: false,
  depthWrite: false,
  cullFace: 'none',
  stencil: null,
  blend: blendModes.premultiplied,
};
const noLight = [0, 0, 0] as const;
const greyAmbient = [0.3, 0.3, 0.3] as const;
