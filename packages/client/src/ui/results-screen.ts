import { formatRaceTime, type Standing } from '@nvmc/core';

export interface ResultsScreenActions {
  raceAgain(): void;
  /** The race just run in the replay viewer (a local race records itself). */
  watchReplay(): void;
  backToStart(): void;
}

/**
 * The end of the race (issue 18 item 3): once the player has finished (or is out), the standings with
 * each car's total and best lap, DNFs marked, and the player's row picked out; Race again and Back to
 * start. Names are set as text, never as markup (a name can come from the network).
 */
export class ResultsScreen {
  readonly element: HTMLElement;
  private readonly body: HTMLTableSectionElement;
  private shownFor: string | null = null;

  constructor(parent: HTMLElement, actions: ResultsScreenActions) {
    const doc = parent.ownerDocument;
    this.element = doc.createElement('section');
    this.element.id = 'nvmc-results';
    this.element.className = 'nvmc-screen';
    this.element.hidden = true;
    this.element.setAttribute('aria-label', 'Results');
    const title = doc.createElement('h2');
    title.textContent = 'Results';
    const table = doc.createElement('table');
    const head = table.createTHead().insertRow();
    for (const name of ['Pos', 'Driver', 'Time', 'Best lap']) {
      const cell = doc.createElement('th');
      cell.textContent = name;
      head.append(cell);
    }
    this.body = table.createTBody();
    const buttons = doc.createElement('div');
    buttons.className = 'nvmc-screen-buttons';
    const button = (label: string, action: () => void) => {
      const node = doc.createElement('button');
      node.type = 'button';
      node.textContent = label;
      node.addEventListener('click', action);
      buttons.append(node);
      return node;
    };
    button('Race again', () => actions.raceAgain()).dataset.action = 'race-again';
    button('Watch replay', () => actions.watchReplay()).dataset.action = 'watch-replay';
    button('Back to start', () => actions.backToStart()).dataset.action = 'back-to-start';
    this.element.append(title, table, buttons);
    parent.append(this.element);
  }

  get visible(): boolean {
    return !this.element.hidden;
  }

  /** Shows the standings (kept up to date while the others finish), or hides the screen for null. */
  show(results: readonly Standing[] | null, playerCarId: number): void {
    // Told every frame: the DOM is written only when something changed.
    if (this.element.hidden !== (results === null)) this.element.hidden = results === null;
    if (!results) {
      this.shownFor = null;
      return;
    }
    const key = JSON.stringify(results.map((s) => [s.carId, s.rank, s.totalTicks, s.bestLapTicks, s.dnf]));
    if (key === this.shownFor) return;
    this.shownFor = key;
    this.body.replaceChildren();
    for (const standing of results) {
      const row = this.body.insertRow();
      if (standing.carId === playerCarId) row.className = 'results-player';
      const total = standing.dnf
        ? 'DNF'
        : standing.finished
          ? formatRaceTime(standing.totalTicks)
          : 'racing…';
      const best = standing.bestLapTicks > 0 ? formatRaceTime(standing.bestLapTicks) : '–';
      for (const text of [String(standing.rank), standing.name, total, best])
        row.insertCell().textContent = text;
    }
  }
}
