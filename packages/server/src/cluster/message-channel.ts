import type { Duplex } from 'node:stream';

/**
 * The directory's own channel between the primary and one worker: JSON messages, one a line, on a
 * pipe of their own (the worker's fd 4, `stdio[4]` of the primary's `fork`). The IPC channel carries
 * only the handed sockets: Node sends nothing more on an IPC channel until the worker has
 * acknowledged the last socket, so directory answers sent there wait behind every socket still
 * queued for a worker whose event loop lags (docs/scaling.md). Here they wait for nothing.
 */
export class MessageChannel<Message> {
  private partial = '';

  constructor(
    private readonly stream: Duplex,
    onMessage: (message: Message) => void,
  ) {
    stream.setEncoding('utf8');
    stream.on('data', (chunk: string) => {
      const lines = (this.partial + chunk).split('\n');
      this.partial = lines.pop() ?? '';
      for (const line of lines) if (line.length > 0) onMessage(JSON.parse(line) as Message);
    });
    // A worker that dies closes its end; the primary learns of it from the process's exit.
    stream.on('error', () => {});
  }

  /** Queues one message; false when the other end is gone. */
  send(message: Message): boolean {
    if (!this.stream.writable) return false;
    this.stream.write(`${JSON.stringify(message)}\n`);
    return true;
  }

  /** Called when the other end closed its side (its process ended). */
  onClose(listener: () => void): void {
    this.stream.once('close', listener);
  }
}
