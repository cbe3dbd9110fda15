import type { GLContext, Restorable } from '../../gl/context';
import type { Framebuffer } from '../../gl/framebuffer';
import { Texture } from '../../gl/texture';
import { cubeFaceChunks, cubeFaceFramebuffers, drawCubeFaces } from '../cube-face-draw';
import type { Frame } from '../frame';
import { useFullScreenProgram } from '../full-screen-triangle';
import equirectFragment from '../shaders/equirect-cube.frag.glsl?raw';
import { type Panorama, samplePanorama } from './equirect';
import { cubeFaces } from './preetham';

/** Texels per side of an HDR sky's cube faces: a 512-wide panorama has 128 texels per 90°. */
export const hdriCubeSize = 128;
/** The CPU copy's faces for the image-based light's harmonics (smooth: a few texels suffice). */
export const hdriHarmonicsSize = 32;

/**
 * An HDR sky's cube map (chapter 7's skybox, 7.7.3, from a panorama): the equirectangular panorama
 * uploaded as a half-float texture and drawn into the six faces of a half-float cube on the GPU
 * (shaders/equirect-cube.frag.glsl), once, and again after a context loss. What the sky draws, the cars
 * reflect (7.7.4) and the image-based light pre-filters. `texels` is a small CPU cube of the same
 * panorama (render/sky/equirect.ts's mapping), for the light's spherical harmonics, which are projected
 * on the CPU.
 */
export class HdriCube implements Restorable {
  readonly size = hdriHarmonicsSize;
  readonly texels: readonly Float32Array[];
  /** How many times the faces were drawn (once, then once per context loss). */
  draws = 0;
  private readonly context: GLContext;
  private readonly rgba: Float32Array;
  private readonly panorama: Panorama;
  private readonly source: Texture;
  private readonly cube: Texture;
  private readonly faces: Framebuffer[];
  private drawn = false;

  constructor(context: GLContext, panorama: Panorama) {
    this.context = context;
    this.panorama = panorama;
    context.extension('EXT_color_buffer_float');
    const { width, height, rgb } = panorama;
    this.rgba = new Float32Array(width * height * 4);
    for (let k = 0; k < width * height; k++) {
      this.rgba.set(rgb.subarray(k * 3, k * 3 + 3), k * 4);
      this.rgba[k * 4 + 3] = 1;
    }
    this.source = new Texture(context, { width, height, format: 'rgba16f' });
    this.cube = new Texture(context, {
      width: hdriCubeSize,
      height: hdriCubeSize,
      kind: 'cube',
      format: 'rgba16f',
    });
    this.faces = cubeFaceFramebuffers(context, this.cube);
    this.texels = cubeFaces(hdriHarmonicsSize, (d) => samplePanorama(panorama, d));
    this.upload();
    context.track(this);
  }

  restore(): void {
    this.upload();
    this.drawn = false;
  }

  /**
   * Draws the cube's faces from the panorama if they are not drawn yet (the first frame, a lost
   * context), leaving the target and viewport bound as it found them (a pass may ask mid-draw).
   */
  prepare(frame: Frame): void {
    if (this.drawn) return;
    const { state, gl } = frame.context;
    const target = gl.getParameter(gl.DRAW_FRAMEBUFFER_BINDING) as WebGLFramebuffer | null;
    const [x, y, width, height] = gl.getParameter(gl.VIEWPORT) as Int32Array;
    const program = useFullScreenProgram(frame, {
      name: 'equirect-cube',
      fragment: equirectFragment,
      chunks: cubeFaceChunks,
    });
    this.source.bind(0);
    program.setInt('uPanorama', 0);
    drawCubeFaces(frame, program, this.faces);
    state.bindFramebuffer(target);
    state.setViewport({ x, y, width, height });
    this.drawn = true;
    this.draws++;
  }

  bind(unit: number): void {
    this.cube.bind(unit);
  }

  /** The panorama's texels to the GPU, wrapping round the horizon (s) and clamped at the poles (t). */
  private upload(): void {
    const gl = this.context.gl;
    const { width, height } = this.panorama;
    this.source.bind(0);
    gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, 0, width, height, gl.RGBA, gl.FLOAT, this.rgba);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.REPEAT);
  }
}
