import { writeFileSync } from 'node:fs';
import { treeMesh } from '@nvmc/scene';
import pixelmatch from 'pixelmatch';
import type { Page } from 'playwright-core';
import { describe, expect, it } from 'vitest';
import {
  needleAngleDegrees,
  needleDirection,
  speedometerLayout,
} from '../../packages/client/src/render/impostors/speedometer-gauge';
import { treeCloud } from '../../packages/client/src/render/impostors/tree-cloud';
import { canvasPng, setClientTime } from './helpers/browser';
import { useBrowser } from './helpers/browser-session';
import { decodePng } from './helpers/golden';

// Chapter 9's impostors in the browser (clients 9.0 and 9.1), one page per preset variant, on small
// canvases (SwiftShader draws on the CPU). NVMC_DUMP=<folder> writes the canvases looked at.
const browser = useBrowser({ timeoutMs: 60_000 });
const dump = process.env.NVMC_DUMP;
const chapter9 = { chapter: 9, t: 0, paused: 1, logPanel: 0 };

async function pixels(page: Page, name: string) {
  const png = await canvasPng(page);
  if (dump) writeFileSync(`${dump}/${name}.png`, png);
  return decodePng(png);
}

type Image = Awaited<ReturnType<typeof pixels>>;

/** The needle's red (sprite-pictures.ts's needleColour), not the dial's grey or white ticks. */
const isNeedleRed = ([r, g, b]: number[]) => r > 150 && r - g > 80 && r - b > 80;

/** How many of the points along the dial's radius at this angle (0.3–0.75 of it) are needle red. */
function redAlong(image: Image, angleDegrees: number): { red: number; of: number } {
  const { dial } = speedometerLayout(image.width, image.height, false);
  const [dx, dy] = needleDirection(angleDegrees);
  const radius = dial.halfSize[0];
  let red = 0;
  let of = 0;
  for (let f = 0.3; f <= 0.75; f += 0.05) {
    const x = Math.floor(dial.centre[0] + dx * f * radius);
    const y = Math.floor(image.height - (dial.centre[1] + dy * f * radius));
    of++;
    if (isNeedleRed(image.pixel(x, y))) red++;
  }
  return { red, of };
}

describe('the speedometer of client 9.0', () => {
  it("points its needle at the car's speed, at rest and racing, at pixel ratio 2", async () => {
    // 320×180 CSS pixels at device pixel ratio 2: a 640×360 canvas, the gadget sized from it.
    const { page } = await browser.open({
      width: 320,
      height: 180,
      deviceScaleFactor: 2,
      query: { ...chapter9, autopilot: 1, lensFlares: 0 },
    });
    const speeds: number[] = [];
    for (const t of [0, 8]) {
      const state = await setClientTime(page, t);
      speeds.push(state.car.speedKmh);
      const image = await pixels(page, `speedometer-${t}`);
      expect(image.width).toBe(640);
      const angle = needleAngleDegrees(state.car.speedKmh);
      const on = redAlong(image, angle);
      expect(
        on.red,
        `needle at ${angle.toFixed(1)}° for ${state.car.speedKmh.toFixed(1)} km/h`,
      ).toBeGreaterThanOrEqual(on.of - 1);
      for (const off of [angle - 35, angle + 35])
        expect(redAlong(image, off).red, `no needle at ${off.toFixed(1)}°`).toBe(0);
    }
    // The two speeds are far enough apart for the needle to have moved by more than the 35° checked.
    expect(speeds[0]).toBe(0);
    expect(speeds[1]).toBeGreaterThan(40);
  });
});

type V3 = [number, number, number];
const along = (p: V3, d: readonly number[], t: number): V3 => [
  p[0] + d[0] * t,
  p[1] + d[1] * t,
  p[2] + d[2] * t,
];

/** Flies the test's camera to a fixed view and draws it. */
async function look(page: Page, eye: V3, target: V3) {
  await page.evaluate(({ eye, target }) => window.nvmc!.setCameraPath({ keys: [{ t: 0, eye, target }] }), {
    eye,
    target,
  });
  return setClientTime(page, 5);
}

