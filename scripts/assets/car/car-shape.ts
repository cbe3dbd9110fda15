import { defaultArcadeSpec } from '@nvmc/core';
import { type Mesh, mergeMeshes, transformMesh } from '@nvmc/scene';
import { mat4 } from 'gl-matrix';
import { gridMesh, keyCurve, superellipse } from './surfaces';

/**
 * The built-in car's shape: a stylised two-seat sports car in the car frame of `@nvmc/scene`
 * (forward +z, left +x, up +y, the ground at y = 0, metres), as long and as wide as the physics car
 * (`defaultArcadeSpec`: 4.4 m × 1.8 m) with its wheels on the spec's axles, so the fit to the car's
 * box is the identity.
 *
 * The body is a loft (book chapter 3, "Parametric Surfaces"): a superellipse section, rounded like a
 * pressed panel, swept from the tail to the nose, its width, its top (tail, rear deck, waist, bonnet,
 * nose) and its bottom (raised over each wheel into an arch) changing along the way, its ends pinched
 * shut. The cabin is a second, narrower loft on top; its upper middle is the painted roof, the rest
 * glass. Wheels are lathes (a profile revolved about the axle) with five spokes.
 */

const spec = defaultArcadeSpec;
export const carLength = spec.length;
export const carWidth = spec.width;
export const wheelRadius = spec.wheelRadius;
export const wheelWidth = 0.24;
const halfLength = carLength / 2;
const frontAxle = spec.centreToFrontAxle;
const rearAxle = -spec.centreToRearAxle;
/** Hubs across the car: the tyres' outer faces flush with the spec's width. */
export const hubX = carWidth / 2 - wheelWidth / 2;

export interface CarPart {
  mesh: Mesh;
  /** Name of the material (car-materials.ts). */
  material: string;
}

// The body's long profile, key points (z, y) from the tail to the nose.
const bodyTop = keyCurve([
  [-halfLength, 0.74],
  [-1.85, 0.9],
  [-1.3, 0.93],
  [-0.7, 0.9],
  [0.5, 0.84],
  [1.3, 0.76],
  [halfLength, 0.56],
]);
const bodyBottomBase = 0.2;
/** Wheel arches: circles about a point on the sill line under each hub, clear of the tyre. */
const archRadius = 0.55;
function bodyBottom(z: number): number {
  let y = bodyBottomBase;
  for (const axle of [frontAxle, rearAxle]) {
    const d = z - axle;
    if (Math.abs(d) < archRadius) y = Math.max(y, bodyBottomBase + Math.sqrt(archRadius ** 2 - d * d));
  }
  return y;
}
/** Half-width: wider over the wheels (the wings), narrower at the doors and towards the ends. */
const bodyHalfWidth = (z: number): number => {
  const wing = (axle: number) => 0.03 * Math.exp(-(((z - axle) / 0.45) ** 2));
  return (
    keyCurve([
      [-halfLength, 0.82],
      [-1.6, 0.87],
      [0, 0.86],
      [1.6, 0.87],
      [halfLength, 0.78],
    ])(z) +
    wing(frontAxle) +
    wing(rearAxle)
  );
};
/** Pinches the ends shut: 1 in the middle, falling to 0 at the nose and the tail (a superellipse in plan). */
const endPinch = (z: number): number => Math.max(0, 1 - Math.abs(z / halfLength) ** 7) ** (1 / 7);

function bodySurface(u: number, v: number): [number, number, number] {
  const z = -halfLength + v * carLength;
  const [cx, cy] = superellipse(u, 3.2);
  const k = endPinch(z);
  const top = bodyTop(z);
  const bottom = bodyBottom(z);
  const centre = (top + bottom) / 2;
  const halfHeight = ((top - bottom) / 2) * k;
  // The panel's section bulges more at its shoulder (upper half) than along the sill.
  const width = bodyHalfWidth(z) * k * (cy > 0 ? 1 - 0.08 * cy * cy : 1);
  return [width * cx, centre + halfHeight * cy, z];
}

