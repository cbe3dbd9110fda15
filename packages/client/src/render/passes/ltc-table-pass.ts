import { decodeLtcTable, type LtcTable } from '@nvmc/scene';
import ltcTableUrl from '../../../../../assets/ltc/cook-torrance.ltc?url';
import type { GLContext } from '../../gl/context';
import { DataTexture } from '../../gl/data-texture';
import type { Pass } from '../frame';
import { litTextureUnits } from '../texture-units';

/** The texture unit of the table in the lit pass. */
export const ltcTableUnit = litTextureUnits.ltcTable;

/** Fetches the fitted LTC table (npm run assets:ltc) the `areaLights=ltc` mode needs. */
export async function loadLtcTable(): Promise<LtcTable> {
  const response = await fetch(ltcTableUrl);
  if (!response.ok) throw new Error(`render: the LTC table ${ltcTableUrl} answered HTTP ${response.status}`);
  return decodeLtcTable(new Uint8Array(await response.arrayBuffer()), ltcTableUrl);
}

/**
 * The table of linearly transformed cosines as a float texture for the lit pass's rectangle lights
 * (`areaLights=ltc`, shaders/area-lights.glsl). A pass of its own only so the frame plan loads it — with
 * the fetch of its 32 KB file — when the setting asks for it, never at start; it draws nothing: the lit
 * pass binds its texture.
 */
export class LtcTablePass implements Pass<null> {
  readonly name = 'ltcTable';
  /** The unit the lit pass binds the table to (the lit pass imports only this pass's type: its chunk
   * loads when `areaLights=ltc` asks for it). */
  readonly unit = ltcTableUnit;
  readonly table: LtcTable;
  private readonly texture: DataTexture;

  constructor(context: GLContext, table: LtcTable) {
    this.table = table;
    // Two RGBA texels a cell: a row of the table is 2 · size texels.
    this.texture = new DataTexture(context, { format: 'rgba32f', width: 2 * table.size });
  }

  setup(): null {
    return null;
  }

  /** Uploads the table (again: a lost context gives the texture back empty) onto unit 0; the lit pass binds it after. */
  execute(): void {
    this.texture.upload(this.table.data, this.table.data.length);
  }

  bind(unit: number): void {
    this.texture.bind(unit);
  }
}
