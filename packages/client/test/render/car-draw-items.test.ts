import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { carFrame, defaultArcadeSpec } from '@nvmc/core';
import { carModelFromModel } from '@nvmc/scene';
import { readGltf } from '@nvmc/scene/readers';
import { type mat4, vec3 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { CarDrawItems, ghostLook, type PlacedCar, pickedPaintSlots } from '../../src/render/car-hierarchy';
import { carPaints, pickedPaint } from '../../src/render/car-paint';
import { recordingContext } from '../helpers/recording-gl';

const glb = fileURLToPath(new URL('../../../../assets/cars/nvmc-car.glb', import.meta.url));

async function builtInCar() {
  const model = await readGltf(new Uint8Array(readFileSync(glb)), 'nvmc-car.glb');
  return new CarDrawItems(recordingContext().context, carModelFromModel(model, defaultArcadeSpec));
}

const at = (id: number, player: boolean, x: number, steerAngle = 0): PlacedCar => ({
  id,
  player,
  frame: carFrame([x, 0, 0], 0),
  steerAngle,
  wheelSpin: 0,
});

describe('CarDrawItems: the cars drawn from the built-in glTF car', () => {
  it('has, for the player and for the others, the five unpainted body pieces, a paint per colour and the two wheel pieces', async () => {
    const cars = await builtInCar();
    const names = cars.items.map((i) => i.material.name);
    // 5 + 8 paints + the picked paints' slots + 2 wheel pieces, twice; then the ghost's 6 body pieces
    // (the paint among them) and 2 wheel pieces.
    expect(cars.items.length).toBe(2 * (5 + carPaints.length + pickedPaintSlots + 2) + 6 + 2);
    expect(names.slice(0, 5)).toEqual(['glass', 'headlight', 'tailLight', 'chrome', 'trim']);
    expect(cars.items.filter((i) => i.playerCar).length).toBe((cars.items.length - 8) / 2);
    // Uploaded once each: the player's items and the others' share the GPU meshes.
    expect(new Set(cars.items.map((i) => i.mesh)).size).toBe(6 + 2);
    // No wireframe on a smooth model.
    expect(cars.items.every((i) => !i.mesh.hasEdges)).toBe(true);
  });

  it('paints each car by its id, the player in its own items, four wheels per car', async () => {
    const cars = await builtInCar();
    cars.place([at(0, true, 0), at(1, false, 5), at(2, false, 10), at(1 + carPaints.length, false, 15)], {
      animateWheels: true,
    });
    const drawn = cars.items
      .filter((i) => i.instances.length > 0)
      .map((i) => `${i.playerCar ? 'player' : 'other'} ${i.material.name} ×${i.instances.length}`);
    expect(drawn).toEqual([
      'player glass ×1',
      'player headlight ×1',
      'player tailLight ×1',
      'player chrome ×1',
      'player trim ×1',
      // Paint 0 is the model's own.
      'player paint ×1',
      'player tyre ×4',
      'player rim ×4',
      'other glass ×3',
      'other headlight ×3',
      'other tailLight ×3',
      'other chrome ×3',
      'other trim ×3',
      // Ids 1 and 9 wear paint 1, id 2 paint 2.
      'other paint.1 ×2',
      'other paint.2 ×1',
      'other tyre ×12',
      'other rim ×12',
    ]);
    const paint1 = cars.items.find((i) => !i.playerCar && i.material.name === 'paint.1')!;
    expect(paint1.material.baseColor).toEqual(carPaints[1]);
    // The body of car 9 (the second wearing paint 1) is where that car is, 15 m along (model −x, book frame).
    const origin = vec3.transformMat4(vec3.create(), [0, 0, 0], paint1.instances[1] as mat4);
    expect(origin[0]).toBeCloseTo(15, 6);
  });

  it("paints a car in the colour its player picked, one slot per colour, the id's paint past the slots", async () => {
    const cars = await builtInCar();
    const blue = pickedPaint('#1e90ff');
    const picked = (id: number, player: boolean, x: number, colour: string): PlacedCar => ({
      ...at(id, player, x),
      paint: pickedPaint(colour),
    });
    // Two others share blue; then more colours than slots.
    const others = Array.from({ length: pickedPaintSlots }, (_, k) =>
      picked(3 + k, false, 20 + k, `#0000${(k + 1).toString(16).padStart(2, '0')}`),
    );
    cars.place(
      [
        picked(0, true, 0, '#1e90ff'),
        picked(1, false, 5, '#1e90ff'),
        picked(2, false, 10, '#1e90ff'),
        ...others,
      ],
      { animateWheels: false },
    );
    const paintsDrawn = cars.items
      .filter((i) => i.instances.length > 0 && /paint/.test(i.material.name))
      .map((i) => `${i.playerCar ? 'player' : 'other'} ${i.material.name} ×${i.instances.length}`);
    expect(paintsDrawn).toEqual([
      'player paint.picked0 ×1',
      // The last other car finds no free slot: it wears the paint of its id, 3 + 7 = 10 → paint 2.
      'other paint.2 ×1',
      'other paint.picked0 ×2',
      ...Array.from({ length: pickedPaintSlots - 1 }, (_, k) => `other paint.picked${k + 1} ×1`),
    ]);
    const playerPaint = cars.items.find((i) => i.playerCar && i.material.name === 'paint.picked0')!;
    expect(playerPaint.material.baseColor).toEqual(blue);
    expect(playerPaint.material.baseColorSpace).toBe('srgb');
    expect(blue).toEqual([0x1e / 255, 0x90 / 255, 1]);
    // Next frame without picked paints: the slots are free again and the cars wear their ids' paints.
    cars.place([at(0, true, 0), at(1, false, 5)], { animateWheels: false });
    expect(cars.items.filter((i) => i.instances.length > 0 && /picked/.test(i.material.name))).toEqual([]);
    expect(() => pickedPaint('red')).toThrow(/"red" is not a colour of the form #rrggbb/);
  });

  it('draws the ghost as a see-through car that casts no shadow, only when given a pose', async () => {
    const cars = await builtInCar();
    const ghosts = () => cars.items.filter((i) => i.material.name.endsWith('.ghost'));
    expect(ghosts().length).toBe(8);
    for (const item of ghosts()) {
      expect(item.material).toMatchObject({
        alphaMode: 'blend',
        opacity: ghostLook.opacity,
        baseColor: ghostLook.baseColor,
      });
      expect(item.castsShadow).toBe(false);
    }
    // Every other car item casts.
    expect(cars.items.filter((i) => i.castsShadow === false).length).toBe(8);
    cars.place([at(0, true, 0)], { animateWheels: true }, at(0, false, 30));
    const drawn = ghosts().map((i) => `${i.material.name} ×${i.instances.length}`);
    expect(drawn).toEqual([
      'paint.ghost ×1',
      'glass.ghost ×1',
      'headlight.ghost ×1',
      'tailLight.ghost ×1',
      'chrome.ghost ×1',
      'trim.ghost ×1',
      'tyre.ghost ×4',
      'rim.ghost ×4',
    ]);
    const body = ghosts().find((i) => i.material.name === 'paint.ghost')!;
    expect(vec3.transformMat4(vec3.create(), [0, 0, 0], body.instances[0] as mat4)[0]).toBeCloseTo(30, 6);
    // No headlights of its own: the bodies kept are the cars'.
    expect(cars.bodyMatrices.length).toBe(1);
    cars.place([at(0, true, 0)], { animateWheels: true });
    expect(ghosts().every((i) => i.instances.length === 0)).toBe(true);
  });

  it('puts the wheels on the hubs and steers the front ones only', async () => {
    const cars = await builtInCar();
    const steer = 0.3;
    cars.place([at(0, true, 0, steer)], { animateWheels: true });
    const tyres = cars.items.find((i) => i.playerCar && i.material.name === 'tyre')!;
    const body = cars.items.find((i) => i.playerCar && i.material.name === 'glass')!.instances[0] as mat4;
    cars.hubs.forEach((hub, w) => {
      const wheel = tyres.instances[w] as mat4;
      const hubInWorld = vec3.transformMat4(vec3.create(), hub as vec3, body);
      const wheelOrigin = vec3.transformMat4(vec3.create(), [0, 0, 0], wheel);
      for (let k = 0; k < 3; k++) expect(wheelOrigin[k]).toBeCloseTo(hubInWorld[k], 5);
      // The wheel's forward against the body's: turned by the steer angle at the front only.
      const forward = (m: mat4) =>
        vec3.sub(
          vec3.create(),
          vec3.transformMat4(vec3.create(), [0, 0, 1], m),
          vec3.transformMat4(vec3.create(), [0, 0, 0], m),
        );
      const angle = Math.acos(Math.min(1, vec3.dot(forward(wheel), forward(body))));
      expect(angle).toBeCloseTo(cars.steers[w] ? steer : 0, 5);
    });
    expect(cars.steers).toEqual([true, true, false, false]);
  });
});
