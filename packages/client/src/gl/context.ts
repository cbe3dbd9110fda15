import { GLState } from './gl-state';

/** Something that lives on the GPU and can rebuild itself from what it keeps on the CPU. */
export interface Restorable {
  /** Recreates the GL objects on the (new) context after a context loss. */
  restore(): void;
}

/** Thrown when the browser gives no WebGL2 context; the client shows it in the error overlay. */
export class NoWebGL2Error extends Error {
  constructor() {
    super('gl: this browser gives no WebGL2 context (WebGL2 disabled or unsupported)');
    this.name = 'NoWebGL2Error';
  }
}

export interface GLContextOptions {
  antialias?: boolean;
  /** Keep the drawing buffer after presenting, so screenshots and readPixels see the last frame. */
  preserveDrawingBuffer?: boolean;
  /** A stencil buffer on the canvas (the cockpit mask of book client 5.0 needs one). */
  stencil?: boolean;
}

/**
 * The WebGL2 context of one canvas, its state cache and the GPU objects made on it. On context
 * loss it stops the owner drawing; on restore it forgets the state cache and rebuilds every object.
 */
export class GLContext {
  readonly canvas: HTMLCanvasElement;
  readonly gl: WebGL2RenderingContext;
  readonly state: GLState;
  private resources = new Set<Restorable>();
  private extensions = new Set<string>();
  private restoredListeners: (() => void)[] = [];
  private lost = false;

  constructor(
    canvas: HTMLCanvasElement,
    { antialias = false, preserveDrawingBuffer = true, stencil = true }: GLContextOptions = {},
  ) {
    const gl = canvas.getContext('webgl2', { antialias, preserveDrawingBuffer, stencil });
    if (!gl) throw new NoWebGL2Error();
    this.canvas = canvas;
    this.gl = gl;
    this.state = new GLState(gl);
    canvas.addEventListener('webglcontextlost', (event) => {
      // preventDefault tells the browser we will handle the restore.
      event.preventDefault();
      this.lost = true;
    });
    canvas.addEventListener('webglcontextrestored', () => {
      this.state.forget();
      // Extensions belong to the context: enable them again before anything that needs them is rebuilt.
      for (const name of this.extensions) gl.getExtension(name);
      // In creation order: buffers before the vertex arrays and textures before the framebuffers using them.
      for (const resource of this.resources) resource.restore();
      this.lost = false;
      for (const listener of this.restoredListeners) listener();
    });
  }

  /**
   * Enables a WebGL extension (null when the browser has none), and enables it again on the restored
   * context before the GPU objects are rebuilt (float render targets need EXT_color_buffer_float).
   */
  extension(name: string): unknown {
    const found = this.gl.getExtension(name);
    if (found) this.extensions.add(name);
    return found;
  }

  /** True between a context loss and its restore: nothing may be drawn. */
  get isLost(): boolean {
    return this.lost;
  }

  /** Calls `listener` after every restore, once the GPU objects are rebuilt (the owner redraws). */
  onRestored(listener: () => void): void {
    this.restoredListeners.push(listener);
  }

  /** Registers a GPU object to rebuild after context loss. */
  track<T extends Restorable>(resource: T): T {
    this.resources.add(resource);
    return resource;
  }

  /** Stops tracking a deleted GPU object. */
  untrack(resource: Restorable): void {
    this.resources.delete(resource);
  }
}
