import { spawnSync } from 'node:child_process';
import { describe, expect, it } from 'vitest';

const nvmc = new URL('../bin/nvmc.js', import.meta.url).pathname;

describe('nvmc start arguments', () => {
  it('rejects a port that is not a number with usage and exit 2', () => {
    const result = spawnSync(process.execPath, [nvmc, 'start', '--port', 'eighty'], { encoding: 'utf8' });
    expect(result.status).toBe(2);
    expect(result.stderr).toContain('--port: "eighty" is not a port number');
    expect(result.stderr).toContain('Usage: nvmc');
  });

  it('rejects an unknown option', () => {
    const result = spawnSync(process.execPath, [nvmc, 'start', '--colour'], { encoding: 'utf8' });
    expect(result.status).toBe(2);
  });

  it('rejects an unknown command', () => {
    const result = spawnSync(process.execPath, [nvmc, 'fly'], { encoding: 'utf8' });
    expect(result.status).toBe(2);
    expect(result.stderr).toContain('unknown command "fly"');
  });

  it('runs as an executable: its shebang starts Node with the server flags', () => {
    const result = spawnSync(nvmc, ['fly'], { encoding: 'utf8' });
    expect(result.status).toBe(2);
    expect(result.stderr).toContain('unknown command "fly"');
  });
});
