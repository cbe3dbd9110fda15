import type { Race } from '../../race/model';
import { seedRandom } from '../../random/prng';
import { type CarInput, sanitiseInput } from '../inputs';
import { raceDerived } from '../race-derived';
import { TICK_SECONDS } from '../world';
import type { BotState, CarState } from '../world-state';
import { botInput, newBotState } from './bot-driver';

/** Skill the autopilot drives with: near the best bot's, so a demo or a test finishes its laps quickly. */
export const autopilotSkill = 0.9;

/**
 * The bots' driver at the wheel of a car the world does not drive (the player's): its decision is an
 * input like the keys' (`World.setInput`), so a client feeds it through the same path. It keeps its own
 * mind (a BotState with its own random stream), so driving with it never touches the world's streams.
 */
export class Autopilot {
  private readonly mind: BotState;
  private readonly race: Race;

  constructor(race: Race, { skill = autopilotSkill, seed = 1 }: { skill?: number; seed?: number } = {}) {
    this.race = race;
    this.mind = newBotState(skill, seedRandom(seed, 0x20000));
  }

  /** The input for `car` now, among `cars` (every car of the race, `car` included). */
  input(car: CarState, cars: readonly CarState[]): CarInput {
    const { track, racingLine } = raceDerived(this.race);
    const decision = botInput({ track, line: racingLine, cars, dt: TICK_SECONDS }, car, this.mind);
    return sanitiseInput(decision).input;
  }
}
