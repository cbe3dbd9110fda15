import { type CarInput, type CarState, encodeServerMessage, protocolLimits } from '@nvmc/core';
import { describe, expect, it } from 'vitest';
import { checkSnapshotHz, cleanPlayerName, defaultLimits } from '../src/limits';
import { racesDir } from '../src/paths';
import { type CreateRoomRequest, Lobby, LobbyError } from '../src/rooms/lobby';
import type { RoomMember, RoomWorld } from '../src/rooms/room';
import { TokenBucket } from '../src/token-bucket';

describe('token bucket', () => {
  it('allows the burst, then the sustained rate, and refuses a flood', () => {
    const bucket = new TokenBucket(120, 240, 0);
    let accepted = 0;
    for (let i = 0; i < 1000; i++) if (bucket.take(0)) accepted++;
    expect(accepted).toBe(240);
    expect(bucket.take(0)).toBe(false);
    let later = 0;
    for (let t = 1; t <= 1000; t++) if (bucket.take(t)) later++; // one message a millisecond for a second
    expect(later).toBeGreaterThanOrEqual(119);
    expect(later).toBeLessThanOrEqual(121);
  });
});

describe('player names', () => {
  it('removes markup and control characters and limits the length', () => {
    expect(cleanPlayerName('<script>alert(1)</script>', 20)).toBe('scriptalert1script');
    expect(cleanPlayerName('  Zoë   the\u0000 Racer\u202e ', 20)).toBe('Zoë the Racer');
    expect(cleanPlayerName('a'.repeat(50), 20)).toBe('a'.repeat(20));
    expect(cleanPlayerName('<<>>', 20)).toBeUndefined();
  });
});

describe('snapshot rate', () => {
  it('accepts 10–60 Hz divisors of the tick rate only', () => {
    expect(checkSnapshotHz(20)).toBe(20);
    expect(() => checkSnapshotHz(25)).toThrow(/snapshotHz 25/);
    expect(() => checkSnapshotHz(5)).toThrow();
    expect(() => checkSnapshotHz(120)).toThrow();
  });
});

/** A World stand-in holding cars only: limits are about places, not driving. */
class PlacesWorld implements RoomWorld {
  tick = 0;
  private readonly list: CarState[] = [];
  addCar({ id, bot }: { id: number; bot?: { skill: number } }): CarState {
    const car = {
      id,
      bot: bot ? {} : null,
      position: [id, 0, 0],
      linearVelocity: [0, 0, 0],
    } as unknown as CarState;
    this.list.push(car);
    return car;
  }
  removeCar(id: number): void {
    this.list.splice(
      this.list.findIndex((c) => c.id === id),
      1,
    );
  }
  setInput(_id: number, _input: CarInput): void {}
  step(): void {
    this.tick++;
  }
  cars(): readonly CarState[] {
    return this.list;
  }
  car(id: number): CarState | undefined {
    return this.list.find((c) => c.id === id);
  }
  racePhase() {
    return { phase: 'countdown', countdownTicksLeft: 100 };
  }
  drainEvents() {
    return [];
  }
}

/** A new room member (a member joins a room once). */
const member = (): RoomMember => ({ onSnapshot() {}, onRoster() {}, onRoomClosed() {} });

function lobby() {
  return new Lobby({
    racesDir,
    defaultRaceId: 'city',
    limits: defaultLimits,
    snapshotEveryTicks: 3,
    createWorld: () => new PlacesWorld(),
    onRoomCreated() {},
    onRoomClosed() {},
  });
}

const request: CreateRoomRequest = {
  name: '',
  raceId: 'city',
  laps: 1,
  carModel: 'arcade',
  maxPlayers: 8,
  bots: 0,
};

/** The LobbyError `create` throws (anything else fails). */
function refusal(create: () => unknown): LobbyError {
  try {
    create();
  } catch (error) {
    if (error instanceof LobbyError) return error;
    throw error;
  }
  throw new Error('the room was created');
}

