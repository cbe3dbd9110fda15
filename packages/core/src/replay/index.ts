// Replays: record a World's inputs compactly, encode/decode them, play them back and verify hashes.
export { fromBase64, ReplayError, toBase64 } from './bytes';
export { type ReplayMismatch, ReplayPlayer, type ReplayVerdict, verifyReplay } from './player';
export { raceContentId } from './race-id';
export { ReplayRecorder, type ReplayRecorderOptions } from './recorder';
export {
  decodeReplay,
  encodeReplay,
  type InputRun,
  modelDefaultSpec,
  REPLAY_FORMAT,
  type Replay,
  type ReplayCar,
  type ReplayCheckpoint,
} from './replay';
export { ReplayTimeline, type ReplayTimelineOptions } from './timeline';
