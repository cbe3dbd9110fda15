import type { Race } from '@nvmc/core';
import { carParts, lampLightPosition, type Mesh, mergeMeshes, quad, transformMesh } from '@nvmc/scene';
import { mat4 } from 'gl-matrix';
import type { PointLight, Sky, SunLight } from './lights';
import type { Material, Rgb } from './materials';
import { raceParts } from './race-geometry';
import type { CameraPose, SceneDescription, SceneObject } from './trace-scene';

/**
 * THE ADAPTER from a race to the tracer's scene — the one place to change when `@nvmc/scene` gains
 * materials and lights as plain data (another branch is adding them): until then every colour, light
 * strength and camera below is derived here from the race file and the client's top-view palette.
 * Geometry is not derived here: it is `@nvmc/scene`'s race meshes, as the game draws them.
 */

/** Colours of the parts the race file gives no colour for (the client's top-view palette, linear). */
const palette = {
  buildings: [0.78, 0.7, 0.58],
  tunnels: [0.52, 0.48, 0.44],
  treeTrunk: [0.4, 0.26, 0.14],
  treeCrown: [0.12, 0.38, 0.16],
  lampPole: [0.55, 0.56, 0.6],
  lampHead: [0.95, 0.88, 0.45],
  carBody: [0.95, 0.75, 0.1],
  carWheel: [0.05, 0.05, 0.05],
} as const satisfies Record<string, Rgb>;

/** Light strengths, chosen by eye for a pleasant exposure at 1.0 (no photometric source exists yet). */
const lighting = {
  /** Irradiance of the sun at its highest, W/m² relative units. */
  sunIrradiance: 3.2,
  /** The sun's angular radius: the real 0.27° widened a little so the soft shadow edges show. */
  sunAngularRadius: (0.5 * Math.PI) / 180,
  /** Scale of the race's sky colours as radiance. */
  skyScale: 0.9,
  /** Each lamp's intensity, W/sr, warm white. */
  lampIntensity: [14, 11, 7] as Rgb,
  /** Radiance of the tunnels' area lights per unit of the file's colour. */
  areaLightRadiance: 6,
} as const;

export interface RaceSceneOptions {
  /** Put the player's car on the start line (default true). */
  car?: boolean;
}

/** The race as a scene: `@nvmc/scene` meshes, materials and lights derived from the race file. */
export function raceScene(race: Race, { car = true }: RaceSceneOptions = {}): SceneDescription {
  const materials: Material[] = [];
  const byName = new Map<string, number>();
  const material = (name: string, m: Material) => {
    if (!byName.has(name)) byName.set(name, materials.push(m) - 1);
    return byName.get(name) as number;
  };
  const diffuse = (name: string, albedo: Rgb) => material(name, { kind: 'diffuse', albedo });
  const partMaterial: Record<string, number> = {
    ground: diffuse('ground', race.materials[race.groundSurface].color),
    track: diffuse('track', race.materials[race.track.surface].color),
    curbs: diffuse('curbs', race.materials.curb.color),
    buildings: diffuse('buildings', palette.buildings),
    tunnels: diffuse('tunnels', palette.tunnels),
    'tree.trunk': diffuse('tree.trunk', palette.treeTrunk),
    'tree.crown': diffuse('tree.crown', palette.treeCrown),
    'lamp.pole': material('lamp.pole', { kind: 'conductor', f0: [0.6, 0.6, 0.62], roughness: 0.35 }),
    'lamp.head': material('lamp.head', {
      kind: 'diffuse',
      albedo: palette.lampHead,
      emission: [2, 1.7, 1.1],
    }),
  };
  const objects: SceneObject[] = raceParts(race).map((part) => ({
    mesh: part.mesh,
    material: partMaterial[part.name] ?? diffuse('other', [0.5, 0.5, 0.5]),
  }));
  // The tunnels' area lights: a w × h rectangle in the light frame's x–z plane, shining down (−y).
  race.areaLights.forEach((light, i) => {
    const [w, h] = light.size;
    const frame = mat4.clone(light.frame as unknown as mat4);
    // quad() lies in z = 0 facing +z: turn it to face −y, then size it and place it with the frame.
    const local = mat4.fromRotation(mat4.create(), Math.PI / 2, [1, 0, 0]);
    mat4.scale(local, local, [w / 2, h / 2, 1]);
    const mesh = transformMesh(quad(), mat4.multiply(mat4.create(), frame, local));
    const radiance = light.color.map((c) => c * lighting.areaLightRadiance) as Rgb;
    objects.push({
      mesh: { ...mesh, name: `areaLight.${i}` },
      material: material(`areaLight.${i}`, { kind: 'diffuse', albedo: [0.8, 0.8, 0.8], emission: radiance }),
    });
  });
  if (car)
    objects.push(
      ...carObjects(race, diffuse('car.body', palette.carBody), diffuse('car.wheel', palette.carWheel)),
    );
  return {
    objects,
    materials,
    sun: raceSun(race),
    sky: raceSky(race),
    lamps: race.lamps.map(
      (lamp): PointLight => ({ position: lampLightPosition(lamp), intensity: [...lighting.lampIntensity] }),
    ),
    cameras: raceCameras(race),
  };
}

