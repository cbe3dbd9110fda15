import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { type CarInput, neutralInput, parseRace, type RaceEvent, World } from '@nvmc/core';
import { describe, expect, it } from 'vitest';
import { LocalSession } from '../../src/session/local-session';

const city = parseRace(
  readFileSync(fileURLToPath(new URL('../../../../races/city.json', import.meta.url)), 'utf8'),
  {
    fileName: 'city',
  },
).race;
const full: CarInput = { ...neutralInput, throttle: 1 };

describe('local session on the core World', () => {
  it('puts the player and three bots on the grid by default, arcade cars, three laps', () => {
    const session = new LocalSession({ race: city });
    expect(session.tick).toBe(0);
    expect(session.cars().map((c) => c.id)).toEqual([0, 1, 2, 3]);
    expect(session.cars().map((c) => c.bot !== null)).toEqual([false, true, true, true]);
    expect(session.playerCarId).toBe(0);
    expect(session.playerCar.gridSlot).toBe(0);
    expect(session.laps).toBe(3);
    expect(session.carModel).toBe('arcade');
    expect(session.raceStatus().phase).toBe('countdown');
    expect(session.stats()).toBeNull();
    // Every car on its own grid slot.
    const slots = new Set(session.cars().map((c) => c.position.join()));
    expect(slots.size).toBe(4);
  });

  it('spreads the bots down from the strongest bot skill asked for, and refuses one outside [0, 1]', () => {
    const session = new LocalSession({ race: city, bots: 2, botSkill: 1 });
    expect(session.cars().map((c) => c.bot?.skill ?? null)).toEqual([null, 1, 0.65]);
    expect(() => new LocalSession({ race: city, botSkill: 1.5 })).toThrow(
      'session: botSkill must be a number in [0, 1], got 1.5',
    );
  });

  it('steps exactly as a World with the same cars and inputs', () => {
    const session = new LocalSession({ race: city, seed: 5, bots: 2, countdownTicks: 30 });
    const world = new World({ race: city, seed: 5, countdownTicks: 30 });
    world.addCar({ id: 0, name: 'You' });
    world.addCar({ id: 1, bot: { skill: 0.9 } });
    world.addCar({ id: 2, bot: { skill: 0.55 } });
    session.setInput(full);
    world.setInput(0, full);
    for (let i = 0; i < 150; i++) world.step();
    expect(session.advance(1.5)).toBe(15); // capped at 0.25 s of catch-up
    for (let i = 0; i < 9; i++) session.advance(0.25);
    expect(session.tick).toBe(150);
    expect(session.cars()).toEqual(world.cars());
    expect(session.playerCar.speed).toBeGreaterThan(5);
  });

  it('advances whole ticks from frame times and keeps the remainder', () => {
    const session = new LocalSession({ race: city, bots: 0 });
    let ticks = 0;
    for (let i = 0; i < 60; i++) ticks += session.advance(1 / 60);
    expect(ticks).toBe(60);
    expect(session.time).toBe(1);
    expect(session.advance(0.005)).toBe(0);
    expect(session.advance(0.012)).toBe(1);
    session.setPaused(true);
    expect(session.advance(1)).toBe(0);
    expect(session.tick).toBe(61);
  });

  it('seeks forward with the input held and back by replaying from the start with no input', () => {
    const session = new LocalSession({ race: city, countdownTicks: 0, bots: 1 });
    const start = [...session.playerCar.position];
    session.setInput(full);
    session.seek(1);
    expect(session.tick).toBe(60);
    const moved = [...session.playerCar.position];
    expect(moved).not.toEqual(start);
    session.seek(0.5);
    expect(session.tick).toBe(30);
    // No input from a standing start: the player's car has not moved.
    expect(session.playerCar.position).toEqual(start);
    session.reset();
    session.seek(1);
    expect(session.playerCar.position).toEqual(moved);
    expect(() => session.seek(-1)).toThrow(/seek\(-1\)/);
  });

  it('drives the book’s classic model with ?model=classic', () => {
    const session = new LocalSession({ race: city, carModel: 'classic', bots: 0, countdownTicks: 0 });
    const world = new World({ race: city, seed: 1, carModel: 'classic', countdownTicks: 0 });
    world.addCar({ id: 0, name: 'You' });
    session.setInput(full);
    world.setInput(0, full);
    session.seek(1);
    for (let i = 0; i < 60; i++) world.step();
    expect(session.playerCar).toEqual(world.car(0));
  });

  it('reports race events to its listeners', () => {
    const session = new LocalSession({ race: city, bots: 0, countdownTicks: 10 });
    const events: RaceEvent[] = [];
    const stop = session.onEvent((e) => events.push(e));
    session.seek(1);
    expect(events.filter((e) => e.kind === 'start')).toEqual([{ kind: 'start', tick: 11 }]);
    stop();
    session.seek(0);
    session.seek(1);
    expect(events.filter((e) => e.kind === 'start')).toHaveLength(1);
  });

  it('rejects a bad bot count with a clear error', () => {
    expect(() => new LocalSession({ race: city, bots: 99 })).toThrow(
      /bots must be an integer in \[0, 15\], got 99/,
    );
  });
});
