import type { GLContext } from '../gl/context';
import {
  type ColorFormat,
  canRenderFloat,
  type DepthFormat,
  formatInfo,
  renderableColorFormat,
} from '../gl/formats';
import { Framebuffer } from '../gl/framebuffer';
import { Renderbuffer } from '../gl/renderbuffer';
import { Texture, type TextureFilter, type TextureKind } from '../gl/texture';

/** A target's size: [width, height] in pixels, or a fraction of the canvas (1: the canvas's size). */
export type TargetSize = readonly [number, number] | { readonly canvasFraction: number };

/**
 * What a pass asks for when it creates a target (STYLE.md, "The frame graph, by example"): its size,
 * its colour attachments (several: multiple render targets, the G-buffer of deferred shading, chapter 10
 * "Advanced Techniques"), a depth or
 * depth-stencil attachment, 2D / cube / array, mip levels, multisampling.
 */
export interface TargetDescription {
  size?: TargetSize;
  colors?: readonly ColorFormat[];
  depth?: DepthFormat | null;
  kind?: TextureKind;
  /** Layers of an array target. */
  layers?: number;
  mipLevels?: number;
  /** MSAA samples (0: none). A multisampled target is drawn into and resolved, never sampled. */
  samples?: number;
  filter?: TextureFilter;
}

/** A target as `window.nvmc.state().render.targets` and the inspector list it. */
export interface TargetFigures {
  name: string;
  width: number;
  height: number;
  /** Actual formats of its attachments, colours first (a float format that fell back reads `rgba8 (for
   * rgba16f)`). */
  formats: string[];
  kind: TextureKind;
  samples: number;
}

/** The names of a target's attachments, as passes read and write them: `<target>.color` (`.color0`… with
 * MRT), `.depth`, `.stencil`. */
export function attachmentNames(name: string, description: TargetDescription): string[] {
  const colors = description.colors ?? [];
  const names = colors.length === 1 ? [`${name}.color`] : colors.map((_, i) => `${name}.color${i}`);
  if (description.depth) names.push(`${name}.depth`);
  if (description.depth && formatInfo(description.depth).stencil) names.push(`${name}.stencil`);
  return names;
}

/** The size in pixels a description asks for on a canvas of this size. */
export function resolveSize(
  size: TargetSize | undefined,
  canvasWidth: number,
  canvasHeight: number,
): [number, number] {
  if (size === undefined) return [canvasWidth, canvasHeight];
  if ('canvasFraction' in size) {
    const f = size.canvasFraction;
    if (!(f > 0 && f <= 4)) throw new Error(`render: target size canvasFraction ${f} is not in (0, 4]`);
    return [Math.max(1, Math.round(canvasWidth * f)), Math.max(1, Math.round(canvasHeight * f))];
  }
  const [w, h] = size;
  if (!(Number.isInteger(w) && w >= 1 && Number.isInteger(h) && h >= 1))
    throw new Error(`render: target size ${w}×${h} must be integers ≥ 1`);
  return [w, h];
}

/** Checks a description; returns the problems (empty when sound), each naming the target. */
export function descriptionProblems(name: string, d: TargetDescription): string[] {
  const problems: string[] = [];
  const colors = d.colors ?? [];
  if (colors.length === 0 && !d.depth) problems.push(`render: target "${name}" has neither colour nor depth`);
  for (const f of colors)
    try {
      if (formatInfo(f).depth)
        problems.push(`render: target "${name}": ${f} is a depth format, not a colour`);
    } catch (error) {
      problems.push(`render: target "${name}": ${(error as Error).message}`);
    }
  if (d.depth)
    try {
      if (!formatInfo(d.depth).depth)
        problems.push(`render: target "${name}": depth ${d.depth} is not a depth format`);
    } catch (error) {
      problems.push(`render: target "${name}": ${(error as Error).message}`);
    }
  const samples = d.samples ?? 0;
  if (!Number.isInteger(samples) || samples < 0)
    problems.push(`render: target "${name}": samples ${samples} must be an integer ≥ 0`);
  if (samples > 0 && ((d.kind ?? '2d') !== '2d' || (d.mipLevels ?? 1) !== 1))
    problems.push(`render: target "${name}": a multisampled target is 2D with one mip level`);
  return problems;
}

function sameDescription(a: TargetDescription, b: TargetDescription): boolean {
  return JSON.stringify(normalise(a)) === JSON.stringify(normalise(b));
}

function normalise(
  d: TargetDescription,
): Required<Omit<TargetDescription, 'size'>> & { size: TargetSize | null } {
  return {
    size: d.size ?? null,
    colors: d.colors ?? [],
    depth: d.depth ?? null,
    kind: d.kind ?? '2d',
    layers: d.layers ?? 1,
    mipLevels: d.mipLevels ?? 1,
    samples: d.samples ?? 0,
    filter: d.filter ?? 'linear',
  };
}

/**
 * One allocated target: its textures (renderbuffers when multisampled) and the framebuffers that draw
 * into them, one per (layer or cube face, mip level) asked for. Everything it holds is tracked by the
 * context, so after a context loss the textures come back first and the framebuffers reattach them.
 */
export class RenderTarget {
  readonly name: string;
  readonly description: TargetDescription;
  /** Colour textures in attachment order (empty when multisampled: see `colorBuffers`). */
  readonly colors: Texture[] = [];
  readonly depth: Texture | null = null;
  readonly colorBuffers: Renderbuffer[] = [];
  readonly depthBuffer: Renderbuffer | null = null;
  /** The formats actually allocated (a float format falls back to rgba8 without EXT_color_buffer_float). */
  readonly formats: string[];
  private readonly context: GLContext;
  private readonly framebuffers = new Map<string, Framebuffer>();
  private size: [number, number];

