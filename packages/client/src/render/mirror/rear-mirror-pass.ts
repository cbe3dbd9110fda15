import { vec3, vec4 } from 'gl-matrix';
import { Buffer } from '../../gl/buffer';
import type { GLContext } from '../../gl/context';
import { VertexArray } from '../../gl/vertex-array';
import type { CameraMatrices, Frame, Pass, PassBuilder } from '../frame';
import type { TargetRef, ViewRef } from '../frame-graph';
import rearMirrorFragment from '../shaders/rear-mirror.frag.glsl?raw';
import rearMirrorVertex from '../shaders/rear-mirror.vert.glsl?raw';
import { mirrorInsetRect, mirrorTextureCoordinates } from './rear-mirror';

/** Floats per vertex: clip position (4), texture coordinates before the division (3). */
const stride = 7;
/** The frame's colour round the glass (display values) and its width, a fraction of the glass's size. */
const frameColor: readonly [number, number, number] = [0.05, 0.05, 0.06];
const frameWidth = 0.06;

interface RearMirrorResources {
  camera: ViewRef;
  mirror: ViewRef;
  picture: TargetRef;
}

/**
 * The rear mirror's picture on the screen (book 7.6): in the driver's view, on the mirror's glass, each
 * corner at its projection by the driver's camera with the texture coordinates T P V′ p_i, interpolated
 * projectively; in the other cameras, a rear-view inset at the top of the screen (mirrorInsetRect). A
 * dark frame round it; drawn over the finished screen (and over the cockpit).
 */
export class RearMirrorPass implements Pass<RearMirrorResources> {
  readonly name = 'rearMirror';
  private readonly vertices: Buffer;
  private readonly array: VertexArray;
  private readonly data = new Float32Array(12 * stride);

  constructor(context: GLContext) {
    this.vertices = new Buffer(context, { data: this.data, usage: 'dynamic' });
    this.array = new VertexArray(context, {
      attributes: [
        { location: 0, buffer: this.vertices, size: 4, stride: stride * 4, offset: 0 },
        { location: 1, buffer: this.vertices, size: 3, stride: stride * 4, offset: 16 },
      ],
    });
  }

  setup(b: PassBuilder): RearMirrorResources {
    const picture = b.read('mirror.color');
    b.write('screen.color');
    return { camera: b.view('camera'), mirror: b.view('mirror'), picture };
  }

  execute(frame: Frame, { camera, mirror, picture }: RearMirrorResources): void {
    const corners = mirror.view.options.mirrorCorners;
    const onGlass = frame.player?.cameraName === 'driver' && corners !== undefined;
    if (onGlass) this.glassCorners(camera.view.camera, mirror.view.camera, corners);
    else this.insetCorners(frame.width, frame.height);
    this.vertices.write(this.data);
    const { state } = frame.context;
    state.applyPipeline({ depthTest: false, depthWrite: false, cullFace: 'none', stencil: null });
    const program = frame.programs.get({
      name: 'rear-mirror',
      vertex: rearMirrorVertex,
      fragment: rearMirrorFragment,
    });
    program.use();
    picture.target.colors[0].bind(0);
    program.setInt('uMirror', 0);
    program.setVec3('uFrameColor', frameColor);
    this.array.bind();
    // The frame (the first six vertices), then the glass.
    program.setInt('uFrame', 1);
    state.drawArrays(state.gl.TRIANGLES, 6);
    program.setInt('uFrame', 0);
    state.drawArrays(state.gl.TRIANGLES, 6, 6);
  }

  /** The glass's corners seen by the driver's camera, with their texture coordinates in the mirror's view. */
  private glassCorners(
    driver: CameraMatrices,
    mirror: CameraMatrices,
    corners: readonly (readonly number[])[],
  ): void {
    const centre = [0, 1, 2].map((k) => corners.reduce((sum, c) => sum + c[k], 0) / corners.length);
    const quad = (offset: number, grow: number, uvs: boolean) => {
      const at = corners.map((c) =>
        vec3.fromValues(
          ...([0, 1, 2].map((k) => centre[k] + (c[k] - centre[k]) * grow) as [number, number, number]),
        ),
      );
      const clip = at.map((p) =>
        vec4.transformMat4(vec4.create(), [p[0], p[1], p[2], 1], driver.viewProjection),
      );
      const uvq = at.map((p) => (uvs ? mirrorTextureCoordinates(mirror, p) : [0, 0, 1]));
      this.put(
        offset,
        [0, 1, 2, 0, 2, 3].map((i) => [...clip[i], ...uvq[i]]),
      );
    };
    quad(0, 1 + 2 * frameWidth, false);
    quad(6, 1, true);
  }

  /** The inset's rectangle at the top of the screen, the whole picture on it. */
  private insetCorners(width: number, height: number): void {
    const [x, y, w, h] = mirrorInsetRect(width, height);
    const rect = (grow: number): number[][] => {
      const gx = grow * h;
      const left = ((x - gx) / width) * 2 - 1;
      const right = ((x + w + gx) / width) * 2 - 1;
      const top = 1 - ((y - gx) / height) * 2;
      const bottom = 1 - ((y + h + gx) / height) * 2;
      const corner = (cx: number, cy: number, u: number, v: number) => [cx, cy, 0, 1, u, v, 1];
      const c = [
        corner(left, bottom, 0, 0),
        corner(right, bottom, 1, 0),
        corner(right, top, 1, 1),
        corner(left, top, 0, 1),
      ];
      return [0, 1, 2, 0, 2, 3].map((i) => c[i]);
    };
    this.put(0, rect(frameWidth));
    this.put(6, rect(0));
  }

  private put(first: number, vertices: number[][]): void {
    vertices.forEach((v, i) => {
      this.data.set(v, (first + i) * stride);
    });
  }
}
