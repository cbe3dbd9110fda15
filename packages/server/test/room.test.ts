import type { CarInput, CarState, NetRaceEvent, NetSnapshotState, Race } from '@nvmc/core';
import { decodeServerMessage } from '@nvmc/core';
import { describe, expect, it } from 'vitest';
import type { RaceEvent } from '../../core/src/sim/rules/race-rules';
import { defaultLimits } from '../src/limits';
import { Room, type RoomMember, type RoomWorld } from '../src/rooms/room';
import type { SnapshotFrames } from '../src/rooms/snapshot-frames';

/** A World stand-in: cars that never move, a race that is finished after `finishAt` ticks. */
class FakeWorld implements RoomWorld {
  tick = 0;
  readonly inputs = new Map<number, CarInput>();
  private readonly list: CarState[] = [];
  constructor(private readonly finishAt: number) {}
  addCar({ id, name, bot }: { id: number; name?: string; bot?: { skill: number } }): CarState {
    const car = {
      id,
      name: name ?? '',
      bot: bot ? {} : null,
      position: [id, 0, 0],
      orientation: 0,
      linearVelocity: [0, 0, 0],
      angularVelocity: 0,
      lap: 0,
      checkpoint: 0,
      finishTick: -1,
      finishRank: 0,
      gatesPassed: 0,
      distanceToNext: 0,
      wrongWay: false,
      dnf: false,
    } as unknown as CarState;
    this.list.push(car);
    return car;
  }
  removeCar(id: number): void {
    const i = this.list.findIndex((c) => c.id === id);
    if (i >= 0) this.list.splice(i, 1);
  }
  setInput(id: number, input: CarInput): void {
    this.inputs.set(id, input);
  }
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
    return { phase: this.tick >= this.finishAt ? 'finished' : 'racing', countdownTicksLeft: 0 };
  }
  drainEvents(): RaceEvent[] {
    return this.tick === 1 ? [{ kind: 'start', tick: 1 }] : [];
  }
}

/** A race whose phase says whether a third car is in (so a room reading a stale phase would show). */
class CarCountWorld extends FakeWorld {
  override racePhase() {
    return { phase: this.cars().length > 2 ? 'racing' : 'countdown', countdownTicksLeft: 0 };
  }
}

function makeRoom(worlds: FakeWorld[], world: () => FakeWorld = () => new FakeWorld(30)) {
  return new Room({
    id: 1,
    name: 'Test',
    raceId: 'fake',
    race: {} as Race,
    raceHash: 'r',
    carSpecsHash: 'c',
    laps: 1,
    carModel: 'arcade',
    maxPlayers: 3,
    bots: 2,
    seed: 1,
    snapshotEveryTicks: 3,
    limits: defaultLimits,
    restartAfterTicks: 6,
    createWorld: () => {
      const created = world();
      worlds.push(created);
      return created;
    },
  });
}

/** A race in which, at tick 2, every kind of event the World's race rules emit happens. */
class EventfulWorld extends FakeWorld {
  override drainEvents(): RaceEvent[] {
    if (this.tick !== 2) return super.drainEvents();
    return [
      { kind: 'checkpoint', tick: 1, carId: 1, checkpoint: 4 },
      { kind: 'lap', tick: 1, carId: 2, lap: 2, lapTicks: 3000 },
      { kind: 'wrongWay', tick: 1, carId: 1, wrongWay: true },
      { kind: 'wrongWay', tick: 1, carId: 1, wrongWay: false },
      { kind: 'finish', tick: 1, carId: 2, rank: 1, totalTicks: 9000 },
      { kind: 'dnf', tick: 1, carId: 3 },
      { kind: 'reset', tick: 1, carId: 1 },
      { kind: 'missedCheckpoint', tick: 1, carId: 1, checkpoint: 5 },
    ];
  }
}

class Recorder implements RoomMember {
  readonly snapshots: NetSnapshotState[] = [];
  readonly events: NetRaceEvent[] = [];
  rosters = 0;
  /** The v2 bytes of each snapshot, in full (what a client without a baseline gets). */
  readonly frames: Uint8Array[] = [];
  onSnapshot(
    _room: Room,
    state: NetSnapshotState,
    events: readonly NetRaceEvent[],
    frames?: SnapshotFrames,
  ): void {
    this.snapshots.push(state);
    this.events.push(...events);
    if (frames) this.frames.push(frames.bytesFor(undefined, 0));
  }
  onRoster(): void {
    this.rosters++;
  }
  onRoomClosed(): void {}
}

