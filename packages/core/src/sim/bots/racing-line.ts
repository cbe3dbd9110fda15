import type { Race } from '../../race/model';
import type { TrackIndex } from '../physics/surface';
import { computeFreeRoom } from './free-room';

/**
 * The line bots drive: one point per centreline point, shifted sideways within the road to
 * smooth the corners (minimum-curvature smoothing: each point moves towards where its neighbours'
 * second difference vanishes, p ← (4(p₋ + p₊) − (p₋₂ + p₊₂)) / 6, projected on the road's normal
 * and kept inside the road), and a speed profile along it: the cornering limit v = √(μ g / κ) from
 * the curvature, then a backward pass so that every corner's speed can be reached by braking.
 */

export interface RacingLine {
  count: number;
  /** Line points on the ground. */
  x: Float64Array;
  z: Float64Array;
  /** Sideways offset of each point from the centreline, > 0 left. */
  offset: Float64Array;
  /** Left normal of the centreline at each point. */
  normalX: Float64Array;
  normalZ: Float64Array;
  /** How far each point may go sideways (road half width less clearance). */
  limit: Float64Array;
  /** Target speed at each point for a perfect driver, m/s. */
  speed: Float64Array;
  /**
   * The band a path shifted to pass may use at each point, from the centreline (free-room.ts):
   * up to `passLeft` left and `passRight` right; both meet at the line where walls or a narrow
   * road leave no room to pass.
   */
  passLeft: Float64Array;
  passRight: Float64Array;
}

export interface RacingLineOptions {
  /** Distance kept from the curbs: half the car's width plus a margin, metres. */
  clearance?: number;
  /** Extra distance kept from the walls of tunnels, metres. */
  tunnelClearance?: number;
  /** Friction the speed profile counts on (tyre grip × track grip × a safety factor). */
  grip?: number;
  topSpeed?: number;
  /** Deceleration the braking pass assumes, m/s². */
  braking?: number;
  iterations?: number;
  /** Metres between the three points the curvature is measured on. */
  curvatureSpan?: number;
}

const GRAVITY = 9.81;

/** Computes the racing line of a race's track. */
export function computeRacingLine(
  race: Race,
  track: TrackIndex,
  {
    clearance = 1.9,
    tunnelClearance = 0.6,
    grip = 0.95,
    topSpeed = 54,
    braking = 7,
    iterations = 400,
    curvatureSpan = 6,
  }: RacingLineOptions = {},
): RacingLine {
  const { centerline, widths, length } = race.track;
  const n = centerline.length;
  const normalX = new Float64Array(n);
  const normalZ = new Float64Array(n);
  const limit = new Float64Array(n);
  const inTunnel = centerline.map((p, i) => track.surfaceAt(p[0], p[2], i) === 'tunnel');
  for (let i = 0; i < n; i++) {
    const a = centerline[(i - 1 + n) % n];
    const b = centerline[(i + 1) % n];
    const dx = b[0] - a[0];
    const dz = b[2] - a[2];
    const len = Math.hypot(dx, dz) || 1;
    normalX[i] = dz / len;
    normalZ[i] = -dx / len;
    limit[i] = Math.max(0, widths[i] / 2 - clearance - (inTunnel[i] ? tunnelClearance : 0));
  }
  const offset = new Float64Array(n);
  const x = new Float64Array(n);
  const z = new Float64Array(n);
  const place = (i: number) => {
    x[i] = centerline[i][0] + normalX[i] * offset[i];
    z[i] = centerline[i][2] + normalZ[i] * offset[i];
  };
  for (let i = 0; i < n; i++) place(i);
  // Neighbours `step` points apart: a coarse step first spreads the smoothing along long
  // stretches quickly, the finer steps then shape each corner.
  const meanSpacing = length / n;
  const steps = [8, 4, 2, 1]
    .map((k) => Math.max(1, Math.round((k * 4) / meanSpacing)))
    .filter((k, i, all) => all.indexOf(k) === i);
  for (const step of steps) {
    for (let it = 0; it < iterations / steps.length; it++) {
      for (let i = 0; i < n; i++) {
        const m1 = (i - step + n) % n;
        const p1 = (i + step) % n;
        const m2 = (i - 2 * step + 2 * n) % n;
        const p2 = (i + 2 * step) % n;
        const tx = (4 * (x[m1] + x[p1]) - (x[m2] + x[p2])) / 6;
        const tz = (4 * (z[m1] + z[p1]) - (z[m2] + z[p2])) / 6;
        const wanted = (tx - centerline[i][0]) * normalX[i] + (tz - centerline[i][2]) * normalZ[i];
        const o = offset[i] + 0.5 * (wanted - offset[i]);
        offset[i] = o > limit[i] ? limit[i] : Math.max(o, -limit[i]);
        place(i);
      }
    }
  }
  // Curvature from the circle through points about `curvatureSpan` metres either side.
  const span = Math.max(1, Math.round(curvatureSpan / meanSpacing));
  const speed = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    const a = (i - span + n) % n;
    const c = (i + span) % n;
    const abx = x[i] - x[a];
    const abz = z[i] - z[a];
    const bcx = x[c] - x[i];
    const bcz = z[c] - z[i];
    const acx = x[c] - x[a];
    const acz = z[c] - z[a];
    const cross = Math.abs(abx * bcz - abz * bcx);
    const denominator = Math.hypot(abx, abz) * Math.hypot(bcx, bcz) * Math.hypot(acx, acz);
    const curvature = denominator > 0 ? (2 * cross) / denominator : 0;
    speed[i] = curvature > 1e-6 ? Math.min(topSpeed, Math.sqrt((grip * GRAVITY) / curvature)) : topSpeed;
  }
  // Braking pass, twice round the closed loop so the wrap-around settles.
  for (let k = 0; k < 2 * n; k++) {
    const i = (2 * n - 1 - k) % n;
    const j = (i + 1) % n;
    const ds = Math.hypot(x[j] - x[i], z[j] - z[i]);
    const reachable = Math.sqrt(speed[j] * speed[j] + 2 * braking * ds);
    if (reachable < speed[i]) speed[i] = reachable;
  }
  const room = computeFreeRoom(race, track, offset);
  return {
    count: n,
    x,
    z,
    offset,
    normalX,
    normalZ,
    limit,
    speed,
    passLeft: room.left,
    passRight: room.right,
  };
}
