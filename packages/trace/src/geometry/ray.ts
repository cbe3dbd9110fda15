/**
 * A ray r(t) = o + t·d (book §11.1, "Ray tracing — rays and ray–object intersection"), with what every
 * intersection routine would otherwise recompute per test: the inverse direction for the slab test
 * and the axis permutation and shear of the watertight triangle test (Woop, Benthin and Wald 2013).
 * A ray is mutable and reused (`set`) so the hot loops allocate nothing.
 */
export class Ray {
  readonly origin = new Float64Array(3);
  readonly direction = new Float64Array(3);
  /** 1 / direction per axis (±Infinity for a zero component: the slab test relies on it). */
  readonly inverse = new Float64Array(3);
  /** Only hits with tMin < t < tMax count. */
  tMin = 0;
  tMax = Number.POSITIVE_INFINITY;
  /** Watertight test: the axis the direction is largest along (kz) and the two others, winding kept. */
  kx = 0;
  ky = 1;
  kz = 2;
  /** Shear that maps the direction onto +z: x' = x − sx·z, y' = y − sy·z, z' = sz·z. */
  sx = 0;
  sy = 0;
  sz = 1;

  constructor(origin?: ArrayLike<number>, direction?: ArrayLike<number>, tMax = Number.POSITIVE_INFINITY) {
    if (origin && direction) {
      this.set(origin[0], origin[1], origin[2], direction[0], direction[1], direction[2], tMax);
    }
  }

  /** Points the ray from (ox, oy, oz) along (dx, dy, dz) (not normalised here) and prepares it. */
  set(
    ox: number,
    oy: number,
    oz: number,
    dx: number,
    dy: number,
    dz: number,
    tMax = Number.POSITIVE_INFINITY,
  ): this {
    if (dx === 0 && dy === 0 && dz === 0) throw new Error('trace: a ray needs a non-zero direction');
    const o = this.origin;
    const d = this.direction;
    o[0] = ox;
    o[1] = oy;
    o[2] = oz;
    d[0] = dx;
    d[1] = dy;
    d[2] = dz;
    this.inverse[0] = 1 / dx;
    this.inverse[1] = 1 / dy;
    this.inverse[2] = 1 / dz;
    this.tMin = 0;
    this.tMax = tMax;
    const ax = Math.abs(dx);
    const ay = Math.abs(dy);
    const az = Math.abs(dz);
    const kz = ax > ay ? (ax > az ? 0 : 2) : ay > az ? 1 : 2;
    let kx = kz === 2 ? 0 : kz + 1;
    let ky = kx === 2 ? 0 : kx + 1;
    // A negative major component would mirror the projected triangle: swap to keep its winding.
    if (d[kz] < 0) {
      const swap = kx;
      kx = ky;
      ky = swap;
    }
    this.kx = kx;
    this.ky = ky;
    this.kz = kz;
    this.sx = d[kx] / d[kz];
    this.sy = d[ky] / d[kz];
    this.sz = 1 / d[kz];
    return this;
  }

  /** The point o + t·d into `out`. */
  at(t: number, out: number[] | Float64Array = [0, 0, 0]): number[] | Float64Array {
    out[0] = this.origin[0] + t * this.direction[0];
    out[1] = this.origin[1] + t * this.direction[1];
    out[2] = this.origin[2] + t * this.direction[2];
    return out;
  }
}

/** The nearest hit found so far: distance along the ray, triangle id and barycentrics of vertices 1 and 2. */
export class Hit {
  t = Number.POSITIVE_INFINITY;
  triangle = -1;
  b1 = 0;
  b2 = 0;

  reset(tMax = Number.POSITIVE_INFINITY): this {
    this.t = tMax;
    this.triangle = -1;
    this.b1 = 0;
    this.b2 = 0;
    return this;
  }

  get found(): boolean {
    return this.triangle >= 0;
  }
}

/**
 * How far to push a secondary ray's origin off the surface it leaves, along the geometric normal:
 * relative to the size of the coordinates (a float64 hit point computed from float32 vertices is off
 * by far less than this), plus an absolute floor for points near the origin. Book §11.2.1 (Whitted):
 * secondary rays start at the hit and must not find the surface they start on again.
 */
export function originOffset(x: number, y: number, z: number): number {
  return 1e-7 + 1e-6 * Math.max(Math.abs(x), Math.abs(y), Math.abs(z));
}

/**
 * The origin of a ray leaving the surface point p (geometric normal n, unit) towards `direction`:
 * p moved by `originOffset` to the side of the surface the ray goes to, so reflected rays start
 * above the surface and refracted and shadow-through rays below it.
 */
export function offsetOrigin(
  p: ArrayLike<number>,
  n: ArrayLike<number>,
  direction: ArrayLike<number>,
  out: Float64Array | number[] = [0, 0, 0],
): Float64Array | number[] {
  const side = n[0] * direction[0] + n[1] * direction[1] + n[2] * direction[2] >= 0 ? 1 : -1;
  const e = side * originOffset(p[0], p[1], p[2]);
  out[0] = p[0] + e * n[0];
  out[1] = p[1] + e * n[1];
  out[2] = p[2] + e * n[2];
  return out;
}
