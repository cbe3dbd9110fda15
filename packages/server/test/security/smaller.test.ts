import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { request } from 'node:https';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { connect as connectTls } from 'node:tls';
import { decodeServerMessage, encodeClientMessage } from '@nvmc/core';
import { afterEach, describe, expect, it } from 'vitest';
import WebSocket from 'ws';
import { createGameServer, type GameServer } from '../../src/game-server';
import { silentLogger } from '../../src/log';
import { racesDir } from '../../src/paths';
import { get, playerInRoom } from '../helpers/sockets';
import { quickStartWorld, startTestServer } from '../helpers/test-server';
import { V2TestClient } from '../helpers/v2-test-client';
import { clientFrame, closeCodeIn, rawPeer, statusLine, upgradeRequest } from './attack-helpers';

// Issue 20, "Smaller" and the book's clients on the root path.

let server: GameServer | undefined;
afterEach(async () => {
  await server?.close();
  server = undefined;
});

describe("the book's clients connect to the root", () => {
  it('speaks protocol v1 on / as on /nvmc', async () => {
    const test = await startTestServer();
    server = test;
    const socket = new WebSocket(`ws://127.0.0.1:${test.port}`);
    socket.on('error', () => {});
    await new Promise((done) => socket.once('open', done));
    const answer = new Promise<string>((done) => socket.once('message', (data) => done(String(data))));
    socket.send(JSON.stringify({ c: 1, t: 0, m: {} }));
    const login = JSON.parse(await answer);
    expect(login.c).toBe(1);
    expect(typeof login.m.p).toBe('number');
    // A plain GET / is still the game's page, not an upgrade.
    expect(statusLine((await fetchRaw(test.port, 'GET / HTTP/1.0\r\n\r\n')) as Buffer)).toMatch(
      / 404 | 200 /,
    );
    socket.close();
  });
});

async function fetchRaw(port: number, text: string): Promise<Buffer> {
  const peer = await rawPeer(port);
  peer.socket.write(text);
  await peer.closed;
  return peer.received();
}

describe('a kicked connection', () => {
  it('has the frames that follow its kick ignored', async () => {
    const test = await startTestServer();
    server = test;
    const peer = await rawPeer(test.port);
    peer.socket.write(upgradeRequest('/ws'));
    await peer.until((bytes) => bytes.includes('\r\n\r\n'));
    const hello = clientFrame(2, encodeClientMessage({ type: 'hello', protocol: 2, name: 'Kicked' }));
    const createRoom = clientFrame(
      2,
      encodeClientMessage({
        type: 'createRoom',
        name: '',
        raceId: 'city',
        laps: 1,
        carModel: 'arcade',
        maxPlayers: 4,
        bots: 4,
      }),
    );
    // hello, a second hello (kicked: 4000), then createRoom in the same TCP segment.
    peer.socket.write(Buffer.concat([hello, hello, createRoom]));
    await peer.until((bytes) => closeCodeIn(bytes) !== undefined);
    expect(closeCodeIn(peer.received())).toBe(4000);
    expect(test.multiplayer!.context.lobby.size).toBe(0);
    peer.socket.destroy();
  });
});

describe('reconnection tokens', () => {
  it('are rotated on resume: the welcome carries a new one and the old one is spent', async () => {
    const test = await startTestServer();
    server = test;
    const { client, welcome, joined } = await playerInRoom(test, 'Returning');
    client.socket.terminate();
    await client.closed;
    const resumed = await V2TestClient.hello(test.wsUrl, 'Returning', welcome.token);
    expect(resumed.welcome.playerId).toBe(welcome.playerId);
    expect(Buffer.from(resumed.welcome.token).equals(Buffer.from(welcome.token))).toBe(false);
    expect((await resumed.client.next('joined')).carId).toBe(joined.carId);
    // The old token no longer takes the player over: it makes a new player, the owner stays connected.
    const thief = await V2TestClient.hello(test.wsUrl, 'Thief', welcome.token);
    expect(thief.welcome.playerId).not.toBe(welcome.playerId);
    expect(resumed.client.socket.readyState).toBe(WebSocket.OPEN);
    resumed.client.close();
    thief.client.close();
  });
});

describe('joining a room', () => {
  it('sends joined before the first roster', async () => {
    const test = await startTestServer();
    server = test;
    const { client } = await playerInRoom(test, 'First');
    await client.next('roster');
    const types = client.received.map((message) => message.type);
    expect(types.indexOf('joined')).toBeGreaterThanOrEqual(0);
    expect(types.indexOf('joined')).toBeLessThan(types.indexOf('roster'));
    const { client: second } = await V2TestClient.hello(test.wsUrl, 'Second');
    second.send({ type: 'joinRoom', roomId: 0, spectate: false });
    await second.next('roster');
    const secondTypes = second.received.map((message) => message.type);
    expect(secondTypes.indexOf('joined')).toBeLessThan(secondTypes.indexOf('roster'));
    client.close();
    second.close();
  });
});

