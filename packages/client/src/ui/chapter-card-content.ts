import { presets } from '../settings/presets';
import { type Chapter, chapterIndex, settingsShownIn, specOf } from '../settings/settings';

/**
 * What the chapter card says about a preset (`chapter-card.ts` puts it on the page): its title, the
 * book client it reproduces, the book's sections, the keys that work in it, the one-line help of each
 * of its switches, and the files to read. Plain data, so it is tested without a page.
 */

/** The key that shows and hides the card (`KeyboardEvent.code`); no other control uses C. */
export const chapterCardKey = 'KeyC';

export interface CardKey {
  /** The keys as written on the keyboard ("W/A/S/D", "1–6"). */
  keys: string;
  what: string;
}

export interface CardSwitch {
  label: string;
  help: string;
}

export interface ChapterCardContent {
  chapter: Chapter;
  title: string;
  bookClients: string;
  sections: readonly string[];
  keys: CardKey[];
  switches: CardSwitch[];
  /** Paths from the repository's root. */
  sources: readonly string[];
}

/** The keys of a chapter's client: driving from chapter 3 (the race), the cameras' from chapter 4. */
export function chapterKeys(chapter: Chapter): CardKey[] {
  const keys: CardKey[] = [];
  const from = (first: Chapter) => chapterIndex(chapter) >= chapterIndex(first);
  if (from('3'))
    keys.push(
      {
        keys: 'W/A/S/D or the arrows',
        what: 'drive the car, once the 3 s countdown is over (?countdown=0 skips it)',
      },
      { keys: 'Space', what: 'handbrake' },
      { keys: 'R', what: 'put the car back on the track' },
    );
  if (from('4'))
    keys.push(
      { keys: '1–6', what: 'cameras: top, chase, photographer, observer, driver, front' },
      {
        keys: 'T',
        what: 'observer (4): switch between flying (W/A/S/D move, drag turns the head) and the trackball (drag rolls the view)',
      },
      {
        keys: 'L / U',
        what: 'photographer (3): lock the view onto the car, wherever it goes, and unlock it; the photographer stands at the race’s photo position, often far from the car',
      },
      { keys: 'Q / E', what: 'photographer (3): raise and lower the eye; drag to look around' },
    );
  keys.push(
    { keys: 'H', what: 'show or hide the HUD' },
    { keys: 'I', what: "cycle the inspector's buffers, picture-in-picture" },
    { keys: 'P', what: 'save a screenshot' },
    { keys: 'Esc', what: 'pause and resume' },
    { keys: 'C', what: 'show or hide this card' },
  );
  return keys;
}

/** Everything the card shows for a chapter's preset. */
export function chapterCardContent(chapter: Chapter): ChapterCardContent {
  const preset = presets[chapter];
  return {
    chapter,
    title: preset.title,
    bookClients: preset.bookClients,
    sections: preset.sections,
    keys: chapterKeys(chapter),
    switches: settingsShownIn(chapter).map((name) => {
      const spec = specOf(name);
      return { label: spec.label, help: spec.help };
    }),
    sources: preset.sources,
  };
}

/**
 * Where a source file can be read: `base` + path when a repository viewer is configured (an address
 * ending in `/`, e.g. `https://example.org/nvmc/blob/main/`), else null (the card shows the path).
 */
export function sourceLink(base: string, path: string): string | null {
  if (base === '') return null;
  return new URL(path, base.endsWith('/') ? base : `${base}/`).href;
}
