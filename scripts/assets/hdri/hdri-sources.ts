/**
 * Chapter 7's HDR skies (`skybox=` a name): which panorama of `@pmndrs/assets` (Poly Haven's CC0 HDRIs
 * as 512×256 half-float EXR, DWAB-compressed) each one is, how bright its sky is made in the renderer's
 * units (the mean luminance of its upper half, the sun taken out: chapter 6's clear day sky is about
 * 0.4) and how much of night it is (the street lamps, the headlights, the camera's night exposure).
 */
export interface HdriSource {
  name: string;
  /** The file under node_modules/@pmndrs/assets/hdri/ (a JavaScript module exporting a data: URL). */
  source: string;
  skyLuminance: number;
  night: number;
}

export const hdriSources: readonly HdriSource[] = [
  { name: 'day', source: 'sky.exr.js', skyLuminance: 0.3, night: 0 },
  { name: 'sunset', source: 'sunset.exr.js', skyLuminance: 0.25, night: 0.2 },
  { name: 'night', source: 'night.exr.js', skyLuminance: 0.012, night: 1 },
];
