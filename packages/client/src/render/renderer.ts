import type { GLContext } from '../gl/context';
import type { DrawCounters } from '../gl/gl-state';
import type { ClearValue, Frame, FrameSetup, Pass } from './frame';
import { canvasTarget, type Declarations, declare, lastWriterOf } from './frame-graph';
import { type RenderTarget, type TargetDescription, type TargetFigures, TargetPool } from './frame-resources';
import { FullScreenTriangle } from './full-screen-triangle';
import { ProgramCache } from './program-cache';
import type { SceneCuller } from './scene-culler';
import { type ViewDefinition, type ViewFigures, ViewSet } from './views';

/**
 * The frame's picture before it reaches the page: the scene's colour, depth and stencil at the canvas's
 * size. Every pass that draws the scene draws here, so later passes can sample the scene's depth and the
 * inspector shows the real buffers; the renderer copies its colour onto the canvas after the last pass
 * that draws it. rgba8: chapter 6's lit scene is drawn into its own half-float `scene` target and tone
 * mapped into this one (render/passes/lit-pass.ts, tone-map-pass.ts).
 */
export const screenTarget: TargetDescription = {
  colors: ['rgba8'],
  depth: 'depth24-stencil8',
  filter: 'nearest',
};

/** What one frame is drawn from (the app builds it each frame from the settings). */
export interface FrameInput extends Omit<FrameSetup, 'viewNames' | 'lights' | 'player' | 'effects'> {
  /** The frame's lights (chapter 6); none when the frame is not lit. */
  lights?: FrameSetup['lights'];
  /** The player's speed and camera (chapter 9's speedometer); none without a race. */
  player?: FrameSetup['player'];
  /** The race's state for the particles (chapter 10); none without them. */
  effects?: FrameSetup['effects'];
  /** The views this frame may draw, each culled once if a pass asks for it. */
  views: readonly ViewDefinition[];
  /** The scene's items and their BVH; null when the frame draws no scene (chapter 2). */
  culler: SceneCuller | null;
}

/** What the renderer did in the last frame. */
export interface FrameFigures extends DrawCounters {
  /** Draw calls of the learner's tools (the inspector), not counted in `drawCalls`. */
  toolDrawCalls: number;
  targets: TargetFigures[];
  views: ViewFigures[];
  /** The program variants compiled so far. */
  programs: string[];
}

/**
 * Draws a frame as the book's rendering loop does (ARCHITECTURE.md, "The renderer"): every pass
 * declares what it creates, reads and writes and which views it draws; the renderer checks the order
 * (a read before any write is an error naming both passes), allocates and resizes the targets, culls
 * each view once, clears each attachment as its first writer asks, runs the passes in order, and
 * presents the `screen` target on the canvas after the last pass drawing it.
 */
export class Renderer {
  readonly programs: ProgramCache;
  readonly pool: TargetPool;
  readonly lastFrame: FrameFigures = {
    drawCalls: 0,
    triangles: 0,
    toolDrawCalls: 0,
    targets: [],
    views: [],
    programs: [],
  };
  /** What the passes of the last frame declared (the `frameGraph` setting prints it). */
  lastDeclarations: Declarations | null = null;
  private readonly context: GLContext;
  private readonly views: ViewSet;
  private readonly fullScreen: FullScreenTriangle;
  private readonly imports = new Map<string, TargetDescription>([['screen', screenTarget]]);

  constructor(context: GLContext) {
    this.context = context;
    this.programs = new ProgramCache(context);
    this.pool = new TargetPool(context);
    this.views = new ViewSet(context);
    this.fullScreen = new FullScreenTriangle(context);
  }

