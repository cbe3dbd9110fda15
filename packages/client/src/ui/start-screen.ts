import type { PlayerProfile } from './player-profile';

/** What Race now starts: a local race. */
export interface RaceChoice {
  race: string;
  laps: number;
  bots: number;
  /** The strongest bot's skill (LocalSession's botSkill): the others spread down from it. */
  botSkill: number;
  model: 'arcade' | 'classic';
}

/** The start screen's bot skills: the strongest bot's skill for each (the AI's speed, line and steadiness). */
export const botSkillChoices = { easy: 0.6, medium: 0.9, hard: 1 } as const;

export interface StartScreenActions {
  raceNow(choice: RaceChoice, profile: PlayerProfile): void;
  /** A race file picked or dropped on the page. */
  openRaceFile(file: File): void;
  /** A replay file picked (the replay viewer plays it). */
  openReplayFile(file: File): void;
  /** The name or colour changed (to remember them). */
  profileChanged(profile: PlayerProfile): void;
}

/** The races the server ships (races/*.json). */
export const shippedRaceNames = ['city', 'countryside'] as const;

/**
 * The start screen over the live race (issue 18 item 1): Race now with the race, laps, bots and car
 * model; the player's name and colour; Open a race file (picker, or a file dropped on the page).
 */
export class StartScreen {
  readonly element: HTMLElement;
  private readonly problem: HTMLElement;
  private readonly fields: {
    race: HTMLSelectElement;
    laps: HTMLInputElement;
    bots: HTMLInputElement;
    botSkill: HTMLSelectElement;
    model: HTMLSelectElement;
    name: HTMLInputElement;
    colour: HTMLInputElement;
  };

  constructor(parent: HTMLElement, profile: PlayerProfile, actions: StartScreenActions) {
    const doc = parent.ownerDocument;
    this.element = doc.createElement('section');
    this.element.id = 'nvmc-start';
    this.element.className = 'nvmc-screen';
    this.element.setAttribute('aria-label', 'Start');
    const title = doc.createElement('h2');
    title.textContent = 'EnvyMyCar';
    const form = doc.createElement('form');
    form.className = 'start-form';
    const field = <T extends HTMLElement>(label: string, control: T): T => {
      const row = doc.createElement('label');
      row.textContent = label;
      row.append(control);
      form.append(row);
      return control;
    };
    const select = (values: readonly string[], chosen: string) => {
      const node = doc.createElement('select');
      for (const value of values) node.add(new Option(value, value, value === chosen, value === chosen));
      return node;
    };
    const number = (value: number, min: number, max: number) => {
      const node = doc.createElement('input');
      node.type = 'number';
      node.min = String(min);
      node.max = String(max);
      node.value = String(value);
      return node;
    };
    const name = doc.createElement('input');
    name.type = 'text';
    name.maxLength = 24;
    name.value = profile.name;
    const colour = doc.createElement('input');
    colour.type = 'color';
    colour.value = profile.colour;
    this.fields = {
      name: field('Your name', name),
      colour: field('Car colour', colour),
      race: field('Race', select(shippedRaceNames, 'city')),
      laps: field('Laps', number(3, 1, 99)),
      bots: field('Bots', number(3, 0, 15)),
      botSkill: field('Bot skill', select(Object.keys(botSkillChoices), 'medium')),
      model: field('Car model', select(['arcade', 'classic'], 'arcade')),
    };
    const profileNow = (): PlayerProfile => ({ name: name.value, colour: colour.value });
    name.addEventListener('change', () => actions.profileChanged(profileNow()));
    colour.addEventListener('change', () => actions.profileChanged(profileNow()));
    const raceNow = doc.createElement('button');
    raceNow.type = 'submit';
    raceNow.textContent = 'Race now';
    raceNow.dataset.action = 'race-now';
    const picker = doc.createElement('input');
    picker.type = 'file';
    picker.accept = '.js,.json,.json5';
    picker.hidden = true;
    picker.addEventListener('change', () => {
      const file = picker.files?.[0];
      if (file) actions.openRaceFile(file);
      picker.value = '';
    });
    const open = doc.createElement('button');
    open.type = 'button';
    open.textContent = 'Open a race file…';
    open.dataset.action = 'open-race-file';
    open.addEventListener('click', () => picker.click());
    const replayPicker = doc.createElement('input');
    replayPicker.type = 'file';
    replayPicker.accept = '.nvrp';
    replayPicker.hidden = true;
    replayPicker.dataset.action = 'replay-file';
    replayPicker.addEventListener('change', () => {
      const file = replayPicker.files?.[0];
      if (file) actions.openReplayFile(file);
      replayPicker.value = '';
    });
    const openReplay = doc.createElement('button');
    openReplay.type = 'button';
    openReplay.textContent = 'Watch a replay…';
    openReplay.dataset.action = 'open-replay';
    openReplay.addEventListener('click', () => replayPicker.click());
    const buttons = doc.createElement('div');
    buttons.className = 'nvmc-screen-buttons';
    buttons.append(raceNow, open, openReplay, picker, replayPicker);
    form.append(buttons);
    form.addEventListener('submit', (event) => {
      event.preventDefault();
      actions.raceNow(this.choice(), profileNow());
    });
    const hint = doc.createElement('p');
    hint.className = 'start-hint';
    hint.textContent = 'or drop a race file (book .js / .json, nvmc-race/2) or a replay (.nvrp) on the page';
    this.problem = doc.createElement('pre');
    this.problem.className = 'start-problem';
    this.problem.hidden = true;
    this.element.append(title, form, hint, this.problem);
    parent.append(this.element);
  }

  get visible(): boolean {
    return !this.element.hidden;
  }

  set visible(visible: boolean) {
    this.element.hidden = !visible;
  }

  /** Shows why a race file was refused (the validator's lines), or clears it with null. */
  showProblem(text: string | null): void {
    this.problem.textContent = text ?? '';
    this.problem.hidden = text === null;
  }

  /** The race the form describes, its numbers clamped to what a local race takes. */
  choice(): RaceChoice {
    const whole = (input: HTMLInputElement, min: number, max: number, fallback: number) => {
      const value = Math.round(Number(input.value));
      return Number.isFinite(value) ? Math.min(max, Math.max(min, value)) : fallback;
    };
    return {
      race: this.fields.race.value,
      laps: whole(this.fields.laps, 1, 99, 3),
      bots: whole(this.fields.bots, 0, 15, 3),
      botSkill:
        botSkillChoices[this.fields.botSkill.value as keyof typeof botSkillChoices] ?? botSkillChoices.medium,
      model: this.fields.model.value === 'classic' ? 'classic' : 'arcade',
    };
  }
}
