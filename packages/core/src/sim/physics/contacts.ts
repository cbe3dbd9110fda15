import type { BoxShape, Body as PlanckBody, World as PlanckWorld, Shape } from 'planck';
import type { Vec3 } from '../../race/model';
import { type CarSpec, yawInertia } from '../car-spec';
// Installs planck.js at once in Node; in the browser it waits for loadPhysics() (engine/).
import '#physics-loader';
import { cos, sin } from '../../math/trig';
import { type PlanckModule, physicsEngine } from './engine/physics-engine';
import type { StaticFixtures } from './static-fixtures';

/**
 * Moves the cars one tick and resolves their contacts with each other and with the race's static
 * shapes, using planck.js (the Box2D port): polygon–edge and polygon–polygon manifolds, the
 * sequential-impulse solver, and continuous collision (Box2D's time of impact, which every dynamic
 * body gets against static shapes) so a car at top speed cannot pass through a wall; two cars
 * closing fast are made `bullet`s for the tick so they cannot pass through each other either.
 *
 * Why the planck bodies are built afresh per contact cluster and tick, instead of living on: Box2D
 * keeps history that is not in our state (cached contacts and their warm-start impulses, the
 * broad-phase tree's shape, hence the order contacts are solved in), so a world restored from a
 * snapshot would drift from the one that ran on. Built from our state each tick, the step is a
 * pure function of the snapshot and `restore()` is exact. One planck world is reused, emptied after
 * every cluster (all its bodies destroyed, so no contact, proxy or body is left and the next cluster
 * starts as in a new world): a new world per cluster made garbage enough to cost a server about a
 * quarter of its time in the collector. Building is cheap because it is rare:
 * a car gets a planck body only when its box at mid-tick, grown by its motion over the tick, may
 * come near another car's (separating axes, relative motion) or a static shape;
 * every other car is integrated here with exactly planck's own update (x += h·v, angle += h·ω),
 * so joining or leaving a cluster changes nothing when nothing touches.
 */

/** What the contact step needs of a car (the World's CarState satisfies it). */
export interface RigidCar {
  position: Vec3;
  /** Yaw θ, book convention; planck's angle is −θ (see toPlanckAngle). */
  orientation: number;
  linearVelocity: Vec3;
  angularVelocity: number;
  spec: CarSpec;
}

/** What happened to each car in the step (index = index in the cars array). */
export interface ContactReport {
  touchedStatic: boolean[];
  touchedCar: boolean[];
  /** Largest normal impulse of a contact this tick, N·s (for crash sounds and damage). */
  impulse: number[];
  /** Cars solved by planck this tick (in a cluster), for statistics and benchmarks. */
  clusteredCars: number;
  clusters: number;
}

export interface ContactOptions {
  /**
   * Extra reach of a car's swept box, metres: what planck needs to see a contact coming, its polygon
   * skin (0.01 per shape, so 0.02 between two boxes) and linear slop (0.005). The swept box already
   * covers the tick's motion exactly, so more only sends cars that touch nothing through planck
   * (0.1 did: a quarter more cars clustered in bunched racing, for the same contacts).
   */
  margin?: number;
  /** Box2D solver iterations (planck's defaults). */
  velocityIterations?: number;
  positionIterations?: number;
}

interface BodyTag {
  car: number;
  shape: number;
}

// The plane of planck is our ground: planck (x, y) = world (x, z). Forward is planck's local +y:
// R(a)·(0, 1) = (−sin a, cos a) = (sin θ, cos θ) when a = −θ.

/** Resolves contacts for cars over one race's static fixtures. */
export class ContactSolver {
  private readonly margin: number;
  private readonly velocityIterations: number;
  private readonly positionIterations: number;
  /** Planck shapes are immutable once built and may be shared by fixtures of different worlds. */
  private readonly staticShapes: (Shape | undefined)[];
  private readonly boxes = new Map<string, BoxShape>();
  /** The one planck world, empty between clusters; `post-solve` reports into `solving`. */
  private readonly world: PlanckWorld;
  /** planck.js itself (a chunk of its own in the browser: engine/physics-engine.ts). */
  private readonly planck: PlanckModule;
  private solving: ContactReport | null = null;

