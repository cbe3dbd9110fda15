/**
 * A ghost lap (issue 18, item 4): the path of one of the player's laps, the car's position on the
 * ground and its heading at ticks into the lap, kept in `localStorage` and as a file
 * (`nvmc-ghost/1`, JSON). A later run draws it at the same time into its own lap, so the player races
 * their best. Samples are taken once an animation frame (ghost/lap-recorder.ts): at 60 frames a
 * second that is every tick; the pose between two samples is interpolated.
 */

export const ghostFormat = 'nvmc-ghost/1';

export interface GhostLap {
  format: typeof ghostFormat;
  /** The race's content id (core's raceContentId) and its name: a ghost belongs to one race. */
  raceId: string;
  raceName: string;
  /** The car model the lap was driven with (`arcade` or `classic`): each has its own best. */
  carModel: string;
  /** The lap's time, ticks (1/60 s). */
  lapTicks: number;
  /**
   * Flat runs of four numbers: tick into the lap, x, z (metres), yaw θ (radians, book convention),
   * ticks strictly increasing; the first at or before 0, the last at or after `lapTicks`.
   */
  samples: number[];
}

export interface GhostPose {
  x: number;
  z: number;
  yaw: number;
}

/** Values per sample in `samples`. */
const stride = 4;

/** The ghost's pose `lapTick` ticks into its lap, interpolated between samples; null outside the lap. */
export function ghostPoseAt(lap: GhostLap, lapTick: number): GhostPose | null {
  const s = lap.samples;
  const count = s.length / stride;
  if (count === 0 || !(lapTick >= s[0]) || lapTick > s[(count - 1) * stride] || lapTick > lap.lapTicks)
    return null;
  // Binary search for the last sample at or before lapTick.
  let low = 0;
  let high = count - 1;
  while (low < high) {
    const middle = (low + high + 1) >> 1;
    if (s[middle * stride] <= lapTick) low = middle;
    else high = middle - 1;
  }
  const a = low * stride;
  if (low === count - 1 || s[a] === lapTick) return { x: s[a + 1], z: s[a + 2], yaw: s[a + 3] };
  const b = a + stride;
  const f = (lapTick - s[a]) / (s[b] - s[a]);
  // The heading turns the short way round between the two samples.
  let turn = s[b + 3] - s[a + 3];
  turn -= Math.round(turn / (2 * Math.PI)) * 2 * Math.PI;
  return {
    x: s[a + 1] + (s[b + 1] - s[a + 1]) * f,
    z: s[a + 2] + (s[b + 2] - s[a + 2]) * f,
    yaw: s[a + 3] + turn * f,
  };
}

/** The ghost as its file's text. */
export function writeGhostFile(lap: GhostLap): string {
  return JSON.stringify(lap);
}

/** A ghost file's text read back, checked field by field; an error names the file and what is wrong. */
export function readGhostFile(text: string, fileName: string): GhostLap {
  const fail = (what: string): never => {
    throw new Error(`ghost: ${fileName}: ${what}`);
  };
  let value: unknown;
  try {
    value = JSON.parse(text);
  } catch (error) {
    return fail(`not JSON (${(error as Error).message})`);
  }
  if (typeof value !== 'object' || value === null || Array.isArray(value)) return fail('not an object');
  const file = value as Record<string, unknown>;
  if (file.format !== ghostFormat)
    fail(`format: expected "${ghostFormat}", got ${JSON.stringify(file.format)}`);
  for (const key of ['raceId', 'raceName', 'carModel'] as const)
    if (typeof file[key] !== 'string' || file[key] === '') fail(`${key}: expected a non-empty string`);
  const lapTicks = file.lapTicks;
  if (typeof lapTicks !== 'number' || !Number.isInteger(lapTicks) || lapTicks < 1)
    fail(`lapTicks: expected a whole number ≥ 1, got ${JSON.stringify(lapTicks)}`);
  const samples = file.samples;
  if (!Array.isArray(samples) || samples.length < 2 * stride || samples.length % stride !== 0)
    return fail(`samples: expected a list of at least two runs of ${stride} numbers`);
  for (let i = 0; i < samples.length; i++)
    if (typeof samples[i] !== 'number' || !Number.isFinite(samples[i]))
      fail(`samples[${i}]: expected a finite number, got ${JSON.stringify(samples[i])}`);
  for (let i = stride; i < samples.length; i += stride)
    if (samples[i] <= samples[i - stride])
      fail(`samples[${i}]: tick ${samples[i]} is not after the previous sample's ${samples[i - stride]}`);
  if (samples[0] > 0) fail(`samples[0]: the first sample is at tick ${samples[0]}, after the lap's start`);
  if (samples[samples.length - stride] < (lapTicks as number))
    fail(`samples: the last sample is before the lap's end (tick ${lapTicks})`);
  return {
    format: ghostFormat,
    raceId: file.raceId as string,
    raceName: file.raceName as string,
    carModel: file.carModel as string,
    lapTicks: lapTicks as number,
    samples: samples as number[],
  };
}
