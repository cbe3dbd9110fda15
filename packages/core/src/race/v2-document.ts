import type { BBox, Mat4, SurfaceMaterial, SurfaceMaterialName, Vec2, Vec3 } from './model';

/**
 * The `nvmc-race/2` file as written on disk (JSON). A superset of the book's format: everything the
 * book has, plus a centreline spline, tunnels as stretches of the track, checkpoints, a start grid,
 * surfaces, time of day, sky, name and author. `loadRace` turns it into a `Race` (model.ts).
 *
 * Flat number arrays (curbs, outlines) keep the book's layout so book → v2 → book is lossless.
 */
export interface RaceFileV2 {
  format: 'nvmc-race/2';
  id: string;
  name: string;
  author: string;
  description?: string;
  /** Seed the generator used, when the race was generated (informative). */
  seed?: number;
  bbox: BBox;
  startPosition: Vec3;
  /** Yaw at the start; default: along the track at the centreline point nearest startPosition. */
  startHeading?: number;
  photoPosition: Vec3;
  observerPosition: Vec3;
  track: TrackV2;
  tunnels?: TunnelV2[];
  areaLights?: { frame: Mat4; size: Vec2; color: Vec3 }[];
  lamps?: { position: Vec3; height: number }[];
  trees?: { position: Vec3; height: number }[];
  /** Footprints as the book writes them: flat quadruples x, y, z, h. */
  buildings?: { outline: number[] }[];
  /** Centreline indices of the gates, the first is the start/finish line; default: one every ~25 m. */
  checkpoints?: number[];
  startGrid?: StartGridV2;
  groundSurface?: SurfaceMaterialName;
  /** Overrides of the default materials. */
  materials?: Partial<Record<SurfaceMaterialName, Partial<SurfaceMaterial>>>;
  environment?: {
    timeOfDay?: number;
    sky?: { zenithColor?: Vec3; horizonColor?: Vec3 };
    weather?: { sunLightDirection?: Vec3; cloudDensity?: number; rainStrength?: number };
  };
  /**
   * Top-level keys of a converted file that its format did not know (see `Race.extensions`), kept
   * as they were. A name may not be one of the book's keys, nor `format`: converting to the book's
   * format puts them back at its top level.
   */
  extensions?: Record<string, unknown>;
}

/**
 * Exactly one of `centerline` (the designed form) or `leftCurb`/`rightCurb` (a book import) is given.
 */
export interface TrackV2 {
  /**
   * Closed Catmull-Rom spline on the ground (book chapter 3): control points, the road width at each
   * (or one width for all) and how many samples each segment gets (default 8). The curbs are the
   * sampled centreline offset by ± width / 2 along the ground normal.
   */
  centerline?: { controlPoints: Vec3[]; widths: number[] | number; samplesPerSegment?: number };
  leftCurb?: number[];
  rightCurb?: number[];
  surface?: SurfaceMaterialName;
}

/** A tunnel over a stretch of track (sampled centreline indices, inclusive, may wrap), or explicit curbs. */
export type TunnelV2 =
  | { height: number; from: number; to: number }
  | { height: number; leftCurb: number[]; rightCurb: number[] };

/** Slots behind `startPosition` along the start heading, two abreast. */
export interface StartGridV2 {
  slots?: number;
  /** Metres between rows. */
  rowSpacing?: number;
  /** Metres between the two cars of a row. */
  columnSpacing?: number;
}
