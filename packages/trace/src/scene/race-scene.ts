import type { Race } from '@nvmc/core';
import {
  type AreaLight,
  type CarModel,
  carMaterials,
  carParts,
  type DirectionalLight,
  linearBaseColor,
  type Mesh,
  mergeMeshes,
  quad,
  raceLights,
  raceMaterials,
  type Material as SceneMaterial,
  type PointLight as ScenePointLight,
  transformMesh,
} from '@nvmc/scene';
import { mat4 } from 'gl-matrix';
import { gltfTraceMaterial } from './gltf-scene';
import type { PointLight, Sky, SunLight } from './lights';
import type { Material, Rgb } from './materials';
import { raceParts } from './race-geometry';
import type { CameraPose, SceneDescription, SceneObject } from './trace-scene';

/**
 * THE ADAPTER from a race to the tracer's scene. Geometry, materials and lights are `@nvmc/scene`'s
 * — the race meshes, `raceMaterials`/`carMaterials` and `raceLights`, the data the game's renderer
 * draws with — turned into the tracer's terms here: a material's base colour, roughness and
 * metalness become a Lambertian or a rough conductor, and the lights' relative strengths are scaled
 * to the tracer's units by the factors below (chosen by eye for a pleasant exposure at 1.0: the
 * shared data has no photometric units). Only the sky, the cameras and those scales are ours.
 */

/** From the shared lights' intensities to the tracer's units (also what `nvmc export` writes). */
export const raceLighting = {
  /** Irradiance of the sun at intensity 1, relative units (W/m²-like). */
  sunIrradiance: 3.2,
  /** The sun's angular radius: the real 0.27° widened a little so the soft shadow edges show. */
  sunAngularRadius: (0.5 * Math.PI) / 180,
  /** Scale of the race's sky colours as radiance. */
  skyScale: 0.9,
  /** A lamp's intensity (W/sr) at the shared light's intensity 1. */
  lampIntensity: 15,
  /** Radiance of an emissive surface (the lamp heads) per unit of the material's emission. */
  emissionRadiance: 2,
  /** Radiance of the tunnels' area lights per unit of the light's colour × intensity. */
  areaLightRadiance: 6,
} as const;

/** A shared material as the tracer's: metals (metalness ≥ ½) are GGX conductors, the rest Lambertian. */
export function traceMaterial(m: SceneMaterial): Material {
  const emission = m.emission.some((c) => c > 0)
    ? (m.emission.map((c) => c * raceLighting.emissionRadiance) as Rgb)
    : undefined;
  if (m.metalness >= 0.5)
    return {
      kind: 'conductor',
      f0: [...linearBaseColor(m)] as Rgb,
      roughness: m.roughness,
      ...(emission ? { emission } : {}),
    };
  return { kind: 'diffuse', albedo: [...linearBaseColor(m)] as Rgb, ...(emission ? { emission } : {}) };
}

export interface RaceSceneOptions {
  /** Put the player's car on the start line (default true). */
  car?: boolean;
  /**
   * The car as a fitted glTF model (`carModelFromModel`, as the client fits it: the built-in
   * assets/cars/nvmc-car.glb in `nvmc render`), its materials read as a glTF scene's — the windows
   * glass, the chrome a mirror-like conductor — instead of `@nvmc/scene`'s box car.
   */
  carModel?: CarModel;
  /**
   * Where the cars stand (each car's frame, column-major, as `CarState.frame`) and, where given, its
   * paint (linear RGB, for the model's paint materials): the game's photo mode puts every car where the
   * frame shows it. Without it one car stands on the start line.
   */
  cars?: readonly PlacedCar[];
  /** The sun and sky to light with, replacing the race's own (the game's time of day); null: no sun. */
  sun?: SunLight | null;
  sky?: Sky;
}

/** A car of the scene: where it stands and, optionally, its own paint. */
export interface PlacedCar {
  frame: ArrayLike<number>;
  paint?: Rgb;
}

