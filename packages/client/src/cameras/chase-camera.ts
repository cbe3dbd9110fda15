import { mat4, vec3 } from 'gl-matrix';
import {
  type CameraTarget,
  framePosition,
  frameYaw,
  PerspectiveCamera,
  type PerspectiveOptions,
} from './camera';

export interface ChaseOptions extends PerspectiveOptions {
  /** Eye height above the car's origin, metres. */
  height?: number;
  /** Eye distance behind the car, metres. */
  distance?: number;
  /** Height of the point looked at above the car's origin, metres. */
  lookHeight?: number;
  /**
   * Time constant of the follow, seconds: after a turn the camera swings behind the car, closing
   * 63 % of the remaining angle every `followTime` (0 = rigidly attached).
   */
  followTime?: number;
}

/**
 * The book's Chase camera (book 4.10.1 Upgrade Your Client: Add the View from above and behind,
 * client 4.1): above and behind the car, looking at it. The book's camera is rigidly attached to
 * the car's frame; ours lags behind in heading only, with an exponential follow that does not
 * depend on the frame rate, so turns read as turns while the distance to the car never changes (no
 * lag on straights, however fast the car goes).
 */
export class ChaseCamera extends PerspectiveCamera {
  readonly name = 'chase';
  readonly label = 'Chase';
  readonly height: number;
  readonly distance: number;
  readonly lookHeight: number;
  readonly followTime: number;
  /** Heading the camera looks along (book yaw convention); null until the first update. */
  private yaw: number | null = null;
  private readonly eye = vec3.create();
  private readonly lookAt = vec3.create();

  constructor({
    height = 3,
    distance = 6,
    lookHeight = 1,
    followTime = 0.25,
    ...perspective
  }: ChaseOptions = {}) {
    super(perspective);
    if (!(followTime >= 0)) throw new Error(`camera: chase followTime ${followTime} is not ≥ 0`);
    this.height = height;
    this.distance = distance;
    this.lookHeight = lookHeight;
    this.followTime = followTime;
  }

  /** The heading the camera currently looks along, radians (null before the first update). */
  get heading(): number | null {
    return this.yaw;
  }

  update(dt: number, target: CameraTarget): void {
    const carYaw = frameYaw(target.frame);
    if (this.yaw === null || this.followTime === 0) {
      this.yaw = carYaw;
    } else {
      // Shortest way round, then close the fraction 1 − e^(−dt/τ) of it.
      const behind = Math.atan2(Math.sin(carYaw - this.yaw), Math.cos(carYaw - this.yaw));
      this.yaw += behind * (1 - Math.exp(-dt / this.followTime));
    }
    const car = framePosition(target.frame);
    const forwardX = Math.sin(this.yaw);
    const forwardZ = Math.cos(this.yaw);
    vec3.set(
      this.eye,
      car[0] - forwardX * this.distance,
      car[1] + this.height,
      car[2] - forwardZ * this.distance,
    );
    vec3.set(this.lookAt, car[0], car[1] + this.lookHeight, car[2]);
  }

  viewMatrix(out: mat4): mat4 {
    return mat4.lookAt(out, this.eye, this.lookAt, [0, 1, 0]);
  }
}
