import { mat3, mat4 } from 'gl-matrix';
import type { GLContext } from '../../gl/context';
import type { CameraMatrices, Frame, Pass, PassBuilder } from '../frame';
import type { ViewRef } from '../frame-graph';
import type { FrameLights } from '../lighting/frame-lights';
import skyFragment from '../shaders/sky.frag.glsl?raw';
import skyVertex from '../shaders/sky.vert.glsl?raw';
import type { Panorama } from '../sky/equirect';
import { HdriCube } from '../sky/hdri-cube';
import { cubeFaces, preethamSky } from '../sky/preetham';
import { SkyCube } from '../sky/sky-cube';

/** Texels per side of each face of the sky's cube map (the sky is smooth: a few suffice). */
export const skyCubeSize = 32;

/** The air's turbidity for the sky model (2: very clear … 10: hazy); a clear day. */
const turbidity = 2.5;

/** A sky's cube map as the passes that sample it see it (the procedural SkyCube or an HDRI's). */
export interface SkyEnvironment {
  /** The CPU faces' size and texels (the image-based light's harmonics are projected from them). */
  readonly size: number;
  readonly texels: readonly Float32Array[] | null;
  bind(unit: number): void;
}

const luminance = (c: readonly number[]) => 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];

/**
 * The procedural sky behind the scene (book 7.7.3, the skybox, client 7.3): Preetham's clear sky for the
 * sun of chapter 6's time of day (sky/preetham.ts) into a cube map, rebuilt on the CPU only when the sun
 * or the sky's colour changes, as bright as chapter 6's sky colour and fading to it at night;
 * drawn into the scene target where the scene left the far plane.
 */
export class SkyPass implements Pass<{ camera: ViewRef }> {
  readonly name = 'sky';
  private readonly cube: SkyCube | null;
  /** The HDR panorama's cube (`skybox=` an HDRI), in place of the procedural sky. */
  private readonly hdri: HdriCube | null;
  private key = '';
  private readonly worldFromView = mat3.create();
  private readonly inverseProjection = mat4.create();
  /** How many times the cube map was rebuilt (the figures: once per change of the hour, not per frame). */
  rebuilds = 0;

  /** The procedural sky, or with a panorama (render/sky/equirect.ts) that HDR sky. */
  constructor(context: GLContext, panorama: Panorama | null = null) {
    this.hdri = panorama ? new HdriCube(context, panorama) : null;
    this.cube = panorama ? null : new SkyCube(context, skyCubeSize);
  }

  setup(b: PassBuilder) {
    // The colour and depth only: the sky has no normal or velocity for chapter 10's buffers.
    b.write('scene.color');
    b.write('scene.depth');
    return { camera: b.view('camera') };
  }

  execute(frame: Frame, { camera }: { camera: ViewRef }): void {
    const lights = frame.lights;
    if (!lights) throw new Error('render: pass "sky" needs the frame\'s lights (FrameInput.lights)');
    this.drawSky(frame, camera.view.camera, lights);
  }

  /**
   * The sky behind another view's scene, into the bound target (the rear mirror, a cube-map face: book
   * 7.6, 7.7.4.1), with that view's camera and lights (a mirroring view's rotation is orthogonal too, so
   * its transpose takes view directions back to the world).
   */
  drawSky(frame: Frame, view: CameraMatrices, lights: FrameLights): void {
    const cube = this.skyCube(frame, view, lights);
    const { state } = frame.context;
    state.applyPipeline({
      depthTest: true,
      depthWrite: false,
      depthFunc: 'lequal',
      cullFace: 'none',
      stencil: null,
    });
    const program = frame.programs.get({
      name: 'sky',
      vertex: skyVertex,
      fragment: skyFragment,
      defines: {},
    });
    program.use();
    mat4.invert(this.inverseProjection, view.projection as mat4);
    program.setMat3('uWorldFromView', this.worldFromView as Float32Array);
    program.setMat4('uInverseProjection', this.inverseProjection as Float32Array);
    cube.bind(0);
    program.setInt('uSky', 0);
    frame.fullScreen.draw();
  }

  /**
   * The sky's cube map brought up to date for the frame's sun (from a view's camera and lights): what the
   * sky draws, and the static environment the cars reflect (book 7.7.4).
   */
  skyCube(frame: Frame, view: CameraMatrices, lights: FrameLights): SkyEnvironment {
    mat3.fromMat4(this.worldFromView, view.view as mat4);
    mat3.transpose(this.worldFromView, this.worldFromView);
    if (this.hdri) {
      // The panorama's cube is drawn once (and after a context loss); the light builder took its sun.
      this.hdri.prepare(frame);
      this.rebuilds = this.hdri.draws;
      return this.hdri;
    }
    const cube = this.cube!;
    // The sun is the brighter of the frame's directional lights (the moon's is dim; at night, when only
    // the moon is left, the sky is chapter 6's flat night sky anyway), turned back to world space.
    let sun: number[] = [0, 1, 0];
    let brightest = -1;
    for (const light of lights.directional) {
      const e = luminance(light.irradiance);
      if (e <= brightest) continue;
      brightest = e;
      const d = light.direction;
      const m = this.worldFromView;
      sun = [0, 1, 2].map((r) => m[r] * d[0] + m[3 + r] * d[1] + m[6 + r] * d[2]);
    }
    this.update(cube, sun, lights.sky, lights.night);
    return cube;
  }

  /** Rebuilds the cube map when the sun, the sky's colour or the night changed. */
  private update(cube: SkyCube, sun: readonly number[], sky: readonly number[], night: number): void {
    const key = [...sun, ...sky, night].map((v) => v.toFixed(4)).join();
    if (key === this.key) return;
    this.key = key;
    const model = preethamSky([sun[0], sun[1], sun[2]], turbidity);
    // Calibrated where the cameras mostly look: the sky 10° above the horizon, on the side away from the
    // sun, is as bright as chapter 6's sky colour (the model's units are the paper's kcd/m²).
    const away = Math.hypot(sun[0], sun[2]) > 1e-6 ? [-sun[0], 0, -sun[2]] : [1, 0, 0];
    const h = Math.hypot(away[0], away[2]);
    const reference = luminance(model([away[0] / h, Math.tan((10 * Math.PI) / 180), away[2] / h]));
    const scale = reference > 0 ? luminance(sky) / reference : 0;
    cube.fill(
      cubeFaces(skyCubeSize, (d) => {
        const c = model(d);
        return [0, 1, 2].map((k) => c[k] * scale * (1 - night) + sky[k] * night);
      }),
    );
    this.rebuilds++;
  }
}
