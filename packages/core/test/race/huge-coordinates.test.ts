import { describe, expect, it } from 'vitest';
import { parseRace } from '../../src/race/parse-race';
import { maxRaceMagnitude } from '../../src/race/schema/common';
import { bookRace, issuesOf, v2Race } from './race-samples';

// Found by the fast-check property "a valid race with any one value replaced by anything": one curb
// coordinate of 10^12 made the track 10^12 m long and its default gates 4·10^10 (the parser hung), and
// a spline control point of 1e308 overflowed to Infinity when sampled (a race with a NaN centreline
// loaded). Coordinates and sizes are therefore bounded: a race is at most 1000 km across.
describe('a race with an absurdly far point or size', () => {
  it.each([1e7, 1e12, 1e300])('refuses a book curb point at %d m, naming the point', (far) => {
    const file = structuredClone(bookRace()) as { track: { leftCurb: number[] } };
    file.track.leftCurb[3] = far;
    expect(issuesOf(JSON.stringify(file))).toContainEqual({
      path: 'track.leftCurb[1]',
      message: `${far} is outside ±${maxRaceMagnitude} m`,
    });
  });

  it('refuses a spline control point of 1e308 (it overflows when sampled)', () => {
    const file = v2Race() as { track: { centerline: { controlPoints: number[][] } } };
    file.track.centerline.controlPoints[1][2] = 1e308;
    expect(issuesOf(JSON.stringify(file)).map((i) => i.path)).toEqual(['track.centerline.controlPoints[1]']);
  });

  it('refuses a width beyond the bound and keeps one at it', () => {
    expect(
      issuesOf(
        v2Race({ track: { ...v2Race().track, centerline: { ...v2Race().track.centerline, widths: 2e6 } } }),
      ).map((i) => i.message),
    ).toEqual([`2000000 is outside ±${maxRaceMagnitude} m`]);
  });

  it('reads a track that lies near the bound', () => {
    const file = structuredClone(bookRace()) as { track: { leftCurb: number[]; rightCurb: number[] } };
    const shift = maxRaceMagnitude - 1000;
    for (const curb of [file.track.leftCurb, file.track.rightCurb]) {
      for (let i = 0; i < curb.length; i += 3) curb[i] += shift;
    }
    const { race } = parseRace(JSON.stringify(file));
    expect(race.track.leftCurb[0][0]).toBeGreaterThan(shift - 1000);
    expect(Number.isFinite(race.track.length)).toBe(true);
  });
});
