import { aabb, type CarModel, type Mesh } from '@nvmc/scene';
import { mat4, type ReadonlyMat4 } from 'gl-matrix';
import type { GLContext } from '../gl/context';
import { boxCarModel } from './box-car';
import { carPaints, isPaint, paintIndex, type Rgb } from './car-paint';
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
  /** Which wheels steer, by hub; the first two (the front ones) when not given. */
  steers?: readonly boolean[];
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
  { animateWheels, steers }: CarMatrixOptions,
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
      // Front wheels steer about the vertical, then every wheel rolls about its axle (x).
      if (steers ? steers[i] : i < 2) stack.rotate(pose.steerAngle, [0, 1, 0]);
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

/** A car to draw: its id picks its paint (`car-paint.ts`) unless its driver picked one; the player's
 * own car is left out of the driver's view, where the cockpit stands for it. */
export interface PlacedCar extends CarPose {
  id: number;
  player: boolean;
  /** The paint its driver picked (sRGB, `pickedPaint`), or null for the paint of its id. */
  paint?: Rgb | null;
}

/**
 * Paints picked by players that one frame can show, per owner (the player's car, the others): the
 * culler is given the items once, so picked paints have items of their own, each recoloured on the
 * frame it is used. Past these, a car wears the paint of its id.
 */
export const pickedPaintSlots = 8;

/** The ghost car's look: a pale blue glass of a car, see-through (blended over the opaque scene). */
export const ghostLook = { baseColor: [0.59, 0.88, 1] as Rgb, opacity: 0.35 };

/** A car item: its instances this frame, taken from a pool of matrices kept from frame to frame. */
type MovingItem = DrawItem & { instances: Float32Array[]; pool: Float32Array[] };

function append(item: MovingItem, matrix: mat4): void {
  const at = item.instances.length;
  if (!item.pool[at]) item.pool[at] = new Float32Array(16);
  item.pool[at].set(matrix);
  item.instances.push(item.pool[at]);
}

/** The items of one owner (the player's car, or the other cars): each body piece, each paint, each wheel. */
interface OwnerItems {
  /** Body pieces that are not paint, drawn once per car. */
  body: MovingItem[];
  /** The paint pieces, one item per paint of `carPaints` (its instances are the cars wearing it). */
  paints: MovingItem[][];
  /** The paint pieces for paints players picked, `pickedPaintSlots` of them, recoloured per frame. */
  picked: { items: MovingItem[]; colour: Rgb | null }[];
  /** Per wheel of the model: the items of the pieces it shares (the first wheel with the same meshes). */
  wheels: MovingItem[][];
}

/**
 * Every car of the session as instanced draw items built from one car model (`@nvmc/scene`'s
 * `CarModel`: the built-in glTF car, a `?car=` model, or the box car of chapter 4 when neither
 * loads): a body piece per material, the paint once per colour, the wheels' pieces (four copies per
 * car with the built-in car), placed each frame by `carPartMatrices`. The player's car has items of
 * its own, so the driver's view can leave it out.
 */
export class CarDrawItems {
  readonly model: CarModel;
  readonly hubs: WheelHubs;
  readonly steers: readonly boolean[];
  private readonly player: OwnerItems;
  private readonly others: OwnerItems;
  /** The ghost car's items (a best lap raced again, ghost/ghosts.ts): the body and the wheels. */
  private readonly ghost: { body: MovingItem[]; wheels: MovingItem[][] };
  private readonly all: MovingItem[];
  private readonly stack = new MatrixStack();
  private readonly body = mat4.create();
  private readonly wheelMatrices: mat4[];
  private readonly placedBodies: Float32Array[] = [];
  private placedCount = 0;

