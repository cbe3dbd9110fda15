import type { Hit, Ray } from '../geometry/ray';
import type { TraceScene } from '../scene/trace-scene';

/**
 * What an integrator needs at a hit: the point, the geometric normal ng and the shading normal ns
 * (interpolated vertex normals when the mesh has them), both turned towards the side the ray came
 * from, and whether that side is the triangle's front (emission, entering glass).
 */
export class Surface {
  readonly p = new Float64Array(3);
  readonly ng = new Float64Array(3);
  readonly ns = new Float64Array(3);
  front = true;
  triangle = -1;

  set(scene: TraceScene, ray: Ray, hit: Hit): this {
    const t = hit.triangle;
    this.triangle = t;
    ray.at(hit.t, this.p);
    const d = ray.direction;
    const fn = scene.faceNormals;
    let gx = fn[t * 3];
    let gy = fn[t * 3 + 1];
    let gz = fn[t * 3 + 2];
    this.front = gx * d[0] + gy * d[1] + gz * d[2] < 0;
    const vn = scene.vertexNormals;
    let sx = gx;
    let sy = gy;
    let sz = gz;
    if (!Number.isNaN(vn[t * 9])) {
      const b1 = hit.b1;
      const b2 = hit.b2;
      const b0 = 1 - b1 - b2;
      const k = t * 9;
      sx = b0 * vn[k] + b1 * vn[k + 3] + b2 * vn[k + 6];
      sy = b0 * vn[k + 1] + b1 * vn[k + 4] + b2 * vn[k + 7];
      sz = b0 * vn[k + 2] + b1 * vn[k + 5] + b2 * vn[k + 8];
      const length = Math.hypot(sx, sy, sz);
      if (length > 0) {
        sx /= length;
        sy /= length;
        sz /= length;
      } else {
        sx = gx;
        sy = gy;
        sz = gz;
      }
      // Keep the shading normal on the geometric normal's side.
      if (sx * gx + sy * gy + sz * gz < 0) {
        sx = -sx;
        sy = -sy;
        sz = -sz;
      }
    }
    if (!this.front) {
      gx = -gx;
      gy = -gy;
      gz = -gz;
      sx = -sx;
      sy = -sy;
      sz = -sz;
    }
    this.ng[0] = gx;
    this.ng[1] = gy;
    this.ng[2] = gz;
    this.ns[0] = sx;
    this.ns[1] = sy;
    this.ns[2] = sz;
    return this;
  }
}
