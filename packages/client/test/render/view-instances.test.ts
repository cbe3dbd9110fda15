import { carMaterials } from '@nvmc/scene';
import { mat4 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import type { Buffer } from '../../src/gl/buffer';
import type { DrawItem } from '../../src/render/frame';
import type { GpuMesh } from '../../src/render/gpu-mesh';
import { ViewBatches } from '../../src/render/views';
import { recordingContext } from '../helpers/recording-gl';

/** An item of `copies` copies whose mesh records where its instanced vertex arrays read. */
function item(name: string, copies: number, reads: { name: string; first: number; buffer: Buffer }[]) {
  const mesh = {
    name,
    withInstances: (buffer: Buffer, first = 0) => {
      reads.push({ name, first, buffer });
      return { triangles: null, edges: null };
    },
  } as unknown as GpuMesh;
  return {
    mesh,
    instances: Array.from(
      { length: copies },
      (_, k) => mat4.fromTranslation(mat4.create(), [k, 0, 0]) as Float32Array,
    ),
    material: carMaterials().body,
    edgeColor: [0, 0, 0],
    localBounds: [0, 0, 0, 1, 1, 1],
  } satisfies DrawItem;
}

/** Keeps the first `count` copies of the item of batch `index`, as the culler would. */
function keep(view: ViewBatches, index: number, count: number) {
  const batch = view.batches[index];
  batch.count = count;
  for (let k = 0; k < count; k++) batch.matrices.set(batch.item.instances[k], k * 16);
}

describe("a view's instance matrices in one buffer", () => {
  it('uploads every item in one call, each in its own region, up to the last copy drawn', () => {
    const { context, calls } = recordingContext();
    const reads: { name: string; first: number; buffer: Buffer }[] = [];
    const trees = item('trees', 3, reads);
    const lamps = item('lamps', 2, reads);
    const cars = item('cars', 4, reads);
    const view = new ViewBatches([trees, lamps, cars], context);
    keep(view, 0, 2);
    keep(view, 1, 2);
    view.upload();
    const uploads = calls.filter(([name]) => name === 'bufferSubData');
    // Trees hold matrices 0–2, lamps 3–4, cars 5–8: the lamps' last copy ends at float 5 × 16.
    expect(uploads).toHaveLength(1);
    expect(uploads[0][5]).toBe(5 * 16);
    expect(view.instanceFloats).toBe((3 + 2 + 4) * 16);
    expect(reads.map(({ name, first }) => [name, first])).toEqual([
      ['trees', 0],
      ['lamps', 3],
    ]);
    const data = uploads[0][3] as Float32Array;
    // The second tree's x, the first and second lamps' x, where their regions say.
    expect([data[1 * 16 + 12], data[3 * 16 + 12], data[4 * 16 + 12]]).toEqual([1, 0, 1]);
    expect(view.batches[1].arrays).not.toBeNull();
    // The next frame draws the cars too: the same buffer, the vertex arrays made once, one call.
    calls.length = 0;
    keep(view, 2, 1);
    view.upload();
    expect(calls.filter(([name]) => name === 'bufferSubData').map((c) => c[5])).toEqual([(5 + 1) * 16]);
    expect(calls.some(([name]) => name === 'createBuffer')).toBe(false);
    expect(reads.map(({ name, first }) => [name, first])).toEqual([
      ['trees', 0],
      ['lamps', 3],
      ['cars', 5],
    ]);
  });

  it('lays the regions out anew when an item gains copies (a car joins)', () => {
    const { context, calls } = recordingContext();
    const reads: { name: string; first: number; buffer: Buffer }[] = [];
    const cars = item('cars', 2, reads);
    const lamps = item('lamps', 2, reads);
    const view = new ViewBatches([cars, lamps], context);
    keep(view, 0, 2);
    keep(view, 1, 1);
    view.upload();
    // Two more cars: the culler makes the batch room for four.
    cars.instances.push(...item('more', 2, []).instances);
    view.batches[0].matrices = new Float32Array(4 * 16);
    keep(view, 0, 4);
    keep(view, 1, 1);
    calls.length = 0;
    view.upload();
    expect(calls.filter(([name]) => name === 'deleteBuffer')).toHaveLength(1);
    expect(calls.filter(([name]) => name === 'bufferSubData').map((c) => c[5])).toEqual([(4 + 1) * 16]);
    expect(view.instanceFloats).toBe((4 + 2) * 16);
    // The lamps now start after four cars.
    expect(reads.slice(2).map(({ name, first }) => [name, first])).toEqual([
      ['cars', 0],
      ['lamps', 4],
    ]);
  });
});