  constructor(context: GLContext, model: CarModel = boxCarModel()) {
    this.model = model;
    this.hubs = model.wheels.map((w) => w.hub);
    this.steers = model.wheels.map((w) => w.steers);
    this.wheelMatrices = model.wheels.map(() => mat4.create());
    // Uploaded once, shared by the player's items and the others' (each view keeps its own instances).
    const uploads = new Map<string, ReturnType<typeof uploadMesh>>();
    const upload = (key: string, mesh: Mesh) => {
      let gpu = uploads.get(key);
      if (!gpu) {
        // No wireframe: the edges of a smooth model would cover it.
        gpu = uploadMesh(context, `car.${key}`, mesh, false);
        uploads.set(key, gpu);
      }
      return gpu;
    };
    const item = (
      key: string,
      mesh: Mesh,
      material: DrawItem['material'],
      playerCar: boolean,
      // The ghost's pieces are no part of a car the impostors picture (car-impostor-pass.ts).
      carPart?: DrawItem['carPart'],
    ): MovingItem => ({
      mesh: upload(key, mesh),
      instances: [],
      pool: [],
      material,
      edgeColor: edgeShade(material.baseColor),
      localBounds: meshBox(mesh),
      dynamic: true,
      group: 'cars',
      playerCar,
      ...(carPart ? { carPart } : {}),
    });
    const owner = (playerCar: boolean): OwnerItems => ({
      body: model.body
        .filter((piece) => !isPaint(piece.material.name))
        .map((piece) => item(piece.key, piece.mesh, piece.material, playerCar, 'body')),
      paints: carPaints.map((paint, p) =>
        model.body
          .filter((piece) => isPaint(piece.material.name))
          .map((piece) =>
            item(
              piece.key,
              piece.mesh,
              paint === 'model'
                ? piece.material
                : { ...piece.material, name: `${piece.material.name}.${p}`, baseColor: paint },
              playerCar,
              'paint',
            ),
          ),
      ),
      picked: Array.from({ length: pickedPaintSlots }, (_, slot) => ({
        colour: null,
        items: model.body
          .filter((piece) => isPaint(piece.material.name))
          .map((piece) =>
            item(
              piece.key,
              piece.mesh,
              // Its own material object: `place` sets its colour to the paint this slot shows.
              { ...piece.material, name: `${piece.material.name}.picked${slot}`, baseColorSpace: 'srgb' },
              playerCar,
              'paint',
            ),
          ),
      })),
      wheels: model.wheels.map((wheel, w) =>
        wheel.sharesPiecesWith === w
          ? wheel.pieces.map((piece) => item(piece.key, piece.mesh, piece.material, playerCar, 'wheel'))
          : [],
      ),
    });
    this.player = owner(true);
    this.others = owner(false);
    // The ghost: every piece once more in the ghost's see-through material, casting no shadow.
    const ghostItem = (piece: { key: string; mesh: Mesh; material: DrawItem['material'] }): MovingItem => ({
      ...item(piece.key, piece.mesh, piece.material, false),
      material: {
        ...piece.material,
        name: `${piece.material.name}.ghost`,
        baseColor: ghostLook.baseColor,
        baseColorSpace: 'srgb',
        alphaMode: 'blend',
        opacity: ghostLook.opacity,
        textures: {},
        emission: [0, 0, 0],
      },
      edgeColor: edgeShade(ghostLook.baseColor),
      castsShadow: false,
    });
    this.ghost = {
      body: model.body.map(ghostItem),
      wheels: model.wheels.map((wheel, w) =>
        wheel.sharesPiecesWith === w ? wheel.pieces.map(ghostItem) : [],
      ),
    };
    const flat = (o: OwnerItems) => [
      ...o.body,
      ...o.paints.flat(),
      ...o.picked.flatMap((slot) => slot.items),
      ...o.wheels.flat(),
    ];
    this.all = [...flat(this.player), ...flat(this.others), ...this.ghost.body, ...this.ghost.wheels.flat()];
  }

  /** The draw items, for the culler. */
  get items(): DrawItem[] {
    return this.all;
  }

  /** The body's model matrix of every car placed this frame, in order (where the headlights are). */
  get bodyMatrices(): readonly Float32Array[] {
    return this.placedBodies.slice(0, this.placedCount);
  }

  private keepBody(body: mat4): void {
    if (this.placedCount === this.placedBodies.length) this.placedBodies.push(new Float32Array(16));
    mat4.copy(this.placedBodies[this.placedCount++], body);
  }

  /** The paint items a car wears this frame: a slot showing its picked paint, else its id's paint. */
  private paintItems(items: OwnerItems, car: PlacedCar): readonly MovingItem[] {
    const paint = car.paint;
    if (!paint) return items.paints[paintIndex(car.id)];
    const same = (c: Rgb | null) => c !== null && c[0] === paint[0] && c[1] === paint[1] && c[2] === paint[2];
    const slot = items.picked.find((s) => same(s.colour)) ?? items.picked.find((s) => s.colour === null);
    if (!slot) return items.paints[paintIndex(car.id)];
    if (slot.colour === null) {
      slot.colour = paint;
      for (const item of slot.items) {
        item.material.baseColor = paint;
        item.edgeColor = edgeShade(paint);
      }
    }
    return slot.items;
  }

  /** Places every car's body and wheels for this frame, and the ghost car where given. */
  place(cars: readonly PlacedCar[], options: CarMatrixOptions, ghost: CarPose | null = null): void {
    for (const item of this.all) item.instances.length = 0;
    for (const slot of [...this.player.picked, ...this.others.picked]) slot.colour = null;
    this.placedCount = 0;
    for (const car of cars) {
      const items = car.player ? this.player : this.others;
      carPartMatrices(
        this.stack,
        car,
        this.hubs,
        { steers: this.steers, ...options },
        this.body,
        this.wheelMatrices,
      );
      for (const item of items.body) append(item, this.body);
      this.keepBody(this.body);
      for (const item of this.paintItems(items, car)) append(item, this.body);
      this.model.wheels.forEach((wheel, w) => {
        for (const item of items.wheels[wheel.sharesPiecesWith]) append(item, this.wheelMatrices[w]);
      });
    }
    if (ghost) {
      // Not kept in `bodyMatrices`: the ghost has no headlights.
      carPartMatrices(
        this.stack,
        ghost,
        this.hubs,
        { steers: this.steers, ...options },
        this.body,
        this.wheelMatrices,
      );
      for (const item of this.ghost.body) append(item, this.body);
      this.model.wheels.forEach((wheel, w) => {
        for (const item of this.ghost.wheels[wheel.sharesPiecesWith]) append(item, this.wheelMatrices[w]);
      });
    }
  }
}
