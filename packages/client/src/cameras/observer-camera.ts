import { mat4, quat, vec3 } from 'gl-matrix';
import { type CameraTarget, PerspectiveCamera, type PerspectiveOptions } from './camera';
import { type TrackballOptions, trackballDrag } from './trackball';

export type ObserverMode = 'fly' | 'trackball';

export interface ObserverOptions extends PerspectiveOptions, TrackballOptions {
  /** Where the observer starts: the race's `observerPosition`. */
  position: [number, number, number];
  /** What the observer first looks at (e.g. the centre of the race); along −z when absent. */
  lookAt?: [number, number, number];
  /** Distance from the eye to the point the trackball turns about; the lookAt distance when absent. */
  orbitDistance?: number;
  /** W/S/A/D speed, metres per second. */
  flySpeed?: number;
  /** Radians of turn per pixel of mouse drag in fly mode. */
  dragSensitivity?: number;
  mode?: ObserverMode;
}

/** The key that switches between flying and the trackball. */
export const observerModeKey = 'KeyT';

const moveKeys = new Set(['KeyW', 'KeyA', 'KeyS', 'KeyD']);

/**
 * The book's Observer camera (book chapter 4, the observer camera of client 4.2): a free eye. In
 * fly mode W/S move along the view direction, A/D sideways, and dragging turns the head (yaw about
 * the world's up, pitch about the eye's right). In trackball mode dragging turns the view about a
 * point `orbitDistance` ahead with the virtual trackball (`trackball.ts`), as if the world were
 * grabbed and rolled.
 *
 * Both modes act on one pose (eye position and orientation) and the trackball's pivot is always the
 * point `orbitDistance` straight ahead, so switching modes never moves the view: nothing is converted.
 */
export class ObserverCamera extends PerspectiveCamera {
  readonly name = 'observer';
  readonly label = 'Observer';
  readonly flySpeed: number;
  readonly dragSensitivity: number;
  readonly orbitDistance: number;
  readonly trackball: TrackballOptions;
  mode: ObserverMode;
  /** The eye, world coordinates. */
  readonly eye: vec3;
  /** Eye → world rotation (the eye looks along its −z, up along its +y). */
  readonly orientation: quat;

  constructor({
    position,
    lookAt,
    orbitDistance,
    flySpeed = 10,
    dragSensitivity = 0.005,
    mode = 'fly',
    radius = 1,
    ...perspective
  }: ObserverOptions) {
    super(perspective);
    this.eye = vec3.fromValues(position[0], position[1], position[2]);
    this.orientation = quat.create();
    let lookDistance = 10;
    if (lookAt) {
      const view = mat4.lookAt(mat4.create(), this.eye, lookAt, [0, 1, 0]);
      mat4.getRotation(this.orientation, mat4.invert(view, view)!);
      quat.normalize(this.orientation, this.orientation);
      lookDistance = vec3.distance(this.eye, lookAt) || lookDistance;
    }
    this.orbitDistance = orbitDistance ?? lookDistance;
    if (!(this.orbitDistance > 0))
      throw new Error(`camera: observer orbitDistance ${this.orbitDistance} is not > 0`);
    this.flySpeed = flySpeed;
    this.dragSensitivity = dragSensitivity;
    this.mode = mode;
    this.trackball = { radius };
  }

  /** The point the trackball turns about: `orbitDistance` straight ahead of the eye. */
  pivot(out = vec3.create()): vec3 {
    vec3.transformQuat(out, [0, 0, -this.orbitDistance], this.orientation);
    return vec3.add(out, out, this.eye);
  }

  /** Switches between flying and the trackball; the view stays exactly where it is. */
  setMode(mode: ObserverMode): void {
    this.mode = mode;
  }

  protected override handles(code: string): boolean {
    return moveKeys.has(code) || code === observerModeKey;
  }

  override onKeyDown(code: string): boolean {
    if (code === observerModeKey && !this.held.has(code))
      this.setMode(this.mode === 'fly' ? 'trackball' : 'fly');
    return super.onKeyDown(code);
  }

  override onMouseDrag(dx: number, dy: number, x: number, y: number, width: number, height: number): void {
    if (this.mode === 'fly') {
      // Yaw about the world's up (so the horizon stays level), pitch about the eye's own right.
      const yaw = quat.setAxisAngle(quat.create(), [0, 1, 0], -dx * this.dragSensitivity);
      const pitch = quat.setAxisAngle(quat.create(), [1, 0, 0], -dy * this.dragSensitivity);
      quat.multiply(this.orientation, yaw, this.orientation);
      quat.multiply(this.orientation, this.orientation, pitch);
      quat.normalize(this.orientation, this.orientation);
      return;
    }
    this.orbit(trackballDrag(x - dx, y - dy, x, y, width, height, this.trackball));
  }

  /**
   * Turns the world by `rotation` (eye space) about the pivot, i.e. the eye by its inverse:
   * orientation' = orientation · R⁻¹, eye' = pivot + orientation' · (0, 0, orbitDistance).
   */
  orbit(rotation: quat): void {
    const pivot = this.pivot();
    const inverse = quat.invert(quat.create(), rotation);
    quat.multiply(this.orientation, this.orientation, inverse);
    quat.normalize(this.orientation, this.orientation);
    vec3.transformQuat(this.eye, [0, 0, this.orbitDistance], this.orientation);
    vec3.add(this.eye, this.eye, pivot);
  }

  update(dt: number, _target: CameraTarget): void {
    const forward = (this.held.has('KeyW') ? 1 : 0) - (this.held.has('KeyS') ? 1 : 0);
    const right = (this.held.has('KeyD') ? 1 : 0) - (this.held.has('KeyA') ? 1 : 0);
    if (forward === 0 && right === 0) return;
    const step = vec3.transformQuat(vec3.create(), [right, 0, -forward], this.orientation);
    vec3.scaleAndAdd(this.eye, this.eye, vec3.normalize(step, step), this.flySpeed * dt);
  }

  viewMatrix(out: mat4): mat4 {
    mat4.fromRotationTranslation(out, this.orientation, this.eye);
    return mat4.invert(out, out)!;
  }
}
