import * as z from 'zod/mini';
import type { BBox } from '../model';
import type { RaceFileV2 } from '../v2-document';
import { areaLightSchema, standingObjectSchema } from './book-schema';
import {
  describeValue,
  finite,
  flatPoints,
  nonNegative,
  positive,
  unitInterval,
  vec3,
  vector,
} from './common';

/**
 * Shape and types of an `nvmc-race/2` file (v2-document.ts). Cross-field rules that need the sampled
 * track (tunnel ranges, checkpoint indices, self-intersection) are checked in checks.ts.
 */

const integer = finite.check(
  z.refine((v) => Number.isInteger(v), {
    error: (issue) => `${describeValue(issue.input)} is not an integer`,
    abort: true,
  }),
);

const index = integer.check(z.refine((v) => v >= 0, { error: 'must be >= 0' }));

const color = vec3.check(
  z.refine((c) => c.every((v) => v >= 0 && v <= 1), { error: 'components must be in [0, 1]' }),
);

const nonEmpty = z.string().check(z.refine((s) => s.trim() !== '', { error: 'must not be empty' }));

export const surfaceMaterialNames = ['asphalt', 'grass', 'dirt', 'sand', 'concrete', 'curb'] as const;

const surfaceName = z.enum(surfaceMaterialNames);

/** Most samples per spline segment: more is never useful and would let a small file ask for a huge track. */
export const maxSamplesPerSegment = 64;

const centerlineSchema = z.object({
  controlPoints: z.array(vec3),
  widths: z.union([positive, z.array(positive)]),
  samplesPerSegment: z.optional(
    integer.check(
      z.refine((v) => v >= 1 && v <= maxSamplesPerSegment, {
        error: `must be in [1, ${maxSamplesPerSegment}]`,
      }),
    ),
  ),
});

const trackSchema = z
  .object({
    centerline: z.optional(centerlineSchema),
    leftCurb: z.optional(flatPoints(3)),
    rightCurb: z.optional(flatPoints(3)),
    surface: z.optional(surfaceName),
  })
  .check(
    z.superRefine((track, ctx) => {
      const hasCurbs = track.leftCurb !== undefined || track.rightCurb !== undefined;
      if (track.centerline && hasCurbs) {
        ctx.addIssue({ code: 'custom', message: 'give either centerline or leftCurb/rightCurb, not both' });
      } else if (!track.centerline && !hasCurbs) {
        ctx.addIssue({ code: 'custom', message: 'missing: give centerline or leftCurb and rightCurb' });
      } else if (hasCurbs) {
        if (!track.leftCurb) ctx.addIssue({ code: 'custom', path: ['leftCurb'], message: 'missing' });
        if (!track.rightCurb) ctx.addIssue({ code: 'custom', path: ['rightCurb'], message: 'missing' });
      }
    }),
  );

const tunnelSchema = z
  .object({
    height: positive,
    from: z.optional(index),
    to: z.optional(index),
    leftCurb: z.optional(flatPoints(3)),
    rightCurb: z.optional(flatPoints(3)),
  })
  .check(
    z.superRefine((tunnel, ctx) => {
      const hasRange = tunnel.from !== undefined || tunnel.to !== undefined;
      const hasCurbs = tunnel.leftCurb !== undefined || tunnel.rightCurb !== undefined;
      if (hasRange && hasCurbs) {
        ctx.addIssue({ code: 'custom', message: 'give either from/to or leftCurb/rightCurb, not both' });
        return;
      }
      if (!hasRange && !hasCurbs) {
        ctx.addIssue({ code: 'custom', message: 'missing: give from and to, or leftCurb and rightCurb' });
        return;
      }
      const required = hasRange ? (['from', 'to'] as const) : (['leftCurb', 'rightCurb'] as const);
      for (const key of required) {
        if (tunnel[key] === undefined) ctx.addIssue({ code: 'custom', path: [key], message: 'missing' });
      }
    }),
  );

const materialSchema = z.strictObject({
  grip: z.optional(nonNegative),
  rollingDrag: z.optional(nonNegative),
  color: z.optional(color),
});

export const v2RaceSchema = z.object({
  format: z.literal('nvmc-race/2'),
  id: nonEmpty,
  name: nonEmpty,
  author: z.string(),
  description: z.optional(z.string()),
  seed: z.optional(finite),
  bbox: vector<BBox>(6),
  startPosition: vec3,
  startHeading: z.optional(finite),
  photoPosition: vec3,
  observerPosition: vec3,
  track: trackSchema,
  tunnels: z.optional(z.array(tunnelSchema)),
  areaLights: z.optional(z.array(areaLightSchema)),
  lamps: z.optional(z.array(standingObjectSchema)),
  trees: z.optional(z.array(standingObjectSchema)),
  buildings: z.optional(z.array(z.object({ outline: flatPoints(4) }))),
  checkpoints: z.optional(z.array(index)),
  startGrid: z.optional(
    z.strictObject({
      slots: z.optional(integer.check(z.refine((v) => v >= 1 && v <= 64, { error: 'must be in [1, 64]' }))),
      rowSpacing: z.optional(positive),
      columnSpacing: z.optional(nonNegative),
    }),
  ),
  groundSurface: z.optional(surfaceName),
  materials: z.optional(
    z.strictObject({
      asphalt: z.optional(materialSchema),
      grass: z.optional(materialSchema),
      dirt: z.optional(materialSchema),
      sand: z.optional(materialSchema),
      concrete: z.optional(materialSchema),
      curb: z.optional(materialSchema),
    }),
  ),
  environment: z.optional(
    z.strictObject({
      timeOfDay: z.optional(finite.check(z.refine((v) => v >= 0 && v < 24, { error: 'must be in [0, 24)' }))),
      sky: z.optional(z.strictObject({ zenithColor: z.optional(color), horizonColor: z.optional(color) })),
      weather: z.optional(
        z.strictObject({
          sunLightDirection: z.optional(vec3),
          cloudDensity: z.optional(unitInterval),
          rainStrength: z.optional(unitInterval),
        }),
      ),
    }),
  ),
  extensions: z.optional(z.record(z.string(), z.unknown())),
});

/** The keys the v2 format knows, for the "unknown key" warnings. */
export const v2RaceKeys = Object.keys(v2RaceSchema.shape);

/** A v2 file after the schema: the documented type (tunnels not yet told apart). */
export type ParsedV2File = z.output<typeof v2RaceSchema>;

// What the schema accepts is a RaceFileV2 (the tunnel union is checked field by field above).
const _v2ShapeMatches = (file: RaceFileV2): ParsedV2File => file;
void _v2ShapeMatches;
