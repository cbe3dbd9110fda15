import type { CarState, Race } from '@nvmc/core';
import { describe, expect, it } from 'vitest';
import { MinimapLayers } from '../../src/ui/minimap-layers';

/** A canvas whose 2D context counts the calls that draw (the unit tests run without a DOM). */
function countingCanvas(calls: Record<string, number>, name: string) {
  const count = (what: string) => () => {
    calls[`${name}.${what}`] = (calls[`${name}.${what}`] ?? 0) + 1;
  };
  const context = {
    fillStyle: '',
    strokeStyle: '',
    lineWidth: 1,
    clearRect: count('clearRect'),
    drawImage: count('drawImage'),
    beginPath: () => {},
    moveTo: count('lineTo'),
    lineTo: count('lineTo'),
    closePath: () => {},
    stroke: count('stroke'),
    arc: count('arc'),
    fill: () => {},
  };
  return { width: 160, height: 160, getContext: () => context };
}

const race = {
  bbox: [0, 0, 0, 100, 10, 100],
  track: { centerline: Array.from({ length: 50 }, (_, k) => [k * 2, 0, 50]) },
} as unknown as Race;

const car = (id: number, x: number, z: number) => ({ id, position: [x, 0, z] }) as unknown as CarState;

describe('the minimap in two layers (ui/minimap-layers.ts)', () => {
  it('strokes the track once per race and draws the cars only when a dot moves', () => {
    const calls: Record<string, number> = {};
    const track = countingCanvas(calls, 'track');
    const shown = { ...countingCanvas(calls, 'shown'), ownerDocument: { createElement: () => track } };
    const minimap = new MinimapLayers(shown as unknown as HTMLCanvasElement);
    // 100 frames of a race on the grid (paused), then 100 with the player driving.
    for (let frame = 0; frame < 100; frame++) minimap.draw(race, [car(0, 10, 10), car(1, 20, 10)], 0);
    for (let frame = 0; frame < 100; frame++)
      minimap.draw(race, [car(0, 10 + frame * 0.5, 10), car(1, 20, 10)], 0);
    expect(calls['track.stroke']).toBe(1);
    expect(calls['track.lineTo']).toBe(50);
    // The first frame, then each of the 99 driving frames that moved the player's dot.
    expect(calls['shown.drawImage']).toBe(100);
    expect(calls['shown.arc']).toBe(200);
  });
});
