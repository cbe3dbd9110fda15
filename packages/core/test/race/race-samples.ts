import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import type { BookRaceFile } from '../../src/race/book-document';
import { parseRace } from '../../src/race/parse-race';
import { RaceError, type RaceIssue } from '../../src/race/race-error';
import type { RaceFileV2 } from '../../src/race/v2-document';

/** Test helpers: the fixtures, small races built in code, and "what did it refuse and why". */

export function fixture(name: string): Uint8Array {
  return readFileSync(fileURLToPath(new URL(`../fixtures/${name}`, import.meta.url)));
}

/** A closed circle of `n` points, radius `radius` ± width / 2, travelled counter-clockwise from +x. */
export function circleCurbs(n: number, radius = 40, width = 8): { leftCurb: number[]; rightCurb: number[] } {
  const leftCurb: number[] = [];
  const rightCurb: number[] = [];
  for (let i = 0; i < n; i++) {
    const t = (2 * Math.PI * i) / n;
    // Travel towards +z at t = 0: left (up × forward) is +x, the outside.
    leftCurb.push((radius + width / 2) * Math.cos(t), 0, (radius + width / 2) * Math.sin(t));
    rightCurb.push((radius - width / 2) * Math.cos(t), 0, (radius - width / 2) * Math.sin(t));
  }
  return { leftCurb, rightCurb };
}

/** Curbs closing their loop explicitly, as the book's files do: the first point repeated at the end. */
export function closeCurbs(track: { leftCurb: number[]; rightCurb: number[] }): {
  leftCurb: number[];
  rightCurb: number[];
} {
  return {
    leftCurb: [...track.leftCurb, ...track.leftCurb.slice(0, 3)],
    rightCurb: [...track.rightCurb, ...track.rightCurb.slice(0, 3)],
  };
}

/** Curbs without their last point (the closing copy of a curb that closes explicitly). */
export function openCurbs(track: { leftCurb: number[]; rightCurb: number[] }): {
  leftCurb: number[];
  rightCurb: number[];
} {
  return { leftCurb: track.leftCurb.slice(0, -3), rightCurb: track.rightCurb.slice(0, -3) };
}

/** A valid book race, for tests to break one field at a time. */
export function bookRace(overrides: Record<string, unknown> = {}): BookRaceFile & Record<string, unknown> {
  return {
    startPosition: [40, 0, 0],
    photoPosition: [0, 0, 0],
    observerPosition: [0, 20, 60],
    bbox: [-60, 0, -60, 60, 10, 60],
    track: circleCurbs(32),
    tunnels: [{ height: 5, leftCurb: [44, 0, 0, 43, 0, 8], rightCurb: [36, 0, 0, 35, 0, 7] }],
    arealigths: [
      { frame: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 40, 4, 4, 1], size: [1, 1], color: [1, 1, 1] },
    ],
    lamps: [{ position: [48, 0, 0], height: 4 }],
    trees: [
      { position: [0, 0, 0], height: 3 },
      { position: [10, 0, 10], height: 2 },
    ],
    buildings: [{ outline: [-5, 0, -5, 10, -5, 0, 5, 10, 5, 0, 5, 10, 5, 0, -5, 10] }],
    weather: { sunLightDirection: [0.4, 1, 0.6], cloudDensity: 0.2, rainStrength: 0 },
    ...overrides,
  };
}

/** A valid v2 race with a spline centreline. */
export function v2Race(overrides: Record<string, unknown> = {}): RaceFileV2 & Record<string, unknown> {
  return {
    format: 'nvmc-race/2',
    id: 'test-square',
    name: 'Test square',
    author: 'tests',
    bbox: [-80, 0, -80, 80, 20, 80],
    startPosition: [0, 0, -40],
    photoPosition: [0, 0, 0],
    observerPosition: [0, 30, 70],
    track: {
      centerline: {
        controlPoints: [
          [-40, 0, -40],
          [40, 0, -40],
          [40, 0, 40],
          [-40, 0, 40],
        ],
        widths: 10,
        samplesPerSegment: 8,
      },
    },
    tunnels: [{ height: 6, from: 30, to: 2 }],
    trees: [{ position: [0, 0, 0], height: 4 }],
    ...overrides,
  };
}

/** The issues of the RaceError `parse` throws; fails the test when it throws anything else or nothing. */
export function issuesOf(input: string | Uint8Array | object): RaceIssue[] {
  const text = typeof input === 'object' && !(input instanceof Uint8Array) ? JSON.stringify(input) : input;
  try {
    parseRace(text as string | Uint8Array);
  } catch (error) {
    if (error instanceof RaceError) return error.issues;
    throw error;
  }
  throw new Error('expected a RaceError, but the race loaded');
}

/** `path: message` lines, for readable expectations. */
export function issueLines(input: string | Uint8Array | object): string[] {
  return issuesOf(input).map((issue) => `${issue.path}: ${issue.message}`);
}