/** The sun from the race's weather: its direction, dimmed near the horizon and by the clouds. */
function raceSun(race: Race): SunLight | null {
  const [x, y, z] = race.environment.weather.sunLightDirection;
  if (y <= 0) return null;
  // Lower sun: longer path through the air, redder and weaker light (a simple stand-in for ch. 7's model).
  const elevation = Math.asin(Math.min(1, y));
  const redden = Math.max(0, 1 - elevation / (Math.PI / 4));
  const strength = lighting.sunIrradiance * (1 - 0.6 * race.environment.weather.cloudDensity);
  return {
    direction: [x, y, z],
    irradiance: [strength, strength * (1 - 0.15 * redden), strength * (1 - 0.35 * redden)],
    angularRadius: lighting.sunAngularRadius,
  };
}

function raceSky(race: Race): Sky {
  const { zenithColor, horizonColor } = race.environment.sky;
  const s = lighting.skyScale;
  const ground = race.materials[race.groundSurface].color;
  return {
    kind: 'gradient',
    zenith: zenithColor.map((c) => c * s) as Rgb,
    horizon: horizonColor.map((c) => c * s) as Rgb,
    // Below the horizon: the ground lit by the sky, roughly.
    ground: ground.map((c) => c * 0.3) as Rgb,
  };
}

/** The car at the start position, facing the start heading (book frame: forward [sin θ, 0, cos θ]). */
function carObjects(race: Race, body: number, wheel: number): SceneObject[] {
  const parts = carParts();
  const place = mat4.fromTranslation(mat4.create(), race.startPosition);
  mat4.rotateY(place, place, race.startHeading);
  const wheels: Mesh[] = parts.wheelOffsets.map((offset) =>
    transformMesh(parts.wheel, mat4.fromTranslation(mat4.create(), offset)),
  );
  return [
    { mesh: transformMesh(parts.body, place), material: body },
    { mesh: transformMesh(mergeMeshes(wheels), place), material: wheel },
  ];
}

/** The race's cameras as the book's clients place them (chapter 4): top, chase, photographer, observer. */
export function raceCameras(race: Race): CameraPose[] {
  const [minX, , minZ, maxX, , maxZ] = race.bbox;
  const centre: [number, number, number] = [(minX + maxX) / 2, 0, (minZ + maxZ) / 2];
  const fovY = Math.PI / 3;
  const [sx, sy, sz] = race.startPosition;
  const fx = Math.sin(race.startHeading);
  const fz = Math.cos(race.startHeading);
  const span = Math.max(maxX - minX, maxZ - minZ);
  const eye = (p: number[], height: number): [number, number, number] => [p[0], p[1] + height, p[2]];
  return [
    {
      name: 'top',
      eye: [centre[0], span / 2 / Math.tan(fovY / 2) + 5, centre[2]],
      target: centre,
      up: [0, 0, -1],
      fovY,
    },
    // Chase camera (client 4.1): 6 m behind the car, 3 m up, looking at it.
    { name: 'chase', eye: [sx - 6 * fx, sy + 3, sz - 6 * fz], target: [sx, sy + 1, sz], up: [0, 1, 0], fovY },
    { name: 'photographer', eye: eye(race.photoPosition, 1.7), target: centre, up: [0, 1, 0], fovY },
    { name: 'observer', eye: eye(race.observerPosition, 1.7), target: centre, up: [0, 1, 0], fovY },
  ];
}