  constructor(
    private readonly statics: StaticFixtures,
    { margin = 0.03, velocityIterations = 8, positionIterations = 3 }: ContactOptions = {},
  ) {
    this.margin = margin;
    this.velocityIterations = velocityIterations;
    this.positionIterations = positionIterations;
    this.staticShapes = new Array(statics.shapes.length);
    this.planck = physicsEngine();
    const planck = this.planck;
    this.world = new planck.World({ gravity: planck.Vec2(0, 0), allowSleep: false });
    this.world.on('post-solve', (contact, impulse) => {
      const report = this.solving;
      if (!report) return;
      const a = contact.getFixtureA().getUserData() as BodyTag;
      const b = contact.getFixtureB().getUserData() as BodyTag;
      let strongest = 0;
      for (const value of impulse.normalImpulses) strongest = Math.max(strongest, value);
      reportTouch(report, a, b, strongest);
      reportTouch(report, b, a, strongest);
    });
  }

  private staticShape(index: number): Shape {
    const planck = this.planck;
    let shape = this.staticShapes[index];
    if (!shape) {
      const s = this.statics.shapes[index];
      if (s.kind === 'circle') {
        shape = new planck.CircleShape(planck.Vec2(s.x, s.z), s.radius);
      } else {
        const edge = new planck.EdgeShape(planck.Vec2(s.x1, s.z1), planck.Vec2(s.x2, s.z2));
        if (s.previous) edge.setPrevVertex(planck.Vec2(s.previous[0], s.previous[1]));
        if (s.next) edge.setNextVertex(planck.Vec2(s.next[0], s.next[1]));
        shape = edge;
      }
      this.staticShapes[index] = shape;
    }
    return shape;
  }

  private box(spec: CarSpec): BoxShape {
    const planck = this.planck;
    const key = `${spec.width}x${spec.length}`;
    let box = this.boxes.get(key);
    if (!box) {
      box = new planck.BoxShape(spec.width / 2, spec.length / 2);
      this.boxes.set(key, box);
    }
    return box;
  }

  /** Advances every car by dt: positions from velocities, contacts resolved. Cars sorted by id. */
  step(cars: readonly RigidCar[], dt: number): ContactReport {
    const n = cars.length;
    // One report, refilled every step (the World reads it before the next).
    const report = this.report;
    // (Lengths set only when they change: setting an array's length is a runtime call even then.)
    if (report.impulse.length !== n)
      report.touchedStatic.length = report.touchedCar.length = report.impulse.length = n;
    report.touchedStatic.fill(false);
    report.touchedCar.fill(false);
    report.impulse.fill(0);
    report.clusteredCars = report.clusters = 0;
    const sweep = this.sweep(cars, dt);
    const { cx, cz, reach, bound } = sweep;
    // (reach: against static shapes, the car's own motion; between cars, their relative motion.)
    // Union-find over cars whose swept boxes may come within reach (sweep and prune along x on
    // their bounding circles, then the separating-axis gap between the boxes).
    const parent = this.scratchInts(n);
    for (let i = 0; i < n; i++) parent[i] = i;
    const order = this.order;
    if (order.length !== n) order.length = n;
    for (let i = 0; i < n; i++) order[i] = i;
    sortByLeftEdge(order, cx, bound);
    let paired = false;
    const hasNeighbour = this.scratchBytes(n, 'neighbour');
    const bullet = this.scratchBytes(n, 'bullet');
    for (let oi = 0; oi < n; oi++) {
      const i = order[oi];
      const maxX = cx[i] + bound[i];
      for (let oj = oi + 1; oj < n; oj++) {
        const j = order[oj];
        if (cx[j] - bound[j] > maxX) break;
        const dx = cx[i] - cx[j];
        const dz = cz[i] - cz[j];
        const circles = bound[i] + bound[j];
        if (dx * dx + dz * dz > circles * circles) continue;
        // Against each other only their relative motion counts: two cars running nose to tail at
        // the same speed are as far apart at the end of the tick as at its start.
        const rvx = cars[i].linearVelocity[0] - cars[j].linearVelocity[0];
        const rvz = cars[i].linearVelocity[2] - cars[j].linearVelocity[2];
        const closing = Math.hypot(rvx, rvz) * dt;
        const r = (closing + sweep.turn[i] + sweep.turn[j]) * 0.5 + 2 * this.margin;
        if (boxSeparation(sweep, i, j) <= r) {
          parent[findRoot(parent, i)] = findRoot(parent, j);
          hasNeighbour[i] = hasNeighbour[j] = 1;
          paired = true;
          // Closing fast enough to overlap by a quarter of a car's width in one tick: both get
          // planck's continuous collision against each other (bullets), which is costly, so only then.
          if (closing > 0.25 * Math.min(cars[i].spec.width, cars[j].spec.width)) bullet[i] = bullet[j] = 1;
        }
      }
    }
    // The static shapes each car's box can reach this tick (the grid answers for the circle).
    const nearStatics = this.nearStatics;
    if (nearStatics.length !== n) nearStatics.length = n;
    const scratch = this.nearScratch;
    for (let i = 0; i < n; i++) {
      scratch.length = 0;
      this.statics.near(cx[i], cz[i], bound[i], scratch);
      let kept: number[] | null = null;
      for (const index of scratch) {
        if (!this.reaches(index, sweep, i, reach[i])) continue;
        if (!kept) kept = [];
        kept.push(index);
      }
      nearStatics[i] = kept ?? noShapes;
    }
    // Group the cars that need planck by cluster root, members in ascending index (= id) order.
    let groups: Map<number, number[]> | null = null;
    for (let i = 0; i < n; i++) {
      if (!hasNeighbour[i] && nearStatics[i].length === 0) {
        integrateFreely(cars[i], dt);
        continue;
      }
      groups ??= new Map();
      const root = paired ? findRoot(parent, i) : i;
      let members = groups.get(root);
      if (!members) groups.set(root, (members = []));
      members.push(i);
    }
    if (!groups) return report;
    // Solve clusters in the order of their first member, so the report is independent of the map.
    const clusters = [...groups.values()].sort((a, b) => a[0] - b[0]);
    for (const members of clusters) this.solveCluster(cars, members, nearStatics, bullet, dt, report);
    return report;
  }