describe('room', () => {
  it('reports the phase of the race as it is now, cars coming and going between ticks', () => {
    const room = makeRoom([], () => new CarCountWorld(30));
    room.join(new Recorder()); // a spectator: the 2 bots are the cars
    for (let i = 0; i < 3; i++) room.tick();
    expect(room.phase()).toBe('countdown');
    const p = room.join(new Recorder(), { name: 'P' })!; // P and 2 bots: 3 cars
    expect(room.phase()).toBe('racing');
    expect(room.summary().phase).toBe('racing');
    const q = room.join(new Recorder(), { name: 'Q' })!; // a bot gives way: 3 cars
    room.removeCar(p);
    room.removeCar(q); // the 2 bots again
    expect(room.phase()).toBe('countdown');
  });

  it('fills empty places with bots and gives them up to players', () => {
    const room = makeRoom([]);
    expect(room.summary()).toMatchObject({ players: 0, bots: 2 });
    const a = room.join(new Recorder(), { name: 'A' });
    const b = room.join(new Recorder(), { name: 'B' });
    expect(room.summary()).toMatchObject({ players: 2, bots: 1 });
    expect(room.join(new Recorder(), { name: 'C' })).not.toBeNull();
    expect(room.summary()).toMatchObject({ players: 3, bots: 0 });
    expect(room.join(new Recorder(), { name: 'D' })).toBeNull();
    room.removeCar(a!);
    room.removeCar(b!);
    expect(room.summary()).toMatchObject({ players: 1, bots: 2 });
  });

  it('applies each tick the newest input stamped for it, and reports the applied sequence', () => {
    const worlds: FakeWorld[] = [];
    const room = makeRoom(worlds);
    const car = room.join(new Recorder(), { name: 'P' })!;
    const input = (seq: number, tick: number, throttle: number) => ({
      seq,
      tick,
      throttle,
      brake: 0,
      steer: 0,
      handbrake: false,
      reset: false,
    });
    const verdict = room.submitInputs(car, [input(1, 0, 10), input(2, 0, 20), input(3, 2, 255)]);
    expect(verdict).toMatchObject({ accepted: 2, rejected: 1 }); // tick 0 twice: not increasing
    expect(room.submitInputs(car, [input(2, 1, 0)]).duplicates).toBe(1);
    room.tick(); // tick 0: input 1
    expect(room.lastAppliedSeq(car)).toBe(1);
    room.tick(); // tick 1: nothing new (input 3 is for tick 2)
    expect(room.lastAppliedSeq(car)).toBe(1);
    room.tick();
    expect(room.lastAppliedSeq(car)).toBe(3);
    expect(worlds[0].inputs.get(car)?.throttle).toBe(1);
    expect(room.submitInputs(car, [input(9, room.currentTick + 61, 0)]).rejected).toBe(1);
  });

  it('starts a new race after the finish, with the same cars and a room tick that keeps increasing', () => {
    const worlds: FakeWorld[] = [];
    const room = makeRoom(worlds);
    const member = new Recorder();
    const car = room.join(member, { name: 'P' })!;
    for (let i = 0; i < 45; i++) {
      room.tick();
      room.flush(); // as the room loop does after each pass
    }
    expect(worlds).toHaveLength(2);
    expect(worlds[1].cars().map((c) => c.id)).toEqual(worlds[0].cars().map((c) => c.id));
    expect(worlds[1].car(car)).toBeDefined();
    const ticks = member.snapshots.map((s) => s.tick);
    expect(ticks.slice(1).every((t, i) => t === ticks[i] + 3)).toBe(true);
    expect(room.currentTick).toBe(45);
    // Each race's start event, on the room's clock.
    expect(member.events.filter((e) => e.kind === 'start').map((e) => e.tick)).toEqual([1, 37]);
  });

  it('puts lap, checkpoint, finish, wrong way, reset and DNF on the wire with their values', () => {
    const room = makeRoom([], () => new EventfulWorld(1000));
    const member = new Recorder();
    room.join(member);
    for (let i = 0; i < 3; i++) {
      room.tick();
      room.flush();
    }
    // The snapshot of tick 3 carries the events of tick 2's step (stamped tick 1 by the World: the
    // first race, so on the room's clock too). docs/protocol.md: kinds 0 lap (value = laps done),
    // 1 checkpoint, 2 finish (value = place), 3 wrongWay (1/0), 4 reset, 6 dnf; the World's
    // missedCheckpoint has no wire form and is dropped.
    const expected: NetRaceEvent[] = [
      { kind: 'checkpoint', carId: 1, tick: 1, value: 4 },
      { kind: 'lap', carId: 2, tick: 1, value: 2 },
      { kind: 'wrongWay', carId: 1, tick: 1, value: 1 },
      { kind: 'wrongWay', carId: 1, tick: 1, value: 0 },
      { kind: 'finish', carId: 2, tick: 1, value: 1 },
      { kind: 'dnf', carId: 3, tick: 1, value: 0 },
      { kind: 'reset', carId: 1, tick: 1, value: 0 },
    ];
    expect(member.events.filter((e) => e.kind !== 'start')).toEqual(expected);
    const bytes = member.frames.at(-1)!;
    const message = decodeServerMessage(bytes);
    if (message.type !== 'snapshot') throw new Error('not a snapshot');
    expect(message.events).toEqual([{ kind: 'start', carId: 0, tick: 1, value: 0 }, ...expected]);
    // The events section, written by hand from docs/protocol.md (count varuint, then per event
    // kind u8, carId varuint, tick varuint, value varint as zigzag: 0→0, 1→2, 2→4, 4→8): the last
    // bytes of the frame.
    const events = [
      [8], // count
      [5, 0, 1, 0], // start, car 0, tick 1, value 0
      [1, 1, 1, 8], // checkpoint, car 1, tick 1, value 4
      [0, 2, 1, 4], // lap, car 2, tick 1, value 2
      [3, 1, 1, 2], // wrongWay on
      [3, 1, 1, 0], // wrongWay off
      [2, 2, 1, 2], // finish, car 2, place 1
      [6, 3, 1, 0], // dnf, car 3
      [4, 1, 1, 0], // reset, car 1
    ].flat();
    expect([...bytes.subarray(bytes.length - events.length)]).toEqual(events);
  });
});
