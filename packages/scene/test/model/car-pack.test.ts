import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { defaultArcadeSpec } from '@nvmc/core';
import { describe, expect, it } from 'vitest';
import { carModelFromModel, packCarModel, unpackCarModel } from '../../src';
import { readGltf } from '../../src/readers';

const carFile = fileURLToPath(new URL('../../../../assets/cars/nvmc-car.glb', import.meta.url));

async function builtInCar() {
  const model = await readGltf(new Uint8Array(readFileSync(carFile)), 'nvmc-car.glb');
  return carModelFromModel(model, defaultArcadeSpec);
}

describe('the car pack: a fitted car model as bytes the client reads without a glTF reader', () => {
  it('gives back the same model: pieces, materials, meshes, wheels, box and scale', async () => {
    const car = await builtInCar();
    const back = unpackCarModel(packCarModel(car), 'test.carpack');
    expect(back.source).toBe(car.source);
    expect(back.box).toEqual(car.box);
    expect(back.scale).toBe(car.scale);
    expect(back.body.map((p) => [p.key, p.material])).toEqual(car.body.map((p) => [p.key, p.material]));
    for (const [i, piece] of car.body.entries()) {
      const mesh = back.body[i].mesh;
      expect(mesh.positions).toEqual(piece.mesh.positions);
      expect(mesh.normals).toEqual(piece.mesh.normals);
      expect(mesh.uvs).toEqual(piece.mesh.uvs);
      expect(mesh.indices).toEqual(piece.mesh.indices);
      expect(mesh.indices.constructor).toBe(piece.mesh.indices.constructor);
    }
    expect(back.wheels.map(({ pieces, ...w }) => w)).toEqual(car.wheels.map(({ pieces, ...w }) => w));
    // A wheel that shares another's pieces gets that wheel's meshes (what the renderer draws for it).
    for (const [w, wheel] of car.wheels.entries()) {
      const shared = car.wheels[wheel.sharesPiecesWith].pieces;
      expect(back.wheels[w].pieces.map((p) => p.key)).toEqual(shared.map((p) => p.key));
      for (const [i, piece] of shared.entries())
        expect(back.wheels[w].pieces[i].mesh.positions).toEqual(piece.mesh.positions);
    }
  });

  it('writes the same bytes for the same model, and shared wheels once', async () => {
    const car = await builtInCar();
    const once = packCarModel(car);
    expect(Buffer.from(packCarModel(car)).equals(Buffer.from(once))).toBe(true);
    const unshared = packCarModel({
      ...car,
      wheels: car.wheels.map((wheel, w) => ({ ...wheel, sharesPiecesWith: w })),
    });
    expect(unshared.length).toBeGreaterThan(once.length);
  });

  it('refuses what is not a pack, another version, a cut file and a slice past the end, naming the file', async () => {
    const bytes = packCarModel(await builtInCar());
    expect(() => unpackCarModel(new Uint8Array(4), 'a.carpack')).toThrow(
      'car pack: a.carpack: 4 bytes is too short for a car pack',
    );
    expect(() => unpackCarModel(new Uint8Array(readFileSync(carFile)), 'car.glb')).toThrow(
      'car pack: car.glb: not a car pack (no NVCP magic)',
    );
    const otherVersion = bytes.slice();
    new DataView(otherVersion.buffer).setUint32(4, 2, true);
    expect(() => unpackCarModel(otherVersion, 'v2.carpack')).toThrow(
      'car pack: v2.carpack: version 2, this client reads version 1',
    );
    expect(() => unpackCarModel(bytes.subarray(0, bytes.length - 8), 'cut.carpack')).toThrow(
      /car pack: cut\.carpack: wheel "wheel\.frontLeft" "wheel\.0\.rim"\.indices lies outside the file/,
    );
  });
});
