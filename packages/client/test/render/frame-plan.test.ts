import { mat4 } from 'gl-matrix';
import { describe, expect, it, vi } from 'vitest';
import type { GLContext } from '../../src/gl/context';
import type { DrawItem, Pass } from '../../src/render/frame';
import { framePasses, frameViews, type PassLookup, PassRegistry } from '../../src/render/frame-plan';
import { mirrorViews } from '../../src/render/mirror/rear-mirror';
import { presetSettings } from '../../src/settings/presets';

/** Passes by name only: the plan chooses and orders them, it never draws. */
const made: string[] = [];
const passes: PassLookup = (name) => {
  made.push(name);
  return { name, setup: () => null, execute: () => {} } as Pass;
};

const names = (list: Pass[]) => list.map((pass) => pass.name);
const camera = { view: mat4.create(), projection: mat4.create(), viewProjection: mat4.create() };

describe('the frame as passes chosen by the settings', () => {
  it("chapter 8's shadows: maps, volumes (8.5), or both for the split screen, before the lit scene", () => {
    const chapter8 = presetSettings('8');
    const plan = (values: Partial<typeof chapter8>) =>
      names(framePasses(passes, { ...chapter8, ...values }, 'chase')).filter((n) =>
        ['shadowMap', 'shadowVolumes', 'lit', 'litTextured'].includes(n),
      );
    const lit = chapter8.textures ? 'litTextured' : 'lit';
    expect(plan({ shadows: 'pcss' })).toEqual(['shadowMap', lit]);
    expect(plan({ shadows: 'volumes' })).toEqual(['shadowVolumes', lit]);
    expect(plan({ shadows: 'volumes', shadowCompare: true })).toEqual(['shadowMap', 'shadowVolumes', lit]);
    expect(plan({ shadows: 'pcf', shadowCompare: true })).toEqual(['shadowMap', 'shadowVolumes', lit]);
    expect(plan({ shadows: 'off', shadowCompare: true })).toEqual([lit]);
  });

  it("chapter 8's headlight and lamp shadows: their pass before the lit scene, when lit per pixel", () => {
    const chapter8 = presetSettings('8');
    expect(chapter8.headlightShadows).toBe(true);
    expect(chapter8.lampShadows).toBe(4);
    expect(presetSettings('full').headlightShadows).toBe(false);
    const plan = (values: Partial<typeof chapter8>) =>
      names(framePasses(passes, { ...chapter8, ...values }, 'chase')).filter((n) =>
        ['shadowMap', 'localShadows', 'lit', 'litTextured'].includes(n),
      );
    const lit = chapter8.textures ? 'litTextured' : 'lit';
    expect(plan({})).toEqual(['shadowMap', 'localShadows', lit]);
    expect(plan({ shadows: 'off' })).toEqual(['localShadows', lit]);
    expect(plan({ headlightShadows: false })).toEqual(['shadowMap', 'localShadows', lit]);
    expect(plan({ headlightShadows: false, lampShadows: 0 })).toEqual(['shadowMap', lit]);
    // Lit per vertex (Gouraud), nothing samples a map.
    expect(plan({ shading: 'gouraud' })).toEqual(['shadowMap', lit]);
  });

  it('chapter 2 draws the triangle alone, and asks the registry for no other pass', () => {
    made.length = 0;
    expect(names(framePasses(passes, presetSettings('2'), 'top'))).toEqual(['triangle']);
    expect(made).toEqual(['triangle']);
    expect(frameViews(presetSettings('2'), 'top', camera)).toEqual([]);
  });

  it('chapters 3 and 4 draw the filled scene and its wireframe', () => {
    expect(names(framePasses(passes, presetSettings('3'), 'top'))).toEqual(['flat', 'wireframe']);
    expect(names(framePasses(passes, presetSettings('4'), 'chase'))).toEqual(['flat', 'wireframe']);
    expect(names(framePasses(passes, { ...presetSettings('4'), wireframe: false }, 'chase'))).toEqual([
      'flat',
    ]);
  });

  it("chapter 5 masks the cockpit first and draws it last, in the driver's view only", () => {
    const five = presetSettings('5');
    expect(five.camera).toBe('driver');
    expect(names(framePasses(passes, five, 'driver'))).toEqual([
      'cockpitMask',
      'flat',
      'wireframe',
      'cockpit',
    ]);
    expect(frameViews(five, 'driver', camera)[0].options?.cockpitMask).toBe(true);
    expect(names(framePasses(passes, five, 'chase'))).toEqual(['flat', 'wireframe']);
    expect(frameViews(five, 'chase', camera)[0].options?.cockpitMask).toBe(false);
  });

  it('culls the camera view as the settings say', () => {
    const [view] = frameViews(
      { ...presetSettings('4'), frustumCulling: false, instancing: false },
      'top',
      camera,
    );
    expect(view).toMatchObject({ name: 'camera', frustumCulling: false, instancing: false });
  });

  it("leaves the player's own car out of the driver's view only (the eye is inside it)", () => {
    const item = (playerCar: boolean, group: DrawItem['group']) => ({ playerCar, group }) as DrawItem;
    const own = item(true, 'cars');
    const rival = item(false, 'cars');
    const lamp = item(false, 'treesAndLamps');
    const five = presetSettings('5');
    const driver = frameViews(five, 'driver', camera)[0].include!;
    expect([own, rival, lamp].map(driver)).toEqual([false, true, true]);
    expect(frameViews(five, 'chase', camera)[0].include).toBeUndefined();
    const noTrees = frameViews({ ...five, treesAndLamps: false }, 'driver', camera)[0].include!;
    expect([own, rival, lamp].map(noTrees)).toEqual([false, true, false]);
  });
});

