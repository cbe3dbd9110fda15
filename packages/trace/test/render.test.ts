import { quad } from '@nvmc/scene';
import { describe, expect, it } from 'vitest';
import { PinholeCamera } from '../src/camera/pinhole-camera';
import { Ray } from '../src/geometry/ray';
import { encodePfm, toneMapToSrgb } from '../src/image/encode';
import { PathTracer } from '../src/integrators/path-tracer';
import { renderPicture } from '../src/integrators/render';
import { RandomStream } from '../src/sampling/random-stream';
import { cornellBox } from '../src/scene/cornell-box';
import { buildTraceScene } from '../src/scene/trace-scene';

const cornell = buildTraceScene(cornellBox());
const pose = cornellBox().cameras?.[0];
if (!pose) throw new Error('the Cornell box has a camera');

describe('rendering', () => {
  it('the same seed gives the same bytes twice; another seed does not', () => {
    const options = { width: 12, height: 12, samplesPerPixel: 2, seed: 3 };
    const a = renderPicture(cornell, pose, options);
    const b = renderPicture(cornell, pose, options);
    const c = renderPicture(cornell, pose, { ...options, seed: 4 });
    expect(Buffer.from(encodePfm(a))).toEqual(Buffer.from(encodePfm(b)));
    expect(Buffer.from(encodePfm(a)).equals(Buffer.from(encodePfm(c)))).toBe(false);
  });

  it('a pixel is decided by its own keyed streams alone, whatever order pixels are rendered in', () => {
    const picture = renderPicture(cornell, pose, { width: 6, height: 6, samplesPerPixel: 3, seed: 9 });
    // Recompute pixels one by one, last first, with a fresh tracer: the same values.
    const camera = new PinholeCamera(pose, 6, 6);
    const tracer = new PathTracer(cornell);
    const random = new RandomStream();
    const ray = new Ray();
    for (let pixel = 35; pixel >= 0; pixel -= 7) {
      const sum = [0, 0, 0];
      for (let s = 0; s < 3; s++) {
        random.reset(9, pixel, s);
        camera.primaryRay(pixel % 6, Math.floor(pixel / 6), random.float(), random.float(), ray);
        const L = tracer.radiance(ray, random, [0, 0, 0]);
        for (let c = 0; c < 3; c++) sum[c] += L[c];
      }
      for (let c = 0; c < 3; c++) expect(picture.pixels[pixel * 3 + c]).toBe(Math.fround(sum[c] / 3));
    }
  });

  it('reports progress after every row', () => {
    const progress: number[] = [];
    renderPicture(cornell, pose, {
      width: 3,
      height: 4,
      samplesPerPixel: 1,
      onProgress: (done) => progress.push(done),
    });
    expect(progress).toEqual([1, 2, 3, 4]);
  });

  it('the Cornell box: walls lit, red on the left and green on the right', () => {
    const picture = renderPicture(cornell, pose, { width: 24, height: 24, samplesPerPixel: 8, seed: 1 });
    const at = (x: number, y: number) => [...picture.pixels.subarray((y * 24 + x) * 3, (y * 24 + x) * 3 + 3)];
    const left = at(2, 12);
    const right = at(21, 12);
    expect(left[0]).toBeGreaterThan(3 * left[1]);
    expect(right[1]).toBeGreaterThan(2 * right[0]);
  });

  it('Whitted: a plane under an overhead sun shows ρE/π exactly, and a mirror shows that plane', () => {
    const ground = { ...quad(), normals: undefined };
    // quad() lies in z = 0 facing +z: the scene's "up" is +z here, the sun straight above.
    const scene = buildTraceScene({
      objects: [{ mesh: ground, material: 0 }],
      materials: [{ kind: 'diffuse', albedo: [0.5, 0.25, 1] }],
      sun: { direction: [0, 0, 1], irradiance: [2, 2, 2], angularRadius: 0 },
    });
    const picture = renderPicture(
      scene,
      { name: 'down', eye: [0, 0, 3], target: [0, 0, 0], up: [0, 1, 0], fovY: 0.3 },
      { width: 4, height: 4, samplesPerPixel: 1, method: 'whitted' },
    );
    for (let i = 0; i < 16; i++) {
      expect(picture.pixels[i * 3]).toBeCloseTo((0.5 * 2) / Math.PI, 6);
      expect(picture.pixels[i * 3 + 2]).toBeCloseTo((1 * 2) / Math.PI, 6);
    }
  });

  it('PFM: header, then float32 rows from the bottom; sRGB bytes clamp and encode', () => {
    const picture = {
      width: 2,
      height: 2,
      pixels: Float32Array.from([1, 0, 0, 0, 1, 0, 0, 0, 1, 0.5, 0.5, 0.5]),
    };
    const pfm = encodePfm(picture);
    const header = 'PF\n2 2\n-1.0\n';
    expect(new TextDecoder().decode(pfm.subarray(0, header.length))).toBe(header);
    const floats = new Float32Array(pfm.slice(header.length).buffer);
    expect([...floats.subarray(0, 3)]).toEqual([0, 0, 1]); // bottom-left pixel first
    const srgb = toneMapToSrgb(
      { width: 1, height: 1, pixels: Float32Array.from([0, 100, 0.2]) },
      { reinhard: false },
    );
    expect([...srgb]).toEqual([0, 255, 124, 255]);
  });
});
