import type { Vec3 } from '@nvmc/core';
import type { BrdfName } from '@nvmc/scene';
import { settingsSpec } from '../settings/settings';

/**
 * The material lab's own URL parameters (`?scene=lab&…`), read by the lab's chunk alone (the start
 * bundle does not carry them):
 *
 *   labSplit=A,B          a split screen, the left half lit with model A, the right with model B (either
 *                         may be `classes`: each material by its class's setting, brdfPaint and the rest);
 *   labPatch=r,g,b,ρ,μ    a flat square patch instead of the samples (linear base colour, roughness,
 *                         metalness; `labPatch=1` is a mid grey of roughness 0.5), lit by the light
 *                         alone: no ambient (the analytic read-back tests);
 *   labLight=x,y,z[,I]    where the lab's point light starts (world metres) and its intensity;
 *   labArea=x,y,z,w,h,L   a rectangle light instead of the point light: centred at (x, y, z), half-sizes
 *                         w (along x) and h (along y) in the plane parallel to the patch, shining towards
 *                         −z with radiance L (lit as the `areaLights` setting says: points or ltc).
 */
export interface LabParams {
  split: [SplitModel, SplitModel] | null;
  patch: { baseColor: Vec3; roughness: number; metalness: number } | null;
  light: { position: Vec3; intensity: number } | null;
  area: { centre: Vec3; halfSize: [number, number]; radiance: number } | null;
}

export type LabParamsResult = { ok: true; params: LabParams } | { ok: false; errors: string[] };

/** A half of the split: one model for every material, or each material its class's (`classes`). */
export type SplitModel = BrdfName | 'classes';

const brdfNames = settingsSpec.brdf.values as readonly BrdfName[];
const splitNames: readonly SplitModel[] = [...brdfNames, 'classes'];

function numbers(name: string, text: string, counts: readonly number[], errors: string[]): number[] | null {
  const values = text.split(',').map((part) => Number(part));
  if (!counts.includes(values.length) || values.some((v) => !Number.isFinite(v) || text.trim() === '')) {
    errors.push(
      `lab: ?${name}=${JSON.stringify(text)} is not ${counts.join(' or ')} comma-separated numbers`,
    );
    return null;
  }
  return values;
}

/** The lab's parameters from a query string; every problem named (nothing is half-applied). */
export function readLabParams(query: URLSearchParams): LabParamsResult {
  const errors: string[] = [];
  let split: LabParams['split'] = null;
  const splitText = query.get('labSplit');
  if (splitText !== null) {
    const names = splitText.split(',');
    const unknown = names.filter((n) => !splitNames.includes(n as SplitModel));
    if (names.length !== 2 || unknown.length > 0)
      errors.push(
        `lab: ?labSplit=${JSON.stringify(splitText)} is not two of ${splitNames.join(', ')} (e.g. labSplit=phong,cook-torrance)`,
      );
    else split = [names[0] as SplitModel, names[1] as SplitModel];
  }
  let patch: LabParams['patch'] = null;
  const patchText = query.get('labPatch');
  if (patchText === '1') patch = { baseColor: [0.5, 0.5, 0.5], roughness: 0.5, metalness: 0 };
  else if (patchText !== null) {
    const v = numbers('labPatch', patchText, [5], errors);
    if (v?.some((x) => x < 0 || x > 1))
      errors.push(`lab: ?labPatch=${JSON.stringify(patchText)}: every value must be in [0, 1]`);
    else if (v) patch = { baseColor: [v[0], v[1], v[2]], roughness: v[3], metalness: v[4] };
  }
  let light: LabParams['light'] = null;
  const lightText = query.get('labLight');
  if (lightText !== null) {
    const v = numbers('labLight', lightText, [3, 4], errors);
    if (v && v.length === 4 && v[3] <= 0)
      errors.push(`lab: ?labLight=${JSON.stringify(lightText)}: the intensity must be > 0`);
    else if (v) light = { position: [v[0], v[1], v[2]], intensity: v[3] ?? labLightIntensity };
  }
  let area: LabParams['area'] = null;
  const areaText = query.get('labArea');
  if (areaText !== null) {
    const v = numbers('labArea', areaText, [6], errors);
    if (v && (v[3] <= 0 || v[4] <= 0 || v[5] <= 0))
      errors.push(`lab: ?labArea=${JSON.stringify(areaText)}: the half-sizes and the radiance must be > 0`);
    else if (v) area = { centre: [v[0], v[1], v[2]], halfSize: [v[3], v[4]], radiance: v[5] };
  }
  return errors.length > 0 ? { ok: false, errors } : { ok: true, params: { split, patch, light, area } };
}

/** The lab light's intensity unless `labLight` gives one (its irradiance 1 m away). */
export const labLightIntensity = 40;
