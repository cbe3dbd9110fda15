import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { Document, WebIO } from '@gltf-transform/core';
import { KHRLightsPunctual, KHRMaterialsEmissiveStrength } from '@gltf-transform/extensions';
import { afterAll, describe, expect, it } from 'vitest';
import { run as render } from '../src/commands/render';
import { UsageError } from '../src/usage-error';
import { captureOutput } from './helpers/capture-output';

const work = mkdtempSync(join(tmpdir(), 'nvmc-render-gltf-'));
const output = captureOutput();
afterAll(() => rmSync(work, { recursive: true, force: true }));

/** A quad of side `size` at height y, facing +y (its triangles counter-clockwise seen from above). */
function horizontalQuad(document: Document, name: string, y: number, size: number) {
  const h = size / 2;
  const positions = new Float32Array([-h, y, -h, -h, y, h, h, y, h, h, y, -h]);
  const buffer = document.getRoot().listBuffers()[0];
  return document
    .createPrimitive()
    .setAttribute(
      'POSITION',
      document.createAccessor(`${name}.position`, buffer).setType('VEC3').setArray(positions),
    )
    .setIndices(
      document
        .createAccessor(`${name}.index`, buffer)
        .setType('SCALAR')
        .setArray(new Uint32Array([0, 1, 2, 0, 2, 3])),
    );
}

const albedo = 0.5;
const lampIntensity = 8;
const lampHeight = 2;
const emission = 3;

/**
 * A 2 m grey plane at y = 0 under a point light 2 m above its centre; a black emissive quad (strength
 * 3) 3 m below it facing up, which the plane hides from the light; a camera "top" 1 m above the plane
 * looking down with a narrow field of view, and a camera "quad" looking down at the quad.
 */
async function writeScene(
  file: string,
  {
    cameras = true,
    quad = true,
    spot = null,
  }: { cameras?: boolean; quad?: boolean; spot?: 'down' | 'up' | null } = {},
) {
  const document = new Document();
  document.createBuffer();
  const lights = document.createExtension(KHRLightsPunctual);
  const strength = document.createExtension(KHRMaterialsEmissiveStrength);
  const grey = document
    .createMaterial('grey')
    .setBaseColorFactor([albedo, albedo, albedo, 1])
    .setMetallicFactor(0)
    .setRoughnessFactor(1);
  const glowing = document
    .createMaterial('glowing')
    .setBaseColorFactor([0, 0, 0, 1])
    .setMetallicFactor(0)
    .setEmissiveFactor([1, 1, 1])
    .setExtension(
      'KHR_materials_emissive_strength',
      strength.createEmissiveStrength().setEmissiveStrength(emission),
    );
  const scene = document.createScene('scene');
  const plane = document
    .createMesh('plane')
    .addPrimitive(horizontalQuad(document, 'plane', 0, 2).setMaterial(grey));
  scene.addChild(document.createNode('plane').setMesh(plane));
  if (quad) {
    const mesh = document
      .createMesh('quad')
      .addPrimitive(horizontalQuad(document, 'quad', -3, 1).setMaterial(glowing));
    scene.addChild(document.createNode('quad').setMesh(mesh));
  }
  const lamp = lights
    .createLight('lamp')
    .setType(spot ? 'spot' : 'point')
    .setColor([1, 1, 1])
    .setIntensity(lampIntensity)
    .setInnerConeAngle(0.2)
    .setOuterConeAngle(0.3);
  // A spotlight shines along its node's −z: turned to point down (−y) or up (+y).
  const turn: [number, number, number, number] =
    spot === 'up' ? [Math.SQRT1_2, 0, 0, Math.SQRT1_2] : [-Math.SQRT1_2, 0, 0, Math.SQRT1_2];
  scene.addChild(
    document
      .createNode('lamp')
      .setTranslation([0, lampHeight, 0])
      .setRotation(turn)
      .setExtension('KHR_lights_punctual', lamp),
  );
  if (cameras) {
    // A camera looks along its −z: a quarter turn about x, −90°, points it down (−y).
    const down: [number, number, number, number] = [-Math.SQRT1_2, 0, 0, Math.SQRT1_2];
    const narrow = (name: string) =>
      document.createCamera(name).setType('perspective').setYFov(0.05).setAspectRatio(1).setZNear(0.01);
    scene.addChild(
      document.createNode('top camera').setTranslation([0, 1, 0]).setRotation(down).setCamera(narrow('top')),
    );
    scene.addChild(
      document
        .createNode('quad camera')
        .setTranslation([0, -1.5, 0])
        .setRotation(down)
        .setCamera(narrow('quad')),
    );
  }
  document.getRoot().setDefaultScene(scene);
  const io = new WebIO().registerExtensions([KHRLightsPunctual, KHRMaterialsEmissiveStrength]);
  writeFileSync(file, await io.writeBinary(document));
}

