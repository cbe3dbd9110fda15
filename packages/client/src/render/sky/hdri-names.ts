/**
 * The names of chapter 7's HDR skies (`skybox=day|sunset|night`; render/sky/hdri-skies.ts has their
 * suns, assets/hdri/ their panoramas): apart, so the settings know them without the table.
 */
export const hdriNames = ['day', 'sunset', 'night'] as const;
export type HdriName = (typeof hdriNames)[number];

/** True when the skybox setting names an HDRI. */
export function isHdriName(name: string): name is HdriName {
  return (hdriNames as readonly string[]).includes(name);
}
