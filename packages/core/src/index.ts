// @nvmc/core: race world, simulation, netcode. Pure TypeScript: no DOM, no Node APIs, no GL.

export * from './net/car-state-codec';
export * from './net/clock-sync';
export * from './net/messages';
export * from './net/net-input';
export * from './net/net-stats';
export * from './net/prediction';
export * from './net/protocol-error';
export * from './net/quantise';
export * from './net/snapshot-buffer';
export * from './net/v2-codec';
export type { BookRaceFile } from './race/book-document';
export * from './race/defaults';
export { formatBookRace, formatV2Race } from './race/format-file';
export type * from './race/model';
export { type ParsedRace, type ParseRaceOptions, parseRace } from './race/parse-race';
export { RaceError, type RaceIssue } from './race/race-error';
export { maxNestingDepth, maxRaceFileBytes } from './race/source-text';
export { raceToBookFile } from './race/to-book';
export { raceToV2File } from './race/to-v2';
export type * from './race/v2-document';
export * from './replay/index';
export type { CarModelName } from './sim/car-models/car-model';
export * from './sim/car-models/classic-physics';
export * from './sim/car-spec';
export * from './sim/inputs';
export * from './sim/world';
export { type BotState, copyCar } from './sim/world-state';