/** The linear RGB of pixel (x, y) of a PFM (rows bottom to top, little-endian floats). */
function pfmPixel(bytes: Buffer, width: number, x: number, row: number): number[] {
  const header = bytes.indexOf('-1.0\n') + 5;
  const offset = header + (row * width + x) * 12;
  return [0, 1, 2].map((c) => bytes.readFloatLE(offset + c * 4));
}

const small = ['--spp', '4', '--width', '3', '--threads', '1'];

describe('nvmc render --scene FILE.glb', () => {
  const scene = join(work, 'plane.glb');

  it("uses the file's first camera, at its aspect ratio, and the point light gives I/r² on the plane", async () => {
    await writeScene(scene);
    const file = join(work, 'top.pfm');
    expect(await render(['--scene', scene, ...small, '-o', file])).toBe(0);
    expect(JSON.parse(output.stdout)).toMatchObject({ camera: 'top', width: 3, height: 3 });
    // Radiance of a Lambertian plane under a point light straight above: (ρ/π)·I/r².
    const expected = (albedo / Math.PI) * (lampIntensity / lampHeight ** 2);
    for (const value of pfmPixel(readFileSync(file), 3, 1, 1))
      expect(Math.abs(value - expected) / expected).toBeLessThan(0.005);
  });

  it('lights the plane with a spotlight turned down at it as a point light would, and not one turned up', async () => {
    const expected = (albedo / Math.PI) * (lampIntensity / lampHeight ** 2);
    for (const [way, radiance] of [
      ['down', expected],
      ['up', 0],
    ] as const) {
      await writeScene(scene, { spot: way });
      const file = join(work, `spot-${way}.pfm`);
      expect(await render(['--scene', scene, ...small, '-o', file])).toBe(0);
      for (const value of pfmPixel(readFileSync(file), 3, 1, 1)) expect(value).toBeCloseTo(radiance, 3);
    }
  });

  it('renders the emissive quad (times its emissive strength) through the camera --camera names', async () => {
    await writeScene(scene);
    const file = join(work, 'quad.pfm');
    expect(await render(['--scene', scene, '--camera', 'quad', ...small, '-o', file])).toBe(0);
    expect(JSON.parse(output.stdout)).toMatchObject({ camera: 'quad' });
    for (const value of pfmPixel(readFileSync(file), 3, 1, 1)) expect(value).toBeCloseTo(emission, 4);
  });

  it('refuses an unknown camera, listing the cameras of the file', async () => {
    await writeScene(scene);
    await expect(render(['--scene', scene, '--camera', 'side', '-o', join(work, 'x.png')])).rejects.toThrow(
      new UsageError('--camera "side" is not a camera of this scene (it has "top", "quad")'),
    );
  });

  it('frames the whole scene with a default camera when the file has none', async () => {
    const bare = join(work, 'bare.glb');
    await writeScene(bare, { cameras: false, quad: false });
    const file = join(work, 'bare.pfm');
    expect(await render(['--scene', bare, ...small, '-o', file])).toBe(0);
    // No camera, no aspect ratio: 16:9.
    expect(JSON.parse(output.stdout)).toMatchObject({ camera: 'default', height: 2 });
    const square = join(work, 'bare-square.pfm');
    expect(await render(['--scene', bare, ...small, '--height', '3', '-o', square])).toBe(0);
    // The middle of the picture is the plane's centre, lit by the lamp; the corners see past it.
    const bytes = readFileSync(square);
    expect(pfmPixel(bytes, 3, 1, 1)[0]).toBeGreaterThan(0.1);
    expect(pfmPixel(bytes, 3, 0, 2)[0]).toBe(0);
  });

  it('says which file it cannot read', async () => {
    await expect(render(['--scene', join(work, 'missing.glb'), '-o', join(work, 'x.png')])).rejects.toThrow(
      /--scene .*missing\.glb: cannot read it \(ENOENT\)/,
    );
  });
});
