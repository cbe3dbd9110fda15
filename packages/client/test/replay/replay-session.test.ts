import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { encodeReplay, neutralInput, parseRace, verifyReplay } from '@nvmc/core';
import { describe, expect, it } from 'vitest';
import { fetchReplay, readReplayBytes } from '../../src/replay/read-replay-file';
import { ReplaySession } from '../../src/replay/replay-session';
import { LocalSession } from '../../src/session/local-session';

const city = parseRace(
  readFileSync(fileURLToPath(new URL('../../../../races/city.json', import.meta.url)), 'utf8'),
  { fileName: 'city' },
).race;

/** A local race of six seconds, the player steering by a pattern, recorded as the session runs it. */
function raceLocally() {
  const local = new LocalSession({ race: city, bots: 2, countdownTicks: 60 });
  const positions: number[][][] = [];
  positions.push(local.cars().map((c) => [...c.position]));
  for (let tick = 0; tick < 360; tick++) {
    local.setInput({ ...neutralInput, throttle: 1, steer: Math.floor(tick / 45) % 2 ? 0.5 : -0.25 });
    local.step();
    positions.push(local.cars().map((c) => [...c.position]));
  }
  return { local, positions };
}

describe('the local session records itself as a replay', () => {
  it('gives the replay nvmc replay --verify accepts, restarted when the clock goes back', () => {
    const { local } = raceLocally();
    const replay = local.replay();
    expect(replay.ticks).toBe(360);
    expect(verifyReplay(city, replay)).toEqual({ ok: true, ticks: 360, checked: 7 });
    local.seek(1);
    expect(local.replay().ticks).toBe(60);
  });
});

describe('ReplaySession', () => {
  const { local, positions } = raceLocally();
  const replay = local.replay();

  it('shows the cars where the race had them, at any tick sought, following the car picked', () => {
    const session = new ReplaySession(city, replay);
    expect(session.kind).toBe('replay');
    expect(session.playerCarId).toBe(0);
    for (const tick of [200, 30, 360, 0, 359]) {
      session.seekTick(tick);
      expect(session.cars().map((c) => [...c.position])).toEqual(positions[tick]);
    }
    session.follow(2);
    expect([...session.playerCar.position]).toEqual(positions[359][2]);
    expect(() => session.follow(9)).toThrow('replay: there is no car 9 to follow');
  });

  it('plays at the speed chosen (ticks per simulated second), and holds paused at the end', () => {
    const session = new ReplaySession(city, replay);
    // The player's keys drive nothing.
    session.setInput({ ...neutralInput, throttle: 1 });
    expect(session.advance(0.1)).toBe(6);
    session.speed = 4;
    expect(session.advance(0.1)).toBe(24);
    session.speed = 0.25;
    let ticks = 0;
    for (let k = 0; k < 10; k++) ticks += session.advance(0.1);
    expect(ticks).toBe(15);
    expect(session.tick).toBe(45);
    expect(session.cars().map((c) => [...c.position])).toEqual(positions[45]);
    expect(() => {
      session.speed = 3;
    }).toThrow('replay: speed 3 is not one of 0.25, 0.5, 1, 2, 4');
    session.speed = 4;
    session.seekTick(350);
    expect(session.advance(0.25)).toBe(10);
    expect(session.tick).toBe(360);
    expect(session.paused).toBe(true);
    expect(session.advance(0.25)).toBe(0);
  });
});

describe('reading a replay file', () => {
  const bytes = encodeReplay(raceLocally().local.replay());

  it('reads the bytes of a replay', () => {
    expect(readReplayBytes(bytes, 'race.nvrp').ticks).toBe(360);
  });

  it('names the file, what is wrong and the byte', () => {
    expect(() => readReplayBytes(new Uint8Array(0), 'empty.nvrp')).toThrow(
      'empty.nvrp: the file is empty, not a replay (nvmc-replay/1)',
    );
    expect(() => readReplayBytes(new TextEncoder().encode('{"format":"nvmc-race/2"}'), 'race.json')).toThrow(
      'race.json: this is a JSON file, not a replay; a replay (nvmc-replay/1) is binary and starts with "NVRP"',
    );
    const corrupt = Uint8Array.from(bytes);
    corrupt[30] ^= 1;
    expect(() => readReplayBytes(corrupt, 'corrupt.nvrp')).toThrow(
      `corrupt.nvrp: replay: byte ${bytes.length - 4}: checksum mismatch: the file is corrupt`,
    );
    expect(() =>
      readReplayBytes(Uint8Array.from([0x4e, 0x56, 0x52, 0x51, 1, 0, 0, 0, 0]), 'other.bin'),
    ).toThrow('other.bin: replay: byte 0: not a replay (magic "NVRP" expected)');
  });

  it('fetches ?replay= addresses relative to the page, naming the address on failure', async () => {
    const address = `data:application/octet-stream;base64,${Buffer.from(bytes).toString('base64')}`;
    expect((await fetchReplay(address, 'http://localhost/')).ticks).toBe(360);
    await expect(fetchReplay('data:application/octet-stream;base64,', 'http://localhost/')).rejects.toThrow(
      /: the file is empty, not a replay/,
    );
    await expect(fetchReplay('x.nvrp', 'not a base')).rejects.toThrow(
      'replay: ?replay="x.nvrp" is not an address',
    );
  });
});
