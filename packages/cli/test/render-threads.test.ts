import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { buildTraceScene, cornellBox, encodePfm, renderPicture } from '@nvmc/trace';
import { afterAll, describe, expect, it } from 'vitest';
import { run as render } from '../src/commands/render';
import { renderInWorkers } from '../src/render/render-in-workers';
import { captureOutput } from './helpers/capture-output';

const work = mkdtempSync(join(tmpdir(), 'nvmc-render-threads-'));
const output = captureOutput();
afterAll(() => rmSync(work, { recursive: true, force: true }));

// Worker threads start tsx and build their scene: slow on a loaded machine, so a generous timeout
// (only to catch a hang; nothing here measures time).
const hang = 120_000;

describe('rendering on worker threads', () => {
  it(
    'the Cornell box on 3 threads, in tiles handed out as they finish, is the same bytes as on 1',
    async () => {
      const description = cornellBox();
      const pose = description.cameras?.[0];
      if (!pose) throw new Error('the Cornell box has a camera');
      // 21 × 18 in 8 × 8 tiles: 9 tiles, narrower on the right and at the bottom, more tiles than threads.
      const options = { width: 21, height: 18, samplesPerPixel: 2, seed: 11 };
      const progress: number[] = [];
      const parallel = await renderInWorkers(
        { description, accelerator: 'bvh', pose, options },
        { threads: 3, tileSize: 8, onProgress: (done) => progress.push(done) },
      );
      const single = renderPicture(buildTraceScene(description), pose, options);
      expect(Buffer.from(encodePfm(parallel)).equals(Buffer.from(encodePfm(single)))).toBe(true);
      expect(progress).toEqual([1, 2, 3, 4, 5, 6, 7, 8, 9]);
    },
    hang,
  );

  it(
    'nvmc render --threads 3 writes the bytes of --threads 1',
    async () => {
      const args = ['--scene', 'cornell', '--spp', '1', '--width', '40', '--height', '36', '--seed', '2'];
      const one = join(work, 'one.pfm');
      const three = join(work, 'three.pfm');
      expect(await render([...args, '--threads', '1', '-o', one])).toBe(0);
      expect(await render([...args, '--threads', '3', '-o', three])).toBe(0);
      expect(output.stderr).toMatch(/3 threads/);
      expect(output.stderr).toMatch(/render: 100% \(4\/4 tiles\)/);
      expect(readFileSync(three).equals(readFileSync(one))).toBe(true);
    },
    hang,
  );

  it.each([
    ['radiosity', ['--scene', 'cornell', '--method', 'radiosity', '--max-patch-area', '0.02']],
    ['photons', ['--scene', 'cornell-glass', '--method', 'photons', '--photons', '3000']],
  ])(
    'nvmc render --method %s on 2 threads (the solution or photon map handed to the workers) writes the bytes of 1',
    async (name, method) => {
      const args = [...method, '--spp', '2', '--width', '36', '--height', '33', '--seed', '4'];
      const one = join(work, `${name}-one.pfm`);
      const two = join(work, `${name}-two.pfm`);
      expect(await render([...args, '--threads', '1', '-o', one])).toBe(0);
      expect(await render([...args, '--threads', '2', '-o', two])).toBe(0);
      expect(output.stderr).toMatch(/render: 100% \(4\/4 tiles\)/);
      expect(readFileSync(two).equals(readFileSync(one))).toBe(true);
    },
    hang,
  );
});
