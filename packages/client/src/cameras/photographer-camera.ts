import { mat4, vec3 } from 'gl-matrix';
import { type CameraTarget, framePosition, PerspectiveCamera, type PerspectiveOptions } from './camera';
import { clampPitch, directionFromYawPitch, yawPitchFromDirection } from './look-direction';

export interface PhotographerOptions extends PerspectiveOptions {
  /** Where the photographer stands: the race's `photoPosition`. */
  position: [number, number, number];
  /** Height of the eye above `position` at the start, metres. */
  eyeHeight?: number;
  /** Lowest and highest eye (world y), metres: Q and E move between them. */
  minHeight?: number;
  maxHeight?: number;
  /** How fast Q raises and E lowers the eye, metres per second. */
  heightSpeed?: number;
  /** Where the photographer first looks (e.g. the centre of the race); straight along +z when absent. */
  lookAt?: [number, number, number];
  /** Radians of turn per pixel of mouse drag. */
  dragSensitivity?: number;
  /** Start locked onto the car. */
  locked?: boolean;
}

/**
 * The book's Photographer camera (book chapter 4, the photographer view of client 4.2): a person
 * standing at the race's `photoPosition`. Q and E raise and lower the eye within limits, dragging
 * the mouse looks around, L locks the view onto the car (it follows the car wherever it goes) and U
 * unlocks it, keeping the direction it had so the view does not jump.
 */
export class PhotographerCamera extends PerspectiveCamera {
  readonly name = 'photographer';
  readonly label = 'Photographer';
  readonly minHeight: number;
  readonly maxHeight: number;
  readonly heightSpeed: number;
  readonly dragSensitivity: number;
  /** The eye, world coordinates. */
  readonly eye: vec3;
  yaw = 0;
  pitch = 0;
  locked: boolean;
  private readonly car = vec3.create();
  private hasCar = false;

  constructor({
    position,
    eyeHeight = 1.7,
    minHeight = 0.5,
    maxHeight = 30,
    heightSpeed = 3,
    lookAt,
    dragSensitivity = 0.005,
    locked = false,
    ...perspective
  }: PhotographerOptions) {
    super(perspective);
    if (!(minHeight <= maxHeight))
      throw new Error(`camera: photographer minHeight ${minHeight} is above maxHeight ${maxHeight}`);
    this.minHeight = minHeight;
    this.maxHeight = maxHeight;
    this.heightSpeed = heightSpeed;
    this.dragSensitivity = dragSensitivity;
    this.locked = locked;
    this.eye = vec3.fromValues(position[0], this.clampHeight(position[1] + eyeHeight), position[2]);
    if (lookAt) this.lookTowards(lookAt);
  }

  protected override handles(code: string): boolean {
    return code === 'KeyQ' || code === 'KeyE' || code === 'KeyL' || code === 'KeyU';
  }

  override onKeyDown(code: string): boolean {
    if (code === 'KeyL') this.locked = true;
    if (code === 'KeyU' && this.locked) {
      this.locked = false;
      // Keep looking where the lock was looking: free look starts from there.
      if (this.hasCar) this.lookTowards(this.car);
    }
    return super.onKeyDown(code);
  }

  override onMouseDrag(
    dx: number,
    dy: number,
    _x: number,
    _y: number,
    _width: number,
    _height: number,
  ): void {
    if (this.locked) return;
    // Drag right looks right (yaw towards −x when facing +z), drag up looks up.
    this.yaw -= dx * this.dragSensitivity;
    this.pitch = clampPitch(this.pitch - dy * this.dragSensitivity);
  }

  update(dt: number, target: CameraTarget): void {
    const rise = (this.held.has('KeyQ') ? 1 : 0) - (this.held.has('KeyE') ? 1 : 0);
    this.eye[1] = this.clampHeight(this.eye[1] + rise * this.heightSpeed * dt);
    framePosition(target.frame, this.car);
    this.hasCar = true;
  }

  viewMatrix(out: mat4): mat4 {
    if (this.locked && this.hasCar && !vec3.equals(this.car, this.eye)) {
      return mat4.lookAt(out, this.eye, this.car, [0, 1, 0]);
    }
    const centre = vec3.add(vec3.create(), this.eye, directionFromYawPitch(this.yaw, this.pitch));
    return mat4.lookAt(out, this.eye, centre, [0, 1, 0]);
  }

  /** Locked on the car, the distance from the eye to it (depth of field focuses there, book 10.1.2). */
  focusDistance(): number | null {
    return this.locked && this.hasCar ? vec3.distance(this.eye, this.car) : null;
  }

  private lookTowards(point: ArrayLike<number>): void {
    const direction = vec3.subtract(vec3.create(), [point[0], point[1], point[2]], this.eye);
    if (vec3.length(direction) === 0) return;
    const { yaw, pitch } = yawPitchFromDirection(direction);
    this.yaw = yaw;
    this.pitch = pitch;
  }

  private clampHeight(y: number): number {
    return Math.min(this.maxHeight, Math.max(this.minHeight, y));
  }
}
