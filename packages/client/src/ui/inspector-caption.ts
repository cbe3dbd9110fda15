/**
 * The inspector's caption (issue 22, "Inspector for learners"): one line over the picture-in-picture
 * naming the buffer, its format and size and what its colours mean — or why it is empty (the stencil in
 * chapters 2–4). Placed over the canvas's bottom-right corner, above the picture, each time it changes;
 * it belongs to the HUD (`#nvmc-hud`), so it hides with it.
 */
export class InspectorCaption {
  private readonly element: HTMLElement;
  private readonly canvas: HTMLCanvasElement;
  /** The picture's width as a fraction of the canvas's, and its gap to the corner in canvas pixels. */
  private readonly size: number;
  private readonly margin: number;

  constructor(
    canvas: HTMLCanvasElement,
    { size = 1 / 3, margin = 8 }: { size?: number; margin?: number } = {},
  ) {
    this.canvas = canvas;
    this.size = size;
    this.margin = margin;
    this.element = canvas.ownerDocument.createElement('div');
    this.element.id = 'nvmc-inspector-caption';
    this.element.setAttribute('role', 'status');
    Object.assign(this.element.style, {
      position: 'fixed',
      display: 'none',
      boxSizing: 'border-box',
      padding: '2px 6px',
      background: 'rgba(17, 20, 24, 0.85)',
      color: '#e6e6e6',
      font: '11px/1.3 ui-monospace, monospace',
      pointerEvents: 'none',
      transform: 'translateY(-100%)',
    });
  }

  /** Shows this caption (null hides it). */
  show(text: string | null): void {
    if (!this.element.isConnected) {
      const document = this.canvas.ownerDocument;
      (document.getElementById('nvmc-hud') ?? document.body).append(this.element);
    }
    this.element.textContent = text ?? '';
    this.element.style.display = text ? 'block' : 'none';
    if (!text) return;
    const rect = this.canvas.getBoundingClientRect();
    const cssPerPixel = rect.width / Math.max(1, this.canvas.width);
    const width = rect.width * this.size;
    const margin = this.margin * cssPerPixel;
    Object.assign(this.element.style, {
      left: `${rect.right - margin - width}px`,
      top: `${rect.bottom - margin - rect.height * this.size}px`,
      width: `${width}px`,
    });
  }

  /** The caption shown now, or null. */
  get text(): string | null {
    return this.element.style.display === 'none' ? null : this.element.textContent;
  }
}
