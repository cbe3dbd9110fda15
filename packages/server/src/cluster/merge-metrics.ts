/**
 * One `/metrics` page from every worker's (`nvmc start --workers`): each sample gets a `worker`
 * label, and the samples of one metric family stay together under one HELP and TYPE, as the
 * Prometheus text format requires.
 */
export function mergeMetrics(pages: { worker: number; text: string }[]): string {
  const families = new Map<string, { header: string[]; samples: string[] }>();
  for (const { worker, text } of pages) {
    let family: { header: string[]; samples: string[] } | undefined;
    for (const line of text.split('\n')) {
      if (line === '') continue;
      const described = /^# (HELP|TYPE) (\S+)/.exec(line);
      if (described) {
        const name = described[2];
        family = families.get(name);
        if (!family) {
          family = { header: [], samples: [] };
          families.set(name, family);
        }
        if (
          family.header.length < 2 &&
          !family.header.some((seen) => seen.startsWith(`# ${described[1]} `))
        ) {
          family.header.push(line);
        }
        continue;
      }
      if (line.startsWith('#') || !family) continue;
      family.samples.push(withWorkerLabel(line, worker));
    }
  }
  const lines: string[] = [];
  for (const { header, samples } of families.values()) lines.push(...header, ...samples);
  return `${lines.join('\n')}\n`;
}

/** `name{a="b"} 1` → `name{worker="2",a="b"} 1`; `name 1` → `name{worker="2"} 1`. */
function withWorkerLabel(sample: string, worker: number): string {
  const match = /^([a-zA-Z_:][a-zA-Z0-9_:]*)(\{[^}]*\})?(\s.*)$/.exec(sample);
  if (!match) return sample;
  const [, name, labels, rest] = match;
  const inner = labels ? labels.slice(1, -1) : '';
  return `${name}{worker="${worker}"${inner ? `,${inner}` : ''}}${rest}`;
}
