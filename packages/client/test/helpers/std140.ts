/**
 * The members of `uniform <block> { … }` in a GLSL source, comments and precision qualifiers left out:
 * type, name and array length (1 when not an array; a define's name is looked up in `defines`).
 */
export function blockMembers(
  source: string,
  block: string,
  defines: Record<string, number> = {},
): { type: string; name: string; length: number; array: boolean }[] {
  const body = new RegExp(`uniform\\s+${block}\\s*\\{([^}]*)\\}`).exec(source.replace(/\/\/.*$/gm, ''));
  if (!body) throw new Error(`no ${block} block`);
  return [...body[1].matchAll(/(?:(?:lowp|mediump|highp)\s+)?(\w+)\s+(\w+)\s*(?:\[(\w+)\])?\s*;/g)].map(
    (m) => {
      const size = m[3] === undefined ? 1 : /^\d+$/.test(m[3]) ? Number(m[3]) : defines[m[3]];
      if (size === undefined) throw new Error(`array size ${m[3]} unknown`);
      return { type: m[1], name: m[2], length: size, array: m[3] !== undefined };
    },
  );
}

/**
 * std140's offsets (OpenGL ES 3.0 §2.12.6.4, the rules the GPU reads a block by), in floats: a scalar
 * aligns to 4 bytes, a vec2 to 8, a vec3 and a vec4 to 16 (a vec3 is 12 bytes, so a scalar may follow
 * in its last 4); an array's elements and a matrix's columns each take a whole vec4.
 */
export function std140Offsets(members: ReturnType<typeof blockMembers>): {
  offsets: Record<string, number>;
  floats: number;
} {
  const rule: Record<string, { align: number; size: number }> = {
    float: { align: 1, size: 1 },
    int: { align: 1, size: 1 },
    vec2: { align: 2, size: 2 },
    vec3: { align: 4, size: 3 },
    vec4: { align: 4, size: 4 },
    mat4: { align: 4, size: 16 },
  };
  const offsets: Record<string, number> = {};
  let at = 0;
  for (const { type, name, length, array } of members) {
    const r = rule[type];
    if (!r) throw new Error(`type ${type} not handled`);
    const align = array ? 4 : r.align;
    const size = array ? Math.ceil(r.size / 4) * 4 * length : r.size;
    at = Math.ceil(at / align) * align;
    offsets[name] = at;
    at += size;
  }
  return { offsets, floats: Math.ceil(at / 4) * 4 };
}
