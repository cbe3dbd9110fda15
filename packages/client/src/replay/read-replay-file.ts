import { decodeReplay, REPLAY_FORMAT, type Replay, ReplayError } from '@nvmc/core';

/**
 * Reads a replay file (`nvmc sim --record`, the server's recordings, the viewer's Save replay):
 * the binary `nvmc-replay/1` layout of core/replay/replay.ts. Every refusal is an Error whose message
 * starts with the file's name and says what is wrong and where (the byte offset the decoder names).
 */
export function readReplayBytes(bytes: Uint8Array, fileName: string): Replay {
  if (bytes.length === 0) throw new Error(`${fileName}: the file is empty, not a replay (${REPLAY_FORMAT})`);
  // A text file (a race, a ghost) picked by mistake: say what it looks like rather than "bad magic".
  const first = String.fromCharCode(bytes[0]);
  if (first === '{' || first === '[')
    throw new Error(
      `${fileName}: this is a JSON file, not a replay; a replay (${REPLAY_FORMAT}) is binary and starts with "NVRP"`,
    );
  try {
    return decodeReplay(bytes);
  } catch (error) {
    if (error instanceof ReplayError) throw new Error(`${fileName}: ${error.message}`);
    throw error;
  }
}

/** Fetches a replay from an address (`?replay=`), relative to the page; errors name the address. */
export async function fetchReplay(url: string, base: string): Promise<Replay> {
  let address: URL;
  try {
    address = new URL(url, base);
  } catch {
    throw new Error(`replay: ?replay=${JSON.stringify(url)} is not an address`);
  }
  let response: Response;
  try {
    response = await fetch(address);
  } catch (error) {
    throw new Error(`replay: ${url}: ${(error as Error).message}`);
  }
  if (!response.ok) throw new Error(`replay: ${url}: HTTP ${response.status}`);
  return readReplayBytes(new Uint8Array(await response.arrayBuffer()), url);
}
