import type { Frame, FrameSetup, Pass, PassBuilder } from '../frame';
import { canvasTarget, type TargetRef, type ViewRef } from '../frame-graph';
import { attachmentNames, type TargetDescription } from '../frame-resources';
import type { InspectorPicture } from './inspector-picture';

/** How an attachment's texels are shown (see `shaders/inspect.frag.glsl`). */
export type InspectKind = 'color' | 'depth' | 'mask' | 'channel' | 'cube';

/** The short names the settings, the I key and the URL use, and the attachment each shows. */
export const inspectorShortcuts = {
  depth: 'screen.depth',
  stencil: 'screen.stencil',
  color: 'screen.color',
} as const;

export interface InspectorPassOptions {
  /** Width of the picture-in-picture as a fraction of the canvas's. */
  size?: number;
  /** Gap to the canvas's bottom-right corner, pixels. */
  margin?: number;
  /** The attachment shown at start (a short name or `<target>.<attachment>`), or null for none. */
  selected?: string | null;
  /** Told the caption whenever it changes (the page shows it over the picture). */
  onCaption?: ((caption: string | null) => void) | null;
  /** Told when the picture's chunk has arrived (the app draws again, even paused). */
  onPictureReady?: (() => void) | null;
}

/** The attachment shown, its target, and how. */
export interface ShownAttachment {
  attachment: string;
  ref: TargetRef;
  kind: InspectKind;
}

export interface InspectorResources {
  shown: ShownAttachment | null;
  mask: TargetRef | null;
  camera: ViewRef | null;
}

/**
 * The inspector (ARCHITECTURE.md, "The renderer"): shows one attachment of the frame's real targets as
 * a picture-in-picture in the bottom-right corner of the canvas, after the screen is presented, so a
 * learner sees the buffers the frame is made of — the depth buffer of chapter 5 ("Turning Vertices into
 * Pixels"), the cockpit's stencil
 * mask (client 5.0), later shadow maps (§8.2), the G-buffer, ping-pong buffers. Nothing is drawn again: depth
 * and colour are sampled from the targets the passes drew; the stencil, which GL cannot sample, is
 * turned into a mask by a full-screen draw tested against the screen's own stencil. Its draws are
 * counted apart from the frame's (it is a tool).
 */
export class InspectorPass implements Pass<InspectorResources> {
  readonly name = 'inspector';
  readonly tool = true;
  private readonly size: number;
  private readonly margin: number;
  private selectedName: string | null;
  private picture: InspectorPicture | null = null;
  private pictureLoading: Promise<void> | null = null;
  /** Whether the last frame had an attachment to show. */
  private showing = false;
  private readonly onPictureReady: (() => void) | null;
  private captionText: string | null = null;
  private readonly onCaption: ((caption: string | null) => void) | null;
  /** Every attachment of the last frame's targets but the inspector's own (what the I key cycles through). */
  private available: string[] = [];

  constructor({
    size = 1 / 3,
    margin = 8,
    selected = null,
    onCaption = null,
    onPictureReady = null,
  }: InspectorPassOptions = {}) {
    if (!(size > 0 && size <= 1)) throw new Error(`render: inspector: size ${size} is not in (0, 1]`);
    this.size = size;
    this.margin = margin;
    this.onCaption = onCaption;
    this.onPictureReady = onPictureReady;
    this.selectedName = null;
    this.select(selected);
  }

  /** The attachment shown (as selected: a short name or a full one), or null. */
  get selected(): string | null {
    return this.selectedName;
  }

  /**
   * What the picture shows, its format and what the colours mean — or why it is empty (a buffer no pass
   * of this frame writes, such as the stencil in chapters 2–4). Null while nothing is selected.
   */
  get caption(): string | null {
    return this.captionText;
  }

  /** The screen's depth-stencil buffer always has a stencil (the cockpit mask of client 5.0 uses it). */
  get hasStencil(): boolean {
    return true;
  }

  /** Shows an attachment (null hides the picture); a malformed name is an error. */
  select(name: string | null): void {
    if (
      name !== null &&
      !(name in inspectorShortcuts) &&
      !/^[\w-]+(\.[\w-]+)*\.(color\d*|depth|stencil)$/.test(name)
    )
      throw new Error(
        `render: inspector: "${name}" is neither ${Object.keys(inspectorShortcuts).join(', ')} nor <target>.<color|depth|stencil>`,
      );
    this.selectedName = name;
  }

