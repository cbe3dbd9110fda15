import GUI from 'lil-gui';
import { presetSettings } from './presets';
import { type SettingName, type Settings, settingsShownIn, specOf } from './settings';

/**
 * The settings panel (lil-gui): one control per switch of the current chapter, built from the
 * settings description so a new technique appears here by being described in `settings.ts`.
 * Changing the chapter loads that chapter's preset and rebuilds the panel with its switches.
 * This is the one settings file that touches the DOM.
 *
 * Ownership: the panel keeps one settings object of its own, which every lil-gui controller is bound
 * to for the panel's whole life: `set()` and a chapter change copy new values into that object (never
 * replace it), so a controller always reads and writes the settings in use. `onChange` gets a fresh copy.
 */

export interface SettingsPanelOptions {
  /** Called with the complete new settings after every change made in the panel. */
  onChange?: (settings: Settings) => void;
  /** Element to place the panel in; lil-gui's fixed top-right corner when absent. */
  container?: HTMLElement;
  title?: string;
  /** Start folded to its title bar, so the view is not covered until the panel is opened. */
  closed?: boolean;
}

export class SettingsPanel {
  private gui: GUI;
  /** The object every controller is bound to: only ever written into, never replaced. */
  private readonly values: Settings;
  private readonly options: SettingsPanelOptions;

  constructor(settings: Settings, options: SettingsPanelOptions = {}) {
    this.options = options;
    this.values = { ...settings };
    this.gui = this.build();
  }

  /** The settings as the panel shows them. */
  get settings(): Settings {
    return { ...this.values };
  }

  /** Shows new settings (from keys, the HUD menu or the URL), rebuilding if the chapter changed. */
  set(settings: Settings): void {
    const chapterChanged = settings.chapter !== this.values.chapter;
    Object.assign(this.values, settings);
    if (chapterChanged) this.rebuild();
    else for (const controller of this.gui.controllersRecursive()) controller.updateDisplay();
  }

  /** Removes the panel from the page. */
  destroy(): void {
    this.gui.destroy();
  }

  /** A new chapter's switches, in a panel left open or folded as the learner had it. */
  private rebuild(): void {
    const closed = this.gui._closed;
    this.gui.destroy();
    this.gui = this.build(closed);
  }

  private build(closed = this.options.closed ?? false): GUI {
    const { container, title = 'Settings' } = this.options;
    const gui = new GUI({ title, ...(container ? { container } : {}) });
    // Settings with a group go into a folder of that name, in the order they come.
    const folders = new Map<string, GUI>();
    for (const name of settingsShownIn(this.values.chapter)) {
      const group = specOf(name).group;
      if (group && !folders.has(group)) folders.set(group, gui.addFolder(group));
      this.addControl(group ? (folders.get(group) as GUI) : gui, name);
    }
    if (closed) gui.close();
    return gui;
  }

  private addControl(gui: GUI, name: SettingName): void {
    const spec = specOf(name);
    const target = this.values as Record<SettingName, unknown>;
    const controller =
      spec.kind === 'number'
        ? gui.add(target, name, spec.min, spec.max, spec.step)
        : spec.kind === 'choice'
          ? gui.add(target, name, [...spec.values])
          : gui.add(target, name);
    controller.name(spec.label);
    controller.domElement.title = spec.help;
    controller.onChange(() => {
      if (name === 'chapter') {
        // A new chapter starts from its preset, and shows its own switches.
        Object.assign(this.values, presetSettings(this.values.chapter));
        this.rebuild();
      }
      this.options.onChange?.({ ...this.values });
    });
  }
}
