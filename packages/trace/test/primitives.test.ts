import { describe, expect, it } from 'vitest';
import { intersectAabb } from '../src/geometry/aabb';
import { intersectPlane } from '../src/geometry/plane';
import { Hit, offsetOrigin, Ray } from '../src/geometry/ray';
import { intersectSphere, sphereRoots } from '../src/geometry/sphere';
import { intersectTriangle } from '../src/geometry/triangle';

// Hand-computed answers from book §11.1 (chapters-6-11.md 11.A and 11.B).
describe('ray–plane', () => {
  it('meets z = 5 at t = 5 from the origin along +z', () => {
    expect(intersectPlane(new Ray([0, 0, 0], [0, 0, 1]), 0, 0, 1, -5)).toBe(5);
  });
  it('gives t in units of the direction length and misses behind the origin', () => {
    expect(intersectPlane(new Ray([0, 0, 0], [0, 0, 2]), 0, 0, 1, -5)).toBe(2.5);
    expect(intersectPlane(new Ray([0, 0, 0], [0, 0, -1]), 0, 0, 1, -5)).toBeNaN();
  });
  it('misses when the ray is parallel to the plane', () => {
    expect(intersectPlane(new Ray([0, 0, 0], [1, 0, 0]), 0, 0, 1, -5)).toBeNaN();
  });
});

describe('ray–sphere', () => {
  it('hits the unit sphere at t = 4 and t = 6 from (0, 0, −5)', () => {
    const ray = new Ray([0, 0, -5], [0, 0, 1]);
    expect(sphereRoots(ray, 0, 0, 0, 1)).toEqual([4, 6]);
    expect(intersectSphere(ray, 0, 0, 0, 1)).toBe(4);
  });
  it('a tangent ray has the double root', () => {
    const roots = sphereRoots(new Ray([1, 0, -5], [0, 0, 1]), 0, 0, 0, 1);
    expect(roots).toEqual([5, 5]);
  });
  it('from inside only the far root counts', () => {
    expect(intersectSphere(new Ray([0, 0, 0], [0, 0, 1]), 0, 0, 0, 1)).toBe(1);
  });
  it('misses a sphere off the line and one behind the origin', () => {
    expect(sphereRoots(new Ray([2, 0, -5], [0, 0, 1]), 0, 0, 0, 1)).toBeNull();
    expect(intersectSphere(new Ray([0, 0, 5], [0, 0, 1]), 0, 0, 0, 1)).toBeNaN();
  });
  it('keeps the near root of a far, small sphere (no cancellation)', () => {
    const t = intersectSphere(new Ray([0, 0, -1e7], [0, 0, 1]), 0, 0, 0, 1e-3);
    expect(t).toBeCloseTo(1e7 - 1e-3, 6);
  });
});

describe('ray–AABB (slabs)', () => {
  const unit = [0, 0, 0, 1, 1, 1];
  const span = [0, 0];
  it('enters the unit box at 2 and leaves at 3 from (−2, 0.5, 0.5) along +x', () => {
    expect(intersectAabb(new Ray([-2, 0.5, 0.5], [1, 0, 0]), unit, 0, Infinity, span)).toBe(true);
    expect(span).toEqual([2, 3]);
  });
  it('misses pointing away and passing beside', () => {
    expect(intersectAabb(new Ray([-2, 0.5, 0.5], [-1, 0, 0]), unit, 0, Infinity, span)).toBe(false);
    expect(intersectAabb(new Ray([-2, 1.5, 0.5], [1, 0, 0]), unit, 0, Infinity, span)).toBe(false);
  });
  it('starts at tMin = 0 from inside', () => {
    expect(intersectAabb(new Ray([0.5, 0.5, 0.5], [0, 1, 0]), unit, 0, Infinity, span)).toBe(true);
    expect(span).toEqual([0, 0.5]);
  });
  it('treats an axis-parallel ray on a face plane the same way every time (inside the slab)', () => {
    const ray = new Ray([-1, 0, 0.5], [1, 0, 0]);
    expect(intersectAabb(ray, unit, 0, Infinity, span)).toBe(true);
    expect(span).toEqual([1, 2]);
  });
  it('honours the box offset and the tMax clip', () => {
    const boxes = [9, 9, 9, 9, 9, 9, ...unit];
    expect(intersectAabb(new Ray([-2, 0.5, 0.5], [1, 0, 0]), boxes, 6, 1.5, span)).toBe(false);
  });
});

