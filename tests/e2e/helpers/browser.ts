import { type Browser, chromium, type Page } from 'playwright-core';
import { rememberedSettingsKey } from '../../../packages/client/src/settings/remembered-settings';
import type { ClientState } from '../../../packages/client/src/test-hook';

/** Headless WebGL2 on SwiftShader (the GPU emulated on the CPU): what Debian's Chromium can do here. */
export const chromiumArgs = [
  '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader',
  '--no-sandbox',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
  '--disable-quic',
];

/** Launches Debian's Chromium; playwright gives it a fresh temporary profile every time. */
export function launchChromium(): Promise<Browser> {
  return chromium.launch({
    executablePath: process.env.CHROMIUM_PATH ?? '/usr/bin/chromium',
    args: chromiumArgs,
  });
}

export interface OpenClientOptions {
  width: number;
  height: number;
  /** Query parameters (?race, ?seed, ?t, ?paused). */
  query?: Record<string, string | number>;
  /** Wait for `window.nvmc.ready` (default); false to look at a page that is meant to fail. */
  waitReady?: boolean;
  /** Device pixels per CSS pixel (default 1: one CSS pixel is one canvas pixel). */
  deviceScaleFactor?: number;
  /**
   * Settings the browser remembers from an earlier visit (`localStorage`, as the settings panel keeps
   * them), put there before every load of the page: what a page with no settings in its URL starts with.
   */
  rememberedSettings?: Record<string, string | number>;
}

export interface OpenedClient {
  page: Page;
  /** Console errors and uncaught exceptions of the page, to print when a test fails. */
  errors: string[];
}

/** Opens the client in a new page of this size and waits for its first frame. */
export async function openClient(
  browser: Browser,
  baseUrl: string,
  {
    width,
    height,
    query = {},
    waitReady = true,
    deviceScaleFactor = 1,
    rememberedSettings,
  }: OpenClientOptions,
): Promise<OpenedClient> {
  // deviceScaleFactor 1 by default: one CSS pixel is one canvas pixel, so screenshots have a known size.
  const page = await browser.newPage({ viewport: { width, height }, deviceScaleFactor });
  if (rememberedSettings) {
    const text = new URLSearchParams(
      Object.entries(rememberedSettings).map(([key, value]) => [key, String(value)]),
    ).toString();
    await page.addInitScript(
      ([key, stored]) => localStorage.setItem(key, stored),
      [rememberedSettingsKey, text],
    );
  }
  const errors: string[] = [];
  page.on('console', (message) => {
    if (message.type() === 'error') errors.push(`console: ${message.text()}`);
  });
  page.on('pageerror', (error) => errors.push(`page: ${error.message}`));
  const url = new URL(baseUrl);
  for (const [key, value] of Object.entries(query)) url.searchParams.set(key, String(value));
  await page.goto(url.href);
  if (waitReady) {
    try {
      await page.waitForFunction(() => window.nvmc !== undefined);
      await page.evaluate(() => window.nvmc!.ready);
    } catch (error) {
      throw new Error(
        `e2e: the client at ${url.href} did not start: ${(error as Error).message}\n${errors.join('\n')}`,
      );
    }
  }
  return { page, errors };
}

/** `window.nvmc.state()` of the page. */
export function clientState(page: Page): Promise<ClientState> {
  return page.evaluate(() => window.nvmc!.state());
}

/** `window.nvmc.setTime(t)`: moves the simulation (forward with the keys held) and draws a frame. */
export function setClientTime(page: Page, time: number): Promise<ClientState> {
  return page.evaluate((t) => window.nvmc!.setTime(t), time);
}

/** Waits until the client has drawn `count` more frames than it had. */
export async function waitFrames(page: Page, count: number): Promise<void> {
  const start = await page.evaluate(() => window.nvmc!.frames());
  await page.waitForFunction((target) => window.nvmc!.frames() >= target, start + count);
}

/**
 * Loses the page's WebGL context with WEBGL_lose_context, restores it, and waits until the client has
 * drawn again. Returns whether the context really was lost in between. A missing event fails within
 * 10 s instead of hanging until the test's timeout.
 */
export async function loseAndRestoreContext(page: Page): Promise<boolean> {
  const framesBefore = await page.evaluate(() => window.nvmc!.frames());
  const lost = await page.evaluate(async () => {
    const canvas = document.getElementById('nvmc-canvas') as HTMLCanvasElement;
    const extension = canvas.getContext('webgl2')!.getExtension('WEBGL_lose_context')!;
    const event = (name: string) =>
      new Promise((fired, failed) => {
        canvas.addEventListener(name, fired, { once: true });
        setTimeout(() => failed(new Error(`no ${name} event within 10 s`)), 10_000);
      });
    const lostEvent = event('webglcontextlost');
    extension.loseContext();
    await lostEvent;
    // Chromium decides whether a restore is allowed (was the lost event's default prevented?) only after
    // every listener has run; restoreContext() called from this listener's microtask would be refused.
    await new Promise((later) => setTimeout(later, 0));
    const isLost = canvas.getContext('webgl2')!.isContextLost();
    const restoredEvent = event('webglcontextrestored');
    extension.restoreContext();
    await restoredEvent;
    return isLost;
  });
  // Every program, buffer and vertex array was rebuilt, and the client (paused or not) drew again.
  await page.waitForFunction((n) => window.nvmc!.frames() > n, framesBefore, { timeout: 15_000 });
  return lost;
}

/** The canvas's own pixels as a PNG (toDataURL: no settings panel or HUD over them). */
export async function canvasPng(page: Page): Promise<Buffer> {
  const url = await page.evaluate(() =>
    (document.getElementById('nvmc-canvas') as HTMLCanvasElement).toDataURL('image/png'),
  );
  return Buffer.from(url.slice(url.indexOf(',') + 1), 'base64');
}
