import { readFile, writeFile } from 'node:fs/promises';
import { parseArgs } from 'node:util';
import { RaceError } from '@nvmc/core';
import { readGltf } from '@nvmc/scene/readers';
import {
  type AcceleratorKind,
  acceleratorKinds,
  buildTraceScene,
  type CausticGather,
  computeRadiosity,
  cornellBox,
  defaultGltfCamera,
  defaultLightModes,
  describeAccelerator,
  encodePfm,
  type FormFactorMethod,
  formFactorMethods,
  gltfScene,
  type HemisphereSampler,
  hemisphereSamplers,
  type RadiosityMap,
  type RadiositySolver,
  type RenderMethod,
  raceScene,
  radiosityExport,
  radiositySolvers,
  renderMethods,
  renderPicture,
  type SceneDescription,
  toneMapToSrgb,
  tracePhotons,
} from '@nvmc/trace';
import { PNG } from 'pngjs';
import { loadBuiltInCar } from '../render/built-in-car';
import { defaultThreadCount, renderInWorkers } from '../render/render-in-workers';
import { UsageError } from '../usage-error';
import { integerOption } from './sim';
import { issueLines, loadRaceFile } from './validate';

/**
 * `nvmc render [--race FILE | --scene cornell|cornell-glass|FILE.glb|FILE.gltf] [--camera NAME]
 * [--method path|whitted|photons|radiosity] [--spp N] [--width W --height H] [--threads N] [--seed S]
 * [--sampler S] [--accelerator A] [--exposure EV] [--photons N] [--solver jacobi|gauss-seidel|shooting]
 * [--form-factors mc|hemicube] [--max-patch-area A] [--radiosity-out FILE.json] -o OUT`: ray-traces the
 * race scene (or a built-in Cornell box, or a glTF scene with its lights and cameras) on the CPU with `@nvmc/trace` (book chapter 11), on N worker
 * threads (default: the available cores; 1 renders in this thread), the same bytes for any N. The
 * photon map and the radiosity solution are computed here once, before the threads start, and sent to
 * them. OUT ending in .png is tone-mapped sRGB, .pfm linear float RGB. Progress goes to stderr.
 */

export const builtInScenes = ['cornell', 'cornell-glass'] as const;

/** One of `choices`, or the UsageError naming the option and what it accepts. */
function choiceOption<T extends string>(
  name: string,
  text: string | undefined,
  choices: readonly T[],
  fallback: T,
): T {
  if (text === undefined) return fallback;
  if (!(choices as readonly string[]).includes(text))
    throw new UsageError(`--${name} must be one of ${choices.join(', ')}, got "${text}"`);
  return text as T;
}

