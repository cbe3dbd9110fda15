import dayUrl from '../../../../../assets/hdri/day.hdr?url';
import nightUrl from '../../../../../assets/hdri/night.hdr?url';
import sunsetUrl from '../../../../../assets/hdri/sunset.hdr?url';
import type { Panorama } from './equirect';
import type { HdriName } from './hdri-names';
import { readRadianceHdr } from './radiance-hdr';

/** Each HDR sky's file (assets/hdri/, made by npm run assets:hdri; assets/README.md). */
const hdriUrls: Record<HdriName, string> = { day: dayUrl, sunset: sunsetUrl, night: nightUrl };

/** Fetches and decodes an HDR sky's panorama (loaded with its sky pass, never at start-up). */
export async function loadHdriSky(name: HdriName): Promise<Panorama> {
  const url = hdriUrls[name];
  const response = await fetch(url);
  if (!response.ok)
    throw new Error(`render: the HDR sky "${name}" (${url}) did not load: HTTP ${response.status}`);
  return readRadianceHdr(new Uint8Array(await response.arrayBuffer()), url);
}
