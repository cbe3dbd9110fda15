import type { Race } from '../race/model';
import { computeRacingLine, type RacingLine } from './bots/racing-line';
import { StaticFixtures } from './physics/static-fixtures';
import { TrackIndex } from './physics/surface';
import { buildGates, type Gate } from './rules/checkpoints';

/** What a World derives from its race: point queries, gates, racing line, solid shapes. */
export interface RaceDerived {
  readonly track: TrackIndex;
  readonly gates: readonly Gate[];
  readonly racingLine: RacingLine;
  readonly statics: StaticFixtures;
}

const derivedByRace = new WeakMap<Race, RaceDerived>();

/**
 * The derived structures of a race, built once per race object and shared by every World of it.
 * A server runs a hundred rooms of one race: with a copy each, the grids and arrays a tick reads
 * were a hundred copies competing for the cache (a World step cost 2–3× its isolated time between
 * the server's socket work). Nothing here changes after it is built (the shapes' query stamps are
 * scratch, used within one synchronous query), and races are never mutated once parsed.
 */
export function raceDerived(race: Race): RaceDerived {
  let derived = derivedByRace.get(race);
  if (!derived) {
    const track = new TrackIndex(race);
    derived = {
      track,
      gates: buildGates(race),
      racingLine: computeRacingLine(race, track),
      statics: new StaticFixtures(race),
    };
    derivedByRace.set(race, derived);
  }
  return derived;
}
