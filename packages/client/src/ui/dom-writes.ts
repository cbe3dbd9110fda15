/**
 * DOM writes that happen only when what they show changes. Assigning an overlay's `textContent`,
 * `hidden` or `style.transform` invalidates its style and layout even when the value is the same, so a
 * HUD that rewrote every line each animation frame made the browser restyle and repaint the overlays
 * every frame. Each writer keeps the value last written and touches the node only on a change; none of
 * them reads the node back (a read of layout after a write would force a synchronous layout).
 */

/**
 * An empty text node appended to `element`, for a `TextWriter`: changing a text node's `data` only
 * relays its line out, where `textContent` would replace the node (a style recalc and a new layout object).
 */
export function textIn(element: HTMLElement): Text {
  const text = element.ownerDocument.createTextNode('');
  element.append(text);
  return text;
}

/** A text node's text, written when it differs from the last text written. */
export class TextWriter {
  private readonly node: { data: string };
  private shown: string;

  constructor(node: { data: string }) {
    this.node = node;
    this.shown = node.data;
  }

  /** Shows `text`; true when the node was written. */
  write(text: string): boolean {
    if (text === this.shown) return false;
    this.node.data = text;
    this.shown = text;
    return true;
  }
}

/** A node's `hidden` flag, written when it changes. */
export class HiddenWriter {
  private readonly node: { hidden: boolean };
  private shown: boolean;

  constructor(node: { hidden: boolean }) {
    this.node = node;
    this.shown = node.hidden;
  }

  /** Hides or shows the node; true when it was written. */
  write(hidden: boolean): boolean {
    if (hidden === this.shown) return false;
    this.node.hidden = hidden;
    this.shown = hidden;
    return true;
  }
}

/** Steps a position is kept at, per CSS pixel: finer than a quarter of a pixel is not seen. */
const stepsPerPixel = 4;

/**
 * A node placed by `style.transform` (a translation by x, y CSS pixels, then `suffix`): a transform
 * moves the node without laying the page out again. Written when the position, kept to a quarter of a
 * pixel, changes.
 */
export class TranslateWriter {
  private readonly style: { transform: string };
  private readonly suffix: string;
  private shownX = Number.NaN;
  private shownY = Number.NaN;

  constructor(style: { transform: string }, suffix = '') {
    this.style = style;
    this.suffix = suffix;
  }

  /** Places the node at (x, y) CSS pixels; true when it was written. */
  write(x: number, y: number): boolean {
    const qx = Math.round(x * stepsPerPixel) / stepsPerPixel;
    const qy = Math.round(y * stepsPerPixel) / stepsPerPixel;
    if (qx === this.shownX && qy === this.shownY) return false;
    this.style.transform = `translate(${qx}px, ${qy}px)${this.suffix}`;
    this.shownX = qx;
    this.shownY = qy;
    return true;
  }
}
