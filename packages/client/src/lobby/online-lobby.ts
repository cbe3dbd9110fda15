import type { RoomSummary } from '@nvmc/core';
import type { LobbyState } from '../client-state';
import type { NewRoom } from '../session/remote-session';
import { listRooms, type RoomListing } from './room-list';

export interface OnlineLobbyActions {
  /** Joins a room of the server by id. */
  join(roomId: number): Promise<void>;
  /** Creates a room on the server (the start screen's race, laps, bots and car model) and joins it. */
  create(room: NewRoom): Promise<void>;
  /** The room the start screen's form describes, named after the player. */
  newRoom(): NewRoom;
}

/** How often the list is asked for again while the start screen shows. */
const refreshMs = 5000;

/**
 * The start screen's Online part (issue 18 item 1): the rooms of the game server that served the page
 * (race, players, phase, ping) with Join, Create room and Refresh; when no server answers it says so
 * and the local race stays the game. A chunk of its own (main.ts loads it after the first frame).
 */
export class OnlineLobby {
  readonly element: HTMLElement;
  private readonly status: HTMLElement;
  private readonly body: HTMLTableSectionElement;
  private readonly table: HTMLTableElement;
  private readonly createButton: HTMLButtonElement;
  private current: LobbyState = { status: 'connecting', rooms: [], pingMs: null, problem: null };
  private timer: ReturnType<typeof setInterval> | null = null;
  private busy = false;

  constructor(
    parent: HTMLElement,
    private readonly url: string,
    private readonly actions: OnlineLobbyActions,
    private readonly list: (url: string) => Promise<RoomListing> = (to) => listRooms(to),
  ) {
    const doc = parent.ownerDocument;
    this.element = doc.createElement('fieldset');
    this.element.id = 'nvmc-lobby';
    const legend = doc.createElement('legend');
    legend.textContent = 'Online';
    this.status = doc.createElement('p');
    this.status.className = 'lobby-status';
    this.table = doc.createElement('table');
    const head = this.table.createTHead().insertRow();
    for (const name of ['Room', 'Race', 'Players', 'Phase', '']) {
      const cell = doc.createElement('th');
      cell.textContent = name;
      head.append(cell);
    }
    this.body = this.table.createTBody();
    const buttons = doc.createElement('div');
    buttons.className = 'nvmc-screen-buttons';
    this.createButton = doc.createElement('button');
    this.createButton.type = 'button';
    this.createButton.textContent = 'Create room';
    this.createButton.dataset.action = 'create-room';
    this.createButton.addEventListener('click', () => void this.run(() => actions.create(actions.newRoom())));
    const refresh = doc.createElement('button');
    refresh.type = 'button';
    refresh.textContent = 'Refresh';
    refresh.dataset.action = 'refresh-rooms';
    refresh.addEventListener('click', () => void this.refresh());
    buttons.append(this.createButton, refresh);
    this.element.append(legend, this.status, this.table, buttons);
    parent.append(this.element);
    this.show();
  }

  /** Lists the rooms now and every few seconds while `visible` says the start screen is up. */
  start(visible: () => boolean): void {
    void this.refresh();
    this.timer = setInterval(() => {
      if (visible()) void this.refresh();
    }, refreshMs);
  }

  stop(): void {
    if (this.timer !== null) clearInterval(this.timer);
    this.timer = null;
  }

  /** `state().ui.lobby`. */
  state(): LobbyState {
    return { ...this.current, rooms: this.current.rooms.map((room) => ({ ...room })) };
  }

  async refresh(): Promise<void> {
    try {
      const listing = await this.list(this.url);
      this.current = {
        status: 'online',
        rooms: listing.rooms,
        pingMs: Math.round(listing.pingMs),
        problem: null,
      };
    } catch (error) {
      this.current = { status: 'offline', rooms: [], pingMs: null, problem: (error as Error).message };
    }
    this.show();
  }

  /** Join or Create: one at a time; a refusal (full room, no server) shows in the status line. */
  private async run(action: () => Promise<void>): Promise<void> {
    if (this.busy) return;
    this.busy = true;
    try {
      await action();
    } catch (error) {
      this.current = { ...this.current, problem: (error as Error).message };
      this.show();
    } finally {
      this.busy = false;
    }
  }

  private show(): void {
    const { status, rooms, pingMs, problem } = this.current;
    this.status.textContent =
      status === 'connecting'
        ? 'Looking for the game server…'
        : status === 'offline'
          ? `No game server answers (${problem}): race locally with Race now.`
          : `${rooms.length === 0 ? 'No rooms yet' : `${rooms.length} room${rooms.length === 1 ? '' : 's'}`} · ping ${pingMs} ms${problem ? ` · ${problem}` : ''}`;
    this.status.title = problem ?? '';
    this.table.hidden = rooms.length === 0;
    this.createButton.disabled = status !== 'online';
    const doc = this.element.ownerDocument;
    this.body.replaceChildren();
    for (const room of rooms) {
      const row = this.body.insertRow();
      row.dataset.roomId = String(room.id);
      // Names come from other players: text, never markup.
      for (const text of [room.name || `room ${room.id}`, room.raceId, players(room), room.phase])
        row.insertCell().textContent = text;
      const join = doc.createElement('button');
      join.type = 'button';
      join.textContent = 'Join';
      join.dataset.action = 'join-room';
      join.disabled = room.players >= room.maxPlayers;
      join.addEventListener('click', () => void this.run(() => this.actions.join(room.id)));
      row.insertCell().append(join);
    }
  }
}

function players(room: RoomSummary): string {
  return `${room.players}/${room.maxPlayers}${room.bots ? ` +${room.bots} bots` : ''}`;
}