describe('watertight ray–triangle', () => {
  const triangle = Float64Array.from([0, 0, 0, 1, 0, 0, 0, 1, 0]);
  const cast = (ox: number, oy: number, dz = 1) => {
    const hit = new Hit();
    const found = intersectTriangle(new Ray([ox, oy, -1], [0, 0, dz]), triangle, 0, 7, hit);
    return { found, hit };
  };
  it('hits inside with the barycentrics of v1 and v2', () => {
    const { found, hit } = cast(0.25, 0.5);
    expect(found).toBe(true);
    expect(hit.t).toBe(1);
    expect(hit.triangle).toBe(7);
    expect(hit.b1).toBeCloseTo(0.25, 15);
    expect(hit.b2).toBeCloseTo(0.5, 15);
  });
  it('misses outside (u + v > 1, u < 0) and behind the origin', () => {
    expect(cast(0.6, 0.6).found).toBe(false);
    expect(cast(-0.1, 0.5).found).toBe(false);
    expect(cast(0.25, 0.25, -1).found).toBe(false);
  });
  it('counts a ray exactly on an edge or a vertex', () => {
    expect(cast(0.5, 0.5).found).toBe(true);
    expect(cast(0, 0.3).found).toBe(true);
    expect(cast(1, 0).found).toBe(true);
  });
  it('leaves no crack on a shared edge: every ray through a fan of triangles hits one', () => {
    // Eight triangles round a centre, slightly tilted out of plane so the edges are not axis-aligned.
    const fan: number[] = [];
    const corner = (k: number) => {
      const j = k % 8;
      return [Math.cos((j * Math.PI) / 4), Math.sin((j * Math.PI) / 4), 0.1 * Math.sin(j)];
    };
    for (let k = 0; k < 8; k++) fan.push(0.013, -0.007, 0.05, ...corner(k), ...corner(k + 1));
    const positions = Float64Array.from(fan);
    const ray = new Ray();
    const hit = new Hit();
    let misses = 0;
    // Rays aimed exactly at points of the shared edges (from the centre to each corner).
    for (let i = 0; i < 20000; i++) {
      const k = i % 8;
      const s = ((i * 0.618034) % 1) * 0.9;
      const c = corner(k);
      const px = 0.013 + s * (c[0] - 0.013);
      const py = -0.007 + s * (c[1] + 0.007);
      const pz = 0.05 + s * (c[2] - 0.05);
      const ox = px + 0.3 * Math.sin(i);
      const oy = py + 0.3 * Math.cos(i * 1.3);
      ray.set(ox, oy, -2, px - ox, py - oy, pz + 2);
      hit.reset();
      for (let t = 0; t < 8; t++) intersectTriangle(ray, positions, t * 9, t, hit);
      if (!hit.found) misses++;
    }
    expect(misses).toBe(0);
  });
});

describe('secondary-ray origins', () => {
  it('move to the side of the surface the ray leaves towards', () => {
    const above = offsetOrigin([100, 0, 0], [0, 1, 0], [0.3, 1, 0]);
    const below = offsetOrigin([100, 0, 0], [0, 1, 0], [0.3, -1, 0]);
    expect(above[1]).toBeGreaterThan(0);
    expect(below[1]).toBeLessThan(0);
    expect(above[0]).toBe(100);
  });
});
