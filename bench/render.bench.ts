/**
 * `npm run bench:render`: the renderer's cost per chapter preset (issue 5, Benchmark). Builds the
 * client, serves it with the game server, opens it in headless Chromium (SwiftShader: the GPU emulated
 * on the CPU) at 1280×720 and flies the same scripted camera once round the default race for 10 s of
 * simulation time per preset. Prints one JSON line per preset:
 *
 *   {"bench":"render","preset":"4","width":1280,"height":720,"frameMsP50":…,"frameMsP95":…,"cpuMsP50":…,"drawCalls":…,"triangles":…}
 *
 * frameMs is the time between animation frames (SwiftShader's drawing dominates it); cpuMs is the
 * client's JavaScript time per frame (simulation step, cameras, culling, draw submission), measured
 * in the page with performance.now; simulationMs and drawMs are its two main parts (the fixed ticks
 * of the frame, and the renderer: the frame's lights and views, culling, the passes' submission).
 * Only ratios between presets mean anything on SwiftShader.
 *
 * jsCpuMsP50/P95 are the same frames' JavaScript as CPU time: the renderer main thread's own clock
 * while its animation-frame callbacks ran, read from a Chromium trace taken over the measured seconds
 * (bench/thread-cpu.ts). On SwiftShader a WebGL call can block until the emulated GPU drains the command
 * buffer; cpuMs counts that wait, jsCpuMs does not, so jsCpuMs is the figure the ≤ 2 ms targets of issues
 * 12–14 and 16 are read against (and another process's load stretches it far less). mainThreadCpuMsP50
 * adds the page's style, layout and paint. `--no-trace` leaves the trace out.
 *
 * Chapter 6 runs as `6` (by day), `6-night` (21 h: every lamp, the headlights, the tunnels' lights) and the
 * light sweep `6-lights16`, `6-lights64`, `6-lights256` (that many point lights at night over the same view,
 * binned per screen tile).
 *
 * Chapter 10 runs as `10` (depth of field and unsharp masking) and each effect alone after `~`, e.g.
 * `10~depthOfField=0~unsharp=0` (no post-processing), `10~unsharp=0` (depth of field alone),
 * `10~depthOfField=0~unsharp=0~blur=gaussian`.
 *
 * Chapter 9's impostors run the same way, e.g. `9~treeImpostors=mesh~carImpostor=off~impostorRefreshAngle=0`
 * (every tree and car its mesh) against `9` (billboards, car clouds, on-the-fly tree groups) or
 * `9~treeImpostors=cloud`, `9~treeImpostors=lod`.
 *
 * Options: --seconds=N (default 10), --presets=2,3,4,5,6,6-night,full, --width=1280 --height=720,
 * --camera=orbit|chase (orbit, the default: the scripted camera once round the race in the measured
 * seconds, a view that changes fast, the worst case for what a frame can keep from the last; chase: the race
 * under way with the autopilot driving the player's car and the app's own chase camera, what a player sees),
 * --frame-clock=N (each animation frame advances the race by 1/N s, `?frameClock`: a frame then does the
 * work of a frame of an N-fps client, one fixed tick at 60, where real time on SwiftShader's slow frames
 * runs several ticks and moves the camera further per frame; --seconds is then race time, N frames a second),
 * --client=DIR (serve a client already built there, e.g. main's, instead of building this checkout's),
 * --gl-calls (count the WebGL calls by name: the bench page alone wraps every method of the context's
 * prototype before the app starts, and each line gains `glCallsPerFrame` and the ten most frequent calls
 * per frame, `glTop`; the wrapping costs time, so that run's cpuMs is not comparable with a plain run's).
 */
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { parseRace } from '@nvmc/core';
import { createGameServer, racesDir } from '@nvmc/server';
import { orbitPath } from '../packages/client/src/ui/camera-path';
import { launchChromium } from '../tests/e2e/helpers/browser';
import { threadCpuFigures, traceCategories } from './thread-cpu';

function option(name: string, fallback: string): string {
  const prefix = `--${name}=`;
  return process.argv.find((arg) => arg.startsWith(prefix))?.slice(prefix.length) ?? fallback;
}

