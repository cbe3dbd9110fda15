import {
  aabb,
  type Model,
  mergeAabbs,
  type Material as SceneMaterial,
  transformMesh,
  worldMatrices,
} from '@nvmc/scene';
import type { PointLight, SunLight } from './lights';
import type { Material, Rgb } from './materials';
import type { CameraPose, SceneDescription, SceneObject } from './trace-scene';

/**
 * THE ADAPTER from a glTF scene (read by `@nvmc/scene/readers` into a `Model`) to the tracer's scene:
 * every mesh placed by its node's world matrix (book ch. 4, "Hierarchies of Frames"), the
 * metallic-roughness materials, emission (× KHR_materials_emissive_strength, already applied by the
 * reader) as radiance, KHR_lights_punctual lights and the perspective cameras. Units are taken as
 * they come — a point or spot light's candela as the tracer's W/sr, a directional light's lux as
 * irradiance, an emissive value as radiance — so a file's relative strengths survive and only
 * `--exposure` scales the picture.
 */

/** The name of the camera made when a file has none. */
export const defaultGltfCamera = 'default';

/** The real sun's angular radius, for a file's directional light: nearly hard shadows. */
const directionalAngularRadius = (0.27 * Math.PI) / 180;

export interface GltfSceneResult {
  description: SceneDescription;
  /** True when the default sky and sun were added (see `GltfSceneOptions`). */
  defaultLighting: boolean;
  /** Aspect ratio (width / height) by camera name, where the file gives one. */
  aspectRatios: Record<string, number>;
}

/**
 * A glTF material as the tracer's: metalness ≥ ½ a GGX conductor of f0 = base colour (glTF's metals
 * take their reflectance from the base colour), the rest Lambertian of that albedo (the dielectric's
 * specular layer is left out: the tracer has no coated material), `BLEND` materials smooth glass
 * tinted by the base colour (the built-in car's windows). Emission is kept as radiance.
 */
export function gltfTraceMaterial(m: SceneMaterial): Material {
  const emission = m.emission.some((c) => c > 0) ? ([...m.emission] as Rgb) : undefined;
  const extra = emission ? { emission } : {};
  if (m.alphaMode === 'blend')
    return { kind: 'dielectric', ior: 1.5, tint: [...m.baseColor] as Rgb, ...extra };
  if (m.metalness >= 0.5)
    return { kind: 'conductor', f0: [...m.baseColor] as Rgb, roughness: m.roughness, ...extra };
  return { kind: 'diffuse', albedo: [...m.baseColor] as Rgb, ...extra };
}

/** Column `c` (0 x, 1 y, 2 z, 3 translation) of a column-major 4×4 matrix. */
function column(m: Float32Array, c: number): Rgb {
  return [m[c * 4], m[c * 4 + 1], m[c * 4 + 2]];
}

function unit(v: Rgb, what: string): Rgb {
  const length = Math.hypot(v[0], v[1], v[2]);
  if (!(length > 0)) throw new Error(`trace: ${what} has a degenerate direction (a zero scale)`);
  return [v[0] / length, v[1] / length, v[2] / length];
}

export interface GltfSceneOptions {
  /**
   * The default sky and sun: `auto` (the default) adds them when the file has no KHR_lights_punctual
   * light — a model such as the built-in car brings only small emissive parts, and would be black —
   * `on` always, `off` never (a scene lit by its emissive surfaces alone).
   */
  defaultLight?: 'auto' | 'on' | 'off';
}

export const defaultLightModes = ['auto', 'on', 'off'] as const;

