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
  readonly closed: Promise<number>;
  private constructor(readonly socket: WebSocket) {
    socket.on('message', (data) => this.frames.push(JSON.parse(data.toString())));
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

  /** The next frame with code `c` (after the previous one returned) passing `test`. */
  async next(c: number, test: (f: Frame) => boolean = () => true, timeoutMs = 4000): Promise<Frame> {
    const deadline = Date.now() + timeoutMs;
    while (Date.now() < deadline) {
      for (; this.cursor < this.frames.length; this.cursor++) {
        const frame = this.frames[this.cursor];
        if (frame.c === c && test(frame)) {
          this.cursor++;
          return frame;
        }
      }
      await new Promise((done) => setTimeout(done, 5));
    }
    throw new Error(`timed out waiting for code ${c}`);
  }

  latest(c: number): Frame | undefined {
    return this.frames.filter((f) => f.c === c).at(-1);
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
