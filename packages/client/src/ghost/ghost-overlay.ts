import type { GhostPose } from './ghost-lap';

/** The ghost's box: the car's footprint (its spec) and a height, metres. */
export interface GhostBox {
  length: number;
  width: number;
  height: number;
}

/**
 * Draws the ghost car as a translucent box on a 2D canvas laid over the race's canvas, projected with
 * the frame's view-projection matrix (column-major, as `state().camera`). It is drawn over the
 * scene, never hidden by it (no depth test): a ghost is there to be seen, through a building too.
 */
export class GhostOverlay {
  readonly canvas: HTMLCanvasElement;
  private readonly context: CanvasRenderingContext2D;

  constructor(private readonly scene: HTMLCanvasElement) {
    const doc = scene.ownerDocument;
    this.canvas = doc.createElement('canvas');
    this.canvas.id = 'nvmc-ghost';
    this.canvas.setAttribute('aria-hidden', 'true');
    Object.assign(this.canvas.style, { position: 'fixed', pointerEvents: 'none', zIndex: '1' });
    (scene.parentElement ?? doc.body).append(this.canvas);
    const context = this.canvas.getContext('2d');
    if (!context) throw new Error('ghost: the browser gave no 2D canvas for the ghost overlay');
    this.context = context;
  }

  /** Clears the overlay and, given a pose, draws the ghost there. */
  draw(pose: GhostPose | null, box: GhostBox, viewProjection: ArrayLike<number>): void {
    const rect = this.scene.getBoundingClientRect();
    const style = this.canvas.style;
    style.left = `${rect.left}px`;
    style.top = `${rect.top}px`;
    style.width = `${rect.width}px`;
    style.height = `${rect.height}px`;
    const width = Math.max(1, Math.round(rect.width));
    const height = Math.max(1, Math.round(rect.height));
    if (this.canvas.width !== width || this.canvas.height !== height) {
      this.canvas.width = width;
      this.canvas.height = height;
    }
    const g = this.context;
    g.clearRect(0, 0, width, height);
    if (!pose) return;
    const corners = boxCorners(pose, box).map((p) => project(viewProjection, p, width, height));
    // Bottom 0-3, top 4-7 (same order): the four sides and the roof.
    const faces = [
      [0, 1, 5, 4],
      [1, 2, 6, 5],
      [2, 3, 7, 6],
      [3, 0, 4, 7],
      [4, 5, 6, 7],
    ];
    g.fillStyle = 'rgba(150, 225, 255, 0.22)';
    g.strokeStyle = 'rgba(210, 245, 255, 0.75)';
    g.lineWidth = 1;
    for (const face of faces) {
      const points = face.map((k) => corners[k]);
      if (points.some((p) => p === null)) continue;
      g.beginPath();
      for (const [k, p] of points.entries()) {
        if (k === 0) g.moveTo(p![0], p![1]);
        else g.lineTo(p![0], p![1]);
      }
      g.closePath();
      g.fill();
      g.stroke();
    }
  }
}

/** The box's eight corners in the world: bottom four then top four, round the car. */
function boxCorners(pose: GhostPose, box: GhostBox): [number, number, number][] {
  // Forward is [sin θ, 0, cos θ] (book convention); across it [cos θ, 0, −sin θ].
  const fx = Math.sin(pose.yaw);
  const fz = Math.cos(pose.yaw);
  const l = box.length / 2;
  const w = box.width / 2;
  const round: [number, number][] = [
    [l, w],
    [l, -w],
    [-l, -w],
    [-l, w],
  ];
  const at = (along: number, across: number, y: number): [number, number, number] => [
    pose.x + fx * along + fz * across,
    y,
    pose.z + fz * along - fx * across,
  ];
  return [...round.map(([a, c]) => at(a, c, 0.05)), ...round.map(([a, c]) => at(a, c, box.height))];
}

/** A world point to canvas pixels (y down), or null behind the camera. */
function project(
  m: ArrayLike<number>,
  [x, y, z]: [number, number, number],
  width: number,
  height: number,
): [number, number] | null {
  const cx = m[0] * x + m[4] * y + m[8] * z + m[12];
  const cy = m[1] * x + m[5] * y + m[9] * z + m[13];
  const cw = m[3] * x + m[7] * y + m[11] * z + m[15];
  if (cw <= 1e-6) return null;
  return [((cx / cw + 1) / 2) * width, ((1 - cy / cw) / 2) * height];
}
