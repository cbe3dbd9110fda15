import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { defaultArcadeSpec } from '@nvmc/core';
import { describe, expect, it } from 'vitest';
import { readGltf } from '../../src/gltf/read-gltf';
import { carModelFromModel } from '../../src/model/car-model';
import { worldMatrices } from '../../src/model/model';

const carFile = fileURLToPath(new URL('../../../../assets/cars/nvmc-car.glb', import.meta.url));
const carBytes = () => new Uint8Array(readFileSync(carFile));

describe('readGltf: the built-in car', () => {
  it('has the car node, the body and four wheels, eight materials', async () => {
    const model = await readGltf(carBytes(), 'nvmc-car.glb');
    expect(model.nodes.map((n) => n.name)).toEqual([
      'car',
      'body',
      'wheel.frontLeft',
      'wheel.frontRight',
      'wheel.rearLeft',
      'wheel.rearRight',
    ]);
    expect(model.roots).toEqual([0]);
    expect(model.nodes[0].children).toEqual([1, 2, 3, 4, 5]);
    expect(model.materials.map((m) => m.name)).toEqual([
      'paint',
      'glass',
      'chrome',
      'trim',
      'headlight',
      'tailLight',
      'tyre',
      'rim',
    ]);
    // One body mesh (a primitive per material) and one wheel mesh the four wheel nodes share.
    expect(model.meshes.map((m) => [m.name, m.primitives.length])).toEqual([
      ['body', 7],
      ['wheel', 2],
    ]);
    expect(new Set(model.nodes.slice(2).map((n) => n.mesh))).toEqual(new Set([1]));
  });

  it('reads PBR metallic-roughness factors and KHR_materials_emissive_strength', async () => {
    const model = await readGltf(carBytes(), 'nvmc-car.glb');
    const byName = Object.fromEntries(model.materials.map((m) => [m.name, m]));
    expect(byName.chrome.metalness).toBe(1);
    expect(byName.chrome.roughness).toBeCloseTo(0.08, 6);
    expect(byName.glass.alphaMode).toBe('blend');
    // Emissive factor [1, 0.96, 0.85] times the strength 4.
    expect(byName.headlight.emission.map((e) => Math.round(e * 100) / 100)).toEqual([4, 3.84, 3.4]);
    expect(byName.paint.emission).toEqual([0, 0, 0]);
    for (const mesh of model.meshes)
      for (const { mesh: m } of mesh.primitives) {
        expect(m.normals?.length).toBe(m.positions.length);
        expect(m.uvs?.length).toBe((m.positions.length / 3) * 2);
      }
  });

  it('fits the physics car box: 4.4 m by 1.8 m, standing on the ground, the wheels on the axles', async () => {
    const model = await readGltf(carBytes(), 'nvmc-car.glb');
    const car = carModelFromModel(model, defaultArcadeSpec);
    expect(car.scale).toBeCloseTo(1, 3);
    expect(car.box.max[2] - car.box.min[2]).toBeCloseTo(defaultArcadeSpec.length, 3);
    expect(car.box.max[0] - car.box.min[0]).toBeCloseTo(defaultArcadeSpec.width, 3);
    expect(car.box.min[1]).toBeCloseTo(0, 3);
    expect(car.wheels.map((w) => [w.name, w.steers, w.sharesPiecesWith])).toEqual([
      ['wheel.frontLeft', true, 0],
      ['wheel.frontRight', true, 0],
      ['wheel.rearLeft', false, 0],
      ['wheel.rearRight', false, 0],
    ]);
    expect(car.wheels[0].hub[2]).toBeCloseTo(defaultArcadeSpec.centreToFrontAxle, 2);
    expect(car.wheels[2].hub[2]).toBeCloseTo(-defaultArcadeSpec.centreToRearAxle, 2);
    expect(car.wheels[0].hub[1]).toBeCloseTo(defaultArcadeSpec.wheelRadius, 2);
    expect(car.body.map((p) => p.material.name)).toEqual([
      'paint',
      'glass',
      'headlight',
      'tailLight',
      'chrome',
      'trim',
    ]);
  });

  it('scales a model twice as large down to the box, and turns one lying along x', async () => {
    const model = await readGltf(carBytes(), 'nvmc-car.glb');
    const turned = structuredClone(model);
    // The root node scaled 2× and turned a quarter turn about y (columns: x → −z, z → x).
    turned.nodes[0].matrix = Float32Array.from([0, 0, -2, 0, 0, 2, 0, 0, 2, 0, 0, 0, 5, 1, 3, 1]);
    expect(worldMatrices(turned)[1][0]).toBe(0);
    const car = carModelFromModel(turned, defaultArcadeSpec);
    expect(car.scale).toBeCloseTo(0.5, 3);
    expect(car.box.max[2] - car.box.min[2]).toBeCloseTo(defaultArcadeSpec.length, 3);
    expect(car.box.max[0] - car.box.min[0]).toBeCloseTo(defaultArcadeSpec.width, 3);
    expect(car.box.min[1]).toBeCloseTo(0, 3);
  });
});

describe('readGltf: a broken file', () => {
  it('rejects bytes that are not glTF, naming the file', async () => {
    await expect(readGltf(new TextEncoder().encode('<html>404</html>'), 'cars/missing.glb')).rejects.toThrow(
      /^model: cars\/missing\.glb: not a glTF 2\.0 file: neither a GLB .*nor glTF JSON/,
    );
  });

  it('rejects a GLB cut short, naming the file', async () => {
    const bytes = carBytes();
    await expect(readGltf(bytes.subarray(0, 2000), 'short.glb')).rejects.toThrow(
      /^model: short\.glb: not a glTF 2\.0 file: /,
    );
  });

  it('rejects a primitive with an index past its vertices, naming the mesh and primitive', async () => {
    const json = {
      asset: { version: '2.0' },
      buffers: [{ byteLength: 42, uri: `data:application/octet-stream;base64,${triangleBuffer(7)}` }],
      bufferViews: [
        { buffer: 0, byteOffset: 0, byteLength: 36 },
        { buffer: 0, byteOffset: 36, byteLength: 6 },
      ],
      accessors: [
        { bufferView: 0, componentType: 5126, count: 3, type: 'VEC3', min: [0, 0, 0], max: [1, 1, 0] },
        { bufferView: 1, componentType: 5123, count: 3, type: 'SCALAR' },
      ],
      meshes: [{ name: 'body', primitives: [{ attributes: { POSITION: 0 }, indices: 1 }] }],
      nodes: [{ name: 'car', mesh: 0 }],
      scenes: [{ nodes: [0] }],
    };
    await expect(readGltf(new TextEncoder().encode(JSON.stringify(json)), 'bad.gltf')).rejects.toThrow(
      'model: bad.gltf: mesh "body" primitive 0 index 2 is 7, past its 3 vertices',
    );
  });
});

/** A triangle's three positions then the indices 0, 1, `last`, base64. */
function triangleBuffer(last: number): string {
  const bytes = new Uint8Array(42);
  new Float32Array(bytes.buffer, 0, 9).set([0, 0, 0, 1, 0, 0, 0, 1, 0]);
  new Uint16Array(bytes.buffer, 36, 3).set([0, 1, last]);
  return Buffer.from(bytes).toString('base64');
}
