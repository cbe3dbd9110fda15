import {
  encodeSharedSnapshot,
  type NetRaceEvent,
  type NetSnapshotState,
  ProtocolError,
  protocolLimits,
  type SharedSnapshotBytes,
  snapshotBytes,
} from '@nvmc/core';
import { binaryFrame } from '../endpoints/ws-frame';

/**
 * One room snapshot's bytes for all its v2 clients. Most clients acknowledged the same baseline, so
 * the cars' delta is encoded once per distinct baseline (and once in full) instead of once per
 * client; only `lastInputSeq`, each client's own field, is spliced in per client, straight into the
 * client's whole WebSocket frame (`frameFor`), which its connection writes to the socket as it is.
 * A client sending events held back from skipped snapshots gets its own encoding (`encodeServerMessage`).
 */
export class SnapshotFrames {
  /** The events every client without held-back events gets (the newest that fit in one snapshot). */
  readonly events: readonly NetRaceEvent[];
  /** Shared bytes by baseline tick (−1: in full). */
  private readonly byBaseline = new Map<number, SharedSnapshotBytes>();

  constructor(
    readonly state: NetSnapshotState,
    events: readonly NetRaceEvent[],
  ) {
    this.events =
      events.length > protocolLimits.eventsPerSnapshot
        ? events.slice(-protocolLimits.eventsPerSnapshot)
        : events;
  }

  /** The snapshot for a client whose newest acknowledged snapshot is `baseline` (none: in full). */
  bytesFor(baseline: NetSnapshotState | undefined, lastInputSeq: number): Uint8Array {
    return snapshotBytes(this.shared(baseline), lastInputSeq);
  }

  /**
   * The same bytes as `bytesFor` as one whole binary WebSocket frame (RFC 6455 §5.2, unmasked):
   * header, the shared head, this client's `lastInputSeq` (the varuint `snapshotBytes` writes) and
   * the shared tail, in one buffer.
   */
  frameFor(baseline: NetSnapshotState | undefined, lastInputSeq: number): Buffer {
    if (!Number.isSafeInteger(lastInputSeq) || lastInputSeq < 0) {
      throw new ProtocolError(
        `snapshot.lastInputSeq: ${lastInputSeq} is not an integer in [0, ${Number.MAX_SAFE_INTEGER}]`,
      );
    }
    const { head, tail } = this.shared(baseline);
    let seqLength = 1;
    for (let rest = lastInputSeq; rest >= 0x80; rest = Math.floor(rest / 0x80)) seqLength++;
    const payloadLength = head.length + seqLength + tail.length;
    const frame = binaryFrame(payloadLength);
    let at = frame.length - payloadLength;
    frame.set(head, at);
    at += head.length;
    let value = lastInputSeq;
    while (value >= 0x80) {
      frame[at++] = (value % 0x80) | 0x80;
      value = Math.floor(value / 0x80);
    }
    frame[at++] = value;
    frame.set(tail, at);
    return frame;
  }

  /** The bytes every client with this baseline shares, encoded on first use. */
  private shared(baseline: NetSnapshotState | undefined): SharedSnapshotBytes {
    const key = baseline ? baseline.tick : -1;
    let shared = this.byBaseline.get(key);
    if (!shared) {
      shared = encodeSharedSnapshot(
        { type: 'snapshot', ...this.state, baseTick: baseline ? baseline.tick : null, events: this.events },
        baseline,
      );
      this.byBaseline.set(key, shared);
    }
    return shared;
  }
}
