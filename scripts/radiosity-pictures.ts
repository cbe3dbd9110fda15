// The in-game radiosity pictures of docs/tracing.md (docs/images/radiosity-*.png): the client built by
// the e2e set-up (tests/e2e/__output__, `npx vitest run --project e2e tests/e2e/photo-mode.test.ts`
// builds it), served by the game server, one page per picture at 1280×720, the bake awaited, the canvas
// saved. Usage: npx tsx scripts/radiosity-pictures.ts OUT_DIR [key=value …] (settings for every picture;
// `eye=x,y,z target=x,y,z` place the camera by window.nvmc.setCameraPath, `size=WxH` the canvas,
// `bits=7` stores 7 bits a channel, rounded, so a textured 1280×720 picture stays under 400 KB).
import { writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { createGameServer, racesDir } from '@nvmc/server';
import { PNG } from 'pngjs';
import { launchChromium, openClient } from '../tests/e2e/helpers/browser';
import { testClientDir } from '../tests/e2e/helpers/client-build';

const [outDir = '.', ...extra] = process.argv.slice(2);
const options = Object.fromEntries(extra.map((kv) => kv.split('=') as [string, string]));
const vector = (text: string | undefined) =>
  text?.split(',').map(Number) as [number, number, number] | undefined;
const eye = vector(options.eye);
const target = vector(options.target);
const [width, height] = (options.size ?? '1280x720').split('x').map(Number);
const bits = Number(options.bits ?? 8);
for (const key of ['eye', 'target', 'size', 'bits']) delete options[key];

/** The screenshot as an RGB PNG with `bits` per channel (each value rounded to a multiple of 2^(8 − bits)). */
function reduced(png: Buffer): Buffer {
  if (bits >= 8) return png;
  const image = PNG.sync.read(png);
  const step = 1 << (8 - bits);
  for (let i = 0; i < image.data.length; i++)
    if (i % 4 !== 3) image.data[i] = Math.min(255, Math.round(image.data[i] / step) * step);
  return PNG.sync.write(image, { colorType: 2, deflateLevel: 9 });
}
const common: Record<string, string | number> = {
  chapter: 'full',
  paused: 1,
  logPanel: 0,
  speedometer: 'off',
  hud: 0,
  radiosity: 1,
  ...options,
};
const pictures: { file: string; query: Record<string, string | number> }[] = [
  { file: 'radiosity-view.png', query: { radiosityView: 1 } },
  { file: 'radiosity-baked.png', query: {} },
  { file: 'radiosity-hemisphere.png', query: { radiosity: 0 } },
];

const server = await createGameServer({ port: 0, clientDir: testClientDir, racesDir });
const browser = await launchChromium();
try {
  for (const { file, query } of pictures) {
    const started = Date.now();
    const { page, errors } = await openClient(browser, server.url, {
      width,
      height,
      query: { ...common, ...query },
    });
    page.setDefaultTimeout(300_000);
    if (eye && target)
      await page.evaluate((key) => window.nvmc!.setCameraPath({ keys: [{ t: 0, ...key }] }), { eye, target });
    const on = (query.radiosity ?? common.radiosity) !== 0 && (query.radiosity ?? common.radiosity) !== '0';
    if (on)
      await page.waitForFunction(() => window.nvmc!.state().render.radiosity?.status === 'ready', undefined, {
        timeout: 300_000,
      });
    // Frames for the baked meshes and the textures to be drawn, and the temporal passes to settle.
    // A string, not a function: tsx's helpers (__name) do not exist in the page.
    await page.evaluate(`new Promise((done) => {
      let left = 30;
      const step = () => (left-- > 0 ? requestAnimationFrame(step) : done());
      step();
    })`);
    // The picture alone: the page's overlays (race HUD, minimap, buttons, panel) hidden.
    await page.addStyleTag({
      content: '* { visibility: hidden !important } #nvmc-canvas { visibility: visible !important }',
    });
    const figures = await page.evaluate(() => window.nvmc!.state().render.radiosity);
    const png = await page.locator('#nvmc-canvas').screenshot({ type: 'png' });
    writeFileSync(join(outDir, file), reduced(png));
    console.log(
      file,
      JSON.stringify(figures),
      `${((Date.now() - started) / 1000).toFixed(0)} s`,
      errors.join(' | '),
    );
    await page.close();
  }
} finally {
  await browser.close();
  await server.close();
}
