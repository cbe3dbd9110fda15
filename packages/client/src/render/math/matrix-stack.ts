import { mat4, type ReadonlyMat4, type ReadonlyVec3 } from 'gl-matrix';

/**
 * The book's matrix stack (`SglMatrixStack`, §4.4.2 "Hierarchies of Frames"): the top is the
 * current transformation; `push` saves it before descending into a child of the hierarchy (the car
 * body, then each wheel), `pop` restores it on the way back up. Every operation post-multiplies the
 * top, so transformations apply to the geometry in the reverse order they are written, as in the book.
 *
 * Ownership: the stack owns its matrices; `top` is a live view of the current one, copy it to keep it.
 */
export class MatrixStack {
  private readonly stack: mat4[] = [mat4.create()];

  /** The current matrix (live: it changes with the next operation). */
  get top(): ReadonlyMat4 {
    return this.stack[this.stack.length - 1];
  }

  /** How many matrices are on the stack (1 when nothing is pushed). */
  get size(): number {
    return this.stack.length;
  }

  /** Saves a copy of the current matrix; the matching `pop` restores it. */
  push(): void {
    this.stack.push(mat4.clone(this.top));
  }

  /** Restores the matrix saved by the matching `push`. */
  pop(): void {
    if (this.stack.length === 1) {
      throw new Error('render: matrix stack: pop without a matching push (stack underflow)');
    }
    this.stack.pop();
  }

  /** Replaces the current matrix with the identity. */
  loadIdentity(): void {
    mat4.identity(this.current());
  }

  /** Replaces the current matrix with `m`. */
  load(m: ReadonlyMat4): void {
    mat4.copy(this.current(), m);
  }

  /** top = top · m */
  multiply(m: ReadonlyMat4): void {
    const top = this.current();
    mat4.multiply(top, top, m);
  }

  /** top = top · T(v) */
  translate(v: ReadonlyVec3): void {
    const top = this.current();
    mat4.translate(top, top, v);
  }

  /** top = top · R(angle, axis); angle in radians, axis need not be unit length. */
  rotate(angle: number, axis: ReadonlyVec3): void {
    const top = this.current();
    mat4.rotate(top, top, angle, axis);
  }

  /** top = top · S(v) */
  scale(v: ReadonlyVec3): void {
    const top = this.current();
    mat4.scale(top, top, v);
  }

  private current(): mat4 {
    return this.stack[this.stack.length - 1];
  }
}