function positiveNumber(name: string, fallback: number): number {
  const value = Number(option(name, String(fallback)));
  if (!(Number.isFinite(value) && value > 0))
    throw new Error(`bench:render: --${name} must be a positive number`);
  return value;
}

const seconds = positiveNumber('seconds', 10);
const width = positiveNumber('width', 1280);
const height = positiveNumber('height', 720);
const presets = option('presets', '2,3,4,5,6,6-night,full').split(',');
const countGlCalls = process.argv.includes('--gl-calls');
const prebuiltClient = option('client', '');
const plainTiming = process.argv.includes('--no-trace');
const camera = option('camera', 'orbit');
if (camera !== 'orbit' && camera !== 'chase')
  throw new Error(`bench:render: --camera must be orbit or chase, not ${camera}`);
const chase = camera === 'chase';
const frameClockOption = option('frame-clock', '');
const frameClock = frameClockOption === '' ? null : Number(frameClockOption);
if (frameClock !== null && !(frameClock >= 1 && frameClock <= 240))
  throw new Error(`bench:render: --frame-clock must be frames a second in [1, 240], not ${frameClockOption}`);

/** The URL of a bench case: a chapter preset, or chapter 6 at night or with a light sweep. */
function caseQuery(name: string): { chapter: string; query: Record<string, string> } {
  // Extra settings after "~": `6-lights64~lightCulling=none`.
  const [base, ...extras] = name.split('~');
  const extra = Object.fromEntries(extras.map((pair) => pair.split('=') as [string, string]));
  if (base === '6-night') return { chapter: '6', query: { timeOfDay: '21', ...extra } };
  const sweep = /^6-lights(\d+)$/.exec(base);
  if (sweep)
    return { chapter: '6', query: { timeOfDay: '21', lightSweep: sweep[1], areaLights: 'off', ...extra } };
  return { chapter: base, query: extra };
}
/** Real time run before measuring: shader compiles, first uploads and the JIT settle. */
const warmUpMs = 1500;
const raceName = 'city';

const race = parseRace(readFileSync(join(racesDir, `${raceName}.json`), 'utf8'), { fileName: raceName }).race;
const path = orbitPath(race.bbox, seconds);

const clientDir = prebuiltClient || mkdtempSync(join(tmpdir(), 'nvmc-bench-render-'));
if (!prebuiltClient) {
  const { build } = await import('vite');
  await build({
    configFile: fileURLToPath(new URL('../packages/client/vite.config.ts', import.meta.url)),
    // stdout carries only the JSON lines.
    logLevel: 'error',
    build: { outDir: clientDir, emptyOutDir: true, sourcemap: false },
  });
}

/**
 * Runs in the bench page before the app (never in the shipped client): every method of
 * WebGL2RenderingContext's prototype counts its calls by name in `window.nvmcGlCalls`.
 */
