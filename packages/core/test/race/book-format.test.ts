import { describe, expect, it } from 'vitest';
import { isCounterClockwiseFromAbove } from '../../src/race/geometry';
import { parseRace } from '../../src/race/parse-race';
import { bookRace, circleCurbs, fixture, issueLines } from './race-samples';

describe('the book format: good files', () => {
  it('reads the synthetic example of the format document', () => {
    const { race, format, warnings } = parseRace(fixture('book-synthetic.js'), {
      fileName: 'fixtures/book-synthetic.js',
    });
    expect(format).toBe('book');
    expect(warnings).toEqual([]);
    expect(race.name).toBe('book-synthetic');
    expect(race.id).toMatch(/^book-[0-9a-f]{8}$/);
    expect(race.track.leftCurb).toHaveLength(4);
    // Centreline = curb midpoints, widths = curb distances, a 52 m square.
    expect(race.track.centerline).toEqual([
      [-26, 0, -26],
      [26, 0, -26],
      [26, 0, 26],
      [-26, 0, 26],
    ]);
    expect(race.track.widths[0]).toBeCloseTo(8 * Math.SQRT2);
    expect(race.track.distances).toEqual([0, 52, 104, 156]);
    expect(race.track.length).toBe(208);
    expect(race.tunnels).toEqual([
      {
        height: 5,
        leftCurb: [
          [-30, 0, -30],
          [-10, 0, -30],
        ],
        rightCurb: [
          [-22, 0, -22],
          [-10, 0, -22],
        ],
      },
    ]);
    expect(race.areaLights[0].frame[12]).toBe(-20);
    expect(race.lamps).toEqual([{ position: [0, 0, -34], height: 4 }]);
    expect(race.trees).toEqual([{ position: [40, 0, 40], height: 3 }]);
  });

  it('reads the hand-made oval in the ES module form', () => {
    const { race, warnings } = parseRace(fixture('book-oval.js'));
    expect(warnings).toEqual([]);
    expect(race.name).toBe('Book race');
    expect(race.track.centerline).toHaveLength(24);
    expect(race.tunnels.map((t) => [t.height, t.leftCurb.length])).toEqual([
      [5, 4],
      [4.5, 3],
    ]);
    expect(race.areaLights).toHaveLength(3);
    expect(race.lamps).toHaveLength(4);
    expect(race.trees).toHaveLength(8);
    expect(race.buildings.map((b) => b.outline.length)).toEqual([4, 4, 5]);
    expect(race.environment.weather.cloudDensity).toBe(0.3);
  });

  it('normalises every outline to counter-clockwise seen from +y and remembers the file winding', () => {
    const { race } = parseRace(fixture('book-oval.js'));
    for (const building of race.buildings) {
      expect(isCounterClockwiseFromAbove(building.outline.map((k) => [k.x, k.y, k.z]))).toBe(true);
    }
    expect(race.buildings.map((b) => b.listedClockwise ?? false)).toEqual([false, true, true]);
    // The second building, listed clockwise, is reversed: its last corner comes first.
    expect(race.buildings[1].outline[0]).toEqual({ x: 66, y: 0, z: 58, h: 6 });
  });

  it('keeps the curbs in the file order, whichever winding the track has', () => {
    const forward = circleCurbs(16);
    // Travel the other way: reverse the order of the points (not the numbers inside each) and swap sides.
    const reversePoints = (flat: number[]) => {
      const points: number[][] = [];
      for (let i = 0; i < flat.length; i += 3) points.push(flat.slice(i, i + 3));
      return points.reverse().flat();
    };
    const backward = {
      leftCurb: reversePoints(forward.rightCurb),
      rightCurb: reversePoints(forward.leftCurb),
    };
    const a = parseRace(JSON.stringify(bookRace({ track: forward }))).race;
    const b = parseRace(JSON.stringify(bookRace({ track: backward }))).race;
    expect(a.track.leftCurb[1]).toEqual(forward.leftCurb.slice(3, 6));
    expect(b.track.leftCurb[1]).toEqual(backward.leftCurb.slice(3, 6));
    // Opposite directions of travel at the start, both along the track.
    expect(Math.cos(a.startHeading - b.startHeading)).toBeCloseTo(-1, 1);
  });

  it('normalises the sun direction and keeps the written one', () => {
    const { race } = parseRace(JSON.stringify(bookRace()));
    const [x, y, z] = race.environment.weather.sunLightDirection;
    expect(Math.hypot(x, y, z)).toBeCloseTo(1, 12);
    expect(race.environment.weather.sunLightDirectionAsWritten).toEqual([0.4, 1, 0.6]);
  });

  it('takes the defaults for everything the book does not say', () => {
    const file = bookRace();
    delete file.weather;
    delete file.tunnels;
    delete file.trees;
    const { race } = parseRace(JSON.stringify(file));
    expect(race.tunnels).toEqual([]);
    expect(race.trees).toEqual([]);
    expect(race.environment.timeOfDay).toBe(12);
    expect(race.environment.weather.cloudDensity).toBe(0);
    expect(race.materials.asphalt.grip).toBe(1);
    expect(race.groundSurface).toBe('grass');
    expect(race.track.surface).toBe('asphalt');
  });

  it('puts the start line at the centreline point nearest startPosition and heads along the track', () => {
    // Point 8 of 32 is at the top of the circle (0, 0, 40), travelled towards −x.
    const { race } = parseRace(JSON.stringify(bookRace({ startPosition: [0.5, 0, 40.2] })));
    expect(race.checkpoints[0].index).toBe(8);
    expect(Math.sin(race.startHeading)).toBeCloseTo(-1, 5);
  });

  it('places a checkpoint every ~25 m, in lap order from the start line', () => {
    const { race } = parseRace(JSON.stringify(bookRace({ track: circleCurbs(100) })));
    const n = race.track.centerline.length;
    // A circle of radius 40: about 251 m, so 10 gates every 10 points.
    expect(race.checkpoints.map((k) => k.index)).toEqual([0, 10, 20, 30, 40, 50, 60, 70, 80, 90]);
    expect(race.checkpoints[3].left).toEqual(race.track.leftCurb[30]);
    expect(race.checkpoints[3].right).toEqual(race.track.rightCurb[30]);
    const started = parseRace(
      JSON.stringify(bookRace({ track: circleCurbs(100), startPosition: [-40, 0, 0] })),
    ).race;
    expect(started.checkpoints[0].index).toBe(50);
    expect(started.checkpoints[1].index).toBe(60);
    expect(started.checkpoints.at(-1)?.index).toBe((50 + 90) % n);
  });

  it('lays out 8 grid slots two abreast behind the start, facing along the track', () => {
    const { race } = parseRace(JSON.stringify(bookRace()));
    // Start at (40, 0, 0), heading +z (θ = 0): rows go back towards −z, left is +x.
    expect(race.startHeading).toBeCloseTo(0, 12);
    expect(race.startGrid).toHaveLength(8);
    const positions = race.startGrid.map((s) => s.position.map((v) => +v.toFixed(9) + 0));
    expect(positions.slice(0, 4)).toEqual([
      [42, 0, 0],
      [38, 0, 0],
      [42, 0, -8],
      [38, 0, -8],
    ]);
    expect(race.startGrid.every((s) => s.heading === race.startHeading)).toBe(true);
  });
});

