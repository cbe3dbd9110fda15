import { describe, expect, it } from 'vitest';
import { FrameGraph } from '../../src/ui/frame-graph';
import { FrameStats } from '../../src/ui/frame-stats';

/** A document whose one canvas counts its 2D context's calls (the unit tests run without a DOM). */
function countingDocument() {
  const calls = { fillRect: 0, drawImage: 0 };
  const context = {
    fillStyle: '',
    globalCompositeOperation: 'source-over',
    fillRect: () => {
      calls.fillRect++;
    },
    drawImage: () => {
      calls.drawImage++;
    },
  };
  const canvas = { width: 0, height: 0, className: '', style: {}, getContext: () => context };
  const document = { createElement: () => canvas } as unknown as Document;
  return { document, calls };
}

describe('the HUD frame graph draws only the new frames (ui/frame-graph.ts)', () => {
  it('draws every column once, then scrolls and draws one column per frame recorded', () => {
    const { document, calls } = countingDocument();
    const graph = new FrameGraph(document, { width: 160 });
    const stats = new FrameStats({ capacity: 240 });
    for (let k = 0; k < 200; k++) stats.record(16.7, 2, null);
    graph.draw(stats);
    expect(graph.columnsDrawn).toBe(160);
    // Background, two bars per column and the budget line.
    expect(calls.fillRect).toBe(1 + 2 * 160 + 1);
    calls.fillRect = 0;
    for (let frame = 0; frame < 100; frame++) {
      stats.record(16.7, 2, null);
      graph.draw(stats);
      expect(graph.columnsDrawn).toBe(1);
    }
    expect(calls.drawImage).toBe(100);
    expect(calls.fillRect).toBe(100 * (1 + 2 + 1));
  });

  it('draws nothing when no frame was recorded (paused), and all again after the stats are cleared', () => {
    const { document, calls } = countingDocument();
    const graph = new FrameGraph(document, { width: 160 });
    const stats = new FrameStats();
    stats.record(16.7, 2, 1);
    graph.draw(stats);
    calls.fillRect = 0;
    graph.draw(stats);
    expect(graph.columnsDrawn).toBe(0);
    expect(calls.fillRect).toBe(0);
    stats.clear();
    graph.draw(stats);
    expect(graph.columnsDrawn).toBe(160);
  });
});