// The cabin: from the base of the rear window to the base of the windscreen.
const cabinRear = -1.55;
const cabinFront = 0.75;
const roofFront = 0.02;
const roofRear = -0.75;
const cabinTop = keyCurve([
  [cabinRear, 0.84],
  [-1.05, 1.1],
  [roofRear, 1.2],
  [-0.3, 1.23],
  [roofFront, 1.21],
  [0.45, 1.03],
  [cabinFront, 0.82],
]);
/** The cabin's foot sits a little inside the body, so no gap shows at the waist. */
const cabinBottom = (z: number) => bodyTop(z) - 0.06;

function cabinSurface(u: number, v: number): [number, number, number] {
  const z = cabinRear + v * (cabinFront - cabinRear);
  const [cx, cy] = superellipse(u, 3);
  const top = Math.max(cabinTop(z), cabinBottom(z));
  const bottom = cabinBottom(z);
  const height = top - bottom;
  const y = bottom + height * (cy + 1) * 0.5;
  // Tumblehome: the side glass leans in towards the roof.
  const halfWidth = 0.74 - 0.16 * ((cy + 1) / 2);
  return [halfWidth * cx, y, z];
}

/** The roof panel and the pillars beside the glass are paint: the upper middle of the cabin's grid. */
function isRoof(u: number, v: number): boolean {
  const z = cabinRear + v * (cabinFront - cabinRear);
  const [cx, cy] = superellipse(u, 3);
  const onTop = cy > 0.55 && Math.abs(cx) < 0.85;
  const pillar = cy > 0 && Math.abs(cx) > 0.55 && (z > 0.05 || z < -1.0);
  return (onTop && z > roofRear && z < roofFront) || pillar;
}

/** A mesh moved by translation, scale (a unit sphere to an ellipsoid) and an optional rotation about x. */
function placed(
  mesh: Mesh,
  at: [number, number, number],
  scale: [number, number, number],
  name: string,
): Mesh {
  const m = mat4.fromTranslation(mat4.create(), at);
  mat4.scale(m, m, scale);
  return { ...transformMesh(mesh, m), name };
}

/** A unit sphere with UVs, its poles on z (what the lamps, mirrors and spokes are scaled from). */
function ball(around = 16, along = 10): Mesh {
  return gridMesh(
    (u, v) => {
      const a = 2 * Math.PI * u;
      const ring = Math.sin(Math.PI * v);
      return [ring * Math.cos(a), ring * Math.sin(a), -Math.cos(Math.PI * v)];
    },
    'ball',
    { around, along },
  );
}

/** A capped tube along z, centred at `at` (exhaust tips, the grille bar turned onto x). */
function tube(radius: number, length: number, name: string): Mesh {
  return gridMesh(
    (u, v) => {
      const a = 2 * Math.PI * u;
      // v in [0, 1]: the back cap (0…0.1), the tube, the front cap (0.9…1), shut at both ends.
      const r = v < 0.1 ? (v / 0.1) * radius : v > 0.9 ? ((1 - v) / 0.1) * radius : radius;
      const z = v < 0.1 ? -length / 2 : v > 0.9 ? length / 2 : -length / 2 + ((v - 0.1) / 0.8) * length;
      return [r * Math.cos(a), r * Math.sin(a), z];
    },
    name,
    { around: 10, along: 6 },
  );
}

