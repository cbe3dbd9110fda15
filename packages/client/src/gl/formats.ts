/**
 * The texel formats a render target or a texture can have, and what GL calls them. Colour formats
 * beyond rgba8 hold what later chapters render off-screen: half floats for the scene's colour before
 * tone mapping, one float for a depth-like value (shadow maps, §8.2 "Shadow Mapping", without §8.3.1's
 * RGBA packing), two
 * half floats for a velocity buffer (motion blur, chapter 10 "Advanced Techniques").
 */
export type ColorFormat = 'rgba8' | 'r8' | 'rg8' | 'rgba16f' | 'rg16f' | 'r16f' | 'rgba32f' | 'r32f';
export type DepthFormat = 'depth24' | 'depth32f' | 'depth24-stencil8';
export type TextureFormat = ColorFormat | DepthFormat;

export interface FormatInfo {
  /** GL enum names: internal format, format, type. */
  internal: keyof WebGL2RenderingContext;
  format: keyof WebGL2RenderingContext;
  type: keyof WebGL2RenderingContext;
  /** Bytes per texel (for the inspector's list and memory figures). */
  bytes: number;
  /** Can be sampled with LINEAR filtering (float32 and depth cannot). */
  filterable: boolean;
  /** Rendering into it needs EXT_color_buffer_float (every float and half-float format). */
  float: boolean;
  depth: boolean;
  stencil: boolean;
}

export const formats: Record<TextureFormat, FormatInfo> = {
  rgba8: {
    internal: 'RGBA8',
    format: 'RGBA',
    type: 'UNSIGNED_BYTE',
    bytes: 4,
    filterable: true,
    float: false,
    depth: false,
    stencil: false,
  },
  r8: {
    internal: 'R8',
    format: 'RED',
    type: 'UNSIGNED_BYTE',
    bytes: 1,
    filterable: true,
    float: false,
    depth: false,
    stencil: false,
  },
  rg8: {
    internal: 'RG8',
    format: 'RG',
    type: 'UNSIGNED_BYTE',
    bytes: 2,
    filterable: true,
    float: false,
    depth: false,
    stencil: false,
  },
  rgba16f: {
    internal: 'RGBA16F',
    format: 'RGBA',
    type: 'HALF_FLOAT',
    bytes: 8,
    filterable: true,
    float: true,
    depth: false,
    stencil: false,
  },
  rg16f: {
    internal: 'RG16F',
    format: 'RG',
    type: 'HALF_FLOAT',
    bytes: 4,
    filterable: true,
    float: true,
    depth: false,
    stencil: false,
  },
  r16f: {
    internal: 'R16F',
    format: 'RED',
    type: 'HALF_FLOAT',
    bytes: 2,
    filterable: true,
    float: true,
    depth: false,
    stencil: false,
  },
  rgba32f: {
    internal: 'RGBA32F',
    format: 'RGBA',
    type: 'FLOAT',
    bytes: 16,
    filterable: false,
    float: true,
    depth: false,
    stencil: false,
  },
  r32f: {
    internal: 'R32F',
    format: 'RED',
    type: 'FLOAT',
    bytes: 4,
    filterable: false,
    float: true,
    depth: false,
    stencil: false,
  },
  depth24: {
    internal: 'DEPTH_COMPONENT24',
    format: 'DEPTH_COMPONENT',
    type: 'UNSIGNED_INT',
    bytes: 4,
    filterable: false,
    float: false,
    depth: true,
    stencil: false,
  },
  depth32f: {
    internal: 'DEPTH_COMPONENT32F',
    format: 'DEPTH_COMPONENT',
    type: 'FLOAT',
    bytes: 4,
    filterable: false,
    float: false,
    depth: true,
    stencil: false,
  },
  'depth24-stencil8': {
    internal: 'DEPTH24_STENCIL8',
    format: 'DEPTH_STENCIL',
    type: 'UNSIGNED_INT_24_8',
    bytes: 4,
    filterable: false,
    float: false,
    depth: true,
    stencil: true,
  },
};

export const colorFormats = Object.keys(formats).filter(
  (f) => !formats[f as TextureFormat].depth,
) as ColorFormat[];
export const depthFormats = Object.keys(formats).filter(
  (f) => formats[f as TextureFormat].depth,
) as DepthFormat[];

export function formatInfo(format: TextureFormat): FormatInfo {
  const info = formats[format];
  if (!info)
    throw new Error(`gl: unknown texture format "${format}" (formats: ${Object.keys(formats).join(', ')})`);
  return info;
}

/** The GL enum of one of a format's names. */
export function glEnum(gl: WebGL2RenderingContext, name: keyof WebGL2RenderingContext): number {
  return gl[name] as number;
}

/**
 * Whether this context can render into float and half-float colour targets (EXT_color_buffer_float:
 * WebGL2 can sample them without it, but not draw into them). Asked once per context: enabling the
 * extension is what makes the formats renderable.
 */
export function canRenderFloat(context: { extension(name: string): unknown }): boolean {
  return context.extension('EXT_color_buffer_float') !== null;
}

/**
 * The format a render target really gets: the one asked for, or rgba8 when it is a float format the
 * context cannot render into. The fallback loses range and precision (HDR values clip at 1), so the
 * caller reports it — the inspector lists a target's actual format next to the one it asked for.
 */
export function renderableColorFormat(
  format: ColorFormat,
  floatRenderable: boolean,
): { format: ColorFormat; fellBack: boolean } {
  if (formatInfo(format).float && !floatRenderable) return { format: 'rgba8', fellBack: true };
  return { format, fellBack: false };
}
