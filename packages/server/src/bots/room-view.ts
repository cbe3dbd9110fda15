import {
  applyNetCarState,
  type BotState,
  type CarInput,
  type CarModelName,
  type NetSnapshotState,
  type Race,
  World,
} from '@nvmc/core';

/** A bot mind's copy (its random stream included), to put it back as it was. */
function copyBotState(bot: BotState): BotState {
  return { ...bot, random: { ...bot.random } };
}

/**
 * What headless bot clients in one process know of one room: a local `World` holding every car of
 * the room's latest snapshot, in which the cars these clients drive are the World's own bots. On a
 * newer snapshot the cars are put where the server says and the view predicts ahead, as a player's
 * client does: it steps through the lead ticks with the inputs already sent for them, then through
 * the ticks the next bundle covers, where the core's bot logic chooses each tick's input from the
 * predicted state of that tick (the other cars included, for overtaking and avoiding). Deciding
 * from the stale snapshot instead, and holding one input for the three ticks between snapshots,
 * is a 20 Hz steering loop 33–67 ms late: in a bench run such bots touched walls six times and
 * other cars twice as often as the same bots in a World, so the server measured their crashes.
 * Contacts are off: the local World only decides, the server simulates. One view serves every bot
 * client of the room in the process, so the decisions cost one prediction per snapshot, not one
 * per client.
 */
export class RoomView {
  private readonly world: World;
  private readonly driven = new Map<number, number>();
  private appliedTick = -1;
  /** Per driven car, the input for each tick from `planStart` on (lead ticks, then the decided ones). */
  private plan = new Map<number, CarInput[]>();
  private planStart = 0;

  constructor(race: Race, carModel: CarModelName, laps: number, seed: number) {
    this.world = new World({ race, seed, laps, carModel, countdownTicks: 0, contacts: false });
  }

  /** A car a bot client of this process drives (its place in the view gets a bot mind). */
  drive(carId: number, skill: number): void {
    this.driven.set(carId, skill);
    if (this.world.car(carId)) this.world.removeCar(carId);
    this.world.addCar({ id: carId, bot: { skill } });
  }

  release(carId: number): void {
    this.driven.delete(carId);
    this.plan.delete(carId);
    this.world.removeCar(carId);
  }

  get drivenCount(): number {
    return this.driven.size;
  }

  /**
   * Takes the snapshot of tick T (once per tick, whichever client has it first) and plans the driven
   * cars' inputs for ticks T + leadTicks … T + leadTicks + planTicks − 1.
   */
  update(snapshot: NetSnapshotState, leadTicks: number, planTicks: number): void {
    if (snapshot.tick <= this.appliedTick) return;
    this.appliedTick = snapshot.tick;
    for (const net of snapshot.cars) {
      let car = this.world.car(net.id);
      if (!car) {
        const skill = this.driven.get(net.id);
        car = this.world.addCar(skill === undefined ? { id: net.id } : { id: net.id, bot: { skill } });
      }
      applyNetCarState(car, net);
    }
    // Cars that left the room (the view holds every car of the snapshot, and the driven ones).
    if (this.world.cars().length > snapshot.cars.length) {
      const present = new Set(snapshot.cars.map((net) => net.id));
      for (const car of [...this.world.cars()]) {
        if (!present.has(car.id) && !this.driven.has(car.id)) this.world.removeCar(car.id);
      }
    }
    const previous = this.plan;
    const previousStart = this.planStart;
    this.plan = new Map();
    this.planStart = snapshot.tick;
    const drivenCars = [...this.driven.keys()].flatMap((id) => this.world.car(id) ?? []);
    for (const car of drivenCars) this.plan.set(car.id, []);
    // The lead ticks: the server applies what was sent for them, so the minds rest meanwhile.
    const minds: (BotState | null)[] = drivenCars.map((car) => car.bot);
    for (const car of drivenCars) car.bot = null;
    for (let tick = snapshot.tick; tick < snapshot.tick + leadTicks; tick++) {
      for (const car of drivenCars) {
        const sent = previous.get(car.id)?.[tick - previousStart];
        if (sent) this.world.setInput(car.id, sent);
        this.plan.get(car.id)?.push(car.input);
      }
      this.world.step();
    }
    drivenCars.forEach((car, k) => {
      car.bot = minds[k];
    });
    // The planned ticks: each step's bots decide from the predicted state of that tick. Before the
    // start the server holds the cars, so the minds must not live through the wait (a bot would
    // count the grid as being stuck): they decide, and are put back as they were.
    const held = snapshot.status.phase === 'waiting' || snapshot.status.phase === 'countdown';
    const kept = held ? drivenCars.map((car) => (car.bot ? copyBotState(car.bot) : null)) : [];
    for (let k = 0; k < planTicks; k++) {
      this.world.step();
      for (const car of drivenCars) this.plan.get(car.id)?.push(car.input);
    }
    if (held) {
      drivenCars.forEach((car, k) => {
        car.bot = kept[k];
      });
    }
  }

  /**
   * The input planned for a driven car at a tick: the nearest planned tick's when it lies outside
   * the plan (a client whose bundles run ahead of the room's snapshots), undefined before any plan.
   */
  inputAt(carId: number, tick: number): CarInput | undefined {
    const inputs = this.plan.get(carId);
    if (!inputs || inputs.length === 0) return undefined;
    const at = Math.min(inputs.length - 1, Math.max(0, tick - this.planStart));
    return inputs[at];
  }
}
