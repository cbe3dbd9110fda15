import { mat3 } from 'gl-matrix';
import type { Frame, FrameSetup, Pass, PassBuilder } from '../frame';
import type { TargetRef, ViewRef } from '../frame-graph';
import type { TargetDescription } from '../frame-resources';
import type { FrameLights } from '../lighting/frame-lights';
import { lightsInView } from '../lighting/lights-in-view';
import type { LitPass } from '../passes/lit-pass';
import type { SkyPass } from '../passes/sky-pass';
import { drawToneMapped } from '../passes/tone-map-pass';
import { mirrorTextureSize } from './rear-mirror';

/** The mirror's linear picture and its depth (drawn as the camera's lit scene is, at the mirror's size). */
const mirrorScene: TargetDescription = {
  size: mirrorTextureSize,
  colors: ['rgba16f'],
  depth: 'depth24',
  filter: 'nearest',
};

/** The mirror's picture as the glass shows it: tone mapped, RGBA8 like the book's render target (7.6.1). */
const mirrorPicture: TargetDescription = { size: mirrorTextureSize, colors: ['rgba8'], filter: 'linear' };

interface MirrorResources {
  camera: ViewRef;
  mirror: ViewRef;
  picture: TargetRef;
  scene: TargetRef;
}

/**
 * Book client 7.1 (7.6 Upgrade Your Client: Add the Rear Mirror, 7.6.1 Rendering to Texture): the scene
 * drawn again from the mirrored view V′ into a texture — with the lit pass's programs and textures, the
 * lights moved into V′, the sky behind — then tone mapped into the `mirror` target, which the rear
 * mirror's glass shows (rear-mirror-pass.ts). V′ mirrors, so front faces are clockwise while it draws.
 */
export class MirrorPass implements Pass<MirrorResources> {
  readonly name = 'mirror';
  /** The lit pass whose programs draw the mirror's scene (the frame plan hands it over). */
  lit: LitPass | null = null;
  /** The sky pass, when the frame has a sky. */
  sky: SkyPass | null = null;
  /** The lights in the mirror's view, refilled every frame (lightsInView). */
  private lightsThere: FrameLights | null = null;
  private readonly rotation = mat3.create();

  setup(b: PassBuilder, frame: FrameSetup): MirrorResources {
    const sky = frame.lights?.sky ?? [0, 0, 0];
    const scene = b.create('mirrorScene', mirrorScene, { color: [sky[0], sky[1], sky[2], 1], depth: 1 });
    const picture = b.create('mirror', mirrorPicture);
    return { camera: b.view('camera'), mirror: b.view('mirror'), picture, scene };
  }

  execute(frame: Frame, { camera, mirror, picture, scene }: MirrorResources): void {
    if (!this.lit) throw new Error('render: pass "mirror" needs the lit pass (the frame plan hands it over)');
    const lights = frame.lights;
    if (!lights) throw new Error('render: pass "mirror" needs the frame\'s lights (FrameInput.lights)');
    const view = mirror.view;
    const mirrored = mat3.determinant(mat3.fromMat4(this.rotation, view.camera.view)) < 0;
    const lightsThere = lightsInView(lights, camera.view.camera.view, view.camera.view, this.lightsThere);
    this.lightsThere = lightsThere;
    this.lit.drawView(frame, view, lightsThere, mirrored ? 'cw' : 'ccw');
    this.sky?.drawSky(frame, view.camera, lightsThere);
    picture.target.bind();
    drawToneMapped(frame, scene.target.colors[0]);
  }
}
