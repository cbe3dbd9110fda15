import type { Vec3 } from '@nvmc/core';
import type { CarModel } from '@nvmc/scene';
import { cylinder, type Material, quad, sphere, splitCreases } from '@nvmc/scene';
import { mat4 } from 'gl-matrix';
import type { GLContext } from '../gl/context';
import { CarDrawItems, meshBox } from '../render/car-hierarchy';
import type { CameraMatrices, DrawItem } from '../render/frame';
import { uploadMesh } from '../render/gpu-mesh';
import type { LabParams } from './lab-params';

/** The samples' roughness, one column each (left to right), and metalness, one row each (top down). */
export const labRoughness = [0.05, 0.25, 0.5, 0.75, 1] as const;
export const labMetalness = [0, 0.5, 1] as const;

/** The patch mode's square: side 2 · `patchHalfSize` m in the plane z = 0, facing +z, the eye on its axis. */
export const patchHalfSize = 1.5;
export const patchEye: Vec3 = [0, 0, 4];

/** Where the car's turntable stands and how fast it turns (radians per second). */
const turntableCentre: Vec3 = [4.2, 0, 1];
const turntableSpeed = 0.4;

function material(name: string, baseColor: Vec3, look: Partial<Material> = {}): Material {
  return {
    name,
    baseColor,
    baseColorSpace: 'linear',
    roughness: 0.8,
    metalness: 0,
    specular: 0.5,
    emission: [0, 0, 0],
    textures: {},
    alphaMode: 'opaque',
    ...look,
  };
}

function staticItem(
  context: GLContext,
  name: string,
  mesh: ReturnType<typeof sphere>,
  material: Material,
  matrices: Float32Array[],
): DrawItem {
  return {
    mesh: uploadMesh(context, `lab.${name}`, mesh, false),
    instances: matrices,
    material,
    edgeColor: [0, 0, 0],
    localBounds: meshBox(mesh),
    group: 'scenery',
  };
}

const placed = (translate: Vec3, scale: Vec3 = [1, 1, 1], rotateX = 0): Float32Array => {
  const m = mat4.create();
  mat4.translate(m, m, translate);
  if (rotateX !== 0) mat4.rotateX(m, m, rotateX);
  mat4.scale(m, m, scale);
  return m as Float32Array;
};

/**
 * What the material lab shows (book chapter 6, the reflection models side by side): spheres of rising
 * roughness (columns) and metalness (rows) over a floor, and the car model on a turntable beside them;
 * or, for the analytic read-back tests, one flat patch facing the eye.
 */
export class LabScene {
  readonly items: DrawItem[];
  readonly cars: CarDrawItems | null;
  readonly patch: Material | null;
  private readonly eye: Vec3;
  private readonly target: Vec3;

  constructor(context: GLContext, carModel: CarModel, params: LabParams) {
    if (params.patch) {
      const { baseColor, roughness, metalness } = params.patch;
      this.patch = material('lab.patch', baseColor, { roughness, metalness });
      this.items = [
        staticItem(context, 'patch', quad({ resolution: 8 }), this.patch, [
          placed([0, 0, 0], [patchHalfSize, patchHalfSize, 1]),
        ]),
      ];
      this.cars = null;
      this.eye = patchEye;
      this.target = [0, 0, 0];
      return;
    }
    this.patch = null;
    const ball = sphere({ subdivisions: 4 });
    this.items = [];
    labMetalness.forEach((metalness, row) => {
      labRoughness.forEach((roughness, column) => {
        const name = `sphere.r${roughness}.m${metalness}`;
        const look = material(name, [0.95, 0.6, 0.25], { roughness, metalness });
        this.items.push(
          staticItem(context, name, ball, look, [
            placed([-8.2 + 2 * column, 1.1 + 2 * (2 - row), 0], [0.8, 0.8, 0.8]),
          ]),
        );
      });
    });
    const floor = material('lab.floor', [0.18, 0.18, 0.2], { roughness: 0.9 });
    this.items.push(
      staticItem(context, 'floor', quad({ resolution: 4 }), floor, [
        placed([0, 0, 0], [14, 14, 1], -Math.PI / 2),
      ]),
    );
    // The turntable: a low disc, its rim's normals split from its top's (a crease).
    const disc = splitCreases(cylinder({ resolution: 64, radius: 1, height: 1 }), 40);
    const table = material('lab.turntable', [0.05, 0.05, 0.06], { roughness: 0.4, metalness: 0.8 });
    this.items.push(
      staticItem(context, 'turntable', disc, table, [placed(turntableCentre, [2.8, 0.08, 2.8])]),
    );
    this.cars = new CarDrawItems(context, carModel);
    this.items.push(...this.cars.items.filter((item) => item.playerCar));
    this.eye = [-1.6, 3.8, 13.5];
    this.target = [-1.6, 2.3, 0];
  }

  /** Turns the car on its turntable to where it is `seconds` after the lab opened. */
  turn(seconds: number): number {
    const angle = (seconds * turntableSpeed) % (2 * Math.PI);
    if (!this.cars) return angle;
    // The book's car frame has columns −x, y, −z: a half turn more than the body's own rotation.
    const frame = mat4.create();
    mat4.translate(frame, frame, [turntableCentre[0], 0.08, turntableCentre[2]]);
    mat4.rotateY(frame, frame, angle + Math.PI);
    this.cars.place([{ id: 0, player: true, frame, steerAngle: 0, wheelSpin: 0 }], { animateWheels: false });
    return angle;
  }

  /** The lab's camera for a canvas of this aspect. */
  camera(aspect: number): CameraMatrices {
    const view = mat4.lookAt(mat4.create(), this.eye, this.target, [0, 1, 0]);
    const fovY = this.patch ? Math.PI / 3 : Math.PI / 4;
    const projection = mat4.perspective(mat4.create(), fovY, aspect, 0.1, 100);
    return { view, projection, viewProjection: mat4.multiply(mat4.create(), projection, view) };
  }
}
