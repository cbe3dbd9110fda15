import type { Vec3 } from '@nvmc/core';
import type { AreaLight, CarModel, PointLight } from '@nvmc/scene';
import type { ClientState } from '../client-state';
import type { GLContext } from '../gl/context';
import type { CameraMatrices } from '../render/frame';
import { framePasses, framePassNames, type PassRegistry } from '../render/frame-plan';
import { areaLightOfRadiance, type FrameLights } from '../render/lighting/frame-lights';
import type { Renderer } from '../render/renderer';
import { SceneCuller } from '../render/scene-culler';
import type { Session } from '../session/session';
import type { Settings } from '../settings/settings';
import { sessionState, type TestHookSource } from '../test-hook';
import { labBackground, labFrameLights } from './lab-lights';
import { type LabParams, labLightIntensity, readLabParams } from './lab-params';
import { LabScene } from './lab-scene';

export interface LabPage {
  canvas: HTMLCanvasElement;
  context: GLContext;
  renderer: Renderer;
  passes: PassRegistry;
  /** The page's session (its race is not drawn; `state()` reports it as the app does). */
  session: Session;
  carModel: CarModel;
  settings: Settings;
  /** Simulation paused (`?paused=1`): the turntable stands still but for `setTime`. */
  paused: boolean;
  log: (message: string) => void;
  /** Told when the panel changes a setting (the page writes it into the URL). */
  onSettings: (settings: Settings) => void;
}

/** Metres the light moves per pixel dragged. */
const dragMetres = 0.03;
const defaultLight: Vec3 = [-3, 6, 6];

/**
 * The material lab (`?scene=lab`, book chapter 6: the reflection models compared side by side): the
 * lab's scene drawn by the chapter's own passes (lit, tone map) with the panel's `brdf`, `shading`,
 * tone mapping and exposure; dragging on the canvas moves the light (up, down, sideways; with Shift,
 * nearer and further). Its own chunk: nothing of it is in the start bundle.
 */
export async function runLab(page: LabPage): Promise<TestHookSource> {
  const read = readLabParams(new URLSearchParams(window.location.search));
  if (!read.ok) throw new Error(read.errors.join('\n'));
  const lab = new Lab(page, read.params);
  await lab.start();
  const { SettingsPanel } = await import('../settings/settings-panel');
  new SettingsPanel(lab.settings, {
    closed: true,
    onChange: (next) => {
      lab.settings = next;
      page.onSettings(next);
    },
  });
  return lab;
}

class Lab implements TestHookSource {
  readonly tools = null;
  readonly sessions = null;
  private current: Settings;
  private readonly scene: LabScene;
  private readonly culler: SceneCuller;
  private readonly light: PointLight;
  /** The rectangle light of `labArea`, in place of the point light; null: the point light. */
  private readonly area: AreaLight | null;
  private seconds = 0;
  private angle = 0;
  private frameCount = 0;
  private dirty = true;
  private lastCamera: CameraMatrices | null = null;
  private lastLights: FrameLights | null = null;
  private lastPasses: string[] = [];

  constructor(
    private readonly page: LabPage,
    private readonly params: LabParams,
  ) {
    this.current = { ...page.settings };
    this.scene = new LabScene(page.context, page.carModel, params);
    this.culler = new SceneCuller(this.scene.items);
    this.light = {
      kind: 'point',
      name: 'lab.light',
      position: [...(params.light?.position ?? defaultLight)],
      color: [1, 1, 1],
      intensity: params.light?.intensity ?? labLightIntensity,
      // Far beyond the lab: the inverse square alone, without the range's fade (the analytic tests).
      range: 1000,
    };
    const a = params.area;
    // Its frame: x along x, the frame's y (its back) towards +z, so it shines towards −z, on the patch.
    this.area = a
      ? areaLightOfRadiance(
          'lab.area',
          [1, 0, 0, 0, 0, 0, 1, 0, 0, -1, 0, 0, a.centre[0], a.centre[1], a.centre[2], 1],
          [a.halfSize[0], a.halfSize[1]],
          a.radiance,
        )
      : null;
    page.context.onRestored(() => {
      this.dirty = true;
    });
    this.listenForDrags();
    page.log(
      `material lab: ${params.patch ? 'a flat patch' : `${this.scene.items.length} items, the car on a turntable`}` +
        `${params.split ? `, split ${params.split[0]} | ${params.split[1]}` : ''}; drag to move the light`,
    );
  }

  get settings(): Settings {
    return { ...this.current };
  }

  set settings(next: Settings) {
    this.current = { ...next };
    this.dirty = true;
  }

  start(): Promise<void> {
    return new Promise((firstFrame, failed) => {
      let last: number | null = null;
      const tick = (timestamp: number) => {
        const elapsed = last === null ? 0 : (timestamp - last) / 1000;
        last = timestamp;
        if (!this.page.paused && !this.params.patch) {
          this.seconds += elapsed;
          this.dirty = true;
        }
        try {
          if (this.resize()) this.dirty = true;
          if (this.dirty) this.draw();
        } catch (error) {
          failed(error);
          throw error;
        }
        if (this.frameCount > 0) firstFrame();
        requestAnimationFrame(tick);
      };
      requestAnimationFrame(tick);
    });
  }