  constructor(
    context: GLContext,
    name: string,
    description: TargetDescription,
    size: [number, number],
    floatRenderable: boolean,
  ) {
    const problems = descriptionProblems(name, description);
    if (problems.length > 0) throw new Error(problems.join('\n'));
    this.context = context;
    this.name = name;
    this.description = description;
    this.size = size;
    const d = normalise(description);
    const [width, height] = size;
    this.formats = [];
    for (const asked of d.colors) {
      const { format, fellBack } = renderableColorFormat(asked, floatRenderable);
      this.formats.push(fellBack ? `${format} (for ${asked})` : format);
      if (d.samples > 0)
        this.colorBuffers.push(
          new Renderbuffer(context, { width, height, format: 'rgba8', samples: d.samples }),
        );
      else
        this.colors.push(
          new Texture(context, {
            width,
            height,
            format,
            filter: d.filter,
            kind: d.kind,
            layers: d.layers,
            levels: d.mipLevels,
          }),
        );
    }
    if (d.depth) {
      this.formats.push(d.depth);
      if (d.samples > 0) {
        if (d.depth !== 'depth24-stencil8')
          throw new Error(`render: target "${name}": a multisampled depth is depth24-stencil8`);
        this.depthBuffer = new Renderbuffer(context, {
          width,
          height,
          format: 'depth24-stencil8',
          samples: d.samples,
        });
      } else
        this.depth = new Texture(context, {
          width,
          height,
          format: d.depth,
          kind: d.kind,
          layers: d.layers,
          levels: d.mipLevels,
        });
    }
  }

  get width(): number {
    return this.size[0];
  }

  get height(): number {
    return this.size[1];
  }

  get samples(): number {
    return this.colorBuffers[0]?.samples ?? this.depthBuffer?.samples ?? 0;
  }

  /** The framebuffer drawing into `layer` (cube face or array layer) at mip `level`, made on first use. */
  framebuffer(layer = 0, level = 0): Framebuffer {
    const key = `${layer}/${level}`;
    let fb = this.framebuffers.get(key);
    if (!fb) {
      const at = (image: Texture | Renderbuffer) =>
        image instanceof Texture ? { texture: image, layer, level } : { renderbuffer: image };
      const depth = this.depth ?? this.depthBuffer;
      fb = new Framebuffer(this.context, {
        attachments: {
          colors: [...this.colors, ...this.colorBuffers].map(at),
          depth: depth ? at(depth) : null,
        },
      });
      this.framebuffers.set(key, fb);
    }
    return fb;
  }

  /** Binds it for drawing (layer and level 0 by default) with the viewport of that level. */
  bind(layer = 0, level = 0): void {
    this.framebuffer(layer, level).bind();
  }

  /** Matches the size asked for; true when it had to reallocate (the contents are then undefined). */
  resize(width: number, height: number): boolean {
    if (width === this.size[0] && height === this.size[1]) return false;
    this.size = [width, height];
    for (const image of [...this.colors, ...this.colorBuffers, this.depth, this.depthBuffer])
      image?.resize(width, height);
    for (const fb of this.framebuffers.values()) fb.attach();
    return true;
  }

  figures(): TargetFigures {
    return {
      name: this.name,
      width: this.width,
      height: this.height,
      formats: [...this.formats],
      kind: this.description.kind ?? '2d',
      samples: this.samples,
    };
  }

  dispose(): void {
    for (const fb of this.framebuffers.values()) fb.dispose();
    for (const image of [...this.colors, ...this.colorBuffers, this.depth, this.depthBuffer])
      image?.dispose();
  }
}

/**
 * The frame's targets, kept from frame to frame: a target asked for again with the same description
 * is reused (resized with the canvas when its size is a fraction of it), one asked for with another
 * description is made anew, and one no pass asked for this frame is freed (its technique was switched off).
 */
export class TargetPool {
  private readonly context: GLContext;
  private readonly targets = new Map<string, RenderTarget>();
  private floatRenderable: boolean | null = null;
  /** Targets made since the pool was created (the reuse test counts them). */
  allocations = 0;

  constructor(context: GLContext) {
    this.context = context;
  }

  /** The target `name` for this frame, allocated or resized as needed. */
  acquire(
    name: string,
    description: TargetDescription,
    canvasWidth: number,
    canvasHeight: number,
  ): RenderTarget {
    const [width, height] = resolveSize(description.size, canvasWidth, canvasHeight);
    const existing = this.targets.get(name);
    if (existing && sameDescription(existing.description, description)) {
      existing.resize(width, height);
      return existing;
    }
    existing?.dispose();
    this.floatRenderable ??= canRenderFloat(this.context);
    const target = new RenderTarget(this.context, name, description, [width, height], this.floatRenderable);
    this.targets.set(name, target);
    this.allocations++;
    return target;
  }

  get(name: string): RenderTarget | undefined {
    return this.targets.get(name);
  }

  /** Frees every target not in `used`. */
  releaseExcept(used: ReadonlySet<string>): void {
    for (const [name, target] of this.targets)
      if (!used.has(name)) {
        target.dispose();
        this.targets.delete(name);
      }
  }

  /** The targets held now, in the order they were first made. */
  all(): RenderTarget[] {
    return [...this.targets.values()];
  }
}
