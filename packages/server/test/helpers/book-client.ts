import WebSocket from 'ws';

/** A frame of the book's protocol (shared/formats/book-protocol-v1.md): code, sender's clock, payload. */
export interface Frame {
  c: number;
  t: number;
  // biome-ignore lint/suspicious/noExplicitAny: frames are read field by field, as the book's client reads them
  m: Record<string, any>;
}

/** A client speaking only what shared/formats/book-protocol-v1.md documents (as the book's nvmc.js does). */
export class BookClient {
  readonly frames: Frame[] = [];
  private cursor = 0;
  private wake: (() => void) | undefined;
  private pings = 0;
  readonly closed: Promise<number>;
  private constructor(readonly socket: WebSocket) {
    socket.on('message', (data) => {
      this.frames.push(JSON.parse(data.toString()));
      this.wake?.();
    });
    this.closed = new Promise((resolve) => socket.on('close', (code) => resolve(code)));
  }

  static open(url: string): Promise<BookClient> {
    const socket = new WebSocket(url);
    return new Promise((resolve, reject) => {
      socket.once('open', () => resolve(new BookClient(socket)));
      socket.once('error', reject);
    });
  }

  send(c: number, m: Record<string, unknown> = {}): void {
    this.socket.send(JSON.stringify({ c, t: Date.now(), m }));
  }

  /**
   * The next frame with code `c` (after the previous one returned) passing `test`; resolves as the
   * frame arrives. `timeoutMs` is a hang guard only.
   */
  async next(c: number, test: (f: Frame) => boolean = () => true, timeoutMs = 20_000): Promise<Frame> {
    const deadline = Date.now() + timeoutMs;
    for (;;) {
      for (; this.cursor < this.frames.length; this.cursor++) {
        const frame = this.frames[this.cursor];
        if (frame.c === c && test(frame)) {
          this.cursor++;
          return frame;
        }
      }
      if (Date.now() > deadline) throw new Error(`timed out waiting for code ${c}`);
      await new Promise<void>((done) => {
        const timer = setTimeout(done, 1000);
        this.wake = () => {
          clearTimeout(timer);
          done();
        };
      });
    }
  }

  latest(c: number): Frame | undefined {
    return this.frames.filter((f) => f.c === c).at(-1);
  }

  count(c: number): number {
    return this.frames.filter((f) => f.c === c).length;
  }

  /**
   * A PING answered: the server handled everything sent before it, and every frame it sent before
   * the PONG (the STATEs of the ticks run so far) has arrived.
   */
  async roundTrip(): Promise<Frame> {
    const t = ++this.pings;
    this.socket.send(JSON.stringify({ c: bookCodes.PING, t, m: {} }));
    return this.next(bookCodes.PONG, (f) => f.m.r === t);
  }
}

/** The book protocol's message codes (client → server and server → client share the numbers). */
export const bookCodes = {
  LOGIN: 1,
  LOGOUT: 2,
  PING: 3,
  PONG: 4,
  JOIN: 5,
  INPUT: 6,
  LEAVE: 6,
  STATE: 7,
} as const;