describe('the pass registry: each pass loaded the first time a frame needs it', () => {
  it('is not ready until the passes asked for have loaded, loads each once, then makes them', async () => {
    const registry = new PassRegistry({} as GLContext);
    let loaded = 0;
    const onLoaded = () => {
      loaded++;
    };
    expect(registry.ready(['flat', 'wireframe'], onLoaded)).toBe(false);
    expect(registry.ready(['flat', 'wireframe'], onLoaded)).toBe(false);
    expect(() => registry.get('flat')).toThrow('render: pass "flat" is used before it is loaded');
    await vi.waitFor(() => expect(loaded).toBe(2));
    expect(registry.ready(['flat', 'wireframe'], onLoaded)).toBe(true);
    expect(registry.get('flat').name).toBe('flat');
    expect(registry.get('flat')).toBe(registry.get('flat'));
    // Nothing else was loaded or made: the triangle of chapter 2 is not.
    expect(registry.names().sort()).toEqual(['flat', 'wireframe']);
    expect(loaded).toBe(2);
  });
});

describe("chapter 7's mirror and reflections in the frame", () => {
  const seven = presetSettings('7');
  const frame = mat4.fromTranslation(mat4.create(), [5, 0, 3]);
  const driver = mat4.invert(mat4.create(), mat4.translate(mat4.create(), frame, [0, 1.2, 0])) as mat4;
  const mirror = mirrorViews(driver, frame);

  it('draws the image-based light, then the environment (lit with it), before the lit scene, the mirror after the sky, its glass after the cockpit', () => {
    expect(names(framePasses(passes, seven, 'driver'))).toEqual([
      'ibl',
      'environment',
      'litTextured',
      'sky',
      'mirror',
      'toneMap',
      'cockpitMask',
      'cockpit',
      'rearMirror',
    ]);
    const off = { ...seven, mirror: false, reflections: 'off' as const, ibl: false };
    expect(names(framePasses(passes, off, 'chase'))).toEqual(['litTextured', 'sky', 'toneMap']);
  });

  it("makes the image-based light before the lit scene, from the sky pass's cube, for the lit pass", () => {
    const list = framePasses(passes, { ...seven, mirror: false, reflections: 'off' as const }, 'chase');
    expect(names(list)).toEqual(['ibl', 'litTextured', 'sky', 'toneMap']);
    const ibl = list[0] as unknown as { sky: unknown };
    expect(ibl.sky).toBe(list[2]);
    expect(names(framePasses(passes, { ...seven, shading: 'gouraud' as const }, 'chase'))).not.toContain(
      'ibl',
    );
  });

  it("defines the mirror's view and the cube's six faces, each without the player's car", () => {
    const views = frameViews(seven, 'chase', camera, { mirror, carPosition: [5, 0, 3] });
    expect(views.map((v) => v.name)).toEqual([
      'camera',
      'mirror',
      'cube+x',
      'cube-x',
      'cube+y',
      'cube-y',
      'cube+z',
      'cube-z',
    ]);
    const player = { playerCar: true } as DrawItem;
    for (const view of views.slice(1)) expect(view.include!(player)).toBe(false);
    expect(views[1].camera).toBe(mirror.mirror);
    expect(frameViews({ ...seven, mirrorView: 'rear' }, 'chase', camera, { mirror })[1].camera).toBe(
      mirror.rear,
    );
    // The cube's centre is 1.5 m above the car (book client 7.4).
    const face = views[2].camera.view;
    const eye = mat4.invert(mat4.create(), face) as mat4;
    expect([eye[12], eye[13], eye[14]].map((v) => Math.round(v * 1e4) / 1e4)).toEqual([5, 1.5, 3]);
  });
});
