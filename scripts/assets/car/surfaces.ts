import { indexArray, type Mesh } from '@nvmc/scene';

type Point = [number, number, number];

/**
 * A parametric surface P(u, v), u around a closed profile (0 and 1 the same point), v along the
 * piece: what a loft (a profile swept and reshaped along a path) and a lathe (a profile revolved
 * about an axis) both are (book chapter 3, "Parametric Surfaces").
 */
export type SurfaceFunction = (u: number, v: number) => Point;

export interface GridOptions {
  /** Quads around (u) and along (v). */
  around: number;
  along: number;
  /**
   * Which quads this mesh keeps, by the (u, v) of their centre: one surface split into two materials
   * (the cabin's glass and its painted roof) is two meshes from the same grid.
   */
  keep?: (u: number, v: number) => boolean;
  /** Flip the winding (a surface whose u and v make its normal point inwards). */
  flip?: boolean;
}

/**
 * The surface sampled on a grid into an indexed mesh with positions, normals and UVs. Normals are the
 * cross product of the two tangents (∂P/∂u × ∂P/∂v, by central differences), so the seam at u = 0/1
 * and the closed ends (a pole, where one tangent vanishes) are as smooth as the rest; a vertex whose
 * tangents vanish takes the normal of the ring next to it. Only the vertices of kept quads are written.
 */
export function gridMesh(surface: SurfaceFunction, name: string, options: GridOptions): Mesh {
  const { around, along, keep = () => true, flip = false } = options;
  const vertexOf = new Map<number, number>();
  const positions: number[] = [];
  const normals: number[] = [];
  const uvs: number[] = [];
  const indices: number[] = [];
  const vertex = (i: number, j: number): number => {
    const key = j * (around + 1) + i;
    const known = vertexOf.get(key);
    if (known !== undefined) return known;
    const u = i / around;
    const v = j / along;
    positions.push(...surface(u, v));
    normals.push(...surfaceNormal(surface, u, v, 1 / along, flip));
    uvs.push(u, v);
    const index = positions.length / 3 - 1;
    vertexOf.set(key, index);
    return index;
  };
  for (let j = 0; j < along; j++) {
    for (let i = 0; i < around; i++) {
      if (!keep((i + 0.5) / around, (j + 0.5) / along)) continue;
      const a = vertex(i, j);
      const b = vertex(i + 1, j);
      const c = vertex(i + 1, j + 1);
      const d = vertex(i, j + 1);
      if (flip) indices.push(a, c, b, a, d, c);
      else indices.push(a, b, c, a, c, d);
    }
  }
  return {
    name,
    positions: Float32Array.from(positions),
    normals: Float32Array.from(normals),
    uvs: Float32Array.from(uvs),
    indices: indexArray(indices, positions.length / 3),
  };
}

function surfaceNormal(surface: SurfaceFunction, u: number, v: number, step: number, flip: boolean): Point {
  const h = 1e-4;
  const du = difference(surface(u + h, v), surface(u - h, v));
  // At a closed end the v-tangent is one-sided; off the end it is taken a little inside.
  const v0 = Math.max(0, v - h);
  const v1 = Math.min(1, v + h);
  let n = cross(du, difference(surface(u, v1), surface(u, v0)));
  if (Math.hypot(...n) < 1e-12) {
    // A pole: every u meets at one point, so take the normal a little way along the surface.
    const inside = v < 0.5 ? v + step * 0.25 : v - step * 0.25;
    const du2 = difference(surface(u + h, inside), surface(u - h, inside));
    const dv2 = difference(surface(u, inside + h), surface(u, inside - h));
    n = cross(du2, dv2);
  }
  const length = Math.hypot(...n) || 1;
  const s = flip ? -1 / length : 1 / length;
  return [n[0] * s, n[1] * s, n[2] * s];
}

function difference(a: Point, b: Point): Point {
  return [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
}

function cross(a: Point, b: Point): Point {
  return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
}

/** A superellipse's point at angle 2πu (exponent 2 an ellipse, larger ever squarer): a rounded panel's section. */
export function superellipse(u: number, exponent: number): [number, number] {
  const angle = 2 * Math.PI * u;
  const c = Math.cos(angle);
  const s = Math.sin(angle);
  const p = 2 / exponent;
  return [Math.sign(c) * Math.abs(c) ** p, Math.sign(s) * Math.abs(s) ** p];
}

/** A smooth curve through (x, y) key points, eased between each pair (smoothstep), flat past the ends. */
export function keyCurve(keys: readonly (readonly [number, number])[]): (x: number) => number {
  return (x) => {
    if (x <= keys[0][0]) return keys[0][1];
    for (let k = 1; k < keys.length; k++) {
      const [x1, y1] = keys[k];
      if (x > x1) continue;
      const [x0, y0] = keys[k - 1];
      const t = (x - x0) / (x1 - x0);
      return y0 + (y1 - y0) * t * t * (3 - 2 * t);
    }
    return keys[keys.length - 1][1];
  };
}