  private readonly report: ContactReport = {
    touchedStatic: [],
    touchedCar: [],
    impulse: [],
    clusteredCars: 0,
    clusters: 0,
  };
  private readonly nearStatics: number[][] = [];
  private readonly order: number[] = [];
  private readonly nearScratch: number[] = [];
  private ints = new Int32Array(64);
  private readonly bytes = { neighbour: new Uint8Array(64), bullet: new Uint8Array(64) };
  private sweepArrays = newSweep(64);

  private scratchInts(n: number): Int32Array {
    if (this.ints.length < n) this.ints = new Int32Array(n * 2);
    return this.ints;
  }

  private scratchBytes(n: number, which: 'neighbour' | 'bullet'): Uint8Array {
    if (this.bytes[which].length < n) this.bytes[which] = new Uint8Array(n * 2);
    const bytes = this.bytes[which];
    bytes.fill(0, 0, n);
    return bytes;
  }

  /**
   * Each car's box at mid-tick, and how far it may stray from it: over the tick every point of the
   * box moves at most |v|·dt + r·|ω|·dt (r up to the half diagonal), half of that either side of the
   * mid-tick pose. `bound` is a circle around the grown box, for the grid and the sweep and prune.
   */
  private sweep(cars: readonly RigidCar[], dt: number): Sweep {
    if (this.sweepArrays.cx.length < cars.length) this.sweepArrays = newSweep(cars.length * 2);
    const s = this.sweepArrays;
    for (let i = 0; i < cars.length; i++) {
      const c = cars[i];
      const vx = c.linearVelocity[0];
      const vz = c.linearVelocity[2];
      const halfLength = c.spec.length / 2;
      const heading = c.orientation + c.angularVelocity * dt * 0.5;
      s.cx[i] = c.position[0] + vx * dt * 0.5;
      s.cz[i] = c.position[2] + vz * dt * 0.5;
      s.fx[i] = sin(heading);
      s.fz[i] = cos(heading);
      s.halfLength[i] = halfLength;
      s.halfWidth[i] = c.spec.width / 2;
      const halfDiagonal = Math.hypot(halfLength, s.halfWidth[i]);
      // Over the tick, a point of the box strays from its mid-tick place by at most half of
      // (|v|·dt + r·|ω|·dt), r up to the half diagonal.
      s.turn[i] = halfDiagonal * Math.abs(c.angularVelocity) * dt;
      const travel = Math.hypot(vx, vz) * dt + s.turn[i];
      s.reach[i] = travel * 0.5 + this.margin;
      s.bound[i] = halfDiagonal + s.reach[i];
    }
    return s;
  }

