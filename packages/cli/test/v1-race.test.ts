import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { parseRace } from '@nvmc/core';
import { afterAll, describe, expect, it } from 'vitest';
import { BookClient, bookCodes } from '../../server/test/helpers/book-client';
import { startTestServer } from '../../server/test/helpers/test-server';
import { V2TestClient } from '../../server/test/helpers/v2-test-client';
import { loadV1Race } from '../src/commands/start';
import { UsageError } from '../src/usage-error';
import { captureOutput } from './helpers/capture-output';

const root = fileURLToPath(new URL('../../../', import.meta.url));
/** A book-layout race whose two curbs repeat their first point at the end, as the book's files do. */
const closedCurbs = join(root, 'packages/core/test/fixtures/book-closed-curbs.js');
const { LOGIN, STATE, INPUT, JOIN } = bookCodes;
const work = mkdtempSync(join(tmpdir(), 'nvmc-v1-race-'));
const output = captureOutput();
afterAll(() => rmSync(work, { recursive: true, force: true }));

describe('nvmc start --v1-race FILE on a book file that closes its curbs explicitly', () => {
  it('loads it with one warning per closed curb on stderr', () => {
    const v1Race = loadV1Race(closedCurbs);
    expect(output.stderr).toBe(
      ['leftCurb', 'rightCurb']
        .map(
          (curb) =>
            `warning: ${closedCurbs}: track.${curb}: the last point repeats the first; the loop is closed once\n`,
        )
        .join(''),
    );
    expect(v1Race.raceId).toBe('book-closed-curbs');
    expect(v1Race.race.track.leftCurb).toHaveLength(16);
    expect(v1Race.text).toBe(readFileSync(closedCurbs, 'utf8'));
  });

  it('refuses, as a usage error naming the index, a file with a zero-length segment inside a curb', () => {
    const text = readFileSync(closedCurbs, 'utf8').replace('59.13, 0, 16.84,', '64, 0, 0,');
    const bad = join(work, 'interior-duplicate.js');
    writeFileSync(bad, text);
    expect(() => loadV1Race(bad)).toThrow(UsageError);
    expect(() => loadV1Race(bad)).toThrow(
      /track\.leftCurb\[0\]: zero-length segment: point 1 is the same point/,
    );
  });

  it('serves it as the book race room: a book client logs in at the start, receives STATE and drives', async () => {
    const v1Race = loadV1Race(closedCurbs);
    const server = await startTestServer({ v1Race, openV1Room: true, bots: 1 });
    try {
      const book = await BookClient.open(server.v1Url);
      book.send(LOGIN);
      const login = await book.next(LOGIN);
      const me = String(login.m.p);
      // The first grid slot is at the file's startPosition [60, 0, 0], give or take the grid layout.
      const [x, , z] = login.m.d.p as number[];
      expect(Math.hypot(x - 60, z)).toBeLessThan(20);
      // JOIN lists who is already racing: the room's bot.
      expect(Object.keys((await book.next(JOIN)).m.p)).toHaveLength(1);
      const first = await book.next(STATE, (f) => me in f.m.s.p);
      const [x0, , z0] = first.m.s.p[me].d.p as number[];
      book.send(INPUT, { s: 1, r: Date.now() });
      // Driving: after the countdown the own car moves, its accelerate bit echoed in STATE.
      const moved = await book.next(
        STATE,
        (f) => {
          const car = f.m.s.p[me];
          return car?.i.s === 1 && Math.hypot(car.d.p[0] - x0, car.d.p[2] - z0) > 2;
        },
        15_000,
      );
      expect(moved.m.s.p[me].i.s).toBe(1);

      // A v2 player sees the same room on the same race, and the race it fetches is the file as given.
      const { client } = await V2TestClient.hello(server.wsUrl, 'Peek');
      client.send({ type: 'listRooms' });
      const room = (await client.next('roomList')).rooms.find((r) => r.name === 'Book race');
      expect(room).toMatchObject({ raceId: 'book-closed-curbs', carModel: 'classic', players: 1 });
      client.send({ type: 'joinRoom', roomId: room!.id, spectate: true });
      const joined = await client.next('joined');
      expect(joined.raceHash).toBe(v1Race.hash);
      client.send({ type: 'resourceRequest', hash: joined.raceHash });
      const resource = await client.next('resource');
      expect(resource.body).toBe(v1Race.text);
      expect(parseRace(resource.body, { fileName: closedCurbs }).race).toEqual(v1Race.race);
      client.close();
      book.socket.close();
    } finally {
      await server.close();
    }
  });
});