function countWebGlCalls(): void {
  const counts: Record<string, number> = {};
  (window as unknown as { nvmcGlCalls: Record<string, number> }).nvmcGlCalls = counts;
  const prototype = WebGL2RenderingContext.prototype as unknown as Record<string, unknown>;
  for (const name of Object.getOwnPropertyNames(prototype)) {
    const descriptor = Object.getOwnPropertyDescriptor(prototype, name);
    const original = descriptor?.value;
    if (typeof original !== 'function' || name === 'constructor') continue;
    counts[name] = 0;
    prototype[name] = function (this: unknown, ...args: unknown[]) {
      counts[name]++;
      return (original as (...a: unknown[]) => unknown).apply(this, args);
    };
  }
}
const server = await createGameServer({ port: 0, clientDir, racesDir });
const browser = await launchChromium();
try {
  for (const preset of presets) {
    const page = await browser.newPage({ viewport: { width, height }, deviceScaleFactor: 1 });
    const errors: string[] = [];
    page.on('pageerror', (error) => errors.push(error.message));
    if (countGlCalls) await page.addInitScript(countWebGlCalls);
    const url = new URL(server.url);
    url.searchParams.set('race', raceName);
    // The player's view: the race under way (past the countdown), the autopilot driving, the app's camera.
    if (frameClock !== null) url.searchParams.set('frameClock', String(frameClock));
    if (chase) {
      url.searchParams.set('autopilot', '1');
      url.searchParams.set('t', '6');
    }
    const { chapter, query } = caseQuery(preset);
    url.searchParams.set('chapter', chapter);
    for (const [key, value] of Object.entries(query)) url.searchParams.set(key, value);
    await page.goto(url.href);
    try {
      await page.waitForFunction(() => window.nvmc !== undefined);
      await page.evaluate(() => window.nvmc!.ready);
    } catch (error) {
      throw new Error(
        `bench:render: preset ${preset} did not start: ${(error as Error).message}\n${errors.join('\n')}`,
      );
    }
    // The log panel takes part of the page: measure the canvas actually drawn.
    await page.evaluate(() => {
      const log = document.getElementById('nvmc-log');
      if (log) log.style.display = 'none';
    });
    await page.waitForTimeout(warmUpMs);
    // The path runs on simulation time from now; the stats count from now.
    await page.evaluate(
      (spec) => {
        if (spec) window.nvmc!.setCameraPath(spec);
        window.nvmc!.clearRenderStats();
        const counts = (window as unknown as { nvmcGlCalls?: Record<string, number> }).nvmcGlCalls;
        for (const name of Object.keys(counts ?? {})) counts![name] = 0;
      },
      chase ? null : path,
    );
    if (!plainTiming) await browser.startTracing(page, { categories: traceCategories });
    const startTime = await page.evaluate(() => window.nvmc!.state().time);
    await page.waitForFunction(
      ({ duration, from }) =>
        from === null
          ? (window.nvmc!.cameraPathTime() ?? 0) >= duration
          : window.nvmc!.state().time - from >= duration,
      { duration: seconds, from: chase ? startTime : null },
      {
        timeout: (seconds * 4 + 30) * 1000,
        polling: 250,
      },
    );
    // Read together, so the calls and the frames cover the same frames.
    const { stats, glCalls } = await page.evaluate(() => ({
      stats: window.nvmc!.renderStats(),
      glCalls: { ...(window as unknown as { nvmcGlCalls?: Record<string, number> }).nvmcGlCalls },
    }));
    const trace = plainTiming ? null : await browser.stopTracing();
    const state = await page.evaluate(() => window.nvmc!.state());
    await page.close();
    if (errors.length > 0)
      throw new Error(`bench:render: preset ${preset}: page errors:\n${errors.join('\n')}`);
    if (state.settings.chapter !== chapter)
      throw new Error(
        `bench:render: asked for preset ${preset}, the client shows chapter ${state.settings.chapter}`,
      );
    const round = (value: number | null) => (value === null ? null : Math.round(value * 1000) / 1000);
    console.log(
      JSON.stringify({
        bench: 'render',
        preset,
        camera,
        frameClock,
        pointLights: state.render.lights.point.length + state.render.lights.area.length * 6,
        width: state.canvas.width,
        height: state.canvas.height,
        frames: stats.frames,
        frameMsP50: round(stats.frameMsP50),
        frameMsP95: round(stats.frameMsP95),
        cpuMsP50: round(stats.cpuMsP50),
        cpuMsP95: round(stats.cpuMsP95),
        gpuMsP50: round(stats.gpuMsP50),
        simulationMsP50: round(stats.simulationMsP50),
        drawMsP50: round(stats.drawMsP50),
        drawMsP95: round(stats.drawMsP95),
        drawCalls: stats.drawCalls,
        triangles: stats.triangles,
        ...(trace ? threadCpuFigures(trace) : {}),
        ...(countGlCalls ? glCallFigures(glCalls, stats.frames) : {}),
      }),
    );
  }
} finally {
  await browser.close();
  await server.close();
  if (!prebuiltClient) rmSync(clientDir, { recursive: true, force: true });
}

/** WebGL calls per frame drawn: in all, and the ten most frequent by name. */
function glCallFigures(counts: Record<string, number>, frames: number) {
  const perFrame = (n: number) => Math.round((n / Math.max(1, frames)) * 10) / 10;
  const named = Object.entries(counts).filter(([, n]) => n > 0);
  named.sort((a, b) => b[1] - a[1]);
  return {
    glCallsPerFrame: perFrame(named.reduce((sum, [, n]) => sum + n, 0)),
    glTop: Object.fromEntries(named.slice(0, 10).map(([name, n]) => [name, perFrame(n)])),
  };
}
