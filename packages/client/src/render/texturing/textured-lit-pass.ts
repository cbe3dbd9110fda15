import type { GLContext } from '../../gl/context';
import type { Pass } from '../frame';
import { LitPass } from '../passes/lit-pass';
import surfaceHooks from '../shaders/texturing.frag.glsl?raw';
import vertexHooks from '../shaders/texturing.vert.glsl?raw';
import { loadRaceTextureImages } from './race-textures';
import { SurfaceTextures } from './surface-textures';

/**
 * The maker of chapter 7's textured lit pass (book 7.4, client 7.0): chapter 6's lit pass with the
 * texturing hooks and the race's textures. Their files are fetched and decoded before the pass exists,
 * so no frame draws with a texture still missing (the book clients' loading barrier).
 */
export async function texturedLitPass(): Promise<(context: GLContext) => Pass> {
  const images = await loadRaceTextureImages();
  return (context) =>
    new LitPass(context, {
      textures: new SurfaceTextures(context, images),
      hooks: { vertex: vertexHooks, surface: surfaceHooks },
    });
}