describe('the Origin check', () => {
  const upgradeFrom = async (port: number, origin: string, host = `127.0.0.1:${port}`) => {
    const peer = await rawPeer(port);
    peer.socket.write(upgradeRequest('/ws', { origin, host }));
    const answer = await peer.until((bytes) => bytes.includes('\r\n\r\n'));
    peer.socket.destroy();
    return statusLine(answer);
  };

  it('refuses pages of other origins with 403 and lets the own origin, localhost and listed ones in', async () => {
    const test = await startTestServer({ allowedOrigins: ['https://game.example'] });
    server = test;
    expect(await upgradeFrom(test.port, 'https://evil.example')).toBe('HTTP/1.1 403 Forbidden');
    expect(await upgradeFrom(test.port, 'null')).toBe('HTTP/1.1 403 Forbidden');
    expect(await upgradeFrom(test.port, 'https://game.example')).toBe('HTTP/1.1 101 Switching Protocols');
    expect(await upgradeFrom(test.port, 'http://localhost:5173')).toBe('HTTP/1.1 101 Switching Protocols');
    expect(await upgradeFrom(test.port, 'https://play.example:8080', 'play.example:8080')).toBe(
      'HTTP/1.1 101 Switching Protocols',
    );
  });
});

describe('/metrics on another address', () => {
  it('is served there and not on the game port', async () => {
    server = await createGameServer({
      port: 0,
      clientDir: mkdtempSync(join(tmpdir(), 'nvmc-client-')),
      metricsAddress: { port: 0 },
      multiplayer: { racesDir, log: silentLogger, createWorld: quickStartWorld },
    });
    expect(await get(server.port, '/metrics')).not.toContain('nvmc_rooms');
    const metricsPort = Number(new URL(server.metricsUrl!).port);
    expect(await get(metricsPort, '/metrics')).toContain('nvmc_rooms');
  });
});

describe('source maps', () => {
  it('are not served unless asked for', async () => {
    const clientDir = mkdtempSync(join(tmpdir(), 'nvmc-client-'));
    writeFileSync(join(clientDir, 'app.js'), 'console.log(1);\n//# sourceMappingURL=app.js.map\n');
    writeFileSync(join(clientDir, 'app.js.map'), '{"version":3,"sourcesContent":["secret"]}');
    server = await createGameServer({ port: 0, clientDir });
    expect(await get(server.port, '/app.js')).toContain('console.log');
    expect(await get(server.port, '/app.js.map')).toMatch(/^not found/);
    expect(await get(server.port, '/APP.JS.MAP')).toMatch(/^not found/);
    await server.close();
    server = await createGameServer({ port: 0, clientDir, sourceMaps: true });
    expect(await get(server.port, '/app.js.map')).toContain('sourcesContent');
  });
});

describe('TLS', () => {
  it('serves https and wss with --tls-cert/--tls-key', async () => {
    const folder = mkdtempSync(join(tmpdir(), 'nvmc-tls-'));
    const [key, cert] = [join(folder, 'key.pem'), join(folder, 'cert.pem')];
    // A throwaway self-signed certificate for localhost.
    execFileSync(
      'openssl',
      [
        'req',
        '-x509',
        '-newkey',
        'rsa:2048',
        '-nodes',
        '-keyout',
        key,
        '-out',
        cert,
        '-days',
        '1',
        '-subj',
        '/CN=localhost',
      ],
      { stdio: 'ignore' },
    );
    server = await createGameServer({
      port: 0,
      clientDir: mkdtempSync(join(tmpdir(), 'nvmc-client-')),
      tls: { cert: readFileSync(cert), key: readFileSync(key) },
      multiplayer: {
        racesDir,
        log: silentLogger,
        createWorld: quickStartWorld,
        limits: { firstRequestTimeoutMs: 300 },
      },
    });
    expect(server.url).toMatch(/^https:/);
    const port = server.port;
    const health = await new Promise<string>((done, fail) => {
      request({ host: '127.0.0.1', port, path: '/healthz', rejectUnauthorized: false }, (response) => {
        let body = '';
        response.on('data', (chunk) => (body += chunk));
        response.on('end', () => done(body));
      })
        .on('error', fail)
        .end();
    });
    expect(JSON.parse(health).ok).toBe(true);
    const socket = new WebSocket(`wss://127.0.0.1:${port}/ws`, { rejectUnauthorized: false });
    await new Promise((done, fail) => {
      socket.once('open', done);
      socket.once('error', fail);
    });
    const welcome = new Promise<Buffer>((done) => socket.once('message', (data: Buffer) => done(data)));
    socket.send(encodeClientMessage({ type: 'hello', protocol: 2, name: 'Secure' }));
    expect(decodeServerMessage(new Uint8Array(await welcome)).type).toBe('welcome');
    // Past the first-request timeout the upgraded TLS connection is still served (the timer is on
    // the TLS socket its requests came on), …
    await new Promise((done) => setTimeout(done, 600));
    const pong = new Promise<Buffer>((done) => socket.once('message', (data: Buffer) => done(data)));
    socket.send(encodeClientMessage({ type: 'ping', clientTime: 1 }));
    expect(decodeServerMessage(new Uint8Array(await pong)).type).toBe('pong');
    socket.close();
    // … while a TLS connection that never sends a request is cut.
    const silent = connectTls({ host: '127.0.0.1', port, rejectUnauthorized: false });
    silent.on('error', () => {});
    await new Promise<void>((done) => silent.once('close', () => done()));
    // Plain ws:// to the TLS port gets nowhere.
    const plain = new WebSocket(`ws://127.0.0.1:${port}/ws`);
    await new Promise<void>((done) => {
      plain.once('error', () => done());
      plain.once('close', () => done());
    });
    expect(plain.readyState).not.toBe(WebSocket.OPEN);
  });
});
