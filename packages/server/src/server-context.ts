import type { AddressLimits } from './address-limits';
import type { RoomDirectory } from './directory/room-directory';
import type { ServerLimits, ServerRates } from './limits';
import type { Logger } from './log';
import type { ServerMetrics } from './metrics';
import type { PlayerRegistry } from './players';
import type { Lobby } from './rooms/lobby';
import type { Room } from './rooms/room';

/** What the endpoints need of the server: rooms, players, limits, the clock, logs and metrics. */
export interface ServerContext {
  lobby: Lobby;
  players: PlayerRegistry;
  limits: ServerLimits;
  rates: ServerRates;
  log: Logger;
  metrics: ServerMetrics;
  /** Per-address caps (sockets, v1 logins, room creations). */
  addresses: AddressLimits;
  /** The server's clock for protocol v2 (ms, monotonic since the server started). */
  serverTime(): number;
  /** The room book clients join (classic model, the operator's race). */
  v1Room(): Room;
  /** The rooms of the other workers or nodes (`nvmc start --workers`, `--redis`); absent: this process alone. */
  directory?: RoomDirectory;
}
