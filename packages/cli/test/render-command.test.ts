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
    const args = [
      '--race',
      city,
      '--camera',
      'chase',
      '--method',
      'whitted',
      '--width',
      '8',
      '--height',
      '6',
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
    [['-o', 'x.png'], 'give exactly one of --race FILE and --scene cornell'],
    [['--scene', 'box', '-o', 'x.png'], '--scene must be one of cornell, got "box"'],
    [
      ['--scene', 'cornell', '--spp', '0', '-o', 'x.png'],
      '--spp must be an integer from 1 to 65536, got "0"',
    ],
    [
      ['--scene', 'cornell', '--method', 'radiosity', '-o', 'x.png'],
      '--method must be one of path, whitted, got "radiosity"',
    ],
    [['--scene', 'cornell', '-o', 'x.jpg'], '-o x.jpg: OUT must end in .png or .pfm'],
    [
      ['--scene', 'cornell', '--threads', '0', '-o', 'x.png'],
      '--threads must be an integer from 1 to 256, got "0"',
    ],
    [
      ['--scene', 'cornell', '--camera', 'chase', '-o', join(work, 'x.png')],
      '--camera "chase" is not a camera of this scene (it has cornell)',
    ],
  ])('refuses %j: %s', async (args, message) => {
    await expect(render(args)).rejects.toThrow(new UsageError(message));
  });

  it('reports an unreadable race file as the other commands do, exit code 1', async () => {
    expect(await render(['--race', join(work, 'missing.json'), '-o', join(work, 'm.png')])).toBe(1);
    expect(output.stderr).toMatch(/^error: .*missing\.json: \$: cannot read: ENOENT$/m);
  });
});
