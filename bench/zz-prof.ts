import { readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { parseRace } from '@nvmc/core';
import { createGameServer, racesDir } from '@nvmc/server';
import { orbitPath } from '../packages/client/src/ui/camera-path';
import { launchChromium } from '../tests/e2e/helpers/browser';
const clientDir = process.argv[2];
const q = process.argv[3];
const race = parseRace(readFileSync(join(racesDir, 'city.json'), 'utf8'), { fileName: 'city' }).race;
const server = await createGameServer({ port: 0, clientDir, racesDir });
const browser = await launchChromium();
const page = await browser.newPage({ viewport: { width: 320, height: 180 }, deviceScaleFactor: 1 });
await page.goto(`${server.url}?race=city&${q}`);
await page.waitForFunction(() => window.nvmc !== undefined);
await page.evaluate(() => window.nvmc!.ready);
await page.waitForTimeout(1500);
const cdp = await page.context().newCDPSession(page);
await cdp.send('Profiler.enable');
await cdp.send('Profiler.setSamplingInterval', { interval: 100 });
await page.evaluate((spec) => window.nvmc!.setCameraPath(spec), orbitPath(race.bbox, 3));
await cdp.send('Profiler.start');
await page.waitForFunction(() => (window.nvmc!.cameraPathTime() ?? 0) >= 3, null, { timeout: 120000, polling: 250 });
const { profile } = await cdp.send('Profiler.stop');
const self = new Map<string, number>();
const dt = profile.timeDeltas!; const byId = new Map(profile.nodes.map((n: any) => [n.id, n]));
const hits = new Map<number, number>();
profile.samples!.forEach((id: number, i: number) => hits.set(id, (hits.get(id) ?? 0) + (dt[i] ?? 0)));
let total = 0;
for (const [id, t] of hits) { const n: any = byId.get(id); const k = `${n.callFrame.functionName || '(anon)'} ${n.callFrame.url.split('/').pop()}:${n.callFrame.lineNumber}`; self.set(k, (self.get(k) ?? 0) + t); total += t; }
// inclusive per function name
const parent = new Map<number, number>();
for (const n of profile.nodes as any[]) for (const c of n.children ?? []) parent.set(c, n.id);
const incl = new Map<string, number>();
for (const [id, t] of hits) { const seen = new Set<string>(); let cur: number | undefined = id; while (cur !== undefined) { const n: any = byId.get(cur); const k = n.callFrame.functionName || '(anon)'; if (!seen.has(k)) { incl.set(k, (incl.get(k) ?? 0) + t); seen.add(k); } cur = parent.get(cur); } }
console.log('total ms', total / 1000);
console.log([...self].sort((a, b) => b[1] - a[1]).slice(0, 30).map(([k, t]) => `${(t / 1000).toFixed(1)} ${k}`).join('\n'));
console.log('--- inclusive');
console.log([...incl].sort((a, b) => b[1] - a[1]).slice(0, 60).map(([k, t]) => `${(t / 1000).toFixed(1)} ${k}`).join('\n'));
await browser.close(); await server.close();
