/**
 * A photon map (Jensen's, for the book's photon tracing, §11.2.1 Global illumination with ray
 * tracing, "Photon tracing"): the photons a light left on surfaces, in a balanced kd-tree for the
 * k-nearest-neighbour gather. Plain data (typed arrays, tree order implicit: the node of the range
 * [lo, hi) is its middle element, splitting along `axis[middle]`), so it can be built once and handed
 * to worker threads.
 */
export interface PhotonMap {
  count: number;
  /** 3 per photon: where it landed, the flux it carries (RGB) and the direction it arrived along (unit). */
  positions: Float64Array;
  power: Float64Array;
  directions: Float64Array;
  /** Per photon: the split axis of the kd-tree node it is. */
  axis: Uint8Array;
  /** Photons emitted to make it (what each photon's power was divided by). */
  emitted: number;
}

/** Photons as they are traced, before the tree is built. */
export class PhotonList {
  positions: number[] = [];
  power: number[] = [];
  directions: number[] = [];

  add(p: ArrayLike<number>, power: ArrayLike<number>, direction: ArrayLike<number>): void {
    this.positions.push(p[0], p[1], p[2]);
    this.power.push(power[0], power[1], power[2]);
    this.directions.push(direction[0], direction[1], direction[2]);
  }

  get count(): number {
    return this.positions.length / 3;
  }
}

/** The balanced kd-tree: each range split at its median along its widest axis. */
export function buildPhotonMap(list: PhotonList, emitted: number): PhotonMap {
  const count = list.count;
  const order = new Int32Array(count);
  for (let i = 0; i < count; i++) order[i] = i;
  const axisOfSlot = new Uint8Array(count);
  const src = list.positions;
  const key = (i: number, axis: number) => src[order[i] * 3 + axis];
  const swap = (a: number, b: number) => {
    const t = order[a];
    order[a] = order[b];
    order[b] = t;
  };
  /** Quickselect: order[lo..hi) partitioned so that order[k] is the k-th along axis. */
  const select = (lo: number, hi: number, k: number, axis: number) => {
    let l = lo;
    let h = hi - 1;
    while (l < h) {
      const pivot = key((l + h) >> 1, axis);
      let i = l;
      let j = h;
      while (i <= j) {
        while (key(i, axis) < pivot) i++;
        while (key(j, axis) > pivot) j--;
        if (i <= j) swap(i++, j--);
      }
      if (k <= j) h = j;
      else if (k >= i) l = i;
      else break;
    }
  };
  const stack: number[] = [0, count];
  while (stack.length > 0) {
    const hi = stack.pop() as number;
    const lo = stack.pop() as number;
    if (hi - lo <= 0) continue;
    const lowest = [Infinity, Infinity, Infinity];
    const highest = [-Infinity, -Infinity, -Infinity];
    for (let i = lo; i < hi; i++)
      for (let a = 0; a < 3; a++) {
        const x = key(i, a);
        if (x < lowest[a]) lowest[a] = x;
        if (x > highest[a]) highest[a] = x;
      }
    const spans = [highest[0] - lowest[0], highest[1] - lowest[1], highest[2] - lowest[2]];
    const axis = spans[0] >= spans[1] ? (spans[0] >= spans[2] ? 0 : 2) : spans[1] >= spans[2] ? 1 : 2;
    const mid = (lo + hi) >> 1;
    select(lo, hi, mid, axis);
    axisOfSlot[mid] = axis;
    stack.push(lo, mid, mid + 1, hi);
  }
  const positions = new Float64Array(count * 3);
  const power = new Float64Array(count * 3);
  const directions = new Float64Array(count * 3);
  for (let s = 0; s < count; s++) {
    const i = order[s];
    for (let a = 0; a < 3; a++) {
      positions[s * 3 + a] = list.positions[i * 3 + a];
      power[s * 3 + a] = list.power[i * 3 + a];
      directions[s * 3 + a] = list.directions[i * 3 + a];
    }
  }
  return { count, positions, power, directions, axis: axisOfSlot, emitted };
}

