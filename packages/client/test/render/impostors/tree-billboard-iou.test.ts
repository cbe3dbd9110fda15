import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { parseRace } from '@nvmc/core';
import { raceMaterials, treeMesh } from '@nvmc/scene';
import { mat4, vec4 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { billboardCamera, billboardFrame } from '../../../src/render/impostors/billboard-frame';
import {
  rasteriseMesh,
  treePicture,
  treePictureHalfWidth,
  treePictureSize,
} from '../../../src/render/impostors/tree-picture';

// The tree billboard against the tree mesh it stands for, on the CPU (reference code of the browser's
// draw): both projected by the same perspective camera at mid distance, their pixel masks compared.
const [width, height] = [160, 160];

function project(viewProjection: mat4) {
  return (x: number, y: number, z: number): [number, number, number] => {
    const clip = vec4.transformMat4(vec4.create(), [x, y, z, 1], viewProjection);
    return [
      ((clip[0] / clip[3] + 1) / 2) * width,
      ((clip[1] / clip[3] + 1) / 2) * height,
      -clip[2] / clip[3],
    ];
  };
}

/** Mask of the tree mesh (trunk and crown, scaled to `treeHeight`, at the origin, turned by `yaw`). */
function meshMask(viewProjection: mat4, treeHeight: number, yaw: number): Uint8Array {
  const model = mat4.create();
  mat4.rotateY(model, model, yaw);
  mat4.scale(model, model, [treeHeight, treeHeight, treeHeight]);
  const mvp = mat4.multiply(mat4.create(), viewProjection, model);
  const { trunk, crown } = treeMesh();
  const grid = rasteriseMesh(trunk, project(mvp), width, height);
  rasteriseMesh(crown, project(mvp), width, height, 1, grid);
  return Uint8Array.from(grid.triangle, (t) => (t >= 0 ? 1 : 0));
}

/** Mask of the billboard: each pixel's ray meets the quad where the picture's alpha is ≥ 0.5 (alpha test). */
function billboardMask(
  view: mat4,
  viewProjection: mat4,
  treeHeight: number,
  alpha: (u: number, v: number) => number,
) {
  const frame = billboardFrame('axis', [0, 0, 0], billboardCamera(view));
  const inverse = mat4.invert(mat4.create(), viewProjection)!;
  const eye = billboardCamera(view).eye;
  const mask = new Uint8Array(width * height);
  const middle = [0, 0.5 * treeHeight, 0];
  for (let y = 0; y < height; y++)
    for (let x = 0; x < width; x++) {
      const ndc = [((x + 0.5) / width) * 2 - 1, ((y + 0.5) / height) * 2 - 1];
      const far = vec4.transformMat4(vec4.create(), [ndc[0], ndc[1], 1, 1], inverse);
      const d = [far[0] / far[3] - eye[0], far[1] / far[3] - eye[1], far[2] / far[3] - eye[2]];
      // Ray–plane: (eye + t d − middle) · z_B = 0.
      const denominator = d[0] * frame.z[0] + d[1] * frame.z[1] + d[2] * frame.z[2];
      const t =
        ((middle[0] - eye[0]) * frame.z[0] +
          (middle[1] - eye[1]) * frame.z[1] +
          (middle[2] - eye[2]) * frame.z[2]) /
        denominator;
      const p = [eye[0] + t * d[0] - middle[0], eye[1] + t * d[1] - middle[1], eye[2] + t * d[2] - middle[2]];
      const u =
        (p[0] * frame.x[0] + p[1] * frame.x[1] + p[2] * frame.x[2]) / (treePictureHalfWidth * treeHeight);
      const v = (p[0] * frame.y[0] + p[1] * frame.y[1] + p[2] * frame.y[2]) / treeHeight + 0.5;
      if (Math.abs(u) <= 1 && v >= 0 && v <= 1 && alpha(u * 0.5 + 0.5, v) >= 0.5) mask[y * width + x] = 1;
    }
  return mask;
}

function iou(a: Uint8Array, b: Uint8Array): number {
  let both = 0;
  let either = 0;
  for (let i = 0; i < a.length; i++) {
    both += a[i] & b[i];
    either += a[i] | b[i];
  }
  return both / either;
}

describe('the tree billboard of client 9.2', () => {
  const racePath = join(import.meta.dirname, '..', '..', '..', '..', '..', 'races', 'city.json');
  const materials = raceMaterials(parseRace(readFileSync(racePath, 'utf8'), { fileName: 'city' }).race);
  const picture = treePicture(materials.treeCrown.baseColor, materials.treeTrunk.baseColor);
  const alpha = (u: number, v: number) => {
    const x = Math.min(treePictureSize.width - 1, Math.floor(u * treePictureSize.width));
    const y = Math.min(treePictureSize.height - 1, Math.floor(v * treePictureSize.height));
    return picture.texels[(y * treePictureSize.width + x) * 4 + 3] / 255;
  };

  it('covers nearly the same pixels as the tree mesh at mid distance (IoU ≥ 0.8), from every side', () => {
    const treeHeight = 6;
    const projection = mat4.perspective(mat4.create(), Math.PI / 3, 1, 0.5, 500);
    for (const [angle, yaw, elevation] of [
      [0, 0, 2],
      [1.1, 0.4, 6],
      [2.5, 1.3, 1.5],
      [4, 2.2, 1],
    ]) {
      const eye = [14 * Math.sin(angle), elevation, 14 * Math.cos(angle)];
      const view = mat4.lookAt(mat4.create(), eye, [0, 0.5 * treeHeight, 0], [0, 1, 0]);
      const viewProjection = mat4.multiply(mat4.create(), projection, view);
      const mesh = meshMask(viewProjection, treeHeight, yaw);
      const board = billboardMask(view, viewProjection, treeHeight, alpha);
      expect(mesh.reduce((s, v) => s + v, 0)).toBeGreaterThan(800);
      expect(iou(mesh, board), `view ${angle}`).toBeGreaterThanOrEqual(0.8);
    }
  });

  it('is made the same every time, transparent around the tree and opaque on its crown', () => {
    const again = treePicture(materials.treeCrown.baseColor, materials.treeTrunk.baseColor);
    expect(again.texels).toEqual(picture.texels);
    expect(alpha(0.02, 0.95)).toBe(0);
    expect(alpha(0.5, 0.5)).toBe(1);
    expect(alpha(0.5, 0.1)).toBe(1); // the trunk
    expect(alpha(0.1, 0.1)).toBe(0); // beside the trunk
  });
});
