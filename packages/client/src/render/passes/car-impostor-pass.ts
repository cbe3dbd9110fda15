import { mat4 } from 'gl-matrix';
import type { GLContext } from '../../gl/context';
import { Texture } from '../../gl/texture';
import type { DrawBatch, Frame, Pass, PassBuilder } from '../frame';
import type { ViewRef } from '../frame-graph';
import { GpuMesh } from '../gpu-mesh';
import { type CarCloud, type CarCloudPart, carCloud } from '../impostors/car-cloud';
import carFragment from '../shaders/car-cloud.frag.glsl?raw';
import carVertex from '../shaders/car-cloud.vert.glsl?raw';
import { usePictureProgram } from './picture-program';

/** The view of the cars drawn as impostors this frame (render/frame-plan.ts defines it). */
export const carImpostorViewName = 'carImpostors';

const encodeSrgb = (c: number) => (c <= 0.0031308 ? 12.92 * c : 1.055 * c ** (1 / 2.4) - 0.055);
const decodeSrgb = (c: number) => (c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4);

/** One car of the view: its body matrix and its paint (linear RGB). */
interface ImpostorCar {
  body: Float32Array;
  paint: readonly number[];
}

/**
 * The cars far enough to be pictures (book chapter 9, 9.4.2 #2: "use the billboard cloud instead of the
 * textured model when the car is far enough from the viewer"): the cars of the `carImpostors` view
 * (those whose projected diagonal is under `carImpostorPixels`, render/impostors/car-impostor-rule.ts)
 * drawn as the five faces of their box, each textured with an orthographic picture of the car
 * (render/impostors/car-cloud.ts), made once from the pieces of the first car this pass sees, into the lit
 * scene after its opaque surfaces, alpha tested. `carImpostor=debug` tints them magenta.
 */
export class CarImpostorPass implements Pass<{ cars: ViewRef }> {
  readonly name = 'car-impostors';
  /** Cars drawn as impostors in the last frame (state().render.impostors.cars). */
  carsDrawn = 0;
  private readonly context: GLContext;
  private cloud: { built: CarCloud; mesh: GpuMesh; atlas: Texture; key: string } | null = null;
  private readonly inverse = mat4.create();

  constructor(context: GLContext) {
    this.context = context;
  }

  setup(b: PassBuilder) {
    b.write('scene.color');
    b.write('scene.depth');
    return { cars: b.view(carImpostorViewName) };
  }

  execute(frame: Frame, { cars }: { cars: ViewRef }): void {
    this.carsDrawn = 0;
    const view = cars.view;
    const found = impostorCars(view.batches);
    if (found.length === 0) return;
    const cloud = this.ensureCloud(view.batches, found);
    const { state } = frame.context;
    const program = usePictureProgram(frame, view.camera.viewProjection, cloud.atlas, {
      name: 'car-cloud',
      vertex: carVertex,
      fragment: carFragment,
      defines: { DEBUG_TINT: frame.settings.carImpostor === 'debug' },
    });
    cloud.mesh.plain.triangles.bind();
    for (const car of found) {
      program.setMat4('uModel', car.body);
      program.setVec3('uPaint', car.paint);
      state.drawElements(state.gl.TRIANGLES, cloud.mesh.triangleIndexCount, cloud.mesh.indexType);
    }
    state.bindVertexArray(null);
    this.carsDrawn = found.length;
  }

  /** The cloud, built the first time from the pieces of the first car of `found`. */
  private ensureCloud(batches: readonly DrawBatch[], found: readonly ImpostorCar[]) {
    // Made again when the car model changes (its pieces are other meshes).
    const key = batches
      .filter((b) => b.item.group === 'cars')
      .map((b) => b.item.mesh.name)
      .join();
    if (this.cloud && this.cloud.key === key) return this.cloud;
    this.cloud?.atlas.dispose();
    const body = found[0].body;
    mat4.invert(this.inverse, body);
    const parts: CarCloudPart[] = [];
    const distance = (a: ArrayLike<number>, b: ArrayLike<number>) =>
      Math.hypot(a[12] - b[12], a[13] - b[13], a[14] - b[14]);
    for (const batch of batches) {
      const { item } = batch;
      if (item.group !== 'cars') continue;
      for (let i = 0; i < batch.count; i++) {
        const model = batch.matrices.subarray(16 * i, 16 * i + 16);
        // This car's pieces only: a body piece shares its body matrix, a wheel is nearest its own body.
        const mine =
          item.carPart === 'wheel'
            ? found.every((other) => distance(model, body) <= distance(model, other.body))
            : distance(model, body) < 1e-3;
        if (!mine) continue;
        const colour =
          item.material.baseColorSpace === 'srgb'
            ? item.material.baseColor
            : item.material.baseColor.map(encodeSrgb);
        parts.push({
          positions: item.mesh.triangles.positions,
          indices: item.mesh.triangles.indices,
          matrix: mat4.multiply(mat4.create(), this.inverse, model),
          colour,
          paint: item.carPart === 'paint',
        });
      }
    }
    const built = carCloud(parts);
    const mesh = new GpuMesh(this.context, 'car.cloud', {
      positions: built.positions,
      uvs: built.uvs,
      indices: built.indices,
    });
    const atlas = new Texture(this.context, {
      width: built.atlas.width,
      height: built.atlas.height,
      data: built.atlas.texels,
      filter: 'nearest',
    });
    this.cloud = { built, mesh, atlas, key };
    return this.cloud;
  }
}

/** The cars of the view, one each: from the paint pieces' copies (each with its paint), or the bodies'. */
function impostorCars(batches: readonly DrawBatch[]): ImpostorCar[] {
  const paints = batches.filter((b) => b.item.carPart === 'paint' && b.count > 0);
  const source = paints.length > 0 ? paints : batches.filter((b) => b.item.carPart === 'body' && b.count > 0);
  const seen = new Set<string>();
  const out: ImpostorCar[] = [];
  for (const batch of source) {
    const material = batch.item.material;
    const paint =
      batch.item.carPart !== 'paint'
        ? [1, 1, 1]
        : material.baseColorSpace === 'srgb'
          ? material.baseColor.map(decodeSrgb)
          : material.baseColor;
    for (let i = 0; i < batch.count; i++) {
      const body = batch.matrices.subarray(16 * i, 16 * i + 16);
      const key = `${body[12].toFixed(3)},${body[13].toFixed(3)},${body[14].toFixed(3)}`;
      if (seen.has(key)) continue;
      seen.add(key);
      out.push({ body: body.slice(), paint });
    }
  }
  return out;
}
