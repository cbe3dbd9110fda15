/**
 * The page's JavaScript CPU per frame, read from a Chromium trace (bench:render).
 *
 * `performance.now()` around a frame counts wall time: on SwiftShader a WebGL call that finds the command
 * buffer full blocks until the emulated GPU has drained it, and that wait is counted as JavaScript. The
 * trace's `tdur` is the renderer main thread's own CPU time (the thread clock), which a blocked thread does
 * not advance, so it measures what the frame's code costs the CPU (command serialisation of the GL calls
 * included) whatever the emulated GPU is doing, and other processes' load does not stretch it either.
 */

/** devtools.timeline gives the animation-frame callbacks (`FireAnimationFrame`) and the tasks around them. */
export const traceCategories = ['devtools.timeline', 'disabled-by-default-devtools.timeline', 'toplevel'];

export interface TraceEvent {
  ph: string;
  name: string;
  pid: number;
  tid: number;
  ts: number;
  dur?: number;
  tdur?: number;
  args?: { name?: string };
}

/** Per frame: the CPU of its animation-frame callbacks, and of the whole main-thread task that ran them. */
export interface ThreadCpuFrame {
  callbackCpuMs: number;
  callbackWallMs: number;
  taskCpuMs: number;
}

/** The frames of a trace: the renderer main threads' tasks that ran at least one animation-frame callback. */
export function traceFrames(events: readonly TraceEvent[]): ThreadCpuFrame[] {
  const mainThreads = new Set<string>();
  for (const e of events)
    if (e.ph === 'M' && e.name === 'thread_name' && e.args?.name === 'CrRendererMain')
      mainThreads.add(`${e.pid}:${e.tid}`);
  const onMain = events.filter((e) => e.ph === 'X' && mainThreads.has(`${e.pid}:${e.tid}`));
  const tasks = onMain.filter((e) => e.name === 'RunTask').sort((a, b) => a.ts - b.ts);
  const callbacks = onMain.filter((e) => e.name === 'FireAnimationFrame').sort((a, b) => a.ts - b.ts);
  if (callbacks.some((e) => e.tdur === undefined))
    throw new Error('bench:render: the trace has no thread times (tdur): cannot measure CPU per frame');
  const frames: ThreadCpuFrame[] = [];
  let t = 0;
  for (const callback of callbacks) {
    // The task that encloses this callback (tasks on one thread do not overlap).
    while (t < tasks.length && tasks[t].ts + (tasks[t].dur ?? 0) < callback.ts) t++;
    const task = tasks[t];
    if (!task || task.ts > callback.ts) continue;
    const last = frames.at(-1) as (ThreadCpuFrame & { task?: TraceEvent }) | undefined;
    if (last && last.task === task) {
      last.callbackCpuMs += (callback.tdur ?? 0) / 1000;
      last.callbackWallMs += (callback.dur ?? 0) / 1000;
      continue;
    }
    const frame = {
      callbackCpuMs: (callback.tdur ?? 0) / 1000,
      callbackWallMs: (callback.dur ?? 0) / 1000,
      taskCpuMs: (task.tdur ?? 0) / 1000,
      task,
    };
    frames.push(frame);
  }
  return frames.map(({ callbackCpuMs, callbackWallMs, taskCpuMs }) => ({
    callbackCpuMs,
    callbackWallMs,
    taskCpuMs,
  }));
}

function percentile(values: readonly number[], q: number): number | null {
  if (values.length === 0) return null;
  const sorted = [...values].sort((a, b) => a - b);
  return sorted[Math.min(sorted.length - 1, Math.floor(q * sorted.length))];
}

const round = (value: number | null) => (value === null ? null : Math.round(value * 1000) / 1000);

/**
 * The JSON fields bench:render adds from a trace: `jsCpuMsP50`/`P95` (the animation-frame callbacks' thread
 * CPU, the figure the ≤ 2 ms targets of issues 12–14 and 16 are read against), the same callbacks' wall time
 * (`jsWallMsP50`, what `cpuMs` measures from inside the page) and the whole main-thread task's CPU
 * (`mainThreadCpuMsP50`: style, layout and paint of the page's overlays besides the JavaScript).
 */
export function threadCpuFigures(trace: Buffer) {
  const frames = traceFrames(
    (JSON.parse(trace.toString('utf8')) as { traceEvents: TraceEvent[] }).traceEvents,
  );
  const cpu = frames.map((f) => f.callbackCpuMs);
  return {
    tracedFrames: frames.length,
    jsCpuMsP50: round(percentile(cpu, 0.5)),
    jsCpuMsP95: round(percentile(cpu, 0.95)),
    jsWallMsP50: round(
      percentile(
        frames.map((f) => f.callbackWallMs),
        0.5,
      ),
    ),
    mainThreadCpuMsP50: round(
      percentile(
        frames.map((f) => f.taskCpuMs),
        0.5,
      ),
    ),
  };
}