  /** Whether static shape `index` may come within `reach` of car i's mid-tick box. */
  private reaches(index: number, sweep: Sweep, i: number, reach: number): boolean {
    const shape = this.statics.shapes[index];
    if (shape.kind === 'circle') {
      // Exact: the circle's centre against the box, in the box's frame.
      const dx = shape.x - sweep.cx[i];
      const dz = shape.z - sweep.cz[i];
      const along = Math.max(0, Math.abs(dx * sweep.fx[i] + dz * sweep.fz[i]) - sweep.halfLength[i]);
      const across = Math.max(0, Math.abs(dx * sweep.fz[i] - dz * sweep.fx[i]) - sweep.halfWidth[i]);
      const r = reach + shape.radius;
      return along * along + across * across <= r * r;
    }
    return edgeSeparation(sweep, i, shape.x1, shape.z1, shape.x2, shape.z2) <= reach;
  }

  private solveCluster(
    cars: readonly RigidCar[],
    members: readonly number[],
    nearStatics: readonly number[][],
    bullet: Uint8Array,
    dt: number,
    report: ContactReport,
  ): void {
    report.clusters++;
    report.clusteredCars += members.length;
    // Continuous collision (time of impact) only when a member moves more than 2 cm in this tick
    // (so it could get further than Box2D's 5 mm slop into a wall before the contact acts); for a
    // cluster at rest, in a pile-up, the costly TOI pass is skipped.
    let continuous = false;
    for (const i of members) {
      const c = cars[i];
      const travel =
        (Math.hypot(c.linearVelocity[0], c.linearVelocity[2]) +
          (c.spec.length / 2) * Math.abs(c.angularVelocity)) *
        dt;
      if (bullet[i] === 1 || travel > MIN_CONTINUOUS_TRAVEL) continuous = true;
    }
    const planck = this.planck;
    const world = this.world;
    world.setContinuousPhysics(continuous);
    const shapeSet = new Set<number>();
    for (const i of members) for (const s of nearStatics[i]) shapeSet.add(s);
    let ground: PlanckBody | null = null;
    if (shapeSet.size > 0) {
      ground = world.createBody({ type: 'static' });
      for (const s of [...shapeSet].sort((a, b) => a - b)) {
        ground.createFixture({
          shape: this.staticShape(s),
          friction: 0.4,
          restitution: 0.1,
          userData: { car: -1, shape: s },
        });
      }
    }
    const bodies: PlanckBody[] = [];
    for (const i of members) {
      const c = cars[i];
      const body = world.createBody({
        type: 'dynamic',
        position: planck.Vec2(c.position[0], c.position[2]),
        angle: -c.orientation,
        linearVelocity: planck.Vec2(c.linearVelocity[0], c.linearVelocity[2]),
        angularVelocity: -c.angularVelocity,
        // Against walls planck's continuous collision works for every dynamic body.
        bullet: bullet[i] === 1,
        allowSleep: false,
      });
      body.createFixture({
        shape: this.box(c.spec),
        friction: c.spec.bodyFriction,
        restitution: c.spec.bodyRestitution,
        density: 1,
        userData: { car: i, shape: -1 } satisfies BodyTag,
      });
      // Exact centre at the origin and the model's inertia, so free motion matches integrateFreely.
      body.setMassData({ mass: c.spec.mass, center: planck.Vec2(0, 0), I: yawInertia(c.spec) });
      bodies.push(body);
    }
    this.solving = report;
    try {
      world.step(dt, this.velocityIterations, this.positionIterations);
    } finally {
      this.solving = null;
      // Empty the world again (bodies take their fixtures, proxies and contacts with them).
      for (const body of bodies) world.destroyBody(body);
      if (ground) world.destroyBody(ground);
    }
    members.forEach((i, k) => {
      const c = cars[i];
      const body = bodies[k];
      const p = body.getPosition();
      const v = body.getLinearVelocity();
      c.position[0] = p.x;
      c.position[2] = p.y;
      c.orientation = -body.getAngle();
      c.linearVelocity[0] = v.x;
      c.linearVelocity[2] = v.y;
      c.angularVelocity = -body.getAngularVelocity();
    });
  }
}

interface Sweep {
  cx: Float64Array;
  cz: Float64Array;
  /** Unit forward of the mid-tick pose (left is (fz, −fx)). */
  fx: Float64Array;
  fz: Float64Array;
  halfLength: Float64Array;
  reach: Float64Array;
  bound: Float64Array;
  /** Half the width, and how far the corners swing over the tick (half diagonal · |ω| · dt). */
  halfWidth: Float64Array;
  turn: Float64Array;
}

