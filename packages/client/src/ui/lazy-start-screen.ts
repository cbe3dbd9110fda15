import type { PlayerProfile } from './player-profile';
import type { StartScreen, StartScreenActions } from './start-screen';

/**
 * The start screen, loaded with `import()` only when it is shown (a page opened with no parameters), so
 * a race opened by its URL does not download it and its code is not in the start bundle (bench/RESULTS.md,
 * the start bundle). `visible` is what was asked for at once; the screen itself appears once loaded.
 */
export class LazyStartScreen {
  private screen: StartScreen | null = null;
  private loading = false;
  private wanted = false;
  private problem: string | null = null;
  private readonly parent: HTMLElement;
  private readonly profile: PlayerProfile;
  private readonly actions: StartScreenActions;

  constructor(parent: HTMLElement, profile: PlayerProfile, actions: StartScreenActions) {
    this.parent = parent;
    this.profile = profile;
    this.actions = actions;
  }

  get visible(): boolean {
    return this.wanted;
  }

  set visible(visible: boolean) {
    this.wanted = visible;
    if (this.screen) this.screen.visible = visible;
    else if (visible && !this.loading) {
      this.loading = true;
      void import('./start-screen').then(({ StartScreen }) => {
        this.screen = new StartScreen(this.parent, this.profile, this.actions);
        this.screen.visible = this.wanted;
        this.screen.showProblem(this.problem);
      });
    }
  }

  /** Shows why a race file was refused (the validator's lines), or clears it with null. */
  showProblem(text: string | null): void {
    this.problem = text;
    this.screen?.showProblem(text);
  }
}
