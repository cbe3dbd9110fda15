import { describe, expect, it } from 'vitest';
import { type TraceEvent, threadCpuFigures, traceFrames } from '../../bench/thread-cpu';

// A trace the way Chromium writes it: thread names as metadata, complete events with wall (dur) and
// thread (tdur) microseconds.
const main = { pid: 1, tid: 10 };
const compositor = { pid: 1, tid: 11 };
const meta = [
  { ph: 'M', name: 'thread_name', ...main, ts: 0, args: { name: 'CrRendererMain' } },
  { ph: 'M', name: 'thread_name', ...compositor, ts: 0, args: { name: 'Compositor' } },
];
const task = (ts: number, dur: number, tdur: number, at = main) => ({
  ph: 'X',
  name: 'RunTask',
  ...at,
  ts,
  dur,
  tdur,
});
const callback = (ts: number, dur: number, tdur: number, at = main) => ({
  ph: 'X',
  name: 'FireAnimationFrame',
  ...at,
  ts,
  dur,
  tdur,
});

describe('bench:render thread CPU per frame', () => {
  it('sums the animation-frame callbacks of one task into one frame, by thread time', () => {
    const frames = traceFrames([
      ...meta,
      task(1000, 9000, 4000),
      callback(1100, 7000, 2500),
      callback(8200, 100, 90),
      task(20_000, 5000, 3000),
      callback(20_100, 4000, 1500),
      // A task with no callback is not a frame; a callback on another thread is not the page's.
      task(30_000, 500, 400),
      task(40_000, 5000, 3000, compositor),
      callback(40_100, 4000, 3000, compositor),
    ]);
    expect(frames).toEqual([
      { callbackCpuMs: 2.59, callbackWallMs: 7.1, taskCpuMs: 4 },
      { callbackCpuMs: 1.5, callbackWallMs: 4, taskCpuMs: 3 },
    ]);
  });

  it('reports percentiles of the frames', () => {
    const events: TraceEvent[] = [...meta];
    for (let k = 0; k < 10; k++)
      events.push(task(k * 10_000, 8000, 5000), callback(k * 10_000 + 10, 6000, (k + 1) * 100));
    const figures = threadCpuFigures(Buffer.from(JSON.stringify({ traceEvents: events })));
    expect(figures).toMatchObject({
      tracedFrames: 10,
      jsCpuMsP50: 0.6,
      jsCpuMsP95: 1,
      jsWallMsP50: 6,
      mainThreadCpuMsP50: 5,
    });
  });

  it('refuses a trace without thread times', () => {
    const { tdur: _, ...noThreadTime } = callback(1100, 7000, 2500);
    expect(() => traceFrames([...meta, task(1000, 9000, 4000), noThreadTime])).toThrow(/no thread times/);
  });
});
