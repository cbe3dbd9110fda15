import type { GLContext, Restorable } from '../../gl/context';
import type { Frame, FrameSetup, Pass, PassBuilder } from '../frame';
import type { TargetRef, ViewRef } from '../frame-graph';
import type { RenderTarget, TargetDescription } from '../frame-resources';
import { FullScreenTriangle } from '../full-screen-triangle';
import type { FrameLights } from '../lighting/frame-lights';
import { lightsInView } from '../lighting/lights-in-view';
import type { LitPass } from '../passes/lit-pass';
import { SkyPass } from '../passes/sky-pass';
import sphereMapFragment from '../shaders/sphere-map.frag.glsl?raw';
import { cubeFaceViewNames } from './cube-faces';

/** Texels per side of each face of the car's cube map (the book's is 512; the car is small on screen). */
export const environmentCubeSize = 128;

/** The dynamic cube map round the player's car: linear radiance, a depth for drawing each face. */
const environmentTarget: TargetDescription = {
  size: [environmentCubeSize, environmentCubeSize],
  kind: 'cube',
  colors: ['rgba16f'],
  depth: 'depth24',
  filter: 'linear',
};

/** The book's sphere map, made each frame from the sky's cube map (7.7.1). */
const sphereMapTarget: TargetDescription = { size: [128, 128], colors: ['rgba16f'], filter: 'linear' };

/** What the lit pass samples for the cars' reflections this frame. */
export interface EnvironmentBinding {
  /** A cube map (static, dynamic) or the sphere map. */
  mode: 'cube' | 'sphere';
  bind(unit: number): void;
}

interface EnvironmentResources {
  camera: ViewRef;
  cube: TargetRef | null;
  faces: { face: number; view: ViewRef }[];
  sphere: TargetRef | null;
}

/**
 * The environment the cars reflect (book 7.7.4 Upgrade Your Client: Add Reflections to the Car, client
 * 7.4), before the lit scene: `static` the sky's cube map; `dynamic` a cube map drawn round the player's
 * car (7.7.4.1 Computing the Cubemap on-the-fly: six 90° views, the scene less the car and the sky,
 * `reflectionFacesPerFrame` of them each frame, in turn); `spheremap` the book's sphere map (7.7.1) made
 * from the sky's cube map, to compare. The lit pass samples `binding`.
 */
export class EnvironmentPass implements Pass<EnvironmentResources>, Restorable {
  readonly name = 'environment';
  /** The lit pass whose programs draw the cube's faces (the frame plan hands it over). */
  lit: LitPass | null = null;
  /** The frame's sky pass, when it has one (else the environment keeps its own sky cube). */
  sky: SkyPass | null = null;
  /** What the lit pass samples this frame (null before the first execute). */
  binding: EnvironmentBinding | null = null;
  /** The faces of the cube drawn in the last frame (the figures and the tests). */
  lastFaces: number[] = [];
  private readonly context: GLContext;
  private ownSky: SkyPass | null = null;
  private nextFace = 0;
  /** The cube target last drawn into, and whether all six of its faces have been drawn since it came. */
  private drawnInto: RenderTarget | null = null;
  private complete = false;
  /** The lights in the face's view being drawn, refilled for each face (lightsInView). */
  private lightsThere: FrameLights | null = null;

  constructor(context: GLContext) {
    this.context = context;
    context.track(this);
  }

  /** After a context loss the cube's faces are blank: the next frame draws all six again. */
  restore(): void {
    this.complete = false;
  }

  setup(b: PassBuilder, frame: FrameSetup): EnvironmentResources {
    const mode = frame.settings.reflections;
    const resources: EnvironmentResources = { camera: b.view('camera'), cube: null, faces: [], sphere: null };
    if (mode === 'dynamic') {
      resources.cube = b.create('environment', environmentTarget);
      // Until a cube has all six faces, all six are drawn; then `reflectionFacesPerFrame` in turn.
      const count = this.complete
        ? Math.min(6, Math.max(1, Math.round(frame.settings.reflectionFacesPerFrame)))
        : 6;
      for (let i = 0; i < count; i++) {
        const face = (this.nextFace + i) % 6;
        resources.faces.push({ face, view: b.view(cubeFaceViewNames[face]) });
      }
    }
    if (mode === 'spheremap') resources.sphere = b.create('sphereMap', sphereMapTarget);
    return resources;
  }

  execute(frame: Frame, { camera, cube, faces, sphere }: EnvironmentResources): void {
    const lights = frame.lights;
    if (!lights) throw new Error('render: pass "environment" needs the frame\'s lights (FrameInput.lights)');
    if (!this.lit)
      throw new Error('render: pass "environment" needs the lit pass (the frame plan hands it over)');
    const sky = this.skyPass();
    const cameraView = camera.view.camera;
    this.lastFaces = [];
    if (cube) {
      const target = cube.target;
      if (target !== this.drawnInto) {
        this.drawnInto = target;
        this.complete = false;
      }
      const { gl, state } = frame.context;
      for (const { face, view } of faces) {
        target.bind(face);
        state.prepareClear();
        state.setClearColor(lights.sky[0], lights.sky[1], lights.sky[2], 1);
        gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
        const there = lightsInView(lights, cameraView.view, view.view.camera.view, this.lightsThere);
        this.lightsThere = there;
        this.lit.drawView(frame, view.view, there, 'ccw');
        sky.drawSky(frame, view.view.camera, there);
        this.lastFaces.push(face);
      }
      if (faces.length === 6) this.complete = true;
      if (faces.length > 0) this.nextFace = (faces[faces.length - 1].face + 1) % 6;
      this.binding = { mode: 'cube', bind: (unit) => target.colors[0].bind(unit) };
      return;
    }
    const skyCube = sky.skyCube(frame, cameraView, lights);
    if (sphere) {
      sphere.target.bind();
      frame.context.state.applyPipeline({ depthTest: false, depthWrite: false, cullFace: 'none' });
      const program = frame.programs.get({
        name: 'sphere-map',
        vertex: FullScreenTriangle.vertexShader,
        fragment: sphereMapFragment,
      });
      program.use();
      skyCube.bind(0);
      program.setInt('uEnvironment', 0);
      frame.fullScreen.draw();
      const texture = sphere.target.colors[0];
      this.binding = { mode: 'sphere', bind: (unit) => texture.bind(unit) };
      return;
    }
    this.binding = { mode: 'cube', bind: (unit) => skyCube.bind(unit) };
  }

  /** The frame's sky pass, or one of the environment's own (its cube only; it draws no background). */
  private skyPass(): SkyPass {
    if (this.sky) return this.sky;
    this.ownSky ??= new SkyPass(this.context);
    return this.ownSky;
  }
}
