import { spawnSync } from 'node:child_process';
import { describe, expect, it } from 'vitest';

const nvmc = new URL('../bin/nvmc.js', import.meta.url).pathname;
const start = (...args: string[]) =>
  spawnSync(process.execPath, [nvmc, 'start', ...args], { encoding: 'utf8' });

// The flags of issue 20 (TLS, metrics address), checked before anything is built or bound.
describe('nvmc start security flags', () => {
  it('needs --tls-cert and --tls-key together', () => {
    const result = start('--tls-cert', 'cert.pem');
    expect(result.status).toBe(2);
    expect(result.stderr).toContain('--tls-cert and --tls-key go together');
  });

  it('names a certificate file it cannot read', () => {
    const result = start('--tls-cert', '/nonexistent/cert.pem', '--tls-key', '/nonexistent/key.pem');
    expect(result.status).toBe(2);
    expect(result.stderr).toContain('--tls-cert: cannot read /nonexistent/cert.pem');
  });

  it('needs --metrics-port for --metrics-host, and a port number', () => {
    expect(start('--metrics-host', '127.0.0.1').stderr).toContain('--metrics-host needs --metrics-port');
    const result = start('--metrics-port', 'nine');
    expect(result.status).toBe(2);
    expect(result.stderr).toContain('--metrics-port: "nine" is not a port number');
  });
});
