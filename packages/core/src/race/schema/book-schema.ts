import * as z from 'zod/mini';
import type { BookRaceFile } from '../book-document';
import type { BBox, Mat4, Vec2 } from '../model';
import { flatPoints, positive, unitInterval, vec3, vector } from './common';

/**
 * Shape and types of the book's race file (shared/formats/book-race-format.md). Geometry
 * (curb counts, self-intersection, windings) is checked afterwards, in checks.ts.
 */

const curbs = flatPoints(3);

export const standingObjectSchema = z.object({ position: vec3, height: positive });

export const areaLightSchema = z.object({
  frame: vector<Mat4>(16),
  size: vector<Vec2>(2).check(
    z.refine((s) => s[0] > 0 && s[1] > 0, { error: 'width and height must be > 0' }),
  ),
  color: vec3.check(z.refine((c) => c.every((v) => v >= 0), { error: 'components must be >= 0' })),
});

export const weatherSchema = z.object({
  sunLightDirection: z.optional(vec3),
  cloudDensity: z.optional(unitInterval),
  rainStrength: z.optional(unitInterval),
});

export const bookRaceSchema = z.object({
  startPosition: vec3,
  photoPosition: vec3,
  observerPosition: vec3,
  bbox: vector<BBox>(6),
  track: z.object({ leftCurb: curbs, rightCurb: curbs }),
  tunnels: z.optional(z.array(z.object({ height: positive, leftCurb: curbs, rightCurb: curbs }))),
  arealigths: z.optional(z.array(areaLightSchema)),
  lamps: z.optional(z.array(standingObjectSchema)),
  trees: z.optional(z.array(standingObjectSchema)),
  buildings: z.optional(z.array(z.object({ outline: flatPoints(4) }))),
  weather: z.optional(weatherSchema),
});

/** The keys the book's format knows, for the "unknown key" warnings. */
export const bookRaceKeys = Object.keys(bookRaceSchema.shape);

// The schema's output must be the documented type.
const _bookShapeMatches: z.ZodMiniType<BookRaceFile> = bookRaceSchema;
void _bookShapeMatches;
