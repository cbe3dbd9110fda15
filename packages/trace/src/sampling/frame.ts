/**
 * An orthonormal frame [T B N] round a unit normal (book Listing 11.10: `direction = [T B N] ·
 * sample_d`), built without branches on the normal's direction (Duff et al., "Building an
 * Orthonormal Basis, Revisited", JCGT 2017), so nearby normals get nearby frames.
 */
export class Frame {
  tx = 1;
  ty = 0;
  tz = 0;
  bx = 0;
  by = 1;
  bz = 0;
  nx = 0;
  ny = 0;
  nz = 1;

  set(nx: number, ny: number, nz: number): this {
    const sign = nz >= 0 ? 1 : -1;
    const a = -1 / (sign + nz);
    const b = nx * ny * a;
    this.tx = 1 + sign * nx * nx * a;
    this.ty = sign * b;
    this.tz = -sign * nx;
    this.bx = b;
    this.by = sign + ny * ny * a;
    this.bz = -ny;
    this.nx = nx;
    this.ny = ny;
    this.nz = nz;
    return this;
  }

  /** Local (x, y, z) → world, into out. */
  toWorld(x: number, y: number, z: number, out: Float64Array | number[]): void {
    out[0] = x * this.tx + y * this.bx + z * this.nx;
    out[1] = x * this.ty + y * this.by + z * this.ny;
    out[2] = x * this.tz + y * this.bz + z * this.nz;
  }

  /** World (x, y, z) → local, into out. */
  toLocal(x: number, y: number, z: number, out: Float64Array | number[]): void {
    out[0] = x * this.tx + y * this.ty + z * this.tz;
    out[1] = x * this.bx + y * this.by + z * this.bz;
    out[2] = x * this.nx + y * this.ny + z * this.nz;
  }
}