describe('the book format: bad files', () => {
  it('names the curb whose length is not a multiple of 3', () => {
    const track = circleCurbs(8);
    track.leftCurb.push(1);
    expect(issueLines(bookRace({ track }))).toEqual(['track.leftCurb: length 25 is not a multiple of 3']);
  });

  it('reports wrong types with the JSON path', () => {
    expect(issueLines(bookRace({ trees: [{ position: [0, 0, 0], height: 'tall' }], bbox: 'big' }))).toEqual([
      'bbox: expected an array, got "big"',
      'trees[0].height: expected a number, got "tall"',
    ]);
    expect(issueLines(bookRace({ track: { leftCurb: [0, 0, 0] } }))).toEqual(['track.rightCurb: missing']);
    expect(issueLines(bookRace({ lamps: {} }))).toEqual(['lamps: expected an array, got an object']);
    expect(issueLines(bookRace({ startPosition: [1, 2] }))).toEqual([
      'startPosition: expected 3 numbers, got 2',
    ]);
  });

  it('refuses NaN and infinities, which JSON5 can write', () => {
    const text = JSON.stringify(bookRace()).replace(
      '"trees":[{"position":[0,0,0]',
      '"trees":[{"position":[0,NaN,0]',
    );
    expect(issueLines(text)).toEqual(['trees[0].position: not finite']);
    const curbs = circleCurbs(8);
    const curbText = JSON.stringify(bookRace({ track: curbs })).replace(
      `[${curbs.leftCurb[0]},`,
      '[Infinity,',
    );
    expect(issueLines(curbText)).toEqual(['track.leftCurb[0]: not finite']);
    expect(issueLines(JSON.stringify(bookRace()).replace('"height":5', '"height":1e999'))).toEqual([
      'tunnels[0].height: not finite',
    ]);
  });

  it('refuses curbs of different counts', () => {
    const track = circleCurbs(8);
    track.rightCurb.splice(-3);
    expect(issueLines(bookRace({ track }))).toEqual([
      'track.rightCurb: 7 points but track.leftCurb has 8 (the curbs must face point by point)',
    ]);
  });

  it('refuses a track of fewer than 3 points', () => {
    expect(
      issueLines(bookRace({ track: { leftCurb: [0, 0, 0, 10, 0, 0], rightCurb: [0, 0, 5, 10, 0, 5] } })),
    ).toEqual(['track.leftCurb: 2 points, a closed strip needs at least 3']);
  });

  it('refuses zero-length segments inside a curb (a curb closed explicitly is fine: closed-curbs.test.ts)', () => {
    const doubled = circleCurbs(8);
    doubled.leftCurb.splice(3, 3, ...doubled.leftCurb.slice(0, 3));
    expect(issueLines(bookRace({ track: doubled }))).toEqual([
      'track.leftCurb[0]: zero-length segment: point 1 is the same point',
    ]);
  });

  it('refuses a track that crosses itself (a figure eight)', () => {
    const leftCurb: number[] = [];
    const rightCurb: number[] = [];
    for (let i = 0; i < 40; i++) {
      const t = (2 * Math.PI * (i + 0.5)) / 40;
      const [x, z] = [40 * Math.sin(t), 20 * Math.sin(2 * t)];
      leftCurb.push(x, 0, z + 3);
      rightCurb.push(x, 0, z - 3);
    }
    const [line] = issueLines(bookRace({ track: { leftCurb, rightCurb } }));
    expect(line).toMatch(
      /^track: the track crosses itself: centreline segment (\d+)–\d+ \(.*\) meets segment (\d+)–\d+ \(/,
    );
  });

  it('refuses negative heights and names the corner', () => {
    expect(
      issueLines(bookRace({ buildings: [{ outline: [0, 0, 0, 5, 0, 0, 10, 5, 10, 0, 10, -1] }] })),
    ).toEqual(['buildings[0].outline[2]: height must be > 0']);
    expect(issueLines(bookRace({ trees: [{ position: [0, 0, 0], height: -2 }] }))).toEqual([
      'trees[0].height: must be > 0',
    ]);
    expect(issueLines(bookRace({ lamps: [{ position: [0, 0, 0], height: 0 }] }))).toEqual([
      'lamps[0].height: must be > 0',
    ]);
    expect(
      issueLines(
        bookRace({ tunnels: [{ height: -5, leftCurb: [0, 0, 0, 1, 0, 0], rightCurb: [0, 0, 1, 1, 0, 1] }] }),
      ),
    ).toEqual(['tunnels[0].height: must be > 0']);
  });

  it('refuses footprints that are not simple polygons', () => {
    const bowTie = [0, 0, 0, 5, 10, 0, 10, 5, 10, 0, 0, 5, 0, 0, 10, 5];
    expect(issueLines(bookRace({ buildings: [{ outline: bowTie }] }))).toEqual([
      'buildings[0].outline: not a simple polygon: edge 0 meets edge 2',
    ]);
    expect(issueLines(bookRace({ buildings: [{ outline: [0, 0, 0, 5, 1, 0, 0, 5] }] }))).toEqual([
      'buildings[0].outline: 2 corners, a footprint needs at least 3',
    ]);
    expect(issueLines(bookRace({ buildings: [{ outline: [0, 0, 0, 5, 1, 0, 0, 5, 2, 0, 0, 5] }] }))).toEqual([
      'buildings[0].outline: zero area',
    ]);
  });

  it('refuses tunnels whose curbs do not match or are a single point', () => {
    expect(
      issueLines(bookRace({ tunnels: [{ height: 5, leftCurb: [0, 0, 0], rightCurb: [0, 0, 5] }] })),
    ).toEqual(['tunnels[0].leftCurb: 1 points, a tunnel strip needs at least 2']);
    expect(
      issueLines(bookRace({ tunnels: [{ height: 5, leftCurb: [0, 0, 0, 1, 0, 0], rightCurb: [0, 0, 5] }] })),
    ).toEqual([
      'tunnels[0].rightCurb: 1 points but tunnels[0].leftCurb has 2 (the curbs must face point by point)',
    ]);
  });

  it('refuses an empty bbox and weather values outside [0, 1]', () => {
    expect(issueLines(bookRace({ bbox: [-60, 0, 60, 60, 10, 60] }))).toEqual([
      'bbox: min z 60 is not below max z 60',
    ]);
    expect(
      issueLines(
        bookRace({ weather: { sunLightDirection: [0, 0, 0], cloudDensity: 1.5, rainStrength: -0.1 } }),
      ),
    ).toEqual([
      'weather.cloudDensity: 1.5 is outside [0, 1]',
      'weather.rainStrength: -0.1 is outside [0, 1]',
    ]);
    expect(issueLines(bookRace({ weather: { sunLightDirection: [0, 0, 0] } }))).toEqual([
      'weather.sunLightDirection: zero length',
    ]);
  });

  it('collects every geometric error of a file, not just the first', () => {
    const lines = issueLines(
      bookRace({
        trees: [{ position: [0, 0, 0], height: -1 }],
        buildings: [{ outline: [0, 0, 0, -1, 10, 0, 0, 5, 10, 0, 10, 5] }],
        bbox: [0, 0, 0, 0, 10, 10],
      }),
    );
    expect(lines).toEqual(['trees[0].height: must be > 0']);
    // Schema errors come first and alone (the geometry cannot be checked on wrong types); fix them
    // and the geometric ones are all reported together.
    const geometric = issueLines(
      bookRace({
        buildings: [{ outline: [0, 0, 0, -1, 10, 0, 0, 5, 10, 0, 10, 5] }],
        bbox: [0, 0, 0, 0, 10, 10],
      }),
    );
    expect(geometric).toEqual([
      'bbox: min x 0 is not below max x 0',
      'buildings[0].outline[0]: height must be > 0',
    ]);
  });
});

describe('the book format: warnings', () => {
  it('warns, without failing, about objects outside the bbox', () => {
    const { warnings } = parseRace(
      JSON.stringify(
        bookRace({
          trees: [
            { position: [0, 0, 0], height: 3 },
            { position: [0, 0, 100], height: 3 },
          ],
          lamps: [{ position: [0, -1, 0], height: 4 }],
          photoPosition: [70, 0, 0],
          buildings: [{ outline: [50, 0, 50, 5, 50, 0, 70, 5, 55, 0, 70, 5] }],
        }),
      ),
    );
    expect(warnings.map((w) => `${w.path}: ${w.message}`)).toEqual([
      'lamps[0].position: outside the bbox',
      'trees[1].position: outside the bbox',
      'buildings[0].outline[1]: outside the bbox',
      'photoPosition: outside the bbox',
    ]);
  });

  it('warns about the curbs once, at the first point outside', () => {
    const { warnings } = parseRace(JSON.stringify(bookRace({ bbox: [-30, 0, -60, 60, 10, 60] })));
    expect(warnings.map((w) => `${w.path}: ${w.message}`)).toEqual([
      'track.leftCurb[12]: outside the bbox',
      'track.rightCurb[14]: outside the bbox',
    ]);
  });

  it('warns about unknown keys, with a hint for the spelling of arealigths, and keeps them', () => {
    const file = bookRace({ arealights: [], extra: 1 });
    const { race, warnings } = parseRace(JSON.stringify(file));
    expect(warnings).toEqual([
      { path: 'arealights', message: 'unknown key, kept as an extension (the book spells it "arealigths")' },
      { path: 'extra', message: 'unknown key, kept as an extension' },
    ]);
    expect(race.extensions).toEqual({ arealights: [], extra: 1 });
  });

  it('warns when the start is off the track', () => {
    const { warnings } = parseRace(JSON.stringify(bookRace({ startPosition: [0, 0, 0] })));
    expect(warnings).toEqual([{ path: 'startPosition', message: '39.81 m from the track centreline' }]);
  });
});