/** The scene of a glTF model: meshes, materials, lights, cameras (a default framing view when none). */
export function gltfScene(model: Model, { defaultLight = 'auto' }: GltfSceneOptions = {}): GltfSceneResult {
  const where = (what: string) => `trace: ${model.source}: ${what}`;
  const world = worldMatrices(model);
  const materials = model.materials.map(gltfTraceMaterial);
  const objects: SceneObject[] = [];
  const lamps: PointLight[] = [];
  const suns: { name: string; sun: SunLight }[] = [];
  const cameras: CameraPose[] = [];
  const aspectRatios: Record<string, number> = {};
  // Only the nodes reachable from the scene's roots are drawn (worldMatrices visits those).
  const visit = (index: number) => {
    const node = model.nodes[index];
    const matrix = world[index];
    if (node.mesh !== null)
      for (const primitive of model.meshes[node.mesh].primitives)
        if (primitive.mesh.indices.length > 0)
          objects.push({ mesh: transformMesh(primitive.mesh, matrix), material: primitive.material });
    if (node.light !== null) {
      const light = model.lights[node.light];
      const power = light.color.map((c) => c * light.intensity) as Rgb;
      // KHR_lights_punctual: at the node's origin, shining along its −z.
      const position = column(matrix, 3);
      const shining = unit(column(matrix, 2).map((c) => -c) as Rgb, `light "${light.name}"`);
      if (light.type === 'directional')
        suns.push({
          name: light.name,
          sun: {
            direction: shining.map((c) => -c) as Rgb,
            irradiance: power,
            angularRadius: directionalAngularRadius,
          },
        });
      else if (light.type === 'point') lamps.push({ position, intensity: power });
      else
        lamps.push({
          position,
          intensity: power,
          spot: {
            direction: shining,
            cosInner: Math.cos(light.innerConeAngle),
            cosOuter: Math.cos(light.outerConeAngle),
          },
        });
    }
    if (node.camera !== null) {
      const camera = model.cameras[node.camera];
      // Orthographic cameras are left out: the tracer's camera is a pinhole (book §11.2).
      if (camera.type === 'perspective' && camera.yfov !== null) {
        const eye = column(matrix, 3);
        const forward = unit(column(matrix, 2).map((c) => -c) as Rgb, `camera "${camera.name}"`);
        let name = camera.name;
        for (let k = 2; cameras.some((c) => c.name === name); k++) name = `${camera.name} ${k}`;
        cameras.push({
          name,
          eye,
          target: [eye[0] + forward[0], eye[1] + forward[1], eye[2] + forward[2]],
          up: unit(column(matrix, 1), `camera "${camera.name}"`),
          fovY: camera.yfov,
        });
        if (camera.aspectRatio) aspectRatios[name] = camera.aspectRatio;
      }
    }
    for (const child of node.children) visit(child);
  };
  for (const root of model.roots) visit(root);
  if (objects.length === 0) throw new Error(where('has no triangles to trace'));
  if (suns.length > 1)
    throw new Error(
      where(
        `has ${suns.length} directional lights (${suns.map((s) => `"${s.name}"`).join(', ')}); the tracer has one sun`,
      ),
    );
  const box = mergeAabbs(objects.map((o) => aabb(o.mesh.positions)));
  if (cameras.length === 0) cameras.push(framingCamera(box.min, box.max));
  const defaultLighting =
    defaultLight === 'on' || (defaultLight === 'auto' && lamps.length === 0 && suns.length === 0);
  if (defaultLighting && suns.length > 0)
    throw new Error(
      where("has a directional light of its own: the default sun cannot be added (use the file's)"),
    );
  return {
    description: {
      objects,
      materials,
      lamps,
      sun: defaultLighting ? defaultSun : (suns[0]?.sun ?? null),
      sky: defaultLighting ? defaultSky : null,
      cameras,
    },
    defaultLighting,
    aspectRatios,
  };
}

/** For a file with no light: chapter 7's two-colour sky and a sun high in front, on the left. */
const defaultSky = {
  kind: 'gradient',
  zenith: [0.35, 0.5, 0.8],
  horizon: [0.85, 0.9, 1],
  ground: [0.25, 0.24, 0.22],
} as const satisfies SceneDescription['sky'];
const defaultSun: SunLight = {
  direction: unit([0.4, 0.8, 0.45], 'the default sun'),
  irradiance: [2.6, 2.5, 2.3],
  angularRadius: (1 * Math.PI) / 180,
};

/**
 * A view of the whole box when the file has no camera: 45° high, from the front (glTF's +z) a
 * little to the right and above, far enough that the box's bounding sphere fits the height.
 */
export function framingCamera(min: ArrayLike<number>, max: ArrayLike<number>): CameraPose {
  const centre: Rgb = [(min[0] + max[0]) / 2, (min[1] + max[1]) / 2, (min[2] + max[2]) / 2];
  const radius = Math.max(1e-6, Math.hypot(max[0] - min[0], max[1] - min[1], max[2] - min[2]) / 2);
  const fovY = Math.PI / 4;
  const distance = (radius / Math.sin(fovY / 2)) * 1.05;
  const way = unit([0.55, 0.4, 1], 'the default camera');
  return {
    name: defaultGltfCamera,
    eye: way.map((c, a) => centre[a] + c * distance) as Rgb,
    target: centre,
    up: [0, 1, 0],
    fovY,
  };
}
