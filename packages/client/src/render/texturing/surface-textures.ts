import type { Material } from '@nvmc/scene';
import type { GLContext } from '../../gl/context';
import { MipChainTexture } from '../../gl/mip-chain-texture';
import type { Program } from '../../gl/program';
import { Sampler, type SamplerOptions } from '../../gl/sampler';
import { Texture3D } from '../../gl/texture-3d';
import { litTextureUnits } from '../texture-units';
import { detailNoiseSize, detailNoiseTexels } from './detail-noise';
import { type RaceTextureImages, type RaceTextureName, raceTextures, reliefMaps } from './race-textures';
import type { ReliefMode } from './relief-march';

/**
 * How the textures are filtered (book 7.3 Texture Filtering; the settings' `filtering`); `levels` samples
 * as `mipmap` and the shader colours each pixel by its mip level (book Figure 7.9).
 */
/** How the normal maps are used (the settings' `normalMap`, book 7.8.2.1 and 7.8.4). */
export type NormalMapping = 'off' | 'object' | 'tangent';

export type TextureFiltering = 'nearest' | 'linear' | 'mipmap' | 'anisotropic' | 'levels';

/**
 * The samplers of each filtering mode: magnification and minification both nearest or both linear
 * without mip levels, then trilinear (LINEAR_MIPMAP_LINEAR, the book's client 7.0), then trilinear with
 * 16× anisotropy (EXT_texture_filter_anisotropic, where the browser has it). All wrap with REPEAT.
 */
const samplings: Record<TextureFiltering, SamplerOptions> = {
  nearest: { minFilter: 'nearest', magFilter: 'nearest' },
  linear: { minFilter: 'linear', magFilter: 'linear' },
  mipmap: { minFilter: 'linear-mipmap-linear', magFilter: 'linear' },
  anisotropic: { minFilter: 'linear-mipmap-linear', magFilter: 'linear', anisotropy: 16 },
  levels: { minFilter: 'linear-mipmap-linear', magFilter: 'linear' },
};

/** The texture units the lit pass's maps take (0 and 1 hold its light lists). */
const units = {
  albedo: litTextureUnits.albedo,
  normal: litTextureUnits.normal,
  emissive: litTextureUnits.emissive,
} as const;

/** The colour maps the ground's detail noise breaks the tiling of (`detailNoise`, book 7.10). */
const detailNoiseMaps: readonly string[] = ['grass', 'soil'];

/** How bright a lit window is at full night, linear radiance (the façades' night maps scale it). */
const windowGlow = 2.5;

/**
 * Chapter 7's race textures on the GPU, and what the lit pass does with them per item: a material names
 * its maps in `textures` (`baseColor`, `normal`, `emissive`, @nvmc/scene's Material); the item is drawn
 * with them bound, its uvs scaled to the colour map's tile, or untextured when it names none.
 */
export class SurfaceTextures {
  private readonly textures = new Map<RaceTextureName, MipChainTexture>();
  private readonly samplers = new Map<TextureFiltering, Sampler>();
  private readonly context: GLContext;
  /** The ground's 3D detail noise (book 7.10), r8 with its mip levels (the samplers filter through them). */
  private readonly detailNoise: Texture3D;
  /** A draw's uniform vectors, filled in place (bindMaterial runs on every draw). */
  private readonly albedoSize = new Float32Array(2);
  private readonly emissiveStrength = new Float32Array(3);

  constructor(context: GLContext, images: RaceTextureImages) {
    this.context = context;
    this.detailNoise = new Texture3D(context, {
      width: detailNoiseSize,
      height: detailNoiseSize,
      depth: detailNoiseSize,
      format: 'r8',
      data: detailNoiseTexels(),
    });
    this.makeNoiseLevels();
    // After a context loss the texture comes back with level 0 only (tracked after it: it restores first).
    context.track({ restore: () => this.makeNoiseLevels() });
    for (const name of Object.keys(raceTextures) as RaceTextureName[])
      this.textures.set(
        name,
        new MipChainTexture(context, images[name], raceTextures[name].colorSpace, name),
      );
  }

  /**
   * Binds the filtering mode's sampler to the three map units and points the program's samplers at them;
   * `viewRotation` (the camera's) turns object-space normal maps into view space.
   */
  beginFrame(program: Program, filtering: TextureFiltering, viewRotation: Float32Array): void {
    let sampler = this.samplers.get(filtering);
    if (!sampler) {
      sampler = new Sampler(this.context, samplings[filtering]);
      this.samplers.set(filtering, sampler);
    }
    for (const unit of Object.values(units)) sampler.bind(unit);
    program.setInt('uAlbedoMap', units.albedo);
    program.setInt('uNormalMap', units.normal);
    program.setInt('uEmissiveMap', units.emissive);
    program.setMat3('uViewRotation', viewRotation);
  }

  /**
   * True when the material's colour map is the ground's (grass, soil): drawn with the DETAIL_NOISE
   * variant, whose 3D noise breaks the tile's repeats.
   */
  takesDetailNoise(material: Material): boolean {
    return detailNoiseMaps.includes(material.textures.baseColor ?? '');
  }

