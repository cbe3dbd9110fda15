import type { Declarations } from './frame-graph';
import { lastWriterOf } from './frame-graph';

/**
 * The frame as text, one line per pass in order with the attachments it reads and writes (the frame
 * graph of STYLE.md, "The frame graph, by example"), and where the screen is put on the canvas: what
 * the `frameGraph` setting prints, so a learner sees which buffers each technique of the chapter touches.
 */
export function describeFrame(d: Pick<Declarations, 'passNames' | 'accesses'>): string[] {
  const lines: string[] = [];
  const present = lastWriterOf(d, 'screen');
  d.passNames.forEach((name, pass) => {
    const of = (kind: 'read' | 'write') => [
      ...new Set(d.accesses.filter((a) => a.pass === pass && a.kind === kind).map((a) => a.attachment)),
    ];
    const reads = of('read');
    const writes = of('write');
    lines.push(
      `${pass + 1}. ${name}: reads ${reads.length > 0 ? reads.join(', ') : 'nothing'}; writes ${writes.length > 0 ? writes.join(', ') : 'nothing'}`,
    );
    if (pass === present) lines.push('   then the renderer copies screen.color onto the canvas');
  });
  return lines;
}
