import type { CarState, Race } from '@nvmc/core';

/** Pixels left round the track on the minimap. */
const margin = 8;

/** How the race's ground maps onto the minimap: x to the right and z down the page, as the top camera shows it. */
interface MinimapScale {
  minX: number;
  minZ: number;
  scale: number;
}

function minimapScale(race: Race, size: number): MinimapScale {
  const [minX, , minZ, maxX, , maxZ] = race.bbox;
  return { minX, minZ, scale: (size - 2 * margin) / Math.max(maxX - minX, maxZ - minZ, 1) };
}

/**
 * The race HUD's minimap in two layers: the track's centreline, drawn once per race into a canvas of its
 * own that is not on the page, and the cars, drawn over a copy of it each frame in which a car's dot has
 * moved by a tenth of a pixel or more (not at all while the race is paused or on the grid).
 */
export class MinimapLayers {
  private readonly canvas: HTMLCanvasElement;
  private readonly track: HTMLCanvasElement;
  private trackOf: Race | null = null;
  private map: MinimapScale = { minX: 0, minZ: 0, scale: 1 };
  /** The dots drawn last: x, y per car in the minimap's pixels, tenths of a pixel. */
  private shownDots = new Float64Array(0);
  private shownPlayer = -1;

  constructor(canvas: HTMLCanvasElement) {
    this.canvas = canvas;
    this.track = canvas.ownerDocument.createElement('canvas');
    this.track.width = canvas.width;
    this.track.height = canvas.height;
  }

  /** The track with every car a dot (the player's larger, in yellow). */
  draw(race: Race, cars: readonly CarState[], playerCarId: number): void {
    const g = this.canvas.getContext('2d');
    if (!g) return;
    const redrawTrack = race !== this.trackOf;
    if (redrawTrack) this.drawTrack(race);
    if (!this.dotsMoved(cars, playerCarId) && !redrawTrack) return;
    const { minX, minZ, scale } = this.map;
    g.clearRect(0, 0, this.canvas.width, this.canvas.height);
    g.drawImage(this.track, 0, 0);
    for (const car of cars) {
      const mine = car.id === playerCarId;
      g.fillStyle = mine ? '#ffd54f' : '#4fc3f7';
      g.beginPath();
      const x = margin + (car.position[0] - minX) * scale;
      const y = margin + (car.position[2] - minZ) * scale;
      g.arc(x, y, mine ? 5 : 3.5, 0, 2 * Math.PI);
      g.fill();
    }
  }

  private drawTrack(race: Race): void {
    this.trackOf = race;
    this.map = minimapScale(race, this.canvas.width);
    const g = this.track.getContext('2d');
    if (!g) return;
    const { minX, minZ, scale } = this.map;
    g.clearRect(0, 0, this.track.width, this.track.height);
    g.strokeStyle = 'rgba(230, 230, 230, 0.85)';
    g.lineWidth = 3;
    g.beginPath();
    for (const [k, p] of race.track.centerline.entries()) {
      const x = margin + (p[0] - minX) * scale;
      const y = margin + (p[2] - minZ) * scale;
      if (k === 0) g.moveTo(x, y);
      else g.lineTo(x, y);
    }
    g.closePath();
    g.stroke();
  }

  /** True when a dot is not where it was drawn last (and remembers where they are now). */
  private dotsMoved(cars: readonly CarState[], playerCarId: number): boolean {
    const { minX, minZ, scale } = this.map;
    let moved = playerCarId !== this.shownPlayer || this.shownDots.length !== 2 * cars.length;
    if (this.shownDots.length !== 2 * cars.length) this.shownDots = new Float64Array(2 * cars.length);
    this.shownPlayer = playerCarId;
    for (let k = 0; k < cars.length; k++) {
      const x = Math.round((cars[k].position[0] - minX) * scale * 10);
      const y = Math.round((cars[k].position[2] - minZ) * scale * 10);
      if (x !== this.shownDots[2 * k] || y !== this.shownDots[2 * k + 1]) moved = true;
      this.shownDots[2 * k] = x;
      this.shownDots[2 * k + 1] = y;
    }
    return moved;
  }
}
