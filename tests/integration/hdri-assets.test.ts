import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { equirectUv } from '../../packages/client/src/render/sky/equirect';
import { readRadianceHdr } from '../../packages/client/src/render/sky/radiance-hdr';
import { hdriFiles } from '../../scripts/assets/hdri/hdri-files';
import { hdriSky } from '../../scripts/assets/hdri/hdri-sky';
import { writeRadianceHdr } from '../../scripts/assets/hdri/radiance-encode';

const luminance = (rgb: ArrayLike<number>, k: number) =>
  0.2126 * rgb[k] + 0.7152 * rgb[k + 1] + 0.0722 * rgb[k + 2];

// Chapter 7's HDR skies are made by a script (npm run assets:hdri) from @pmndrs/assets' CC0 EXRs and
// committed: the same sources write the same bytes, the committed files are what they write.
describe('scripts/assets/make-hdri.ts', () => {
  it('writes every file the same twice, the committed assets/hdri/ files are up to date and small', () => {
    const first = hdriFiles();
    const second = hdriFiles();
    let total = 0;
    for (const [index, [name, bytes]] of first.entries()) {
      expect(Buffer.from(bytes).equals(Buffer.from(second[index][1])), name).toBe(true);
      const path = fileURLToPath(new URL(`../../assets/hdri/${name}`, import.meta.url));
      expect(
        Buffer.from(bytes).equals(readFileSync(path)),
        `${name}: run npm run assets:hdri and commit`,
      ).toBe(true);
      total += bytes.length;
    }
    expect(first.map(([name]) => name)).toEqual(['day.hdr', 'sunset.hdr', 'night.hdr', 'skies.json']);
    // Fetched only when chosen, but still: under 1.5 MB for the three.
    expect(total).toBeLessThan(1.5 * 1024 * 1024);
  });

  it('reads back what it writes within RGBE precision (one in 2^8 of the texel brightest channel)', () => {
    const width = 40;
    const height = 3;
    const rgb = new Float32Array(width * height * 3);
    // Runs (a flat stretch), literals (a ramp), zeros and a range of exponents.
    for (let k = 0; k < width * height; k++) {
      const x = k % width;
      const level = x < 10 ? 0.5 : x < 12 ? 0 : 2 ** ((x - 20) / 2);
      rgb.set([level, level * 0.5, level * (1 + Math.floor(k / width))], k * 3);
    }
    const back = readRadianceHdr(writeRadianceHdr(width, height, rgb), 'the test picture');
    expect([back.width, back.height]).toEqual([width, height]);
    for (let k = 0; k < width * height; k++) {
      const peak = Math.max(rgb[k * 3], rgb[k * 3 + 1], rgb[k * 3 + 2]);
      for (let c = 0; c < 3; c++)
        expect(Math.abs(back.rgb[k * 3 + c] - rgb[k * 3 + c])).toBeLessThanOrEqual(peak / 256);
    }
  });

  it('says what is wrong with a file that is not a Radiance picture', () => {
    expect(() => readRadianceHdr(new TextEncoder().encode('P6\n1 1\n255\n'), 'x.hdr')).toThrow(
      /x\.hdr: not a Radiance file/,
    );
    const good = writeRadianceHdr(8, 2, new Float32Array(48).fill(1));
    expect(() => readRadianceHdr(good.subarray(0, good.length - 3), 'cut.hdr')).toThrow(/cut\.hdr: it ends/);
  });

  it("takes the sun out of the panorama into the light: towards the brightest region, the rest scaled to the sky's level", () => {
    // A grey sky and ground with a small hot disc 30° above the horizon towards +x.
    const width = 64;
    const height = 32;
    const rgb = new Float32Array(width * height * 3).fill(1);
    const sun = [Math.cos(Math.PI / 6), Math.sin(Math.PI / 6), 0];
    const [u, v] = equirectUv(sun);
    const [i, j] = [Math.floor(u * width), Math.floor(v * height)];
    rgb.fill(1000, (j * width + i) * 3, (j * width + i) * 3 + 3);
    const { panorama, sun: light } = hdriSky(
      { name: 't', source: '', skyLuminance: 0.5, night: 0 },
      { width, height, rgb },
    );
    const d = light.sunDirection;
    expect(d[0] * sun[0] + d[1] * sun[1] + d[2] * sun[2]).toBeGreaterThan(Math.cos((8 * Math.PI) / 180));
    expect(light.sunIrradiance[0]).toBeGreaterThan(0);
    // Nothing hot is left: every texel at most 8× the sky's median, in the new units 0.5.
    let peak = 0;
    for (let k = 0; k < width * height; k++) peak = Math.max(peak, luminance(panorama.rgb, k * 3));
    expect(peak).toBeLessThanOrEqual(8 * 0.5 + 1e-5);
    expect(luminance(light.skyRadiance, 0)).toBeCloseTo(0.5, 3);
    // A constant upper half of radiance L gives a surface facing up E = π L.
    expect(light.ambientIrradiance[1]).toBeCloseTo(Math.PI * 0.5, 1);
  });
});
