import { describe, expect, it } from 'vitest';
import { FrameStats, nearestRank } from '../../src/ui/frame-stats';

describe('frame stats', () => {
  it('takes percentiles by nearest rank', () => {
    const values = Float64Array.from([5, 1, 4, 2, 3]);
    expect(nearestRank(values.slice(), 5, 0.5)).toBe(3);
    expect(nearestRank(values.slice(), 5, 0.95)).toBe(5);
    expect(nearestRank(values.slice(), 5, 0)).toBe(1);
    expect(nearestRank(values.slice(), 0, 0.5)).toBeNaN();
  });

  it('keeps only the newest frames once the ring is full', () => {
    const stats = new FrameStats({ capacity: 4 });
    for (let i = 1; i <= 6; i++) stats.record(i * 10, i, null);
    expect(stats.count('frameMs')).toBe(4);
    expect(stats.recent('frameMs', 0)).toBe(60);
    expect(stats.recent('frameMs', 3)).toBe(30);
    expect(() => stats.recent('frameMs', 4)).toThrow(/no frameMs value 4 frames back/);
    // Frames 3..6: median by nearest rank is the 2nd of 4.
    expect(stats.percentile('cpuMs', 0.5)).toBe(4);
    expect(stats.percentile('cpuMs', 0.95)).toBe(6);
  });

  it('summarises frame, CPU and GPU times, and reports no GPU time when none was measured', () => {
    const stats = new FrameStats({ capacity: 100 });
    for (let i = 0; i < 100; i++) stats.record(16 + (i % 10), 1 + i / 100, i % 2 === 0 ? 3 : null);
    const summary = stats.summary();
    expect(summary.frames).toBe(100);
    expect(summary.frameMsP50).toBe(20);
    expect(summary.frameMsP95).toBe(25);
    expect(summary.cpuMsP50).toBeCloseTo(1.49, 10);
    expect(summary.gpuMsP50).toBe(3);
    stats.clear();
    expect(stats.summary().gpuMsP50).toBeNull();
    expect(stats.summary().frames).toBe(0);
  });

  it("keeps the simulation's and the drawing's shares apart, null until a frame gives them", () => {
    const stats = new FrameStats({ capacity: 10 });
    stats.record(16, 5, null);
    expect(stats.summary().drawMsP50).toBeNull();
    expect(stats.summary().simulationMsP50).toBeNull();
    for (let i = 1; i <= 4; i++) stats.record(16, 5, null, { simulationMs: i, drawMs: 10 * i });
    const summary = stats.summary();
    expect([summary.simulationMsP50, summary.drawMsP50, summary.drawMsP95]).toEqual([2, 20, 40]);
  });

  it('does not reorder the recorded frames when it sorts for a percentile', () => {
    const stats = new FrameStats({ capacity: 3 });
    stats.record(30, 0, null);
    stats.record(10, 0, null);
    stats.record(20, 0, null);
    stats.percentile('frameMs', 0.5);
    expect([0, 1, 2].map((i) => stats.recent('frameMs', i))).toEqual([20, 10, 30]);
  });

  it('takes a percentile of the newest frames only', () => {
    const stats = new FrameStats({ capacity: 10 });
    for (const ms of [100, 100, 100, 1, 2, 3]) stats.record(ms, ms, null);
    expect(stats.recentPercentile('cpuMs', 0.5, 3)).toBe(2);
    expect(stats.recentPercentile('cpuMs', 1, 4)).toBe(100);
    expect(stats.recentPercentile('cpuMs', 0.5, 50)).toBe(3);
    expect(stats.recentPercentile('gpuMs', 0.5, 3)).toBeNaN();
  });

  it('rejects a bad capacity or percentile with a message naming it', () => {
    expect(() => new FrameStats({ capacity: 0 })).toThrow(/capacity 0/);
    expect(() => new FrameStats().percentile('cpuMs', 1.5)).toThrow(/percentile 1.5/);
  });
});