/** The k nearest photons of a point: their slots and squared distances (a max-heap while gathering). */
export class PhotonNeighbours {
  readonly slots: Int32Array;
  readonly distance2: Float64Array;
  found = 0;
  /** Squared radius the search keeps to: the k-th distance once k are found. */
  radius2 = 0;

  constructor(readonly k: number) {
    this.slots = new Int32Array(k);
    this.distance2 = new Float64Array(k);
  }

  private offer(slot: number, d2: number): void {
    const { slots, distance2 } = this;
    if (this.found < this.k) {
      // Sift up.
      let c = this.found++;
      while (c > 0) {
        const parent = (c - 1) >> 1;
        if (distance2[parent] >= d2) break;
        slots[c] = slots[parent];
        distance2[c] = distance2[parent];
        c = parent;
      }
      slots[c] = slot;
      distance2[c] = d2;
      if (this.found === this.k) this.radius2 = distance2[0];
      return;
    }
    // Replace the farthest and sift down.
    let c = 0;
    for (;;) {
      const l = 2 * c + 1;
      if (l >= this.k) break;
      const r = l + 1;
      const big = r < this.k && distance2[r] > distance2[l] ? r : l;
      if (distance2[big] <= d2) break;
      slots[c] = slots[big];
      distance2[c] = distance2[big];
      c = big;
    }
    slots[c] = slot;
    distance2[c] = d2;
    this.radius2 = distance2[0];
  }

  /** The k nearest photons of (x, y, z) within maxRadius. */
  search(map: PhotonMap, x: number, y: number, z: number, maxRadius: number): this {
    this.found = 0;
    this.radius2 = maxRadius * maxRadius;
    if (map.count > 0) this.visit(map, 0, map.count, x, y, z);
    return this;
  }

  private visit(map: PhotonMap, lo: number, hi: number, x: number, y: number, z: number): void {
    if (hi <= lo) return;
    const mid = (lo + hi) >> 1;
    const p = map.positions;
    const axis = map.axis[mid];
    const q = axis === 0 ? x : axis === 1 ? y : z;
    const delta = q - p[mid * 3 + axis];
    // The side the point is on first, the other only if the splitting plane is within the radius.
    if (delta < 0) {
      this.visit(map, lo, mid, x, y, z);
      if (delta * delta < this.radius2) this.visit(map, mid + 1, hi, x, y, z);
    } else {
      this.visit(map, mid + 1, hi, x, y, z);
      if (delta * delta < this.radius2) this.visit(map, lo, mid, x, y, z);
    }
    const dx = p[mid * 3] - x;
    const dy = p[mid * 3 + 1] - y;
    const dz = p[mid * 3 + 2] - z;
    const d2 = dx * dx + dy * dy + dz * dz;
    if (d2 < this.radius2) this.offer(mid, d2);
  }
}

/**
 * Density estimate of the irradiance at a surface point with unit normal n (into out): the flux of
 * the k nearest photons that arrived on the front, over the disc they cover, E ≈ ΣΦ/(π r²) with r
 * the distance to the farthest of them (the maximum radius when fewer than k are in reach).
 */
export function irradianceEstimate(
  map: PhotonMap,
  neighbours: PhotonNeighbours,
  p: ArrayLike<number>,
  n: ArrayLike<number>,
  maxRadius: number,
  out: number[] | Float64Array,
): number[] | Float64Array {
  out[0] = out[1] = out[2] = 0;
  neighbours.search(map, p[0], p[1], p[2], maxRadius);
  if (neighbours.found === 0) return out;
  const r2 = neighbours.found === neighbours.k ? neighbours.radius2 : maxRadius * maxRadius;
  const d = map.directions;
  const power = map.power;
  for (let k = 0; k < neighbours.found; k++) {
    const s = neighbours.slots[k];
    if (d[s * 3] * n[0] + d[s * 3 + 1] * n[1] + d[s * 3 + 2] * n[2] >= 0) continue;
    out[0] += power[s * 3];
    out[1] += power[s * 3 + 1];
    out[2] += power[s * 3 + 2];
  }
  const area = Math.PI * r2;
  out[0] /= area;
  out[1] /= area;
  out[2] /= area;
  return out;
}
