import { hdriSky, readPmndrsHdri } from './hdri-sky';
import { hdriSources } from './hdri-sources';
import { writeRadianceHdr } from './radiance-encode';

/**
 * Every file of assets/hdri/ as `npm run assets:hdri` writes it: each HDR sky's Radiance .hdr and the
 * suns' table skies.json (the client's render/sky/hdri-skies.ts reads it).
 */
export function hdriFiles(): [string, Uint8Array][] {
  const files: [string, Uint8Array][] = [];
  const table: Record<string, unknown> = {};
  for (const source of hdriSources) {
    const { panorama, sun } = hdriSky(source, readPmndrsHdri(source.source));
    files.push([`${source.name}.hdr`, writeRadianceHdr(panorama.width, panorama.height, panorama.rgb)]);
    table[source.name] = sun;
  }
  // Each triple on one line, as the repository's formatter (Biome) writes JSON.
  const json = JSON.stringify(table, null, 2).replace(
    /\[\s+([^\]]*?)\s+\]/g,
    (_, inner: string) => `[${inner.split(/,\s+/).join(', ')}]`,
  );
  files.push(['skies.json', new TextEncoder().encode(`${json}\n`)]);
  return files;
}