describe('server limits at and over the limit (defaults, docs/protocol.md)', () => {
  it('opens 200 rooms and refuses the 201st with 4005 until one closes', () => {
    const rooms = lobby();
    // Rooms of 4 places: 200 of them reserve 800 of the 1024 simulated cars, so the room cap, not
    // the car budget, is the one reached.
    const small = { ...request, maxPlayers: 4 };
    const opened = Array.from({ length: defaultLimits.maxRooms }, () => rooms.create(small));
    expect(rooms.size).toBe(200);
    const error = refusal(() => rooms.create(small));
    expect(error.code).toBe(4005);
    expect(error.message).toBe('the server has its maximum of 200 rooms');
    rooms.close(opened[17], 'test');
    expect(rooms.create(small).id).toBe(201);
    expect(() => rooms.create(small)).toThrow(LobbyError);
  });

  it('reserves each room its maxPlayers places of 1024 simulated cars and refuses a room over them', () => {
    const rooms = lobby();
    // 128 rooms of 8 places take all 1024; the rooms cap (200) is not reached.
    const opened = Array.from({ length: 128 }, () => rooms.create(request));
    expect(rooms.reservedCars).toBe(1024);
    const error = refusal(() => rooms.create({ ...request, maxPlayers: 1 }));
    expect(error).toMatchObject({
      code: 4005,
      message: 'the server simulates at most 1024 cars and has 0 places left',
    });
    // A closed room gives its 8 places back: a room of 9 does not fit in them, one of 8 does.
    rooms.close(opened[5], 'test');
    expect(refusal(() => rooms.create({ ...request, maxPlayers: 9 })).code).toBe(4005);
    expect(rooms.create(request)).toBeDefined();
    expect(rooms.reservedCars).toBe(1024);
  });

  it('lets one player open 3 rooms, refuses the 4th, and counts only rooms still open', () => {
    const rooms = lobby();
    const mine = [1, 2, 3].map(() => rooms.create({ ...request, creatorId: 7 }));
    const error = refusal(() => rooms.create({ ...request, creatorId: 7 }));
    expect(error).toMatchObject({ code: 4005, message: 'a player may have at most 3 rooms open' });
    expect(rooms.create({ ...request, creatorId: 8 })).toBeDefined(); // another player may
    rooms.close(mine[0], 'test');
    expect(rooms.create({ ...request, creatorId: 7 })).toBeDefined();
  });

  it('seats 16 players a room (asked for up to 64) and refuses the 17th; the roster holds them all', () => {
    const rooms = lobby();
    const room = rooms.create({ ...request, maxPlayers: 64, bots: 64 });
    expect(room.summary()).toMatchObject({ maxPlayers: 16, players: 0, bots: 16 });
    for (let i = 1; i <= 15; i++) expect(room.join(member(), { name: `P${i}` })).not.toBeNull();
    // 15 players and the one bot left of the 16 places.
    expect(room.summary()).toMatchObject({ players: 15, bots: 1 });
    expect(room.join(member(), { name: 'P16' })).not.toBeNull();
    expect(room.summary()).toMatchObject({ players: 16, bots: 0 });
    expect(room.join(member(), { name: 'P17' })).toBeNull();
    expect(room.summary().players).toBe(16);
    // Spectators are not cars: they join a full race, and the roster and snapshot stay at 16.
    expect(room.join(member())).toBeNull();
    const roster = room.roster();
    expect(roster).toHaveLength(16);
    expect(new Set(roster.map((entry) => entry.carId)).size).toBe(16);
    expect(room.snapshotState().cars).toHaveLength(16);
    // The largest roster and snapshot a room can make fit the protocol's 64 cars.
    expect(defaultLimits.maxPlayersPerRoom).toBeLessThanOrEqual(protocolLimits.carsPerSnapshot);
    expect(() => encodeServerMessage({ type: 'roster', cars: roster })).not.toThrow();
  });
});