  /**
   * The next buffer (the I key): the screen's depth, stencil and colour by their short names, then every
   * other attachment of the frame's targets (shadow maps, G-buffer, ping-pong buffers), then none.
   */
  cycle(): string | null {
    const screen = Object.values(inspectorShortcuts) as string[];
    const names = [
      ...Object.keys(inspectorShortcuts),
      ...this.available.filter((name) => !screen.includes(name)),
    ];
    const index = this.selectedName === null ? -1 : names.indexOf(this.selectedName);
    this.selectedName = index + 1 < names.length ? names[index + 1] : null;
    return this.selectedName;
  }

  setup(b: PassBuilder, frame: FrameSetup): InspectorResources {
    return this.declare(b, frame);
  }

  private setCaption(text: string | null): void {
    if (text === this.captionText) return;
    this.captionText = text;
    this.onCaption?.(text);
  }

  private declare(b: PassBuilder, frame: FrameSetup): InspectorResources {
    const none = { shown: null, mask: null, camera: null };
    this.available = [];
    for (const [name, description] of b.targets())
      if (!name.startsWith('inspector.'))
        for (const attachment of attachmentNames(name, description))
          if (b.written(attachment)) this.available.push(attachment);
    if (this.selectedName === null) {
      this.setCaption(null);
      return none;
    }
    const attachment =
      inspectorShortcuts[this.selectedName as keyof typeof inspectorShortcuts] ?? this.selectedName;
    const targetName = attachment.slice(0, attachment.lastIndexOf('.'));
    const description = b.targets().get(targetName);
    if (!description) {
      this.setCaption(`${attachment}: no target "${targetName}" in this frame`);
      return none;
    }
    if (!b.written(attachment)) {
      this.setCaption(
        `${attachment}: empty by design — no pass of this frame writes it${
          attachment === 'screen.stencil'
            ? ' (the cockpit mask of chapter 5 does, in the driver’s view)'
            : attachment === 'screen.depth'
              ? ' (the first triangle of chapter 2 has no depth)'
              : ''
        }`,
      );
      return none;
    }
    const kind = inspectKind(attachment.slice(targetName.length + 1), description);
    const ref = b.read(attachment);
    const mask = kind === 'mask' ? b.create('inspector.mask', { colors: ['rgba8'], filter: 'linear' }) : null;
    b.write(canvasTarget);
    const camera = kind === 'depth' && frame.viewNames.includes('camera') ? b.view('camera') : null;
    return { shown: { attachment, ref, kind }, mask, camera };
  }

  /** Settled when the last frame showed nothing, or once the picture's chunk (fetched on the first frame that shows something) is here. */
  settled(): boolean {
    return !this.showing || this.picture !== null;
  }

  execute(frame: Frame, resources: InspectorResources): void {
    this.showing = resources.shown !== null;
    if (!resources.shown) return;
    if (this.picture) {
      this.picture.draw(frame, resources, (text) => this.setCaption(text));
      return;
    }
    // The drawing (its shaders, the stencil's mask) is a chunk of its own: a learner's tool is not part of
    // every player's start bundle. The frames go on without the picture for the moment it takes.
    this.pictureLoading ??= import('./inspector-picture').then(
      ({ InspectorPicture }) => {
        this.picture = new InspectorPicture(this.size, this.margin);
        this.onPictureReady?.();
      },
      (error: Error) => this.setCaption(`inspector: its picture did not load: ${error.message}`),
    );
  }
}

/**
 * How to show an attachment (`color1`, `depth`, `stencil` of a target so described): the stencil as a
 * mask, depth linearised, a cube map unfolded, a colour of fewer than four channels (r32f, rg16f…) as
 * its first channel in grey, anything else as colour.
 */
function inspectKind(attachment: string, description: TargetDescription): InspectKind {
  if (attachment === 'stencil') return 'mask';
  if (attachment === 'depth') return 'depth';
  if ((description.kind ?? '2d') === 'cube') return 'cube';
  const format = description.colors?.[Number(attachment.slice('color'.length)) || 0] ?? 'rgba8';
  return format.startsWith('rgba') ? 'color' : 'channel';
}