  frames(): number {
    return this.frameCount;
  }

  /** Turns the turntable to where it is t seconds after opening, and draws. */
  setTime(t: number): void {
    this.seconds = t;
    this.draw();
  }

  readScenePixel(x: number, y: number): [number, number, number, number] {
    const { context, renderer } = this.page;
    const scene = renderer.pool.get('scene');
    if (!scene) throw new Error('lab: readScenePixel: the last frame had no lit scene target (lighting on)');
    if (
      !Number.isInteger(x) ||
      !Number.isInteger(y) ||
      x < 0 ||
      y < 0 ||
      x >= scene.width ||
      y >= scene.height
    )
      throw new Error(`lab: readScenePixel(${x}, ${y}) is outside the ${scene.width}×${scene.height} scene`);
    const gl = context.gl;
    context.state.bindFramebuffer(scene.framebuffer().framebuffer);
    const texel = new Float32Array(4);
    gl.readPixels(x, scene.height - 1 - y, 1, 1, gl.RGBA, gl.FLOAT, texel);
    return [texel[0], texel[1], texel[2], texel[3]];
  }

  state(): ClientState {
    const { canvas, session } = this.page;
    const camera = this.lastCamera ?? this.scene.camera(canvas.width / canvas.height);
    const figures = this.page.renderer.lastFrame;
    return {
      ...sessionState(session),
      input: { ...session.playerCar.input },
      camera: {
        view: [...camera.view],
        projection: [...camera.projection],
        viewProjection: [...camera.viewProjection],
      },
      clearColor: [...labBackground],
      canvas: { width: canvas.width, height: canvas.height },
      frames: this.frameCount,
      settings: this.settings,
      render: {
        lights: {
          directional: [],
          point: (this.lastLights?.list.point ?? []).map((l) => ({ ...l, position: [...l.position] })),
          spot: [],
          area: (this.lastLights?.list.area ?? []).map((l) => ({ ...l, frame: [...l.frame] })),
        },
        drawCalls: figures.drawCalls,
        triangles: figures.triangles,
        objectsDrawn: figures.views.find((v) => v.name === 'camera')?.objectsDrawn ?? 0,
        objectsCulled: figures.views.find((v) => v.name === 'camera')?.objectsCulled ?? 0,
        passes: [...this.lastPasses],
        camera: 'lab',
        targets: figures.targets,
        views: figures.views.map((v) => ({ ...v })),
        programs: [...figures.programs],
        inspectorDrawCalls: 0,
        inspectorCaption: null,
        impostors: { billboards: 0, clouds: 0, meshes: 0, cars: 0, refreshedThisFrame: 0 },
      },
      lab: {
        mode: this.params.patch ? 'patch' : 'samples',
        patch: this.scene.patch ? { ...this.scene.patch } : null,
        split: this.params.split ? [...this.params.split] : null,
        turntableAngle: this.angle,
        items: this.scene.items.map((item) => item.material.name),
      },
    };
  }

  private resize(): boolean {
    const canvas = this.page.canvas;
    const scale = Math.min(window.devicePixelRatio || 1, this.current.devicePixelRatioCap);
    const width = Math.max(1, Math.round(canvas.clientWidth * scale));
    const height = Math.max(1, Math.round(canvas.clientHeight * scale));
    if (canvas.width === width && canvas.height === height) return false;
    canvas.width = width;
    canvas.height = height;
    return true;
  }

  private draw(): void {
    const { context, renderer, passes } = this.page;
    if (context.isLost) return;
    const settings = this.current;
    if (!passes.ready(framePassNames(settings, 'lab'), () => (this.dirty = true))) return;
    this.resize();
    const { width, height } = context.canvas;
    this.angle = this.scene.turn(this.seconds);
    const camera = this.scene.camera(width / height);
    const lights = settings.lighting
      ? labFrameLights(this.light, camera.view, settings, this.params.patch !== null, this.area)
      : null;
    const list = framePasses(passes.get, settings, 'lab');
    renderer.render(
      {
        width,
        height,
        settings,
        clearColor: labBackground,
        lights,
        split: this.params.split,
        views: [{ name: 'camera', camera, frustumCulling: false, instancing: settings.instancing }],
        culler: this.culler,
      },
      list,
    );
    this.lastCamera = camera;
    this.lastLights = lights;
    this.lastPasses = list.map((p) => p.name);
    this.frameCount++;
    this.dirty = false;
  }

  private listenForDrags(): void {
    const canvas = this.page.canvas;
    canvas.addEventListener('pointermove', (event) => {
      if (event.buttons === 0) return;
      const p = this.light.position;
      p[0] += event.movementX * dragMetres;
      if (event.shiftKey) p[2] += event.movementY * dragMetres;
      else p[1] = Math.max(0.3, p[1] - event.movementY * dragMetres);
      this.dirty = true;
    });
  }
}