describe('the lens flares of client 9.1', () => {
  it('appear with the sun in view and vanish, the frame unchanged, when a building hides it (and far cars are pictures)', async () => {
    const views: Record<string, Image>[] = [];
    for (const lensFlares of [1, 0]) {
      const { page } = await browser.open({
        width: 320,
        height: 180,
        query: { ...chapter9, t: 5, speedometer: 'off', lensFlares, carImpostor: 'debug' },
      });
      const state = await setClientTime(page, 5);
      const sun = state.render.lights.directional.find((light) => light.name === 'sun')!.direction;
      // Open sky: from above the city's south-east corner, the sun up and left of the centre.
      const open: V3 = [60, 15, 60];
      const openView = await look(page, open, along(along(open, sun, 50), [1, -1, 0], 14));
      const openImage = await pixels(page, `flares-open-${lensFlares}`);
      // Behind the city's tallest building (23.3 m, x −39.7…−20.3, z −96…−76.6): the eye 20 m from the
      // middle of its height, away from the sun, the sun straight ahead through the building.
      const hidden = along([-30, 15, -86], sun, -20);
      await look(page, hidden, along(hidden, sun, 50));
      const images = { open: openImage, hidden: await pixels(page, `flares-hidden-${lensFlares}`) };
      expect(openView.render.passes.includes('lens-flare')).toBe(lensFlares === 1);
      views.push(images);
      if (lensFlares === 0) {
        const started = performance.now();
        await checkCarImpostors(page);
        await checkOnTheFlyImpostors(page);
        console.log(
          `car and on-the-fly impostor checks: ${((performance.now() - started) / 1000).toFixed(1)} s`,
        );
        const reliefStarted = performance.now();
        await checkReliefMapping(page);
        console.log(`relief mapping check: ${((performance.now() - reliefStarted) / 1000).toFixed(1)} s`);
      }
    }
    const [withFlares, without] = views;
    let brighter = 0;
    let changed = 0;
    const { width, height } = withFlares.open;
    for (let y = 0; y < height; y++)
      for (let x = 0; x < width; x++) {
        const a = withFlares.open.pixel(x, y);
        const b = without.open.pixel(x, y);
        if (a[0] + a[1] + a[2] > b[0] + b[1] + b[2] + 12) brighter++;
        const c = withFlares.hidden.pixel(x, y);
        const d = without.hidden.pixel(x, y);
        if (c[0] !== d[0] || c[1] !== d[1] || c[2] !== d[2]) changed++;
      }
    // Added light only (blending ONE, ONE): a good part of the open view is brighter with the flares…
    expect(brighter / (width * height)).toBeGreaterThan(0.2);
    // …and behind the building not one pixel differs.
    expect(changed).toBe(0);
    // Two pages and the car, on-the-fly and relief checks on the second: past the 120 s default on a
    // loaded 2-core machine (a guard against a hang, not a time bound).
  }, 180_000);
});

/** pixelmatch's count of differing pixels (its default threshold 0.1) between two decoded canvases. */
function pixelmatchCount(a: Image, b: Image): number {
  const raw = (image: Image) => {
    const data = new Uint8Array(image.width * image.height * 4);
    for (let y = 0; y < image.height; y++)
      for (let x = 0; x < image.width; x++) data.set(image.pixel(x, y), (y * image.width + x) * 4);
    return data;
  };
  return pixelmatch(raw(a), raw(b), undefined, a.width, a.height, { threshold: 0.1 });
}

