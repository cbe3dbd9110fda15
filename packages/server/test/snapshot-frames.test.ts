import {
  decodeServerMessage,
  encodeServerMessage,
  type NetCarState,
  type NetRaceEvent,
  type NetSnapshotState,
  protocolLimits,
} from '@nvmc/core';
import { describe, expect, it } from 'vitest';
import { SnapshotFrames } from '../src/rooms/snapshot-frames';
import { Sender } from './helpers/ws-framing';

function car(id: number, x: number): NetCarState {
  return {
    id,
    x,
    y: 0,
    z: -x,
    yaw: 100 * id,
    vx: 1500,
    vy: 0,
    vz: -200,
    yawRate: 3,
    lap: 1,
    checkpoint: 2,
    rank: id,
    flags: 0,
  };
}

function state(tick: number, shift: number): NetSnapshotState {
  return {
    tick,
    status: { phase: 'racing', countdownTicks: 0 },
    cars: [1, 2, 3].map((id) => car(id, id * 1000 + shift)),
  };
}

const baseA = state(90, 0);
const baseB = state(93, 45);
const now = state(96, 90);
const events: NetRaceEvent[] = [{ kind: 'lap', carId: 2, tick: 95, value: 2 }];
const lookup = (tick: number) => [baseA, baseB].find((s) => s.tick === tick);

describe('SnapshotFrames', () => {
  it('gives every client the bytes its own encoding would have, whatever its baseline and input seq', () => {
    const frames = new SnapshotFrames(now, events);
    for (const baseline of [undefined, baseA, baseB, baseA]) {
      for (const lastInputSeq of [0, 7, 300, 2 ** 33]) {
        const message = {
          type: 'snapshot' as const,
          ...now,
          baseTick: baseline ? baseline.tick : null,
          lastInputSeq,
          events,
        };
        const bytes = frames.bytesFor(baseline, lastInputSeq);
        expect(bytes).toEqual(encodeServerMessage(message, baseline));
        expect(decodeServerMessage(bytes, lookup)).toEqual(message);
      }
    }
  });

  it('gives each client its snapshot as the WebSocket frame ws would make of its bytes', () => {
    // 40 cars make a full snapshot longer than 125 bytes: the frame's 16-bit length form too.
    const big: NetSnapshotState = { ...now, cars: Array.from({ length: 40 }, (_, i) => car(i + 1, i * 700)) };
    for (const snapshot of [now, big]) {
      const frames = new SnapshotFrames(snapshot, events);
      for (const baseline of snapshot === now ? [undefined, baseA, baseB] : [undefined]) {
        for (const lastInputSeq of [0, 7, 300, 2 ** 33]) {
          const payload = Buffer.from(frames.bytesFor(baseline, lastInputSeq));
          const frame = frames.frameFor(baseline, lastInputSeq);
          const reference = Buffer.concat(
            Sender.frame(payload, { fin: true, opcode: 2, mask: false, readOnly: false, rsv1: false }),
          );
          expect(frame.equals(reference), `seq ${lastInputSeq}, ${payload.length} bytes`).toBe(true);
        }
      }
    }
    expect(new SnapshotFrames(big, []).bytesFor(undefined, 0).length).toBeGreaterThan(125);
    expect(() => new SnapshotFrames(now, events).frameFor(undefined, -1)).toThrow(/lastInputSeq: -1/);
  });

  it('keeps only the newest events that fit in one snapshot', () => {
    const many: NetRaceEvent[] = Array.from({ length: protocolLimits.eventsPerSnapshot + 5 }, (_, i) => ({
      kind: 'lap',
      carId: 1,
      tick: i,
      value: i,
    }));
    const frames = new SnapshotFrames(now, many);
    expect(frames.events).toEqual(many.slice(-protocolLimits.eventsPerSnapshot));
    const decoded = decodeServerMessage(frames.bytesFor(undefined, 1), lookup);
    expect(decoded.type === 'snapshot' && decoded.events).toEqual(frames.events);
  });
});
