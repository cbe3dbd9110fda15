import { blendModes } from '../../gl/gl-state';
import type { Frame, Pass, PassBuilder } from '../frame';
import type { TargetRef, ViewRef } from '../frame-graph';
import { flareKinds, placeFlares, sunNdc, sunNearScreen } from '../impostors/lens-flare-layout';
import flareFragment from '../shaders/lens-flare.frag.glsl?raw';
import flareVertex from '../shaders/lens-flare.vert.glsl?raw';

interface FlareResources {
  depth: TargetRef;
  camera: ViewRef;
}

/** Radius of the depth samples around the sun's pixel, as a fraction of the canvas's shorter side. */
const sampleRadiusFraction = 0.012;

/**
 * Book client 9.1 (chapter 9, the lens flare, 9.2.4): after the lit scene, screen-aligned sprites along
 * the line from the sun through the screen's centre, added to the frame (blending ONE, ONE) with the
 * depth test off. Where the book renders the scene's depth again from the eye into a texture, this pass
 * reads the depth the lit pass already wrote (`scene.depth`): its vertex shader samples it around the
 * sun and fades the flares by the fraction of the sun that shows, all on the GPU (no read-back).
 */
export class LensFlarePass implements Pass<FlareResources> {
  readonly name = 'lens-flare';

  setup(b: PassBuilder): FlareResources {
    const depth = b.read('scene.depth');
    b.write('screen.color');
    return { depth, camera: b.view('camera') };
  }

  execute(frame: Frame, { depth, camera }: FlareResources): void {
    const lights = frame.lights;
    if (!lights) return;
    const sunIndex = lights.list.directional.findIndex((light) => light.name === 'sun');
    if (sunIndex < 0) return;
    const sun = sunNdc(lights.directional[sunIndex].direction, camera.view.camera.projection);
    if (!sun || !sunNearScreen(sun)) return;
    const { state } = frame.context;
    const placed = placeFlares(sun, frame.width, frame.height);
    const rects = new Float32Array(placed.length * 4);
    const tints = new Float32Array(placed.length * 3);
    placed.forEach(({ flare, centre, halfSize }, i) => {
      rects.set([centre[0], centre[1], halfSize, flareKinds[flare.kind]], i * 4);
      tints.set(flare.tint, i * 3);
    });
    state.applyPipeline({
      depthTest: false,
      depthWrite: false,
      cullFace: 'none',
      blend: blendModes.additive,
      stencil: null,
    });
    const program = frame.programs.get({
      name: 'lens-flare',
      vertex: flareVertex,
      fragment: flareFragment,
      defines: { MAX_FLARES: placed.length },
    });
    program.use();
    program.setFloatArray('uRect', rects, 4);
    program.setFloatArray('uTint', tints, 3);
    program.setVec2('uViewport', [frame.width, frame.height]);
    program.setVec2('uSunPixel', [((sun[0] + 1) / 2) * frame.width, ((sun[1] + 1) / 2) * frame.height]);
    program.setFloat('uSampleRadius', sampleRadiusFraction * Math.min(frame.width, frame.height));
    depth.target.depth!.bind(0);
    program.setInt('uDepth', 0);
    state.bindVertexArray(null);
    state.drawArrays(state.gl.TRIANGLES, 6 * placed.length);
  }
}
