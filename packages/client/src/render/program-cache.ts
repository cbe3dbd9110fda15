import type { GLContext } from '../gl/context';
import { Program } from '../gl/program';
import { composeShader, type ShaderDefines, shaderChunks, variantKey } from './shader-library';

/** A program as a pass asks for it: sources (GLSL ES 3.00, with `#include <chunk>`s) and the variant's
 * defines. */
export interface ProgramSpec {
  name: string;
  vertex: string;
  fragment: string;
  defines?: ShaderDefines;
  /** Vertex outputs transform feedback captures (gl/program.ts), none for a program that draws. */
  transformFeedback?: readonly string[];
  /**
   * Chunks beside the library's that only a few lazily loaded passes include (cube-face-draw.ts's),
   * so that their GLSL stays in those passes' files and out of the start bundle.
   */
  chunks?: Readonly<Record<string, string>>;
}

/**
 * Every program of the client, compiled on first use and kept by variant (name plus defines): a
 * technique switched on in the settings compiles its variant the first frame it is drawn, and
 * `?chapter=2` compiles only the triangle's program. Programs restore themselves after a context loss.
 */
export class ProgramCache {
  private readonly context: GLContext;
  private readonly chunks: Readonly<Record<string, string>>;
  private readonly programs = new Map<string, Program>();

  constructor(context: GLContext, chunks: Readonly<Record<string, string>> = shaderChunks) {
    this.context = context;
    this.chunks = chunks;
  }

  /** The program of this variant, compiled now if it is the first time it is asked for. */
  get(spec: ProgramSpec): Program {
    const key = variantKey(spec.name, spec.defines);
    let program = this.programs.get(key);
    if (!program) {
      const chunks = spec.chunks ? { ...this.chunks, ...spec.chunks } : this.chunks;
      program = new Program(this.context, {
        name: key,
        vertex: composeShader(`${spec.name} (vertex)`, spec.vertex, spec.defines, chunks),
        fragment: composeShader(`${spec.name} (fragment)`, spec.fragment, spec.defines, chunks),
        transformFeedback: spec.transformFeedback,
      });
      this.programs.set(key, program);
    }
    return program;
  }

  /** The variants compiled so far, in the order they were first asked for. */
  compiled(): string[] {
    return [...this.programs.keys()];
  }
}