/** The body's parts, each with its material's name. */
export function bodyParts(): CarPart[] {
  const body = gridMesh(bodySurface, 'body', { around: 24, along: 52 });
  const cabin = { around: 20, along: 24 };
  const glass = gridMesh(cabinSurface, 'glass', { ...cabin, keep: (u, v) => !isRoof(u, v) });
  const roof = gridMesh(cabinSurface, 'roof', { ...cabin, keep: isRoof });
  const sphere = ball(12, 8);
  const lamps = (y: number, z: number, x: number, size: [number, number, number], name: string) =>
    mergeMeshes([placed(sphere, [x, y, z], size, name), placed(sphere, [-x, y, z], size, name)], name);
  const headlights = lamps(0.56, 1.98, 0.5, [0.17, 0.06, 0.14], 'headlights');
  const tailLights = lamps(0.77, -2.06, 0.5, [0.2, 0.05, 0.08], 'tailLights');
  const grilleTurn = mat4.fromTranslation(mat4.create(), [0, 0.36, 2.12]);
  mat4.rotateY(grilleTurn, grilleTurn, Math.PI / 2);
  const grille = { ...transformMesh(tube(0.03, 0.9, 'grille'), grilleTurn), name: 'grille' };
  const exhausts = mergeMeshes(
    [0.32, -0.32].map((x) => ({
      ...transformMesh(tube(0.045, 0.2, 'exhaust'), mat4.fromTranslation(mat4.create(), [x, 0.27, -2.1])),
    })),
    'exhausts',
  );
  const mirrors = lamps(0.96, 0.55, 0.82, [0.08, 0.05, 0.06], 'mirrors');
  // A dark splitter under the nose and a diffuser under the tail: the trim colour.
  const splitter = placed(sphere, [0, 0.2, 1.75], [0.72, 0.04, 0.4], 'splitter');
  const diffuser = placed(sphere, [0, 0.25, -1.95], [0.7, 0.05, 0.22], 'diffuser');
  // A black panel across the tail the lamps sit on, so they show on any paint (red on red included).
  const tailPanel = placed(sphere, [0, 0.76, -2.02], [0.74, 0.075, 0.1], 'tailPanel');
  return [
    { mesh: { ...body, name: 'body' }, material: 'paint' },
    { mesh: roof, material: 'paint' },
    { mesh: glass, material: 'glass' },
    { mesh: headlights, material: 'headlight' },
    { mesh: tailLights, material: 'tailLight' },
    { mesh: mergeMeshes([grille, exhausts, mirrors], 'chrome'), material: 'chrome' },
    { mesh: mergeMeshes([splitter, diffuser, tailPanel], 'trim'), material: 'trim' },
  ];
}

/** The tyre: a rounded section (a superellipse in r and x) revolved about the axle (x). */
function tyre(): Mesh {
  const inner = 0.22;
  return gridMesh(
    (u, v) => {
      const [cx, cy] = superellipse(u, 3);
      const r = (wheelRadius + inner) / 2 + ((wheelRadius - inner) / 2) * cx;
      const x = (wheelWidth / 2) * cy;
      const a = 2 * Math.PI * v;
      return [x, r * Math.cos(a), r * Math.sin(a)];
    },
    'tyre',
    { around: 12, along: 32 },
  );
}

/** The rim: a dished disc on each face, a hub cap and five spokes on each (so the spin shows). */
function rim(): Mesh {
  const dish = (side: number) =>
    gridMesh(
      (u, v) => {
        const a = 2 * Math.PI * u;
        const r = 0.225 * v;
        // Dished: the centre sits in, the lip out.
        const x = side * (0.06 + 0.035 * v * v);
        return [x, r * Math.sin(a), r * Math.cos(a)];
      },
      'rim',
      { around: 20, along: 3, flip: side < 0 },
    );
  const sphere = ball(6, 4);
  const spokes: Mesh[] = [];
  for (const side of [1, -1]) {
    for (let k = 0; k < 5; k++) {
      const a = (2 * Math.PI * k) / 5;
      const m = mat4.fromTranslation(mat4.create(), [side * 0.095, 0, 0]);
      mat4.rotateX(m, m, a);
      mat4.translate(m, m, [0, 0.12, 0]);
      mat4.scale(m, m, [0.02, 0.1, 0.028]);
      spokes.push({ ...transformMesh(sphere, m), name: 'spoke' });
    }
    spokes.push(placed(sphere, [side * 0.1, 0, 0], [0.02, 0.05, 0.05], 'hub'));
  }
  return mergeMeshes([dish(1), dish(-1), ...spokes], 'rim');
}

/** One wheel, centred on its hub, its axle along x: the tyre and the rim with their materials. */
export function wheelParts(): CarPart[] {
  return [
    { mesh: tyre(), material: 'tyre' },
    { mesh: rim(), material: 'rim' },
  ];
}

/** The wheels' nodes: name and hub, front-left, front-right, rear-left, rear-right. */
export const wheelHubs: readonly { name: string; hub: [number, number, number] }[] = [
  { name: 'wheel.frontLeft', hub: [hubX, wheelRadius, frontAxle] },
  { name: 'wheel.frontRight', hub: [-hubX, wheelRadius, frontAxle] },
  { name: 'wheel.rearLeft', hub: [hubX, wheelRadius, rearAxle] },
  { name: 'wheel.rearRight', hub: [-hubX, wheelRadius, rearAxle] },
];