  /** Draws one frame with these passes; does nothing while the context is lost. Throws on an unsound
   * order. */
  render(input: FrameInput, passes: readonly Pass[]): void {
    if (this.context.isLost) return;
    const { state } = this.context;
    const setup: FrameSetup = {
      width: input.width,
      height: input.height,
      settings: input.settings,
      clearColor: input.clearColor,
      viewNames: input.views.map((v) => v.name),
      lights: input.lights ?? null,
      focusDistance: input.focusDistance,
      jitter: input.jitter,
      split: input.split ?? null,
      player: input.player ?? null,
      effects: input.effects ?? null,
    };
    state.resetCounters();
    this.views.begin(input.culler, input.views);

    // SETUP: every pass declares its targets and views; the order is checked before anything is drawn.
    const { declarations: d, resources, problems } = declare(passes, setup, this.imports, setup.viewNames);
    if (problems.length > 0) throw new Error(problems.join('\n'));
    this.lastDeclarations = d;

    // TARGETS: allocated (or reused, resized with the canvas); those no pass uses this frame are freed.
    const used = new Set<string>();
    for (const [name, { description }] of d.targets) {
      const refs = d.refs.get(name);
      if (!refs && name !== 'screen') continue;
      const target = this.pool.acquire(name, description, input.width, input.height);
      used.add(name);
      for (const ref of refs ?? []) ref.resolve(target);
    }
    for (const ref of d.refs.get(canvasTarget) ?? []) ref.resolve(null);
    this.pool.releaseExcept(used);

    // VIEWS: each culled once, into its own batches.
    for (const [name, refs] of d.views) {
      const view = this.views.get(name);
      for (const ref of refs) ref.resolve(view);
    }

    // Clears, as the first writer of each attachment declares them.
    const clears = passes.map(() => new Map<string, { attachment: string; value: ClearValue }[]>());
    const firstWrite = new Set<string>();
    for (const a of d.accesses) {
      if (a.kind !== 'write' || firstWrite.has(a.attachment)) continue;
      firstWrite.add(a.attachment);
      if (a.clear === undefined) continue;
      const target = a.attachment.slice(0, a.attachment.lastIndexOf('.'));
      const list = clears[a.pass].get(target) ?? [];
      list.push({ attachment: a.attachment, value: a.clear });
      clears[a.pass].set(target, list);
    }

    // RUN THE PASSES, the screen presented on the canvas after the last one drawing it.
    const frame: Frame = {
      ...setup,
      context: this.context,
      programs: this.programs,
      fullScreen: this.fullScreen,
    };
    const lastScreen = lastWriterOf(d, 'screen');
    let toolDrawCalls = 0;
    let toolTriangles = 0;
    passes.forEach((pass, i) => {
      for (const [name, list] of clears[i]) this.clear(this.pool.get(name)!, list);
      const output = d.writesByPass[i][0];
      if (output === canvasTarget) {
        state.bindFramebuffer(null);
        state.setViewport({ x: 0, y: 0, width: input.width, height: input.height });
      } else if (output) {
        const target = this.pool.get(output)!;
        target.bind();
        // An MRT target (the lit scene with its normal and velocity buffers, chapter 10) is drawn only
        // into the colours the pass declares: the sky's shader writes no normal, and an output a shader
        // does not write is undefined in WebGL2.
        if ((target.description.colors?.length ?? 0) > 1)
          this.drawInto(target, (k) =>
            d.accesses.some(
              (a) => a.pass === i && a.kind === 'write' && a.attachment === `${output}.color${k}`,
            ),
          );
      }
      const before = { ...state.counters };
      pass.execute(frame, resources[i]);
      if (pass.tool) {
        toolDrawCalls += state.counters.drawCalls - before.drawCalls;
        toolTriangles += state.counters.triangles - before.triangles;
      }
      if (i === lastScreen) this.present(input.width, input.height);
    });
    state.bindVertexArray(null);
    Object.assign(this.lastFrame, {
      drawCalls: state.counters.drawCalls - toolDrawCalls,
      triangles: state.counters.triangles - toolTriangles,
      toolDrawCalls,
      targets: this.pool.all().map((t) => t.figures()),
      views: this.views.figures(),
      programs: this.programs.compiled(),
    });
  }

  /** The screen's colour copied texel for texel onto the canvas (a blit: no program, no draw call). */
  private present(width: number, height: number): void {
    const screen = this.pool.get('screen')!;
    this.context.state.blitToCanvas(screen.framebuffer().framebuffer, width, height);
  }

  /** Enables the colour attachments `writes` picks on the bound MRT target, the others NONE. */
  private drawInto(target: RenderTarget, writes: (index: number) => boolean): void {
    const gl = this.context.gl;
    const count = target.description.colors?.length ?? 0;
    gl.drawBuffers(Array.from({ length: count }, (_, k) => (writes(k) ? gl.COLOR_ATTACHMENT0 + k : gl.NONE)));
  }

  private clear(target: RenderTarget, list: { attachment: string; value: ClearValue }[]): void {
    const { gl, state } = this.context;
    target.bind();
    if ((target.description.colors?.length ?? 0) > 1) this.drawInto(target, () => true);
    state.prepareClear();
    let bits = 0;
    for (const { attachment, value } of list) {
      const kind = attachment.slice(target.name.length + 1);
      const v = typeof value === 'number' ? [value] : value;
      if (kind === 'color') {
        state.setClearColor(v[0], v[1], v[2], v[3] ?? 1);
        bits |= gl.COLOR_BUFFER_BIT;
      } else if (kind.startsWith('color')) {
        gl.clearBufferfv(gl.COLOR, Number(kind.slice(5)), [v[0], v[1] ?? 0, v[2] ?? 0, v[3] ?? 1]);
      } else if (kind === 'depth') {
        gl.clearDepth(v[0]);
        bits |= gl.DEPTH_BUFFER_BIT;
      } else if (kind === 'stencil') {
        gl.clearStencil(v[0]);
        bits |= gl.STENCIL_BUFFER_BIT;
      }
    }
    if (bits !== 0) gl.clear(bits);
  }
}
