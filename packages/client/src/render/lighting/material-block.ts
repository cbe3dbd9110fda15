import type { GLContext } from '../../gl/context';
import { UniformBuffer } from '../../gl/uniform-buffer';

/**
 * A material's constants for the lit shaders (book chapter 6: the reflection models' parameters — base
 * colour, roughness, metalness, specular — plus emission, opacity and chapter 7's reflectance). The book
 * sends them as separate uniforms before each draw; WebGL2's way of the same thing is a uniform block
 * (`uniform Material { … }` in lit.vert.glsl and lit.frag.glsl): each drawn item's values sit in their
 * own slot of one buffer, written when they change, and a draw binds its slot with one call instead of
 * setting four to seven uniforms.
 *
 * The floats of one slot, at their std140 offsets (a vec3 takes 16 bytes' alignment and 12 of size, so
 * the float after it shares its last four bytes): the block in the shaders must declare the same order.
 */
export const materialLayout = {
  baseColor: 0,
  opacity: 3,
  emission: 4,
  roughness: 7,
  metalness: 8,
  specular: 9,
  reflectance: 10,
} as const;

/** Floats of one slot's data (three vec4s; the last float is padding). */
export const materialFloats = 12;

/** The block's name in the lit shaders, and the binding point its buffer is bound to. */
export const materialBlockName = 'Material';
export const materialBlockBinding = 1;

/** The values of one material as the lit pass draws it, before they are packed. */
export interface MaterialValues {
  baseColor: ArrayLike<number>;
  opacity: number;
  emission: ArrayLike<number>;
  roughness: number;
  metalness: number;
  specular: number;
  reflectance: number;
}

/** Writes `values` into `out` from float `at` on, each field at its std140 offset (materialLayout). */
export function packMaterial(out: Float32Array, at: number, values: MaterialValues): void {
  // The offsets of materialLayout, written out (the layout object itself is for the tests).
  out[at] = values.baseColor[0];
  out[at + 1] = values.baseColor[1];
  out[at + 2] = values.baseColor[2];
  out[at + 3] = values.opacity;
  out[at + 4] = values.emission[0];
  out[at + 5] = values.emission[1];
  out[at + 6] = values.emission[2];
  out[at + 7] = values.roughness;
  out[at + 8] = values.metalness;
  out[at + 9] = values.specular;
  out[at + 10] = values.reflectance;
  out[at + 11] = 0;
}

/**
 * The buffer of the material slots: one per drawn thing (`key`, the lit pass's draw item), kept from
 * frame to frame, so a frame whose materials did not change uploads nothing and each draw costs one
 * `bindBufferRange` (none when the slot is already bound). Keeps its floats on the CPU: after a context
 * loss it uploads them again.
 */
export class MaterialBlock {
  /** Floats from one slot's start to the next (the offset alignment GL asks of a bound range). */
  private readonly stride: number;
  private readonly buffer: UniformBuffer;
  private slots = new WeakMap<object, number>();
  private used = 0;
  /** The slot bound to the binding point, -1 when unknown. */
  private bound = -1;
  /** Scratch for the values of the draw at hand. */
  private readonly packed = new Float32Array(materialFloats);

  /** `slots`: how many items it holds before it starts over (a new race's items take the old ones' place). */
  constructor(context: GLContext, slots = 1024) {
    const gl = context.gl;
    const alignment = Math.max(4, gl.getParameter(gl.UNIFORM_BUFFER_OFFSET_ALIGNMENT) as number);
    this.stride = Math.ceil((materialFloats * 4) / alignment) * (alignment / 4);
    // A new buffer after a context loss has nothing bound.
    this.buffer = new UniformBuffer(context, this.stride * slots, () => {
      this.bound = -1;
    });
  }

  /** Slots in use (the tests). */
  get slotCount(): number {
    return this.used;
  }

  /** Floats between slots (the tests). */
  get slotStride(): number {
    return this.stride;
  }

  /** Binds `key`'s slot holding `values` to the block's binding point, uploading them if they changed. */
  use(key: object, values: MaterialValues): void {
    const packed = this.packed;
    packMaterial(packed, 0, values);
    let slot = this.slots.get(key);
    if (slot === undefined) {
      if (this.used * this.stride === this.buffer.floats.length) this.startOver();
      slot = this.used++;
      this.slots.set(key, slot);
      this.write(slot);
    } else if (!this.holds(slot)) this.write(slot);
    if (this.bound === slot) return;
    this.buffer.bindRange(materialBlockBinding, slot * this.stride, materialFloats);
    this.bound = slot;
  }

  /** True when the slot already holds the packed values. */
  private holds(slot: number): boolean {
    const at = slot * this.stride;
    const floats = this.buffer.floats;
    for (let i = 0; i < materialFloats; i++) if (floats[at + i] !== this.packed[i]) return false;
    return true;
  }

  private write(slot: number): void {
    const at = slot * this.stride;
    this.buffer.floats.set(this.packed, at);
    this.buffer.upload(at, materialFloats);
  }

  private startOver(): void {
    this.slots = new WeakMap();
    this.used = 0;
    this.bound = -1;
  }
}
