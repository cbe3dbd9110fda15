import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { PNG } from 'pngjs';
import { afterAll, describe, expect, it } from 'vitest';
import { run as render } from '../src/commands/render';
import { UsageError } from '../src/usage-error';
import { captureOutput } from './helpers/capture-output';

const root = fileURLToPath(new URL('../../../', import.meta.url));
const city = join(root, 'races/city.json');
const work = mkdtempSync(join(tmpdir(), 'nvmc-render-cli-'));
const output = captureOutput();
afterAll(() => rmSync(work, { recursive: true, force: true }));

describe('nvmc render', () => {
  it('path-traces the Cornell box to a PNG of the asked size, with progress on stderr and a JSON line', async () => {
    const file = join(work, 'cornell.png');
    expect(
      await render([
        ...['--scene', 'cornell', '--spp', '2', '--width', '16', '--height', '12', '--threads', '1'],
        ...['-o', file],
      ]),
    ).toBe(0);
    const png = PNG.sync.read(readFileSync(file));
    expect([png.width, png.height]).toEqual([16, 12]);
    expect(JSON.parse(output.stdout)).toMatchObject({
      method: 'path',
      width: 16,
      height: 12,
      spp: 2,
      camera: 'cornell',
    });
    expect(output.stderr).toMatch(/render: 100% \(12\/12 rows\)/);
  });

  it('writes linear PFM that is the same bytes for the same seed, with Whitted on the race', async () => {
    const a = join(work, 'a.pfm');
    const b = join(work, 'b.pfm');
    // One thread: worker threads (each starting tsx and building the city's BVH again) are
    // render-threads.test.ts's subject; here the two runs of the same seed are compared.
    const args = [
      ...['--race', city, '--camera', 'chase', '--method', 'whitted'],
      ...['--width', '8', '--height', '6', '--threads', '1'],
    ];
    expect(await render([...args, '-o', a])).toBe(0);
    expect(await render([...args, '-o', b])).toBe(0);
    const bytes = readFileSync(a);
    expect(bytes.subarray(0, 11).toString()).toBe('PF\n8 6\n-1.0');
    expect(bytes.length).toBe(12 + 8 * 6 * 12);
    expect(bytes.equals(readFileSync(b))).toBe(true);
  });

  it.each([
    [['--scene', 'cornell'], '-o OUT is required (OUT ending in .png or .pfm)'],
    [['-o', 'x.png'], 'give exactly one of --race FILE and --scene cornell|cornell-glass|FILE.glb|FILE.gltf'],
    [
      ['--scene', 'box', '-o', 'x.png'],
      '--scene must be one of cornell, cornell-glass or a glTF file (.glb, .gltf), got "box"',
    ],
    [
      ['--scene', 'cornell', '--spp', '0', '-o', 'x.png'],
      '--spp must be an integer from 1 to 65536, got "0"',
    ],
    [
      ['--scene', 'cornell', '--method', 'radiance', '-o', 'x.png'],
      '--method must be one of path, whitted, photons, radiosity, got "radiance"',
    ],
    [
      ['--scene', 'cornell', '--method', 'radiosity', '--solver', 'newton', '-o', 'x.png'],
      '--solver must be one of jacobi, gauss-seidel, shooting, got "newton"',
    ],
    [
      ['--scene', 'cornell', '--method', 'radiosity', '--form-factors', 'exact', '-o', 'x.png'],
      '--form-factors must be one of mc, hemicube, got "exact"',
    ],
    [
      ['--scene', 'cornell', '--method', 'radiosity', '--max-patch-area', 'none', '-o', 'x.png'],
      '--max-patch-area must be a positive number (m²), got "none"',
    ],
    [
      ['--scene', 'cornell', '--radiosity-out', 'r.json', '-o', 'x.png'],
      '--radiosity-out FILE.json needs --method radiosity',
    ],
    [
      ['--scene', 'cornell', '--method', 'radiosity', '--radiosity-out', 'r.txt', '-o', 'x.png'],
      '--radiosity-out r.txt: FILE must end in .json',
    ],
    [
      ['--scene', 'cornell', '--method', 'photons', '--photons', '0', '-o', 'x.png'],
      '--photons must be an integer from 1 to 100000000, got "0"',
    ],
    [['--scene', 'cornell', '-o', 'x.jpg'], '-o x.jpg: OUT must end in .png or .pfm'],
    [
      ['--scene', 'cornell', '--threads', '0', '-o', 'x.png'],
      '--threads must be an integer from 1 to 256, got "0"',
    ],
    [
      ['--scene', 'cornell', '--camera', 'chase', '-o', join(work, 'x.png')],
      '--camera "chase" is not a camera of this scene (it has "cornell")',
    ],
  ])('refuses %j: %s', async (args, message) => {
    await expect(render(args)).rejects.toThrow(new UsageError(message));
  });

  it('renders radiosity with the residual of every iteration on stderr and writes the vertex colours', async () => {
    const file = join(work, 'radiosity.png');
    const data = join(work, 'radiosity.json');
    const args = [
      '--scene',
      'cornell',
      '--method',
      'radiosity',
      '--solver',
      'jacobi',
      '--max-patch-area',
      '0.02',
    ];
    expect(
      await render([...args, '--width', '12', '--threads', '1', '--radiosity-out', data, '-o', file]),
    ).toBe(0);
    expect(PNG.sync.read(readFileSync(file)).width).toBe(12);
    const iterations = [
      ...output.stderr.matchAll(/radiosity: jacobi iteration (\d+), residual ([\d.e+-]+)/g),
    ];
    expect(iterations.length).toBeGreaterThan(3);
    expect(iterations.map((m) => Number(m[1]))).toEqual(iterations.map((_, k) => k + 1));
    expect(Number(iterations.at(-1)?.[2])).toBeLessThan(Number(iterations[0][2]));
    expect(output.stderr).toMatch(
      /radiosity: \d+ patches \(largest area 0.02 m²\), mc form factors: .* converged/,
    );
    const exported = JSON.parse(readFileSync(data, 'utf8'));
    expect(exported).toMatchObject({ format: 'nvmc-radiosity', version: 1 });
    expect(exported.positions.length).toBe(exported.vertexCount * 3);
    expect(exported.radiance.length).toBe(exported.vertexCount * 3);
    expect(exported.indices.length).toBe(exported.triangleCount * 3);
  });

  it('renders photons (caustic map + path tracing) of the glass-sphere Cornell box, the same bytes twice', async () => {
    const a = join(work, 'photons-a.pfm');
    const b = join(work, 'photons-b.pfm');
    const args = [
      '--scene',
      'cornell-glass',
      '--method',
      'photons',
      '--photons',
      '2000',
      '--spp',
      '1',
      '--width',
      '6',
    ];
    expect(await render([...args, '--threads', '1', '-o', a])).toBe(0);
    expect(output.stderr).toMatch(/photons: 2000 traced from the lights, \d+ caustic photons stored/);
    expect(await render([...args, '--threads', '1', '-o', b])).toBe(0);
    expect(readFileSync(a).equals(readFileSync(b))).toBe(true);
  });

  it('reports an unreadable race file as the other commands do, exit code 1', async () => {
    expect(await render(['--race', join(work, 'missing.json'), '-o', join(work, 'm.png')])).toBe(1);
    expect(output.stderr).toMatch(/^error: .*missing\.json: \$: cannot read: ENOENT$/m);
  });
});
