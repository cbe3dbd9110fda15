import type { ClearValue, ClearValues, PassBuilder } from './frame';
import {
  attachmentNames,
  descriptionProblems,
  type RenderTarget,
  type TargetDescription,
} from './frame-resources';
import type { View } from './views';

/** The page's own drawing buffer: passes after the screen is presented may draw on it (the inspector). */
export const canvasTarget = 'canvas';

/** A target a pass declared, resolved to the allocated one when the pass executes. */
export class TargetRef {
  readonly name: string;
  private resolved: RenderTarget | null = null;

  constructor(name: string) {
    this.name = name;
  }

  /** The allocated target (never for the canvas). */
  get target(): RenderTarget {
    if (!this.resolved)
      throw new Error(`render: target "${this.name}" is not allocated (the canvas, or used outside execute)`);
    return this.resolved;
  }

  /** @internal set by the frame graph once the target is allocated. */
  resolve(target: RenderTarget | null): void {
    this.resolved = target;
  }
}

/** A view a pass asked for, culled by the time the pass executes. */
export class ViewRef {
  readonly name: string;
  private resolved: View | null = null;

  constructor(name: string) {
    this.name = name;
  }

  get view(): View {
    if (!this.resolved) throw new Error(`render: view "${this.name}" is used outside execute`);
    return this.resolved;
  }

  /** @internal */
  resolve(view: View): void {
    this.resolved = view;
  }
}

/** One declared use of an attachment by a pass. */
export interface Access {
  pass: number;
  attachment: string;
  kind: 'read' | 'write';
  clear?: ClearValue;
}

/** Everything the passes of one frame declared. */
export interface Declarations {
  passNames: string[];
  /** Targets by name: imported by the renderer (`screen`) or created by a pass. */
  targets: Map<string, { description: TargetDescription; createdBy: number | null }>;
  accesses: Access[];
  /** The refs to resolve, by target name. */
  refs: Map<string, TargetRef[]>;
  views: Map<string, ViewRef[]>;
  /** The targets each pass writes, in declaration order (the first is bound before it executes). */
  writesByPass: string[][];
}

/**
 * Runs every pass's setup with a builder recording its declarations. `imports` are the targets the
 * frame starts with (the off-screen `screen`); `viewNames` the views defined this frame.
 */
export function declare<R>(
  passes: readonly { name: string; setup(builder: PassBuilder, frame: never): R }[],
  frame: unknown,
  imports: ReadonlyMap<string, TargetDescription>,
  viewNames: readonly string[],
): { declarations: Declarations; resources: R[]; problems: string[] } {
  const d: Declarations = {
    passNames: passes.map((p) => p.name),
    targets: new Map([...imports].map(([name, description]) => [name, { description, createdBy: null }])),
    accesses: [],
    refs: new Map(),
    views: new Map(),
    writesByPass: passes.map(() => []),
  };
  const problems: string[] = [];
  // What `targets()` hands out: kept beside `d.targets` as they are created, so the post chain's
  // lookups (`latestImage`, once per post pass) copy nothing.
  const descriptions = new Map<string, TargetDescription>(imports);
  let current = 0;
  const ref = (target: string) => {
    const r = new TargetRef(target);
    const list = d.refs.get(target) ?? [];
    list.push(r);
    d.refs.set(target, list);
    return r;
  };
  /** `screen.depth` → target `screen`, attachments [`screen.depth`]; `screen` → all its attachments. */
  const split = (name: string): { target: string; attachments: string[] } | null => {
    if (name === canvasTarget) return { target: canvasTarget, attachments: [canvasTarget] };
    if (d.targets.has(name))
      return { target: name, attachments: attachmentNames(name, d.targets.get(name)!.description) };
    const dot = name.lastIndexOf('.');
    const target = name.slice(0, dot);
    const entry = d.targets.get(target);
    if (dot < 0 || !entry) {
      problems.push(`render: pass "${d.passNames[current]}" uses "${name}", which no earlier pass creates`);
      return null;
    }
    // With MRT the first colour is `.color0`; `.color` still names it, so a pass reading the picture
    // (`scene.color`) need not know whether the lit pass added normal or velocity buffers (chapter 10).
    if (name === `${target}.color` && (entry.description.colors?.length ?? 0) > 1)
      return { target, attachments: [`${target}.color0`] };
    if (!attachmentNames(target, entry.description).includes(name)) {
      problems.push(
        `render: pass "${d.passNames[current]}" uses "${name}": target "${target}" has ${attachmentNames(target, entry.description).join(', ')}`,
      );
      return null;
    }
    return { target, attachments: [name] };
  };
  const noteWrite = (target: string) => {
    if (!d.writesByPass[current].includes(target)) d.writesByPass[current].push(target);
  };
  const builder: PassBuilder = {
    create(name, description, clear: ClearValues = {}) {
      const existing = d.targets.get(name);
      if (existing) {
        const by = existing.createdBy === null ? 'the renderer' : `pass "${d.passNames[existing.createdBy]}"`;
        problems.push(
          `render: pass "${d.passNames[current]}" creates "${name}", which ${by} already creates`,
        );
        return ref(name);
      }
      problems.push(...descriptionProblems(name, description));
      d.targets.set(name, { description, createdBy: current });
      descriptions.set(name, description);
      for (const attachment of attachmentNames(name, description)) {
        const kind = attachment.slice(name.length + 1);
        const value = kind.startsWith('color')
          ? (clear.colors?.[Number(kind.slice(5)) || 0] ?? clear.color)
          : kind === 'depth'
            ? clear.depth
            : clear.stencil;
        d.accesses.push({ pass: current, attachment, kind: 'write', clear: value });
      }
      noteWrite(name);
      return ref(name);
    },
    write(name, options = {}) {
      const found = split(name);
      if (!found) return ref(name);
      for (const attachment of found.attachments)
        d.accesses.push({ pass: current, attachment, kind: 'write', clear: options.clear });
      noteWrite(found.target);
      return ref(found.target);
    },
    read(name) {
      const found = split(name);
      if (!found) return ref(name);
      for (const attachment of found.attachments)
        d.accesses.push({ pass: current, attachment, kind: 'read' });
      return ref(found.target);
    },
    view(name) {
      if (!viewNames.includes(name))
        problems.push(
          `render: pass "${d.passNames[current]}" asks for view "${name}", which this frame does not define (views: ${viewNames.join(', ') || 'none'})`,
        );
      const r = new ViewRef(name);
      const list = d.views.get(name) ?? [];
      list.push(r);
      d.views.set(name, list);
      return r;
    },
    written(name) {
      return d.accesses.some((a) => a.kind === 'write' && a.attachment === name);
    },
    targets() {
      return descriptions;
    },
  };
  const resources: R[] = [];
  passes.forEach((pass, i) => {
    current = i;
    resources.push(pass.setup(builder, frame as never));
  });
  problems.push(...checkOrder(d));
  return { declarations: d, resources, problems };
}