/** The race as a scene: `@nvmc/scene` meshes, materials and lights. */
export function raceScene(race: Race, options: RaceSceneOptions = {}): SceneDescription {
  const { car = true, carModel } = options;
  const materials: Material[] = [];
  const byName = new Map<string, number>();
  const material = (name: string, m: Material) => {
    if (!byName.has(name)) byName.set(name, materials.push(m) - 1);
    return byName.get(name) as number;
  };
  const shared = (m: SceneMaterial) => material(m.name, traceMaterial(m));
  // The scenery's materials, keyed by the part names of race-meshes.ts (`tree.trunk`, `lamp.head`…).
  const partMaterial: Record<string, number> = {};
  for (const m of Object.values(raceMaterials(race))) partMaterial[m.name] = shared(m);
  const objects: SceneObject[] = raceParts(race).map((part) => {
    const index = partMaterial[part.name];
    if (index === undefined)
      throw new Error(`trace: race part "${part.name}" has no material in @nvmc/scene`);
    return { mesh: part.mesh, material: index };
  });
  const lights = raceLights(race);
  // The tunnels' area lights: a w × h rectangle in the light frame's x–z plane, shining down (−y) —
  // the race files' frames keep y vertical and sit the light under the tunnel roof. (lights.ts's
  // comment says x–y and −z; no renderer draws area lights yet to settle it. Kept as before.)
  for (const light of lights.filter((l): l is AreaLight => l.kind === 'area')) {
    const mesh = areaLightMesh(light);
    const radiance = light.color.map((c) => c * light.intensity * raceLighting.areaLightRadiance) as Rgb;
    objects.push({
      mesh,
      material: material(light.name, { kind: 'diffuse', albedo: [0.8, 0.8, 0.8], emission: radiance }),
    });
  }
  const placements: { place: mat4; paint?: Rgb }[] = !car
    ? []
    : options.cars
      ? options.cars.map((c) => ({ place: mat4.clone(c.frame as unknown as mat4), paint: c.paint }))
      : [{ place: startPlacement(race) }];
  for (const { place, paint } of placements) {
    if (carModel) {
      objects.push(
        ...modelCarObjects(carModel, place, (m) => {
          const own = paint && isPaintMaterial(m.name);
          const key = own ? `car model.${m.name}.${paint.join(',')}` : `car model.${m.name}`;
          return material(key, gltfTraceMaterial(own ? { ...m, baseColor: [...paint] } : m));
        }),
      );
    } else {
      const box = carMaterials();
      const body = paint
        ? material(
            `${box.body.name}.${paint.join(',')}`,
            traceMaterial({ ...box.body, baseColor: [...paint], baseColorSpace: 'linear' }),
          )
        : shared(box.body);
      objects.push(...carObjects(place, body, shared(box.wheel)));
    }
  }
  const sun = lights.find((l): l is DirectionalLight => l.kind === 'directional');
  return {
    objects,
    materials,
    sun: options.sun !== undefined ? options.sun : sun ? traceSun(sun) : null,
    sky: options.sky ?? raceSky(race),
    lamps: lights
      .filter((l): l is ScenePointLight => l.kind === 'point')
      .map(
        (lamp): PointLight => ({
          position: [...lamp.position],
          intensity: lamp.color.map((c) => c * lamp.intensity * raceLighting.lampIntensity) as Rgb,
        }),
      ),
    cameras: raceCameras(race),
  };
}

/** An area light as its emitting rectangle, in world space, facing down. */
export function areaLightMesh(light: AreaLight): Mesh {
  const [w, h] = light.size;
  const frame = mat4.clone(light.frame as unknown as mat4);
  // quad() lies in z = 0 facing +z: turn it to face −y, then size it and place it with the frame.
  const local = mat4.fromRotation(mat4.create(), Math.PI / 2, [1, 0, 0]);
  mat4.scale(local, local, [w / 2, h / 2, 1]);
  return { ...transformMesh(quad(), mat4.multiply(mat4.create(), frame, local)), name: light.name };
}

/** The shared sun as the tracer's disc; none below the horizon. */
function traceSun(sun: DirectionalLight): SunLight | null {
  const [x, y, z] = sun.direction;
  if (y <= 0) return null;
  const length = Math.hypot(x, y, z);
  return {
    direction: [x / length, y / length, z / length],
    irradiance: sun.color.map((c) => c * sun.intensity * raceLighting.sunIrradiance) as Rgb,
    angularRadius: raceLighting.sunAngularRadius,
  };
}

function raceSky(race: Race): Sky {
  const { zenithColor, horizonColor } = race.environment.sky;
  const s = raceLighting.skyScale;
  const ground = race.materials[race.groundSurface].color;
  return {
    kind: 'gradient',
    zenith: zenithColor.map((c) => c * s) as Rgb,
    horizon: horizonColor.map((c) => c * s) as Rgb,
    // Below the horizon: the ground lit by the sky, roughly.
    ground: ground.map((c) => c * 0.3) as Rgb,
  };
}

/** A material of a car model is its paint (what each car wears in its own colour) when its name says so. */
function isPaintMaterial(name: string): boolean {
  return /paint|body/i.test(name);
}

/** The box car placed by `place` (book frame: forward [sin θ, 0, cos θ]). */
function carObjects(place: mat4, body: number, wheel: number): SceneObject[] {
  const parts = carParts();
  const wheels: Mesh[] = parts.wheelOffsets.map((offset) =>
    transformMesh(parts.wheel, mat4.fromTranslation(mat4.create(), offset)),
  );
  return [
    { mesh: transformMesh(parts.body, place), material: body },
    { mesh: transformMesh(mergeMeshes(wheels), place), material: wheel },
  ];
}

/** The fitted model car's pieces in world space at the start, the wheels moved onto their hubs. */
export function placedCarPieces(race: Race, model: CarModel): { mesh: Mesh; material: SceneMaterial }[] {
  return carPiecesAt(model, startPlacement(race));
}

/** The fitted model car's pieces in world space where `place` (its frame) puts it, wheels on their hubs. */
export function carPiecesAt(model: CarModel, place: mat4): { mesh: Mesh; material: SceneMaterial }[] {
  const pieces = model.body.map((piece) => ({
    mesh: transformMesh(piece.mesh, place),
    material: piece.material,
  }));
  for (const wheel of model.wheels) {
    const onHub = mat4.translate(mat4.create(), place, [wheel.hub[0], wheel.hub[1], wheel.hub[2]]);
    for (const piece of wheel.pieces)
      pieces.push({ mesh: transformMesh(piece.mesh, onHub), material: piece.material });
  }
  return pieces;
}

function modelCarObjects(
  model: CarModel,
  place: mat4,
  materialIndex: (m: SceneMaterial) => number,
): SceneObject[] {
  return carPiecesAt(model, place).map((p) => ({
    mesh: p.mesh,
    material: materialIndex(p.material),
  }));
}

/** From the car frame to the world at the start position and heading. */
function startPlacement(race: Race): mat4 {
  const place = mat4.fromTranslation(mat4.create(), race.startPosition);
  return mat4.rotateY(place, place, race.startHeading);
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