function newSweep(n: number): Sweep {
  return {
    cx: new Float64Array(n),
    cz: new Float64Array(n),
    fx: new Float64Array(n),
    fz: new Float64Array(n),
    halfLength: new Float64Array(n),
    reach: new Float64Array(n),
    bound: new Float64Array(n),
    halfWidth: new Float64Array(n),
    turn: new Float64Array(n),
  };
}

const noShapes: number[] = [];

/** Metres a car must move in a tick for its cluster to get continuous collision. */
const MIN_CONTINUOUS_TRAVEL = 0.02;

/** Union-find root of i, halving the path on the way. */
function findRoot(parent: Int32Array, i: number): number {
  let k = i;
  while (parent[k] !== k) k = parent[k] = parent[parent[k]];
  return k;
}

/** Insertion sort of car indices by the left edge of their bound (cx − bound), then index. */
function sortByLeftEdge(order: number[], cx: Float64Array, bound: Float64Array): void {
  for (let a = 1; a < order.length; a++) {
    const item = order[a];
    const key = cx[item] - bound[item];
    let b = a - 1;
    while (b >= 0) {
      const other = order[b];
      const otherKey = cx[other] - bound[other];
      if (otherKey < key || (otherKey === key && other < item)) break;
      order[b + 1] = other;
      b--;
    }
    order[b + 1] = item;
  }
}

/** Half the extent of car k's box along the unit axis (ux, uz). */
function extent(s: Sweep, k: number, ux: number, uz: number): number {
  const f = s.fx[k] * ux + s.fz[k] * uz;
  const l = s.fz[k] * ux - s.fx[k] * uz;
  return s.halfLength[k] * Math.abs(f) + s.halfWidth[k] * Math.abs(l);
}

/**
 * The largest gap between the mid-tick boxes of cars i and j along their four edge normals
 * (separating axes). A projection never lengthens a distance, so this is a lower bound of the
 * distance between the boxes (≤ 0 when they overlap).
 */
function boxSeparation(s: Sweep, i: number, j: number): number {
  const dx = s.cx[j] - s.cx[i];
  const dz = s.cz[j] - s.cz[i];
  let best = Number.NEGATIVE_INFINITY;
  for (let which = 0; which < 2; which++) {
    const k = which === 0 ? i : j;
    for (let axis = 0; axis < 2; axis++) {
      const ux = axis === 0 ? s.fx[k] : s.fz[k];
      const uz = axis === 0 ? s.fz[k] : -s.fx[k];
      const gap = Math.abs(dx * ux + dz * uz) - extent(s, i, ux, uz) - extent(s, j, ux, uz);
      if (gap > best) best = gap;
    }
  }
  return best;
}

/** The same lower bound between car i's box and a wall edge: the box's two axes and the edge's normal. */
function edgeSeparation(s: Sweep, i: number, x1: number, z1: number, x2: number, z2: number): number {
  const ex = x2 - x1;
  const ez = z2 - z1;
  const length = Math.hypot(ex, ez) || 1;
  let best = Number.NEGATIVE_INFINITY;
  for (let axis = 0; axis < 3; axis++) {
    const ux = axis === 0 ? s.fx[i] : axis === 1 ? s.fz[i] : -ez / length;
    const uz = axis === 0 ? s.fz[i] : axis === 1 ? -s.fx[i] : ex / length;
    const centre = s.cx[i] * ux + s.cz[i] * uz;
    const half = extent(s, i, ux, uz);
    const a = x1 * ux + z1 * uz;
    const b = x2 * ux + z2 * uz;
    const gap = Math.max(Math.min(a, b) - (centre + half), centre - half - Math.max(a, b));
    if (gap > best) best = gap;
  }
  return best;
}

/** Records in the report that car `self` (not a static shape) touched `other` with this impulse. */
function reportTouch(report: ContactReport, self: BodyTag, other: BodyTag, impulse: number): void {
  if (self.car < 0) return;
  if (other.car < 0) report.touchedStatic[self.car] = true;
  else report.touchedCar[self.car] = true;
  report.impulse[self.car] = Math.max(report.impulse[self.car], impulse);
}

/** planck's position update for a body that touches nothing: c += h·v, a += h·ω (a = −θ). */
function integrateFreely(c: RigidCar, dt: number): void {
  c.position[0] += dt * c.linearVelocity[0];
  c.position[2] += dt * c.linearVelocity[2];
  c.orientation += dt * c.angularVelocity;
}