  /**
   * The DETAIL_NOISE variant's 3D noise, on the emissive map's unit: the ground has no emissive map, so
   * that sampler reads the albedo's unit instead (two sampler types must never share a unit).
   */
  bindDetailNoise(program: Program): void {
    this.detailNoise.bind(units.emissive);
    program.setInt('uEmissiveMap', units.albedo);
    program.setInt('uDetailNoise', units.emissive);
  }

  private makeNoiseLevels(): void {
    const gl = this.context.gl;
    this.detailNoise.bind(0);
    gl.texParameteri(gl.TEXTURE_3D, gl.TEXTURE_MIN_FILTER, gl.LINEAR_MIPMAP_LINEAR);
    for (const wrap of [gl.TEXTURE_WRAP_S, gl.TEXTURE_WRAP_T, gl.TEXTURE_WRAP_R])
      gl.texParameteri(gl.TEXTURE_3D, wrap, gl.REPEAT);
    gl.generateMipmap(gl.TEXTURE_3D);
  }

  /** Gives the map units back to their textures' own parameters (other passes use those units too). */
  endFrame(): void {
    const sampler = this.samplers.values().next().value;
    if (sampler) for (const unit of Object.values(units)) sampler.unbind(unit);
  }

  /**
   * Sets the program up for one material: its maps bound, the uv scale of its colour map, the night
   * maps' strength (`night` from 0 by day to 1 at night), its normal map as `normalMap` says (book 7.8:
   * none; object space, the book's street only; tangent space), and with `relief` on (chapter 9, relief
   * mapping) its relief map, if it names one, in the normal map's place: the shader marches its height
   * (alpha) and shades with its normals, so depth and shading agree; the ground's detail noise when the
   * program is the DETAIL_NOISE variant. False (and uTextured off) when it has no colour map.
   */
  bindMaterial(
    program: Program,
    material: Material,
    night: number,
    normalMap: NormalMapping,
    relief: ReliefMode | 'off' = 'off',
    /** Chapter 10's exercise: the normal map's alpha (the baked AO) darkens the ambient light. */
    occlusionMap = false,
    /** Chapter 7's 3D detail noise (book 7.10), for the DETAIL_NOISE variant. */
    detailNoise = false,
  ): boolean {
    const albedo = this.texture(material, 'baseColor');
    program.setInt('uTextured', albedo !== null ? 1 : 0);
    if (!albedo) return false;
    albedo.texture.bindForSampling(units.albedo);
    program.setVec2('uUvScale', raceTextures[albedo.name].uvScale);
    this.albedoSize[0] = albedo.texture.width;
    this.albedoSize[1] = albedo.texture.height;
    program.setVec2('uAlbedoSize', this.albedoSize);
    const mapped = this.texture(material, 'normal');
    // The book's object-space map is the street's (7.8.3); the façades have theirs in tangent space only.
    const objectSpace = normalMap === 'object' && mapped?.name === 'asphalt.normal';
    const reliefMap = relief !== 'off' ? this.texture(material, 'relief') : null;
    const normal = reliefMap ?? (normalMap === 'tangent' || objectSpace ? mapped : null);
    program.setInt('uHasNormalMap', normal !== null ? 1 : 0);
    // Only the relief variants of the shader declare it.
    if (relief !== 'off') program.setInt('uHasRelief', reliefMap !== null ? 1 : 0);
    if (reliefMap) {
      const size = reliefMaps[reliefMap.name as keyof typeof reliefMaps];
      if (!size)
        throw new Error(
          `render: material "${material.name}" names relief texture "${reliefMap.name}", which is not a relief map (${Object.keys(reliefMaps).join(', ')})`,
        );
      program.setFloat('uReliefDepth', size.depth);
      program.setVec2('uReliefTile', size.tile);
    }
    program.setInt('uObjectSpaceNormals', objectSpace && !reliefMap ? 1 : 0);
    // Chapter 10's exercise: the AO baked into the street's normal map alpha (the façades' alpha is
    // chapter 9's relief height, not an occlusion).
    const occluded = occlusionMap && mapped?.name === 'asphalt.normal' ? mapped : null;
    program.setInt('uHasOcclusionMap', occluded !== null ? 1 : 0);
    const onNormalUnit = normal ?? occluded;
    if (onNormalUnit) onNormalUnit.texture.bindForSampling(units.normal);
    else albedo.texture.bindForSampling(units.normal);
    const emissive = this.texture(material, 'emissive');
    program.setInt('uHasEmissiveMap', emissive !== null ? 1 : 0);
    if (emissive) emissive.texture.bindForSampling(units.emissive);
    else albedo.texture.bindForSampling(units.emissive);
    if (detailNoise) this.bindDetailNoise(program);
    this.emissiveStrength.fill(windowGlow * night);
    program.setVec3('uEmissiveStrength', this.emissiveStrength);
    return true;
  }

  private texture(
    material: Material,
    role: string,
  ): { name: RaceTextureName; texture: MipChainTexture } | null {
    const name = material.textures[role];
    if (name === undefined) return null;
    const texture = this.textures.get(name as RaceTextureName);
    if (!texture)
      throw new Error(
        `render: material "${material.name}" names ${role} texture "${name}", which is not one of ${[...this.textures.keys()].join(', ')}`,
      );
    return { name: name as RaceTextureName, texture };
  }
}
