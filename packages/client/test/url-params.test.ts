import { readdirSync } from 'node:fs';
import { join } from 'node:path';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { bookClientNames, bookClientSupportFiles } from '../src/book-clients';
import { defaultParams, parseClientParams } from '../src/url-params';

const bookClientsDir = join(import.meta.dirname, '..', 'src', 'book-clients');

describe('client URL parameters', () => {
  it('defaults to the city race, seed 1, t = 0, running', () => {
    expect(parseClientParams('')).toEqual({ ok: true, params: defaultParams });
    expect(defaultParams).toEqual({
      race: 'city',
      seed: 1,
      time: 0,
      paused: false,
      model: 'arcade',
      bots: 3,
      laps: 3,
      botSkill: 0.9,
      countdown: 3,
      server: null,
      room: 0,
      netsim: null,
      client: null,
      car: null,
      autopilot: false,
      replay: null,
      frameClock: null,
    });
  });

  it('takes ?frameClock= (frames a second of race time) in [1, 240] and names a bad value', () => {
    expect(parseClientParams('?frameClock=60')).toMatchObject({ ok: true, params: { frameClock: 60 } });
    expect(parseClientParams('?frameClock=29.97')).toMatchObject({ ok: true, params: { frameClock: 29.97 } });
    for (const bad of ['0', '500', '-60', 'fast', ''])
      expect(parseClientParams(`?frameClock=${bad}`)).toEqual({
        ok: false,
        errors: [`url: ?frameClock=${JSON.stringify(bad)} is not a number of frames a second in [1, 240]`],
      });
  });

  it('takes ?botSkill= in [0, 1] and names a bad value', () => {
    expect(parseClientParams('?botSkill=0.6')).toMatchObject({ ok: true, params: { botSkill: 0.6 } });
    expect(parseClientParams('?botSkill=1')).toMatchObject({ ok: true, params: { botSkill: 1 } });
    expect(parseClientParams('?botSkill=1.5')).toEqual({
      ok: false,
      errors: ['url: ?botSkill="1.5" is not a number in [0, 1]'],
    });
  });

  it('takes ?replay= as the address of a replay file, and refuses an empty or spaced one', () => {
    const parsed = parseClientParams('?replay=replays%2Frace.nvrp');
    expect(parsed.ok && parsed.params.replay).toBe('replays/race.nvrp');
    expect(parseClientParams('?replay=')).toEqual({
      ok: false,
      errors: ['url: ?replay="" is not the address of a replay file'],
    });
    expect(parseClientParams('?replay=a%20b.nvrp').ok).toBe(false);
  });

  it('takes ?autopilot=1 (the bot drives the player) and names a bad value', () => {
    expect(parseClientParams('?autopilot=1')).toMatchObject({ ok: true, params: { autopilot: true } });
    expect(parseClientParams('?autopilot=0')).toMatchObject({ ok: true, params: { autopilot: false } });
    expect(parseClientParams('?autopilot=yes')).toEqual({
      ok: false,
      errors: ['url: ?autopilot="yes" is not one of 1, 0, true, false'],
    });
  });

  it('takes ?car= as the address of a model, and refuses an empty or spaced one', () => {
    const parsed = parseClientParams('?car=cars%2Fmine.glb');
    expect(parsed.ok && parsed.params.car).toBe('cars/mine.glb');
    expect(parseClientParams('?car=')).toEqual({
      ok: false,
      errors: ['url: ?car="" is not the address of a .glb, .gltf or .obj file'],
    });
    expect(parseClientParams('?car=my%20car.obj').ok).toBe(false);
  });

  it('lists every client file of book-clients/ in book-clients/index.ts, by its file name', () => {
    // Found on disk, so a learner's new client file is checked without editing this test.
    const files = readdirSync(bookClientsDir)
      .filter((file) => file.endsWith('.ts') && !(bookClientSupportFiles as readonly string[]).includes(file))
      .map((file) => file.slice(0, -'.ts'.length))
      .sort();
    expect(files.length).toBeGreaterThan(0);
    expect(
      [...bookClientNames].sort(),
      'add each client file to bookClients in book-clients/index.ts',
    ).toEqual(files);
  });

  it('takes ?client= by the names of book-clients/index.ts, and lists them when the name is wrong', () => {
    for (const name of bookClientNames)
      expect(parseClientParams(`?client=${name}`)).toEqual({
        ok: true,
        params: { ...defaultParams, client: name },
      });
    const wrong = parseClientParams('?client=chapter9-teapot');
    expect(wrong.ok).toBe(false);
    if (wrong.ok) return;
    expect(wrong.errors).toEqual([
      `url: ?client="chapter9-teapot" is not a book client; the names are: ${bookClientNames.join(', ')}`,
    ]);
    // Object's own keys are not client names.
    expect(parseClientParams('?client=constructor').ok).toBe(false);
    expect(parseClientParams('?client=').ok).toBe(false);
  });

  it('reads a reproducible-frame URL', () => {
    expect(parseClientParams('?race=countryside&seed=42&t=2.5&paused=1')).toEqual({
      ok: true,
      params: { ...defaultParams, race: 'countryside', seed: 42, time: 2.5, paused: true },
    });
    expect(parseClientParams('?paused=false')).toMatchObject({ ok: true, params: { paused: false } });
  });

  it('reads the local race, the server, the room and the simulated network', () => {
    expect(parseClientParams('?model=classic&bots=0&laps=5&countdown=0')).toEqual({
      ok: true,
      params: { ...defaultParams, model: 'classic', bots: 0, laps: 5, countdown: 0 },
    });
    expect(parseClientParams('?server=1&room=7&netsim=50,5')).toEqual({
      ok: true,
      params: { ...defaultParams, server: 'same', room: 7, netsim: { latencyMs: 50, jitterPercent: 5 } },
    });
    expect(parseClientParams('?server=wss://example.org:8080/ws')).toMatchObject({
      ok: true,
      params: { server: 'wss://example.org:8080/ws' },
    });
    expect(parseClientParams('?model=fast&bots=16&laps=0&server=http://x&room=-1&netsim=50')).toEqual({
      ok: false,
      errors: [
        'url: ?model="fast" is not one of arcade, classic',
        'url: ?bots="16" is not an integer in [0, 15]',
        'url: ?laps="0" is not an integer in [1, 99]',
        'url: ?room="-1" is not an integer in [0, 4294967295]',
        'url: ?server="http://x" is not 1, 0 or a ws:// or wss:// address',
        'url: ?netsim="50" is not LATENCY,JITTER (ms in [0, 2000], percent in [0, 100])',
      ],
    });
  });

  it('names each bad parameter in its own message', () => {
    const result = parseClientParams('?race=../secret&seed=-3&t=soon&paused=maybe');
    expect(result).toEqual({
      ok: false,
      errors: [
        'url: ?race="../secret" is not a race name (lower-case letters, digits, - and _, at most 64)',
        'url: ?seed="-3" is not an integer in [0, 4294967295]',
        'url: ?t="soon" is not a number of seconds in [0, 3600]',
        'url: ?paused="maybe" is not one of 1, 0, true, false',
      ],
    });
  });

  it('rejects seeds past 32 bits, times past the limit, and empty values', () => {
    for (const search of [
      '?seed=4294967296',
      '?seed=1.5',
      '?seed=',
      '?t=3600.5',
      '?t=1e3',
      '?t=',
      '?race=',
    ]) {
      const result = parseClientParams(search);
      expect(result.ok, search).toBe(false);
    }
    expect(parseClientParams('?seed=4294967295&t=3600')).toMatchObject({ ok: true });
  });

  it('never throws and either accepts a valid value or names the parameter', () => {
    fc.assert(
      fc.property(fc.constantFrom('race', 'seed', 't', 'paused'), fc.string(), (name, value) => {
        const result = parseClientParams(new URLSearchParams({ [name]: value }).toString());
        if (!result.ok) {
          expect(result.errors).toHaveLength(1);
          expect(result.errors[0].startsWith(`url: ?${name}=`)).toBe(true);
        }
      }),
    );
  });
});
