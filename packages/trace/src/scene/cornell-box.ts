import { type Mesh, sphere, transformMesh } from '@nvmc/scene';
import { mat4 } from 'gl-matrix';
import type { Material, Rgb } from './materials';
import type { SceneDescription } from './trace-scene';

/**
 * The Cornell Box as published by the Cornell University Program of Computer Graphics ("The Cornell
 * Box", its data page, graphics.cornell.edu/online/box/data.html): every quad below is their vertex
 * list in millimetres (x left, y up, z into the box), scaled to metres; the camera is theirs (at
 * (278, 273, −800) mm, looking +z, 35 mm lens on a 25 mm film: a field of view of
 * 2·atan(12.5/35) = 39.3°). They give the colours as measured spectra (reflectance of the white,
 * red and green paints, emission of the light, 400–700 nm); the RGB values below are the usual
 * reduction of those spectra used by RGB renderers' versions of the scene (pbrt-v4's and
 * Mitsuba's test scenes, after Bitterli's rendering resources), not our own fit.
 */
const quads: Record<string, number[][]> = {
  floor: [
    [552.8, 0, 0],
    [0, 0, 0],
    [0, 0, 559.2],
    [549.6, 0, 559.2],
  ],
  ceiling: [
    [556, 548.8, 0],
    [556, 548.8, 559.2],
    [0, 548.8, 559.2],
    [0, 548.8, 0],
  ],
  back: [
    [549.6, 0, 559.2],
    [0, 0, 559.2],
    [0, 548.8, 559.2],
    [556, 548.8, 559.2],
  ],
  green: [
    [0, 0, 559.2],
    [0, 0, 0],
    [0, 548.8, 0],
    [0, 548.8, 559.2],
  ],
  red: [
    [552.8, 0, 0],
    [549.6, 0, 559.2],
    [556, 548.8, 559.2],
    [556, 548.8, 0],
  ],
  // Lowered 0.5 mm below the ceiling so the light and the ceiling never share a plane.
  light: [
    [343, 548.3, 227],
    [343, 548.3, 332],
    [213, 548.3, 332],
    [213, 548.3, 227],
  ],
};

const shortBlock = [
  [
    [130, 165, 65],
    [82, 165, 225],
    [240, 165, 272],
    [290, 165, 114],
  ],
  [
    [290, 0, 114],
    [290, 165, 114],
    [240, 165, 272],
    [240, 0, 272],
  ],
  [
    [130, 0, 65],
    [130, 165, 65],
    [290, 165, 114],
    [290, 0, 114],
  ],
  [
    [82, 0, 225],
    [82, 165, 225],
    [130, 165, 65],
    [130, 0, 65],
  ],
  [
    [240, 0, 272],
    [240, 165, 272],
    [82, 165, 225],
    [82, 0, 225],
  ],
];

const tallBlock = [
  [
    [423, 330, 247],
    [265, 330, 296],
    [314, 330, 456],
    [472, 330, 406],
  ],
  [
    [423, 0, 247],
    [423, 330, 247],
    [472, 330, 406],
    [472, 0, 406],
  ],
  [
    [472, 0, 406],
    [472, 330, 406],
    [314, 330, 456],
    [314, 0, 456],
  ],
  [
    [314, 0, 456],
    [314, 330, 456],
    [265, 330, 296],
    [265, 0, 296],
  ],
  [
    [265, 0, 296],
    [265, 330, 296],
    [423, 330, 247],
    [423, 0, 247],
  ],
];

export const cornellColours = {
  white: [0.725, 0.71, 0.68],
  red: [0.63, 0.065, 0.05],
  green: [0.14, 0.45, 0.091],
  lightEmission: [17, 12, 4],
} as const satisfies Record<string, Rgb>;

const millimetre = 0.001;

/** Quads (4 corners each, in order round the quad) as one flat-shaded mesh of two triangles per quad. */
function quadsMesh(list: number[][][], name: string): Mesh {
  const positions: number[] = [];
  const indices: number[] = [];
  for (const q of list) {
    const base = positions.length / 3;
    for (const corner of q) positions.push(...corner.map((c) => c * millimetre));
    indices.push(base, base + 1, base + 2, base, base + 2, base + 3);
  }
  return { positions: Float32Array.from(positions), indices: Uint32Array.from(indices), name };
}

export interface CornellBoxOptions {
  /**
   * Not the published box: its tall block replaced by a glass sphere (radius 0.1 m, index 1.5) for
   * the caustic of `--method photons` (`--scene cornell-glass`).
   */
  glassSphere?: boolean;
}

/** The Cornell Box: five walls, the two blocks and the ceiling light, with the published camera. */
export function cornellBox({ glassSphere = false }: CornellBoxOptions = {}): SceneDescription {
  const materials: Material[] = [
    { kind: 'diffuse', albedo: [...cornellColours.white] },
    { kind: 'diffuse', albedo: [...cornellColours.red] },
    { kind: 'diffuse', albedo: [...cornellColours.green] },
    { kind: 'diffuse', albedo: [0.78, 0.78, 0.78], emission: [...cornellColours.lightEmission] },
    { kind: 'dielectric', ior: 1.5 },
  ];
  const [white, red, green, light, glass] = [0, 1, 2, 3, 4];
  const ball = sphere({ subdivisions: 4 });
  const radius = 0.1;
  const sphereMesh = transformMesh(
    ball,
    mat4.fromRotationTranslationScale(
      mat4.create(),
      [0, 0, 0, 1],
      [0.37, radius, 0.33],
      [radius, radius, radius],
    ),
  );
  return {
    objects: [
      { mesh: quadsMesh([quads.floor, quads.ceiling, quads.back], 'walls'), material: white },
      { mesh: quadsMesh([quads.red], 'red wall'), material: red },
      { mesh: quadsMesh([quads.green], 'green wall'), material: green },
      { mesh: quadsMesh([quads.light], 'light'), material: light },
      { mesh: quadsMesh(shortBlock, 'short block'), material: white },
      glassSphere
        ? { mesh: { ...sphereMesh, name: 'glass sphere' }, material: glass }
        : { mesh: quadsMesh(tallBlock, 'tall block'), material: white },
    ],
    materials,
    sky: null,
    cameras: [
      {
        name: 'cornell',
        eye: [0.278, 0.273, -0.8],
        target: [0.278, 0.273, 0],
        up: [0, 1, 0],
        fovY: 2 * Math.atan(12.5 / 35),
      },
    ],
  };
}