/**
 * The frame's order problems: a pass reading an attachment no earlier pass wrote (naming the pass
 * that writes it later, if one does), a pass appearing twice, a pass drawing on the canvas before the
 * last pass drawing the screen (the screen is presented after that one).
 */
export function checkOrder(d: Pick<Declarations, 'passNames' | 'accesses'>): string[] {
  const problems: string[] = [];
  const seen = new Set<string>();
  for (const name of d.passNames) {
    if (seen.has(name)) problems.push(`render: pass "${name}" appears twice in the frame`);
    seen.add(name);
  }
  const written = new Set<string>();
  d.passNames.forEach((name, pass) => {
    const own = d.accesses.filter((a) => a.pass === pass);
    for (const a of own)
      if (a.kind === 'read' && !written.has(a.attachment)) {
        const later = d.accesses.find(
          (b) => b.kind === 'write' && b.attachment === a.attachment && b.pass > pass,
        );
        problems.push(
          later
            ? `render: pass "${name}" reads ${a.attachment} before pass "${d.passNames[later.pass]}" writes it`
            : `render: pass "${name}" reads ${a.attachment}, which no pass writes before it`,
        );
      }
    for (const a of own) if (a.kind === 'write') written.add(a.attachment);
  });
  const lastScreen = lastWriterOf(d, 'screen');
  const firstCanvas = d.accesses.find((a) => a.kind === 'write' && a.attachment === canvasTarget);
  if (firstCanvas && firstCanvas.pass < lastScreen)
    problems.push(
      `render: pass "${d.passNames[firstCanvas.pass]}" draws on the canvas before pass "${d.passNames[lastScreen]}" finishes the screen`,
    );
  return problems;
}

/** The index of the last pass writing an attachment of `target`, or −1. */
export function lastWriterOf(d: Pick<Declarations, 'accesses'>, target: string): number {
  let last = -1;
  for (const a of d.accesses)
    if (a.kind === 'write' && a.attachment.startsWith(`${target}.`) && a.pass > last) last = a.pass;
  return last;
}

/**
 * Two targets of one description used in turn by a chain of full-screen passes (blur, bloom, depth of
 * field: §10.1): each step reads the one the previous step wrote. `next()` names the pair for the
 * next step; a pass's setup reads `source` and writes `destination`.
 */
export class PingPong {
  readonly names: readonly [string, string];
  private index = 0;

  constructor(name: string) {
    this.names = [`${name}.ping`, `${name}.pong`];
  }

  /** Declares both targets (call once per frame, in the chain's first pass's setup). */
  create(builder: PassBuilder, description: TargetDescription): void {
    builder.create(this.names[0], description);
    builder.create(this.names[1], description);
    this.index = 0;
  }

  /** The next step's source (what the last step wrote) and destination (the other one). */
  next(): { source: string; destination: string } {
    const source = this.names[this.index];
    this.index = 1 - this.index;
    return { source, destination: this.names[this.index] };
  }
}

/**
 * The picture so far of chapter 10's post-processing chain (render/post/post-chain.ts): the last
 * `post-` target a pass created this frame, or the lit `scene` when none did. Tone mapping reads it.
 */
export function latestImage(b: PassBuilder): string {
  let latest = 'scene';
  for (const name of b.targets().keys()) if (name.startsWith('post-')) latest = name;
  return latest;
}
