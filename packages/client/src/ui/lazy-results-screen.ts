import type { Standing } from '@nvmc/core';
import type { ResultsScreen, ResultsScreenActions } from './results-screen';

/**
 * The results screen, loaded with `import()` the first time a race ends (it is shown only then), so its
 * code is not in the start bundle (bench/RESULTS.md, the start bundle). Until it has loaded it is not
 * visible; once loaded it shows the last results it was given.
 */
export class LazyResultsScreen {
  private screen: ResultsScreen | null = null;
  private loading = false;
  private last: { results: readonly Standing[] | null; playerCarId: number } = {
    results: null,
    playerCarId: 0,
  };
  private readonly parent: HTMLElement;
  private readonly actions: ResultsScreenActions;

  constructor(parent: HTMLElement, actions: ResultsScreenActions) {
    this.parent = parent;
    this.actions = actions;
  }

  get visible(): boolean {
    return this.screen?.visible ?? false;
  }

  show(results: readonly Standing[] | null, playerCarId: number): void {
    this.last = { results, playerCarId };
    if (this.screen) {
      this.screen.show(results, playerCarId);
      return;
    }
    if (results === null || this.loading) return;
    this.loading = true;
    void import('./results-screen').then(({ ResultsScreen }) => {
      this.screen = new ResultsScreen(this.parent, this.actions);
      this.screen.show(this.last.results, this.last.playerCarId);
    });
  }
}
