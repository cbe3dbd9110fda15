import { describe, expect, it } from 'vitest';
import { carModelFromModel } from '../../src/model/car-model';
import { readObj } from '../../src/obj/read-obj';

/** A box 4 long in x, 1 high, 2 wide in z, lifted 1 off the ground: an OBJ car lying along x. */
const boxObj = `mtllib box.mtl
o box
v -2 1 -1
v 2 1 -1
v 2 2 -1
v -2 2 -1
v -2 1 1
v 2 1 1
v 2 2 1
v -2 2 1
usemtl shell
f 1 4 3 2
f 5 6 7 8
f 1 2 6 5
f 4 8 7 3
f 1 5 8 4
f 2 3 7 6
`;
const boxMtl = `newmtl shell
Kd 0.2 0.4 0.6
Ke 0 0 0
Ns 98
`;

describe("readObj (the book's OBJ car, with @loaders.gl/obj)", () => {
  it("reads the faces as triangles, the MTL's first material, and fits the box turned along z", () => {
    const model = readObj(boxObj, 'box.obj', boxMtl);
    const [primitive] = model.meshes[0].primitives;
    // Six quads, two triangles each.
    expect(primitive.mesh.indices.length / 3).toBe(12);
    expect(primitive.mesh.normals?.length).toBe(primitive.mesh.positions.length);
    expect(model.materials[0].name).toBe('shell');
    expect(model.materials[0].baseColor.map((c) => Math.round(c * 10) / 10)).toEqual([0.2, 0.4, 0.6]);
    expect(model.materials[0].roughness).toBeCloseTo(Math.sqrt(2 / 100), 6);
    const car = carModelFromModel(model, { length: 4.4, width: 1.8 });
    // Turned a quarter turn (its 4 m side along z) and scaled by the tighter of 4.4 / 4 and 1.8 / 2: the
    // width binds, 0.9; centred and standing on the ground.
    expect(car.scale).toBeCloseTo(0.9, 6);
    expect(car.box.max[2] - car.box.min[2]).toBeCloseTo(3.6, 5);
    expect(car.box.max[0] - car.box.min[0]).toBeCloseTo(1.8, 5);
    expect(car.box.min[1]).toBeCloseTo(0, 6);
    expect(car.wheels).toEqual([]);
  });

  it('without an MTL, the one material is the paint', () => {
    expect(readObj(boxObj, 'box.obj').materials[0].name).toBe('paint');
  });

  it('rejects a file that is not OBJ, and one with no faces, naming it', () => {
    expect(() => readObj('<html>not found</html>', 'cars/book.obj')).toThrow(
      'model: cars/book.obj: not an OBJ file: Unexpected line: "<html>not found</html>"',
    );
    expect(() => readObj('# a car, one day\nv 0 0 0\n', 'cars/book.obj')).toThrow(
      'model: cars/book.obj: not an OBJ file, or one with no faces (no "f" lines)',
    );
  });
});
