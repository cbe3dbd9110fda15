/**
 * The race world as every other part of NVMC sees it (scene meshes, simulation, renderer, server).
 *
 * One normalised model whatever file it came from: the book's format (see
 * shared/formats/book-race-format.md) or our `nvmc-race/2`. Points are `Vec3` tuples in metres,
 * y up, ground at y = 0. A yaw angle θ follows the book: forward is [sin θ, 0, cos θ].
 *
 * Ownership: a `Race` is an immutable value once loaded; nothing mutates it after `loadRace`.
 */

export type Vec2 = [number, number];
export type Vec3 = [number, number, number];
/** 4×4 matrix, column-major, 16 numbers (as the book's area-light `frame`). */
export type Mat4 = number[];
/** [minx, miny, minz, maxx, maxy, maxz] */
export type BBox = [number, number, number, number, number, number];

export type RaceSourceFormat = 'book' | 'nvmc-race/2';

/** A closed strip of road between two curbs, point i of one facing point i of the other. */
export interface TrackStrip {
  leftCurb: Vec3[];
  rightCurb: Vec3[];
}

export interface Track extends TrackStrip {
  /**
   * Sampled centreline, one point per curb pair (midpoints), closed: the last joins the first.
   * For v2 races it comes from the spline; for book races from the curbs.
   */
  centerline: Vec3[];
  /** Road width at each centreline point (distance between the facing curb points). */
  widths: number[];
  /** Cumulative distance along the centreline at each point; `length` closes the loop. */
  distances: number[];
  /** Total length of the closed centreline, metres. */
  length: number;
  /**
   * The spline the centreline was sampled from, when the race has one (v2): closed
   * Catmull-Rom control points on the ground (book chapter 3) and the road width at each.
   */
  spline?: { controlPoints: Vec3[]; widths: number[]; samplesPerSegment: number };
  surface: SurfaceMaterialName;
}

export interface Tunnel extends TrackStrip {
  height: number;
  /** Centreline indices [first, last] the tunnel covers, when it is a stretch of the track. */
  range?: [number, number];
}

export interface AreaLight {
  frame: Mat4;
  size: Vec2;
  color: Vec3;
}

export interface Lamp {
  position: Vec3;
  height: number;
}

export interface Tree {
  position: Vec3;
  height: number;
}

export interface BuildingCorner {
  x: number;
  y: number;
  z: number;
  /** Height of the building at this corner. */
  h: number;
}

export interface Building {
  /** Simple polygon on the ground (convex or not), counter-clockwise seen from above (+y). */
  outline: BuildingCorner[];
  /**
   * True when the file listed the corners clockwise (they were reversed on load); writers reverse
   * them back, so a converted file keeps the order of the original.
   */
  listedClockwise?: boolean;
}

export interface Weather {
  /** Direction towards the sun (normalised on load). */
  sunLightDirection: Vec3;
  /** The direction exactly as the file wrote it (any length), so a converted file keeps its values. */
  sunLightDirectionAsWritten?: Vec3;
  cloudDensity: number;
  rainStrength: number;
}

export interface Sky {
  zenithColor: Vec3;
  horizonColor: Vec3;
}

export interface Environment {
  /** Hours in [0, 24). */
  timeOfDay: number;
  sky: Sky;
  weather: Weather;
}

export type SurfaceMaterialName = 'asphalt' | 'grass' | 'dirt' | 'sand' | 'concrete' | 'curb';

/** How a surface drives: multipliers on tyre grip and rolling drag (1 = asphalt). */
export interface SurfaceMaterial {
  grip: number;
  rollingDrag: number;
  color: Vec3;
}

export interface Checkpoint {
  /** Centreline index of the gate. Checkpoint 0 is the start/finish line. */
  index: number;
  left: Vec3;
  right: Vec3;
}

export interface GridSlot {
  position: Vec3;
  /** Yaw, book convention. */
  heading: number;
}

export interface Race {
  /** Stable identifier (v2 `id`, or a hash-derived id for book files). */
  id: string;
  name: string;
  author: string;
  /** Free text from a v2 file. */
  description?: string;
  /** Seed the generator used, when the race was generated (v2 `seed`, informative). */
  seed?: number;
  sourceFormat: RaceSourceFormat;
  bbox: BBox;
  startPosition: Vec3;
  /** Heading at the start, along the track. */
  startHeading: number;
  photoPosition: Vec3;
  observerPosition: Vec3;
  track: Track;
  tunnels: Tunnel[];
  areaLights: AreaLight[];
  lamps: Lamp[];
  trees: Tree[];
  buildings: Building[];
  checkpoints: Checkpoint[];
  startGrid: GridSlot[];
  /** How `startGrid` was laid out (v2 `startGrid`), so the race can be written back as it was given. */
  startGridLayout?: { rowSpacing: number; columnSpacing: number };
  /** Material used off the track (the ground). */
  groundSurface: SurfaceMaterialName;
  materials: Record<SurfaceMaterialName, SurfaceMaterial>;
  environment: Environment;
  /**
   * Top-level keys of the file that its format does not know (a hand-written book file's notes, a
   * newer tool's fields), kept as they were so converting does not lose them: v2 writes them under
   * `extensions`, the book's format back at the top level. Absent when there are none.
   */
  extensions?: Record<string, unknown>;
}

/** A validation warning: the race loads, but something is odd (e.g. a tree outside the bbox). */
export interface RaceWarning {
  path: string;
  message: string;
}
