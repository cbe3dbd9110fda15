import type { Race } from '@nvmc/core';
import type { Sky, SunLight } from '@nvmc/trace';
import type { BakedMesh } from './baked-light';

/**
 * The messages between the game and its radiosity bake worker (bake-worker.ts). Plain data: they cross
 * `postMessage` by structured clone, the meshes' typed arrays transferred. Both ends check what they
 * get (`readBakeRequest`, `readBakeReply`), so a wrong message fails with what was wrong, not later.
 */
export interface BakeRequest {
  kind: 'bake';
  race: Race;
  /** The hour's sun (or moon; null: none) and sky, as the photo mode lights with (photoLighting). */
  sun: SunLight | null;
  sky: Sky;
  /** Largest patch, m². */
  maxPatchArea: number;
  /**
   * With chapter 7's textures: each textured surface's reflectance by draw item name (`ground`,
   * `buildings.facade0`, …), its colour map's mean linear albedo (texture-albedo.ts); null without.
   */
  albedos: Record<string, [number, number, number]> | null;
}

/** One of the race's static meshes, baked: the part's name as the draw items name it (`ground`, …). */
export interface BakedPart extends BakedMesh {
  name: string;
  /** The colours for the radiosity view: B/π per vertex (the `colors` are the baked irradiance). */
  radiance: Float32Array;
}

export type BakeReply =
  | { kind: 'progress'; patches: number; iterations: number; residual: number }
  | {
      kind: 'ready';
      patches: number;
      iterations: number;
      residual: number;
      ms: number;
      parts: BakedPart[];
    }
  | { kind: 'error'; message: string };

function fail(what: string): never {
  throw new Error(`radiosity bake: ${what}`);
}

const isObject = (x: unknown): x is Record<string, unknown> => typeof x === 'object' && x !== null;
const isTriple = (x: unknown) =>
  Array.isArray(x) && x.length === 3 && x.every((c) => typeof c === 'number' && Number.isFinite(c));

/** The request as the worker takes it, or an error naming what is wrong with it. */
export function readBakeRequest(message: unknown): BakeRequest {
  if (!isObject(message)) fail(`the request is ${message === null ? 'null' : typeof message}, not an object`);
  if (message.kind !== 'bake') fail(`the request's kind is ${JSON.stringify(message.kind)}, not "bake"`);
  const { race, sun, sky, maxPatchArea } = message;
  if (!isObject(race) || !Array.isArray(race.buildings))
    fail('the request has no race (an object with its buildings)');
  if (!(typeof maxPatchArea === 'number' && maxPatchArea > 0 && Number.isFinite(maxPatchArea)))
    fail(`the largest patch area must be a positive number of m², got ${String(maxPatchArea)}`);
  if (sun !== null) {
    if (!isObject(sun) || !isTriple(sun.direction) || !isTriple(sun.irradiance))
      fail('the sun must be null or have a direction and an irradiance (3 numbers each)');
    if (!(typeof sun.angularRadius === 'number' && sun.angularRadius > 0))
      fail(`the sun's angular radius must be a positive number, got ${String(sun.angularRadius)}`);
  }
  if (!isObject(sky) || sky.kind !== 'gradient' || !isTriple(sky.zenith) || !isTriple(sky.horizon))
    fail('the sky must be a gradient with a zenith and a horizon colour (3 numbers each)');
  const { albedos } = message;
  if (albedos !== null) {
    if (!isObject(albedos)) fail('the albedos must be null or an object of colours by surface');
    for (const [surface, albedo] of Object.entries(albedos))
      if (!isTriple(albedo) || !(albedo as number[]).every((c) => c >= 0 && c <= 1))
        fail(`surface "${surface}": the albedo must be 3 numbers from 0 to 1, got ${JSON.stringify(albedo)}`);
  }
  return message as unknown as BakeRequest;
}

const meshArrays = ['positions', 'normals', 'colors', 'radiance'] as const;

/** A reply as the game takes it, or an error naming what is wrong with it. */
export function readBakeReply(message: unknown): BakeReply {
  if (!isObject(message)) fail(`the reply is ${message === null ? 'null' : typeof message}, not an object`);
  const count = (name: string) => {
    const x = message[name];
    if (!(typeof x === 'number' && Number.isFinite(x) && x >= 0))
      fail(`the ${String(message.kind)} reply's ${name} is ${String(x)}, not a number ≥ 0`);
  };
  switch (message.kind) {
    case 'error':
      if (typeof message.message !== 'string') fail('the error reply has no message');
      return message as unknown as BakeReply;
    case 'progress':
      for (const name of ['patches', 'iterations', 'residual']) count(name);
      return message as unknown as BakeReply;
    case 'ready': {
      for (const name of ['patches', 'iterations', 'residual', 'ms']) count(name);
      if (!Array.isArray(message.parts)) fail('the ready reply has no parts');
      message.parts.forEach((part: unknown, k: number) => {
        if (!isObject(part) || typeof part.name !== 'string') fail(`part ${k} has no name`);
        const vertices = (part.positions as Float32Array | undefined)?.length;
        for (const name of meshArrays)
          if (!(part[name] instanceof Float32Array) || (part[name] as Float32Array).length !== vertices)
            fail(`part "${part.name}": ${name} must be a Float32Array of 3 floats a vertex`);
        const tangents = part.tangents;
        if (
          tangents !== null &&
          !(tangents instanceof Float32Array && (tangents.length / 4) * 3 === (vertices ?? -1))
        )
          fail(`part "${part.name}": tangents must be null or a Float32Array of 4 floats a vertex`);
        if (!(part.indices instanceof Uint32Array) || part.indices.length % 3 !== 0)
          fail(`part "${part.name}": indices must be a Uint32Array of whole triangles`);
        const n = (vertices ?? 0) / 3;
        for (const i of part.indices as Uint32Array)
          if (i >= n) fail(`part "${part.name}": index ${i} is past its ${n} vertices`);
      });
      return message as unknown as BakeReply;
    }
    default:
      fail(`unknown reply kind ${JSON.stringify(message.kind)}`);
  }
}
