/**
 * The server's numbers in the Prometheus text exposition format (served at /metrics):
 * counters, gauges and one histogram of room tick durations.
 */

class Histogram {
  readonly counts: number[];
  sum = 0;
  count = 0;
  constructor(readonly bounds: readonly number[]) {
    this.counts = bounds.map(() => 0);
  }

  observe(value: number): void {
    this.sum += value;
    this.count++;
    for (let i = 0; i < this.bounds.length; i++) if (value <= this.bounds[i]) this.counts[i]++;
  }
}

export class ServerMetrics {
  roomsGauge = () => 0;
  clientsGauge = () => 0;
  bytesIn = 0;
  bytesOut = 0;
  messagesIn = 0;
  snapshotsSent = 0;
  snapshotsSkipped = 0;
  /** Messages not sent because their socket had more than `sendDropBytes` queued. */
  messagesDropped = 0;
  kicks: Record<string, number> = {};
  readonly tickSeconds = new Histogram([0.0005, 0.001, 0.002, 0.004, 0.008, 0.016, 0.033, 0.1]);

  observeTick(milliseconds: number): void {
    this.tickSeconds.observe(milliseconds / 1000);
  }

  kicked(reason: string): void {
    this.kicks[reason] = (this.kicks[reason] ?? 0) + 1;
  }

  /** The Prometheus text format. */
  render(): string {
    const lines: string[] = [];
    const metric = (name: string, type: string, help: string, samples: [string, number][]) => {
      lines.push(`# HELP ${name} ${help}`, `# TYPE ${name} ${type}`);
      for (const [labels, value] of samples) lines.push(`${name}${labels} ${value}`);
    };
    metric('nvmc_rooms', 'gauge', 'Rooms open.', [['', this.roomsGauge()]]);
    metric('nvmc_clients', 'gauge', 'WebSocket clients connected (v1 and v2).', [['', this.clientsGauge()]]);
    metric('nvmc_bytes_in_total', 'counter', 'WebSocket payload bytes received.', [['', this.bytesIn]]);
    metric('nvmc_bytes_out_total', 'counter', 'WebSocket payload bytes sent.', [['', this.bytesOut]]);
    metric('nvmc_messages_in_total', 'counter', 'WebSocket messages received.', [['', this.messagesIn]]);
    metric('nvmc_snapshots_sent_total', 'counter', 'Snapshots sent.', [['', this.snapshotsSent]]);
    metric('nvmc_snapshots_skipped_total', 'counter', 'Snapshots skipped for backpressure.', [
      ['', this.snapshotsSkipped],
    ]);
    metric('nvmc_messages_dropped_total', 'counter', 'Messages dropped for a backed-up socket.', [
      ['', this.messagesDropped],
    ]);
    metric(
      'nvmc_kicks_total',
      'counter',
      'Connections closed for misbehaving, by reason.',
      Object.entries(this.kicks).map(([reason, n]) => [`{reason="${reason}"}`, n]),
    );
    const h = this.tickSeconds;
    lines.push('# HELP nvmc_tick_seconds Time one room tick takes.', '# TYPE nvmc_tick_seconds histogram');
    for (let i = 0; i < h.bounds.length; i++) {
      lines.push(`nvmc_tick_seconds_bucket{le="${h.bounds[i]}"} ${h.counts[i]}`);
    }
    lines.push(`nvmc_tick_seconds_bucket{le="+Inf"} ${h.count}`);
    lines.push(`nvmc_tick_seconds_sum ${h.sum}`, `nvmc_tick_seconds_count ${h.count}`);
    return `${lines.join('\n')}\n`;
  }
}