describe('the tree billboards of client 9.2 and the forest LOD', () => {
  it('stand in for every tree in view at a fraction of the triangles, the picture alike', async () => {
    const frames: { state: Awaited<ReturnType<typeof setClientTime>>; image: Image }[] = [];
    const tops: { state: Awaited<ReturnType<typeof setClientTime>>; image: Image }[] = [];
    for (const treeImpostors of ['mesh', 'billboard', 'lod']) {
      const { page } = await browser.open({
        width: 320,
        height: 180,
        query: {
          ...chapter9,
          race: 'countryside',
          camera: 'top',
          t: 5,
          speedometer: 'off',
          lensFlares: 0,
          treeImpostors,
          // Every tree its billboard, cloud or mesh here: no far group as one picture.
          impostorRefreshAngle: 0,
        },
      });
      // The race's top view (the whole forest), then over the countryside's forest, looking down across it.
      const top = await setClientTime(page, 5);
      tops.push({ state: top, image: await pixels(page, `trees-top-${treeImpostors}`) });
      if (treeImpostors === 'lod') break;
      const state = await look(page, [-60, 30, -90], [20, 0, 10]);
      frames.push({ state, image: await pixels(page, `trees-${treeImpostors}`) });
    }
    const [mesh, billboard] = frames;
    const trees = billboard.state.render.views.find((view) => view.name === 'trees')!;
    // The trees view holds each tree's trunk and crown (culled each by its own box): one billboard per
    // crown kept.
    expect(billboard.state.render.impostors.billboards).toBeGreaterThanOrEqual(trees.objectsDrawn / 2);
    expect(billboard.state.render.impostors.billboards).toBeLessThanOrEqual(trees.objectsDrawn);
    expect(billboard.state.render.impostors.billboards).toBeGreaterThan(50);
    expect(mesh.state.render.impostors.billboards).toBe(0);
    const saved = mesh.state.render.triangles - billboard.state.render.triangles;
    console.log(
      `trees: ${billboard.state.render.impostors.billboards} billboards; triangles ${mesh.state.render.triangles} → ${billboard.state.render.triangles}`,
    );
    expect(saved).toBeGreaterThan(40 * billboard.state.render.impostors.billboards);
    let differing = 0;
    const { width, height } = mesh.image;
    for (let y = 0; y < height; y++)
      for (let x = 0; x < width; x++) {
        const a = mesh.image.pixel(x, y);
        const b = billboard.image.pixel(x, y);
        if (Math.abs(a[0] - b[0]) + Math.abs(a[1] - b[1]) + Math.abs(a[2] - b[2]) > 48) differing++;
      }
    console.log(
      `trees: ${((100 * differing) / (width * height)).toFixed(2)} % of the pixels differ by > 48 levels`,
    );
    // Measured on SwiftShader: 12.1 % (the mesh's facets shade each side apart, the picture bakes one light).
    expect(differing / (width * height)).toBeLessThan(0.2);

    // The forest LOD on the top view: every tree is a mesh, a cloud or a billboard; the trees' triangles
    // under LOD from the counts (each level's triangles a tree), under meshes from the difference of the
    // two frames' totals (all else is the same frame).
    const [meshTop, , lodTop] = tops;
    const lod = lodTop.state.render.impostors;
    const { trunk, crown } = treeMesh({ resolution: 8 });
    const meshTriangles = (trunk.indices.length + crown.indices.length) / 3;
    const cloudTriangles = treeCloud([0, 0, 0], [0, 0, 0]).indices.length / 3;
    expect(lod.meshes + lod.clouds + lod.billboards).toBeGreaterThanOrEqual(290);
    expect(lod.clouds).toBeGreaterThan(0);
    const lodTrees = lod.meshes * meshTriangles + lod.clouds * cloudTriangles + 2 * lod.billboards;
    const meshTrees = meshTop.state.render.triangles - lodTop.state.render.triangles + lodTrees;
    const alike = pixelmatchCount(meshTop.image, lodTop.image);
    console.log(
      `forest LOD, top view: ${lod.meshes} meshes, ${lod.clouds} clouds, ${lod.billboards} billboards; trees' triangles ${meshTrees} → ${lodTrees} (${(meshTrees / lodTrees).toFixed(1)}×); pixelmatch ${alike} px (${((100 * alike) / (width * height)).toFixed(2)} %)`,
    );
    expect(meshTrees / lodTrees).toBeGreaterThanOrEqual(5);
    expect(alike / (width * height)).toBeLessThan(0.05);
  });
});

/** The debug colour of the car impostor (car-cloud.frag.glsl mixes 60 % magenta in). */
const isMagenta = ([r, g, b]: number[]) => r > 90 && b > 90 && g < 0.6 * Math.min(r, b);

/** Magenta pixels within `radius` of the image's centre. */
function magentaNearCentre(image: Image, radius: number): number {
  let count = 0;
  const [cx, cy] = [Math.floor(image.width / 2), Math.floor(image.height / 2)];
  for (let y = cy - radius; y <= cy + radius; y++)
    for (let x = cx - radius; x <= cx + radius; x++) if (isMagenta(image.pixel(x, y))) count++;
  return count;
}

/**
 * On-the-fly impostors (chapter 9, on-the-fly billboarding), on the same page (`impostorRefreshAngle` 4°
 * in the chapter 9 preset): high over the city's south, the far tree groups are pictures; the same view
 * drawn again takes none, the eye moved 40 m sideways (the groups 160–400 m away turn by 6–14°) takes some.
 */