export async function run(args: string[]): Promise<number> {
  let values: Record<string, string | undefined>;
  try {
    ({ values } = parseArgs({
      args,
      options: {
        race: { type: 'string' },
        scene: { type: 'string' },
        camera: { type: 'string' },
        method: { type: 'string' },
        spp: { type: 'string' },
        width: { type: 'string' },
        height: { type: 'string' },
        seed: { type: 'string' },
        sampler: { type: 'string' },
        accelerator: { type: 'string' },
        exposure: { type: 'string' },
        threads: { type: 'string' },
        solver: { type: 'string' },
        'form-factors': { type: 'string' },
        'max-patch-area': { type: 'string' },
        'radiosity-out': { type: 'string' },
        photons: { type: 'string' },
        'default-light': { type: 'string' },
        output: { type: 'string', short: 'o' },
      },
      strict: true,
      allowPositionals: false,
    }));
  } catch (error) {
    throw new UsageError((error as Error).message);
  }
  if ((values.race === undefined) === (values.scene === undefined))
    throw new UsageError(
      'give exactly one of --race FILE and --scene cornell|cornell-glass|FILE.glb|FILE.gltf',
    );
  const gltfFile =
    values.scene !== undefined && /\.(glb|gltf)$/i.test(values.scene) ? values.scene : undefined;
  if (
    values.scene !== undefined &&
    gltfFile === undefined &&
    !(builtInScenes as readonly string[]).includes(values.scene)
  )
    throw new UsageError(
      `--scene must be one of ${builtInScenes.join(', ')} or a glTF file (.glb, .gltf), got "${values.scene}"`,
    );
  const scene =
    values.scene === undefined || gltfFile !== undefined
      ? undefined
      : (values.scene as (typeof builtInScenes)[number]);
  const method = choiceOption<RenderMethod>('method', values.method, renderMethods, 'path');
  const sampler = choiceOption<HemisphereSampler>('sampler', values.sampler, hemisphereSamplers, 'brdf');
  const accelerator = choiceOption<AcceleratorKind>(
    'accelerator',
    values.accelerator,
    acceleratorKinds,
    'bvh',
  );
  const solver = choiceOption<RadiositySolver>('solver', values.solver, radiositySolvers, 'gauss-seidel');
  const formFactors = choiceOption<FormFactorMethod>(
    'form-factors',
    values['form-factors'],
    formFactorMethods,
    'mc',
  );
  const maxPatchAreaText = values['max-patch-area'];
  const maxPatchArea = maxPatchAreaText === undefined ? (scene ? 0.002 : 16) : Number(maxPatchAreaText);
  if (!(maxPatchArea > 0 && Number.isFinite(maxPatchArea)))
    throw new UsageError(`--max-patch-area must be a positive number (m²), got "${maxPatchAreaText}"`);
  if (values['default-light'] !== undefined && gltfFile === undefined)
    throw new UsageError('--default-light is for a glTF --scene FILE.glb|FILE.gltf');
  const radiosityOut = values['radiosity-out'];
  if (radiosityOut !== undefined && method !== 'radiosity')
    throw new UsageError('--radiosity-out FILE.json needs --method radiosity');
  if (radiosityOut !== undefined && !radiosityOut.toLowerCase().endsWith('.json'))
    throw new UsageError(`--radiosity-out ${radiosityOut}: FILE must end in .json`);
  const photons = integerOption('photons', values.photons, 1, 100_000_000, 200_000);
  const spp = integerOption('spp', values.spp, 1, 65536, 16);
  const width = integerOption('width', values.width, 1, 8192, 320);
  const seed = integerOption('seed', values.seed, 0, 0xffffffff, 1);
  const threads = integerOption('threads', values.threads, 1, 256, defaultThreadCount());
  const exposure = values.exposure === undefined ? 0 : Number(values.exposure);
  if (!Number.isFinite(exposure) || !/^-?\d+(\.\d+)?$/.test(values.exposure ?? '0'))
    throw new UsageError(`--exposure must be a number of stops, got "${values.exposure}"`);
  const output = values.output;
  if (output === undefined || output === '')
    throw new UsageError('-o OUT is required (OUT ending in .png or .pfm)');
  const format = output.toLowerCase().endsWith('.png')
    ? 'png'
    : output.toLowerCase().endsWith('.pfm')
      ? 'pfm'
      : null;
  if (format === null) throw new UsageError(`-o ${output}: OUT must end in .png or .pfm`);

  let description: SceneDescription;
  let aspectRatios: Record<string, number> = {};
  if (gltfFile !== undefined) {
    let bytes: Uint8Array;
    try {
      bytes = await readFile(gltfFile);
    } catch (error) {
      throw new UsageError(
        `--scene ${gltfFile}: cannot read it (${(error as NodeJS.ErrnoException).code ?? (error as Error).message})`,
      );
    }
    const defaultLight = choiceOption('default-light', values['default-light'], defaultLightModes, 'auto');
    const result = gltfScene(await readGltf(bytes, gltfFile), { defaultLight });
    description = result.description;
    aspectRatios = result.aspectRatios;
    if (result.defaultLighting)
      process.stderr.write(
        `render: ${gltfFile} has no lights and no emissive material: lit by a default sky and sun\n`,
      );
  } else if (values.race !== undefined) {
    try {
      const { race, warnings } = await loadRaceFile(values.race);
      process.stderr.write(issueLines(values.race, warnings, 'warning'));
      description = raceScene(race, { carModel: await loadBuiltInCar() });
    } catch (error) {
      if (!(error instanceof RaceError)) throw error;
      process.stderr.write(issueLines(values.race, error.issues));
      return 1;
    }
  } else {
    description = cornellBox({ glassSphere: scene === 'cornell-glass' });
  }
  const cameras = description.cameras ?? [];
  // A glTF scene: its first perspective camera unless --camera names another (or the framing view).
  const cameraName =
    values.camera ??
    (gltfFile !== undefined
      ? (cameras[0]?.name ?? defaultGltfCamera)
      : scene !== undefined
        ? 'cornell'
        : 'photographer');
  const pose = cameras.find((c) => c.name === cameraName);
  if (!pose)
    throw new UsageError(
      `--camera "${cameraName}" is not a camera of this scene (it has ${cameras.map((c) => `"${c.name}"`).join(', ')})`,
    );
  // Default height: the glTF camera's aspect ratio, the Cornell box square, a race 16:9.
  const aspect = aspectRatios[pose.name] ?? (scene !== undefined ? 1 : 16 / 9);
  const height = integerOption('height', values.height, 1, 8192, Math.max(1, Math.round(width / aspect)));

  const traceScene = buildTraceScene(description, accelerator);
  process.stderr.write(`render: ${describeAccelerator(traceScene.accelerator)}\n`);
  process.stderr.write(
    `render: ${method}, ${width}×${height}, ${spp} spp, sampler ${sampler}, seed ${seed}, camera ${pose.name}, ${threads} thread${threads === 1 ? '' : 's'}\n`,
  );
  const started = performance.now();
  let reported = -1;
  const progress = (unit: string) => (done: number, total: number) => {
    const percent = Math.floor((100 * done) / total);
    if (percent < reported + 10 && done < total) return;
    reported = percent;
    const seconds = (performance.now() - started) / 1000;
    const left = (seconds / done) * (total - done);
    process.stderr.write(
      `render: ${percent}% (${done}/${total} ${unit}), ${seconds.toFixed(1)} s, ~${left.toFixed(0)} s left\n`,
    );
  };
  let radiosity: RadiosityMap | undefined;
  let caustics: CausticGather | undefined;
  if (method === 'radiosity') {
    const solved = computeRadiosity(traceScene, {
      maxPatchArea,
      formFactors,
      solver,
      seed,
      onIteration: (k, residual) => {
        if (solver !== 'shooting' || k <= 10 || k % 100 === 0)
          process.stderr.write(
            `radiosity: ${solver} iteration ${k}, residual ${residual.toExponential(3)}\n`,
          );
      },
    });
    const { patches, solution } = solved;
    process.stderr.write(
      `radiosity: ${patches.count} patches (largest area ${maxPatchArea} m²), ${formFactors} form factors: ${solved.rows} rows, ${solved.rays} rays; ${solution.converged ? 'converged' : 'NOT converged'} after ${solution.iterations} iterations, residual ${(solution.residuals.at(-1) ?? 0).toExponential(3)}\n`,
    );
    radiosity = solved.map;
    if (radiosityOut !== undefined) {
      await writeFile(radiosityOut, `${JSON.stringify(radiosityExport(radiosity))}\n`);
      process.stderr.write(`radiosity: vertex colours written to ${radiosityOut}\n`);
    }
  }
  if (method === 'photons') {
    const map = tracePhotons(traceScene, { photons, seed });
    // Gather radius: a hundredth of the scene's size; 50 photons or fewer within it.
    caustics = { map, k: 50, maxRadius: traceScene.size / 100 };
    process.stderr.write(`photons: ${photons} traced from the lights, ${map.count} caustic photons stored\n`);
  }
  const options = { width, height, samplesPerPixel: spp, seed, method, sampler, radiosity, caustics };
  const picture =
    threads === 1
      ? renderPicture(traceScene, pose, { ...options, onProgress: progress('rows') })
      : await renderInWorkers(
          { description, accelerator, pose, options },
          { threads, onProgress: progress('tiles') },
        );
  let bytes: Uint8Array;
  if (format === 'pfm') bytes = encodePfm(picture);
  else {
    const png = new PNG({ width, height });
    png.data = Buffer.from(toneMapToSrgb(picture, { exposure }));
    bytes = PNG.sync.write(png);
  }
  await writeFile(output, bytes);
  const seconds = (performance.now() - started) / 1000;
  process.stdout.write(
    `${JSON.stringify({ output, method, width, height, spp, seed, camera: pose.name, threads, triangles: traceScene.triangles.count, seconds: Number(seconds.toFixed(2)) })}\n`,
  );
  return 0;
}
