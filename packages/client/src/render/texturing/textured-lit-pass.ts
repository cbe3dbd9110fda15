import type { GLContext } from '../../gl/context';
import type { Pass } from '../frame';
import { LitPass } from '../passes/lit-pass';
import litFragmentShader from '../shaders/lit.frag.glsl?raw';
import litVertexShader from '../shaders/lit.vert.glsl?raw';
import surfaceHooks from '../shaders/texturing.frag.glsl?raw';
import vertexHooks from '../shaders/texturing.vert.glsl?raw';
import { loadRaceTextureImages } from './race-textures';
import { SurfaceTextures } from './surface-textures';

// The app swaps the race's items for their textured ones from the same chunk: it loads before the pass's
// textures, so the textured items are in place before the pass draws.
export { texturedRaceItems } from './textured-race-items';

/**
 * `source` with `hooks` pasted in before `before`: the texturing hooks replace the lit shaders' empty ones
 * (their `#ifndef TEXTURED` defaults) and come after the lit shaders' own declarations.
 */
function withHooks(source: string, before: string, hooks: string): string {
  if (!source.includes(before))
    throw new Error(`render: textured lit pass: the lit shader has no "${before}"`);
  return source.replace(before, `${hooks}\n${before}`);
}

/**
 * The maker of chapter 7's textured lit pass (book 7.5, client 7.0): chapter 6's lit pass with the
 * texturing hooks and the race's textures. Their files are fetched and decoded before the pass exists,
 * so no frame draws with a texture still missing (the book clients' loading barrier).
 */
export async function texturedLitPass(): Promise<(context: GLContext) => Pass> {
  const images = await loadRaceTextureImages();
  return (context) =>
    new LitPass(context, {
      textures: new SurfaceTextures(context, images),
      vertex: withHooks(litVertexShader, 'void main()', vertexHooks),
      fragment: withHooks(litFragmentShader, 'layout(location = 0) out vec4 oColor;', surfaceHooks),
    });
}
