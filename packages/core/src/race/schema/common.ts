import * as z from 'zod/mini';
import type { Vec3 } from '../model';
import { formatPath, type RaceIssue } from '../race-error';

/**
 * Building blocks shared by the book and v2 schemas. Messages are written for people: `not finite`,
 * `missing`, `expected a number, got "abc"`. Flat point arrays (curbs, outlines) report problems at
 * the point's index, e.g. `track.leftCurb[5]`, because that is what a person looks for in the file.
 */

/** A short description of a value for messages: `"abc"`, `an array`, `null`. */
export function describeValue(value: unknown): string {
  if (value === null) return 'null';
  if (Array.isArray(value)) return 'an array';
  if (typeof value === 'string') return JSON.stringify(value.length > 20 ? `${value.slice(0, 20)}…` : value);
  if (typeof value === 'object') return 'an object';
  return String(value);
}

/**
 * The largest coordinate or size a race may hold, in metres (1000 km). A finite but huge value such as
 * 1e308 overflows to Infinity as soon as the track is sampled or measured, so it is refused here.
 */
export const maxRaceMagnitude = 1e6;

function outOfRange(value: number): string {
  return `${value} is outside ±${maxRaceMagnitude} m`;
}

function numberProblem(value: unknown): string | undefined {
  if (typeof value !== 'number') return `expected a number, got ${describeValue(value)}`;
  if (!Number.isFinite(value)) return 'not finite';
  if (Math.abs(value) > maxRaceMagnitude) return outOfRange(value);
  return undefined;
}

/** Error map for every parse: turns zod's generic issues into the messages above. */
export function raceErrorMap(issue: z.core.$ZodRawIssue): string | undefined {
  if (issue.code === 'invalid_type') {
    if (issue.input === undefined) return 'missing';
    if (issue.expected === 'number' && typeof issue.input === 'number') return 'not finite';
    const article = /^[aeiou]/.test(issue.expected) ? 'an' : 'a';
    return `expected ${article} ${issue.expected}, got ${describeValue(issue.input)}`;
  }
  if (issue.code === 'unrecognized_keys') {
    return `unknown key${issue.keys.length > 1 ? 's' : ''} ${issue.keys.map((k) => JSON.stringify(k)).join(', ')}`;
  }
  if (issue.code === 'invalid_value') {
    return `expected ${issue.values.map((v) => JSON.stringify(v)).join(' or ')}, got ${describeValue(issue.input)}`;
  }
  return undefined;
}

/** Zod issues as race issues, paths in the `buildings[3].outline[2]` style. */
export function toRaceIssues(error: z.core.$ZodError): RaceIssue[] {
  return error.issues.map((issue) => ({ path: formatPath(issue.path), message: issue.message }));
}

export const finite = z.number();

/** A length or size in metres: finite and within the race's range. */
const size = finite.check(
  z.refine((v) => Math.abs(v) <= maxRaceMagnitude, {
    error: (issue) => outOfRange(issue.input as number),
  }),
);

export const positive = size.check(z.refine((v) => v > 0, { message: 'must be > 0' }));

export const nonNegative = size.check(z.refine((v) => v >= 0, { message: 'must be >= 0' }));

export const unitInterval = finite.check(
  z.refine((v) => v >= 0 && v <= 1, {
    error: (issue) => `${describeValue(issue.input)} is outside [0, 1]`,
  }),
);

/** A fixed-length vector of finite numbers, reported as a whole (`trees[12].position: not finite`). */
export function vector<T extends number[]>(length: number) {
  const checked = z.array(z.unknown()).check(
    z.superRefine((values, ctx) => {
      if (values.length !== length) {
        ctx.addIssue({ code: 'custom', message: `expected ${length} numbers, got ${values.length}` });
        return;
      }
      for (const value of values) {
        const problem = numberProblem(value);
        if (problem) {
          ctx.addIssue({ code: 'custom', message: problem });
          return;
        }
      }
    }),
  );
  return z.pipe(
    checked,
    z.transform((values) => values as T),
  );
}

export const vec3 = vector<Vec3>(3);

/** A flat array of `stride`-tuples (the book's curbs, stride 3, and outlines, stride 4). */
export function flatPoints(stride: number) {
  const checked = z.array(z.unknown()).check(
    z.superRefine((values, ctx) => {
      if (values.length % stride !== 0) {
        ctx.addIssue({ code: 'custom', message: `length ${values.length} is not a multiple of ${stride}` });
      }
      let lastPoint = -1;
      for (let i = 0; i < values.length; i++) {
        const problem = numberProblem(values[i]);
        const point = Math.floor(i / stride);
        if (problem && point !== lastPoint) {
          ctx.addIssue({ code: 'custom', message: problem, path: [point] });
          lastPoint = point;
        }
      }
    }),
  );
  return z.pipe(
    checked,
    z.transform((values) => values as number[]),
  );
}

/** Groups a flat array into points: [x0, y0, z0, x1, …] → [[x0, y0, z0], …]. */
export function toPoints(flat: readonly number[]): Vec3[] {
  const points: Vec3[] = [];
  for (let i = 0; i + 2 < flat.length; i += 3) points.push([flat[i], flat[i + 1], flat[i + 2]]);
  return points;
}

/** Flattens points: [[x0, y0, z0], …] → [x0, y0, z0, x1, …]. */
export function fromPoints(points: readonly Vec3[]): number[] {
  return points.flat();
}
