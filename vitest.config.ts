import { defineConfig } from 'vitest/config';

// Two projects: fast unit/property tests in Node (with tests/integration/, which join packages that
// do not depend on each other, e.g. the client's session against the real server), and browser
// end-to-end tests that drive Debian's Chromium (SwiftShader WebGL2) against a built client served
// by our own server.
export default defineConfig({
  test: {
    projects: [
      {
        test: {
          name: 'unit',
          include: ['packages/*/test/**/*.test.ts', 'tests/integration/**/*.test.ts'],
          environment: 'node',
          testTimeout: 60_000,
        },
      },
      {
        test: {
          name: 'e2e',
          include: ['tests/e2e/**/*.test.ts'],
          environment: 'node',
          globalSetup: ['tests/e2e/global-setup.ts'],
          testTimeout: 120_000,
          hookTimeout: 180_000,
          fileParallelism: false,
        },
      },
    ],
  },
});
