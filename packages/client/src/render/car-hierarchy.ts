import { aabb, type CarMaterials, carMaterials, type Mesh, carParts as sceneCarParts } from '@nvmc/scene';
import { mat4, type ReadonlyMat4 } from 'gl-matrix';
import type { GLContext } from '../gl/context';
import type { Box6, DrawItem } from './frame';
import { uploadMesh } from './gpu-mesh';
import { MatrixStack } from './math/matrix-stack';
import { edgeShade } from './race-draw-items';

/** What the renderer needs of a car to draw it (a `CarState` of the core has all of it). */
export interface CarPose {
  /** The book's car frame: 4×4 column-major, columns −x, y, −z, position. */
  frame: ArrayLike<number>;
  /** Front-wheel angle, radians, > 0 to the left. */
  steerAngle: number;
  /** Wheel rotation angle, radians (grows as the car rolls forward). */
  wheelSpin: number;
}

/** Where the wheels sit in the car model's space (forward +z, left +x): front-left, front-right,
 * rear-left, rear-right. */
export type WheelHubs = readonly (readonly [number, number, number])[];

/**
 * Scene builds the car facing +z (left +x), while the book's car frame (columns −x, y, −z) carries a
 * model facing −z, so the hierarchy starts by turning the car half a turn about y.
 */
const halfTurn = mat4.fromYRotation(mat4.create(), Math.PI);

export interface CarMatrixOptions {
  /** Spin and steer the wheels (§4.4.2 "Hierarchies of Frames"); off, they stay fixed to the body. */
  animateWheels: boolean;
}

/**
 * The car as a hierarchy on the matrix stack (§4.4.2 "Hierarchies of Frames", the car of client
 * 4.0): the car frame carries the body; each wheel is a child of the frame, moved to its hub, turned
 * about the vertical by the steering angle if it is a front wheel, and spun about its axle by the
 * angle it has rolled. Writes the body's matrix into `body` and the four wheels' into `wheels`.
 */
export function carPartMatrices(
  stack: MatrixStack,
  pose: CarPose,
  hubs: WheelHubs,
  { animateWheels }: CarMatrixOptions,
  body: mat4,
  wheels: readonly mat4[],
): void {
  stack.push();
  stack.load(pose.frame as ReadonlyMat4);
  stack.multiply(halfTurn);
  mat4.copy(body, stack.top);
  hubs.forEach((hub, i) => {
    stack.push();
    stack.translate(hub);
    if (animateWheels) {
      // Front wheels (the first two) steer about the vertical, then every wheel rolls about its axle (x).
      if (i < 2) stack.rotate(pose.steerAngle, [0, 1, 0]);
      stack.rotate(pose.wheelSpin, [1, 0, 0]);
    }
    mat4.copy(wheels[i], stack.top);
    stack.pop();
  });
  stack.pop();
}

/** The local bounding box of a mesh, as the culler wants it. */
export function meshBox(mesh: Mesh): Box6 {
  const { min, max } = aabb(mesh.positions);
  return [min[0], min[1], min[2], max[0], max[1], max[2]];
}

/** A car to draw, and whether it is the player's (drawn in its own colour). */
export interface PlacedCar extends CarPose {
  player: boolean;
}

type MovingItem = DrawItem & { instances: Float32Array[] };

/**
 * Every car of the session as three instanced draw items: the player's body, the other cars' bodies
 * (one copy each, in the rivals' colour) and the wheels (four per car), placed each frame by
 * `carPartMatrices`.
 */
export class CarDrawItems {
  readonly body: MovingItem;
  readonly rivalBody: MovingItem;
  readonly wheel: MovingItem;
  readonly hubs: WheelHubs;
  private readonly stack = new MatrixStack();

  /** Wheels' edges: lighter than the black tyre, so the spokes of the book's figures show. */
  static readonly wheelEdges = [0.4, 0.4, 0.4] as const;

  constructor(context: GLContext, materials: CarMaterials = carMaterials()) {
    const parts = sceneCarParts();
    this.hubs = parts.wheelOffsets;
    const uploadPart = (mesh: Mesh) => uploadMesh(context, mesh.name ?? 'car', mesh);
    this.body = {
      mesh: uploadPart(parts.body),
      instances: [],
      material: materials.body,
      edgeColor: edgeShade(materials.body.baseColor),
      localBounds: meshBox(parts.body),
      dynamic: true,
      group: 'cars',
    };
    // The same mesh as the player's body: each view keeps instance data per item, so they never mix.
    this.rivalBody = {
      ...this.body,
      instances: [],
      material: materials.rivalBody,
      edgeColor: edgeShade(materials.rivalBody.baseColor),
    };
    this.wheel = {
      mesh: uploadPart(parts.wheel),
      instances: [],
      material: materials.wheel,
      edgeColor: CarDrawItems.wheelEdges,
      localBounds: meshBox(parts.wheel),
      dynamic: true,
      group: 'cars',
    };
  }

  /** The draw items, for the culler. */
  get items(): DrawItem[] {
    return [this.body, this.rivalBody, this.wheel];
  }

  /** Places every car's body and wheels for this frame. */
  place(cars: readonly PlacedCar[], options: CarMatrixOptions): void {
    const wheelsPerCar = this.hubs.length;
    const players = cars.filter((car) => car.player).length;
    resize(this.body.instances, players);
    resize(this.rivalBody.instances, cars.length - players);
    resize(this.wheel.instances, cars.length * wheelsPerCar);
    let player = 0;
    let rival = 0;
    cars.forEach((car, c) => {
      const wheels = this.wheel.instances.slice(c * wheelsPerCar, (c + 1) * wheelsPerCar);
      const body = car.player ? this.body.instances[player++] : this.rivalBody.instances[rival++];
      carPartMatrices(this.stack, car, this.hubs, options, body, wheels);
    });
  }
}

/** Grows or shrinks a list of matrices to `count`, keeping the matrices it already has. */
function resize(matrices: Float32Array[], count: number): void {
  while (matrices.length < count) matrices.push(new Float32Array(16));
  matrices.length = count;
}
