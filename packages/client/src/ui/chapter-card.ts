import type { Chapter } from '../settings/settings';
import {
  type ChapterCardContent,
  chapterCardContent,
  chapterCardKey,
  sourceLink,
} from './chapter-card-content';
import { isClientKey } from './hotkeys';

/**
 * The chapter card: what the preset on screen is (title, the book client it reproduces, the book's
 * sections, its keys, each switch's help, the files to read). It lies over the log panel at the
 * bottom of the page, so it hides none of the picture. C shows and hides it; it opens by itself the
 * first time this browser shows a preset. Every text goes in with `textContent`.
 */

export interface ChapterCardOptions {
  /** Where the card goes; the page's body by default. */
  parent?: HTMLElement;
  /** A repository viewer's address for the source files (`sourceLink`); '' shows the paths. */
  sourceBaseUrl?: string;
  /** Remembers which presets' cards were seen (localStorage); null: every load is a first one. */
  storage?: Pick<Storage, 'getItem' | 'setItem'> | null;
}

const seenKey = 'nvmc.chapterCard.seen';

/** On the page's body while the chapter card is open. */
const chapterCardOpenClass = 'nvmc-chapter-card-open';

export class ChapterCard {
  readonly element: HTMLElement;
  private readonly document: Document;
  private readonly options: ChapterCardOptions;
  private chapter: Chapter | null = null;
  private readonly detachKey: () => void;

  constructor(document: Document, options: ChapterCardOptions = {}) {
    this.document = document;
    this.options = options;
    this.element = document.createElement('aside');
    this.element.id = 'nvmc-chapter-card';
    this.element.setAttribute('aria-label', 'Chapter card (C shows or hides it)');
    this.element.hidden = true;
    (options.parent ?? document.body).append(this.element);
    const window = document.defaultView;
    const onKey = (event: KeyboardEvent) => {
      if (event.code !== chapterCardKey || !isClientKey(event)) return;
      event.preventDefault();
      this.toggle();
    };
    window?.addEventListener('keydown', onKey);
    this.detachKey = () => window?.removeEventListener('keydown', onKey);
  }

  get visible(): boolean {
    return !this.element.hidden;
  }

  set visible(visible: boolean) {
    this.element.hidden = !visible;
    // The photo button hides under the open card (client.css): a class on the body rather than a
    // `body:has(…)` rule, which the browser checks again on every change of the page's text.
    this.document.body.classList.toggle(chapterCardOpenClass, visible);
  }

  toggle(): void {
    this.visible = !this.visible;
  }

  /**
   * Shows this chapter's content (the page loaded a preset, or the panel changed the chapter); the card
   * opens if this browser has not shown this preset's card before (a chapter's, not the game's), and
   * otherwise stays as it was.
   */
  showChapter(chapter: Chapter): void {
    if (chapter === this.chapter) return;
    this.chapter = chapter;
    this.fill(chapterCardContent(chapter));
    // The game (`full`) is played, not studied: its card waits for C instead of covering the race.
    if (chapter !== 'full' && !this.seen(chapter)) {
      this.visible = true;
      this.markSeen(chapter);
    }
  }

  destroy(): void {
    this.detachKey();
    this.element.remove();
  }

  private fill(content: ChapterCardContent): void {
    const base = this.options.sourceBaseUrl ?? '';
    const header = this.make('header');
    header.append(
      this.make(
        'h2',
        `${content.chapter === 'full' ? 'All chapters' : `Chapter ${content.chapter}`}: ${content.title}`,
      ),
      this.closeButton(),
    );
    const book = this.make('p', `Book client: ${content.bookClients}`);
    book.dataset.row = 'book-client';
    this.element.replaceChildren(
      header,
      book,
      this.section('sections', 'Book sections', this.list(content.sections.map((s) => this.make('span', s)))),
      this.section('keys', 'Keys', this.terms(content.keys.map((k) => [k.keys, k.what]))),
      this.section(
        'switches',
        'Switches (settings panel, top right)',
        this.terms(content.switches.map((s) => [s.label, s.help])),
      ),
      this.section(
        'sources',
        'Source files',
        this.list(
          content.sources.map((path) => {
            const href = sourceLink(base, path);
            const code = this.make('code', path);
            if (!href) return code;
            const link = this.make('a');
            link.setAttribute('href', href);
            link.setAttribute('target', '_blank');
            link.setAttribute('rel', 'noopener');
            link.append(code);
            return link;
          }),
        ),
      ),
    );
  }

  private closeButton(): HTMLButtonElement {
    const button = this.make('button', '×');
    button.type = 'button';
    button.title = 'Hide the card (C shows it again)';
    button.setAttribute('aria-label', 'Hide the chapter card');
    button.addEventListener('click', () => {
      this.visible = false;
    });
    return button;
  }

  private section(name: string, heading: string, body: HTMLElement): HTMLElement {
    const section = this.make('section');
    section.dataset.list = name;
    section.append(this.make('h3', heading), body);
    return section;
  }

  private list(items: HTMLElement[]): HTMLElement {
    const list = this.make('ul');
    for (const item of items) {
      const li = this.make('li');
      li.append(item);
      list.append(li);
    }
    return list;
  }

  private terms(pairs: [string, string][]): HTMLElement {
    const list = this.make('dl');
    for (const [term, description] of pairs) list.append(this.make('dt', term), this.make('dd', description));
    return list;
  }

  private make<K extends keyof HTMLElementTagNameMap>(tag: K, text?: string): HTMLElementTagNameMap[K] {
    const element = this.document.createElement(tag);
    if (text !== undefined) element.textContent = text;
    return element;
  }

  private seen(chapter: Chapter): boolean {
    return this.seenChapters().includes(chapter);
  }

  private markSeen(chapter: Chapter): void {
    try {
      this.options.storage?.setItem(seenKey, JSON.stringify([...this.seenChapters(), chapter]));
    } catch {
      // Storage full or refused: the card opens again next time, which is harmless.
    }
  }

  private seenChapters(): string[] {
    try {
      const stored = JSON.parse(this.options.storage?.getItem(seenKey) ?? '[]');
      return Array.isArray(stored) ? stored.filter((c): c is string => typeof c === 'string') : [];
    } catch {
      return [];
    }
  }
}