async function checkOnTheFlyImpostors(page: Page) {
  const target: V3 = [0, 0, -60];
  const first = await look(page, [0, 60, 260], target);
  const groups = first.render.views.find((view) => view.name === 'treeGroups');
  expect(groups?.objectsDrawn ?? 0, 'trees in far groups').toBeGreaterThan(0);
  const still = await look(page, [0, 60, 260], target);
  const moved = await look(page, [40, 60, 260], target);
  console.log(
    `on-the-fly impostors: ${groups?.objectsDrawn} trees' pieces in far groups; refreshed ${first.render.impostors.refreshedThisFrame}, still ${still.render.impostors.refreshedThisFrame}, moved ${moved.render.impostors.refreshedThisFrame}`,
  );
  expect(still.render.impostors.refreshedThisFrame).toBe(0);
  expect(moved.render.impostors.refreshedThisFrame).toBeGreaterThanOrEqual(1);
  await pixels(page, 'on-the-fly-moved');
}

/** Pixels whose colour moved by more than 12 levels (summed over r, g, b) between two canvases. */
function changedPixels(a: Image, b: Image): number {
  let changed = 0;
  for (let y = 0; y < a.height; y++)
    for (let x = 0; x < a.width; x++) {
      const p = a.pixel(x, y);
      const q = b.pixel(x, y);
      if (Math.abs(p[0] - q[0]) + Math.abs(p[1] - q[1]) + Math.abs(p[2] - q[2]) > 12) changed++;
    }
  return changed;
}

/**
 * Relief mapping (chapter 9, Figure 9.12; `reliefMapping=pom` in the chapter 9 preset), on the flare
 * test's page: a 17.7 m building's north-east wall (-6.2, -59.6) → (7.3, -68.2), seen along it (about 10°
 * from the wall) and head-on from 12 m, with POM and then with relief mapping off (the settings panel).
 * Along the wall the windows' depth moves a good part of the picture; head-on it barely moves.
 */
async function checkReliefMapping(page: Page) {
  const grazing: [V3, V3] = [
    [-8.0, 2, -56.2],
    [7.3, 4, -68.2],
  ];
  const headOn: [V3, V3] = [
    [7.0, 6, -53.8],
    [0.55, 6, -63.9],
  ];
  const shots = async (mode: string) => {
    const graze = await look(page, ...grazing);
    expect(graze.settings.reliefMapping).toBe(mode);
    const grazeImage = await pixels(page, `relief-grazing-${mode}`);
    await look(page, ...headOn);
    return { graze: grazeImage, head: await pixels(page, `relief-head-on-${mode}`) };
  };
  const pom = await shots('pom');
  const root = page.locator('.lil-gui.lil-root');
  if ((await root.getAttribute('class'))?.includes('closed')) await root.locator('> .lil-title').click();
  const frames = await page.evaluate(() => window.nvmc!.frames());
  await root.locator('.lil-controller', { hasText: 'Relief mapping' }).locator('select').selectOption('off');
  await page.waitForFunction((n) => window.nvmc!.frames() > n, frames);
  const off = await shots('off');
  const all = pom.graze.width * pom.graze.height;
  const grazing_ = changedPixels(pom.graze, off.graze) / all;
  const headOn_ = changedPixels(pom.head, off.head) / all;
  console.log(
    `relief mapping: ${(100 * grazing_).toFixed(1)} % of the pixels changed along the wall, ${(100 * headOn_).toFixed(1)} % head-on`,
  );
  expect(grazing_).toBeGreaterThan(0.03);
  expect(headOn_).toBeLessThan(grazing_ / 2);
}

/**
 * The car's billboard cloud (exercise 9.4.2 #2), on the flare test's page without flares (its views
 * drawn with `carImpostor=debug` on both pages alike): 8 m away the player's car spans far more than
 * `carImpostorPixels` (40): its mesh; 60 m away about 13 px: its picture, in the debug colour.
 */
async function checkCarImpostors(page: Page) {
  const start = await setClientTime(page, 5);
  const [x, , z] = start.car.position;
  const centre: V3 = [x, 0.7, z];
  const near = await look(page, [x + 5, 4, z + 6], centre);
  const nearImage = await pixels(page, 'car-impostor-near');
  const far = await look(page, [x + 30, 20, z + 45], centre);
  const farImage = await pixels(page, 'car-impostor-far');
  console.log(
    `car impostor: ${near.render.impostors.cars} near, ${far.render.impostors.cars} far of ${start.cars.length} cars; magenta at the centre ${magentaNearCentre(nearImage, 8)} → ${magentaNearCentre(farImage, 8)} px`,
  );
  expect(far.render.passes).toContain('car-impostors');
  expect(far.render.impostors.cars).toBeGreaterThan(near.render.impostors.cars);
  expect(magentaNearCentre(nearImage, 8)).toBe(0);
  expect(magentaNearCentre(farImage, 8)).toBeGreaterThan(10);
}
