import { loadPhysics, type Race } from '@nvmc/core';
import { LocalSession, type LocalSessionOptions } from './local-session';
import type { NewRoom, RemoteSession, RemoteSessionOptions } from './remote-session';
import type { Session } from './session';

/** The `/ws` address for `?server=` (`same`: the host that served the page, ws or wss as the page). */
export function serverAddress(server: string, page: { protocol: string; host: string }): string {
  if (server !== 'same') return server;
  return `${page.protocol === 'https:' ? 'wss' : 'ws'}://${page.host}/ws`;
}

/**
 * A session on a server. The network client (the protocol's codecs, prediction, the clock) is a chunk
 * of its own, loaded the first time a page connects, so local play does not download it.
 */
export async function connectRemote(options: RemoteSessionOptions): Promise<RemoteSession> {
  // Prediction steps a world from the first snapshot: the physics library comes with the network client.
  const [{ RemoteSession }] = await Promise.all([import('./remote-session'), loadPhysics()]);
  return RemoteSession.connect(options);
}

/** The room of a session on a server; 0 for local play. */
export function roomIdOf(session: Session): number {
  return session.kind === 'remote' ? (session as RemoteSession).roomId : 0;
}

export interface SessionOwnerOptions {
  /** The session the client starts with. */
  initial: Session;
  /** A fresh local race (the race loaded at start, the URL's options). */
  localOptions: () => LocalSessionOptions;
  /** Everything of a remote session but the address and the room. */
  remoteOptions: () => Omit<RemoteSessionOptions, 'url' | 'roomId'>;
  /** Puts a session in front of the player (the app draws it from the next frame on). */
  install: (session: Session, previousRace: Race) => void;
  log?: (message: string) => void;
}

/**
 * Holds the session the player is in and switches between local play and a server without
 * reloading the page: the new session is made ready first (connected, joined, first snapshot),
 * then installed, then the old one is closed; a failed connection leaves the player where they were.
 */
export class SessionOwner {
  private session: Session;
  private switching: Promise<Session> | null = null;

  constructor(private readonly options: SessionOwnerOptions) {
    this.session = options.initial;
  }

  get current(): Session {
    return this.session;
  }

  /** Joins a room (0: quick join) on a server (`same` or a ws:// address), or creates the room `create` describes. */
  connect(
    server: string,
    roomId = 0,
    page = globalThis.location,
    create: NewRoom | null = null,
  ): Promise<Session> {
    const url = serverAddress(server, page);
    return this.switchTo(async () => {
      this.options.log?.(
        `session: connecting to ${url}${create ? ` to create room "${create.name}"` : roomId ? ` room ${roomId}` : ' (quick join)'}…`,
      );
      const session = await connectRemote({ ...this.options.remoteOptions(), url, roomId, create });
      this.options.log?.(`session: playing in room ${session.roomId} on ${url}`);
      return session;
    });
  }

  /** Back to a local race (with bots), off the server. */
  playLocal(): Promise<Session> {
    return this.switchTo(async () => {
      this.options.log?.('session: playing locally');
      return new LocalSession(this.options.localOptions());
    });
  }

  /** Shows a session made elsewhere (the replay viewer's recorded race). */
  show(session: Session): Promise<Session> {
    return this.switchTo(async () => session);
  }

  private switchTo(make: () => Promise<Session>): Promise<Session> {
    if (this.switching) return Promise.reject(new Error('session: already switching sessions'));
    this.switching = (async () => {
      try {
        const next = await make();
        const previous = this.session;
        this.options.install(next, previous.race);
        this.session = next;
        previous.dispose();
        return next;
      } finally {
        this.switching = null;
      }
    })();
    return this.switching;
  }
}
