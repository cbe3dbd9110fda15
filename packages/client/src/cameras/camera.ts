import { mat4, type ReadonlyMat4, vec3 } from 'gl-matrix';

/**
 * The camera interface every view of the race implements (book chapter 4, "Viewing the race"):
 * the main loop calls `update` once per frame with the car it follows, then asks for the view and
 * projection matrices. Input arrives as plain method calls (`onKeyDown('KeyQ')`, `onMouseDrag(…)`)
 * so the DOM wiring stays in main and every camera can be tested without a browser.
 */

/** What a camera follows: the car's book `frame`, 4×4 column-major, columns −x, y, −z and position. */
export interface CameraTarget {
  frame: ArrayLike<number>;
}

/** The depth range the scene needs seen from this camera (see `render/culling/near-far.ts`). */
export interface DepthRange {
  near: number;
  far: number;
}

export interface Camera {
  /** Stable identifier, used by settings and the URL (`?camera=chase`). */
  readonly name: string;
  /** Name shown in the HUD menu. */
  readonly label: string;
  /** Advances the camera by dt seconds towards where it should be for this target. */
  update(dt: number, target: CameraTarget): void;
  /** Writes the world → eye matrix into `out` and returns it. */
  viewMatrix(out: mat4): mat4;
  /** Writes the eye → clip matrix for a viewport of this aspect (width / height) and returns it. */
  projectionMatrix(out: mat4, aspect: number, depth: DepthRange): mat4;
  /** A key went down (`KeyboardEvent.code`); true when the camera used it (so the car should not). */
  onKeyDown(code: string): boolean;
  /** A key went up. */
  onKeyUp(code: string): void;
  /**
   * The mouse moved by (dx, dy) pixels with a button held, now at (x, y) in a viewport of
   * width × height pixels; DOM conventions: origin top left, y down.
   */
  onMouseDrag(dx: number, dy: number, x: number, y: number, width: number, height: number): void;
  /** Forgets held keys (the window lost focus, or the camera stopped being the current one). */
  releaseKeys(): void;
  /** The distance to focus on, metres, when the camera follows something (the photographer locked on the
   * car: book 10.1.2); null or absent otherwise. */
  focusDistance?(): number | null;
}

export interface PerspectiveOptions {
  /** Vertical field of view, radians. */
  fovY?: number;
}

/** The vertical field of view every perspective camera starts with: 60°. */
export const defaultFovY = Math.PI / 3;

/**
 * What the perspective cameras share: a symmetric perspective projection with a vertical field of
 * view (book 4.6.2.1 Perspective Projection), held keys, and no reaction to input unless overridden.
 */
export abstract class PerspectiveCamera implements Camera {
  abstract readonly name: string;
  abstract readonly label: string;
  fovY: number;
  protected readonly held = new Set<string>();

  constructor({ fovY = defaultFovY }: PerspectiveOptions = {}) {
    if (!(fovY > 0 && fovY < Math.PI)) throw new Error(`camera: fovY ${fovY} is not in (0, π) radians`);
    this.fovY = fovY;
  }

  abstract update(dt: number, target: CameraTarget): void;
  abstract viewMatrix(out: mat4): mat4;

  projectionMatrix(out: mat4, aspect: number, depth: DepthRange): mat4 {
    return mat4.perspective(out, this.fovY, aspect, depth.near, depth.far);
  }

  /** Keys this camera reacts to; the base class records them as held. */
  protected handles(_code: string): boolean {
    return false;
  }

  onKeyDown(code: string): boolean {
    if (!this.handles(code)) return false;
    this.held.add(code);
    return true;
  }

  onKeyUp(code: string): void {
    this.held.delete(code);
  }

  onMouseDrag(_dx: number, _dy: number, _x: number, _y: number, _width: number, _height: number): void {}

  releaseKeys(): void {
    this.held.clear();
  }
}

/** The car's position: the frame's fourth column. */
export function framePosition(frame: ArrayLike<number>, out: vec3 = vec3.create()): vec3 {
  return vec3.set(out, frame[12], frame[13], frame[14]);
}

/** A point given in the car's own coordinates (x right, y up, −z forward) placed in the world. */
export function frameTransformPoint(
  frame: ArrayLike<number>,
  local: ArrayLike<number>,
  out: vec3 = vec3.create(),
): vec3 {
  return vec3.transformMat4(out, [local[0], local[1], local[2]], frame as ReadonlyMat4);
}

/** The car's yaw θ (book convention: forward = [sin θ, 0, cos θ] = minus the frame's third column). */
export function frameYaw(frame: ArrayLike<number>): number {
  return Math.atan2(-frame[8], -frame[10]);
}
