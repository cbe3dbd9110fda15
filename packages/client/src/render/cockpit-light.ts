import type { FrameLights } from './lighting/frame-lights';

/** Of the sky's light, the share that reaches the inside of the car through its windows. */
const skyShare = 0.5;
/** Of the sun's, the share that reaches it (through the windshield, off the dashboard). */
const sunShare = 0.2;
/** The darkest the cockpit gets: the instruments' glow at night. */
const instrumentGlow = 0.06;

function luminance([r, g, b]: readonly number[]): number {
  return 0.2126 * r + 0.7152 * g + 0.0722 * b;
}

/**
 * How bright the cockpit's fill is drawn (× its colour) in a lit frame: the light that comes in through
 * the windows (part of the sky's hemisphere light and of the sun's), exposed as the scene is, squeezed
 * into [0, 1) as a Reinhard curve would and scaled so that the noon sun gives about the colour the unlit
 * chapter 5 draws; at night it falls to the instruments' glow. The cockpit is drawn onto the screen after
 * tone mapping (book client 5.0's stencil), so it must follow the hour on its own.
 */
export function cockpitLight(lights: Pick<FrameLights, 'ambient' | 'directional' | 'exposure'>): number {
  const sun = lights.directional.reduce((sum, light) => sum + luminance(light.irradiance), 0);
  const inside = (skyShare * luminance(lights.ambient) + sunShare * sun) * lights.exposure;
  return Math.max(instrumentGlow, (2 * inside) / (1 + inside));
}
