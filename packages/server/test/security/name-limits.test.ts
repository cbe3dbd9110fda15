import { decodeServerMessage, encodeServerMessage, protocolLimits } from '@nvmc/core';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { cleanPlayerName, defaultLimits } from '../../src/limits';

// Issue 20, finding 3, as a property: whatever the decoder lets through (a name of at most
// `nameBytes` UTF-8 bytes) cleans to undefined or to a string the encoder accepts, unchanged by a
// second cleaning and by NFC.

/** Characters that change length under NFC (the BMP's seven letters that grow, U+FA6C and U+FACF–FAD7, decomposed accents, Hangul jamo). */
const tricky = [
  '\uFA6C',
  '\uFA6D',
  '\u{2F800}',
  '\uF900',
  'e\u0301',
  '\u1100\u1161\u11A8',
  'Å',
  '\u212B',
  'ﬁ',
];

const decodable = fc
  .oneof(
    fc.array(fc.oneof(fc.string({ unit: 'binary', maxLength: 8 }), fc.constantFrom(...tricky)), {
      maxLength: 24,
    }),
    // Characters that grow (3 bytes in, 4 out) after a short prefix: the case that broke the roster.
    fc
      .tuple(
        fc.string({ maxLength: 4 }),
        fc.array(fc.constantFrom('\uFA6C', '\uFACF', '\uFAD0', '\uFAD5'), { minLength: 1, maxLength: 16 }),
      )
      .map(([prefix, growing]) => [prefix, ...growing]),
  )
  .map((parts) => parts.join(''))
  .filter((name) => Buffer.byteLength(name, 'utf8') <= protocolLimits.nameBytes);

function encodesAsRoster(name: string): string {
  const bytes = encodeServerMessage({
    type: 'roster',
    cars: [{ carId: 1, name, bot: false, connected: true }],
  });
  const decoded = decodeServerMessage(bytes);
  if (decoded.type !== 'roster') throw new Error('not a roster');
  return decoded.cars[0].name;
}

describe('cleaned names fit the protocol', () => {
  it('any decodable name cleans to one the roster and room list encode', () => {
    fc.assert(
      fc.property(decodable, (name) => {
        const cleaned = cleanPlayerName(name, defaultLimits.maxNameLength);
        if (cleaned === undefined) return;
        expect(Buffer.byteLength(cleaned, 'utf8')).toBeLessThanOrEqual(protocolLimits.nameBytes);
        expect(encodesAsRoster(cleaned)).toBe(cleaned);
        expect(cleanPlayerName(cleaned, defaultLimits.maxNameLength)).toBe(cleaned);
      }),
      { numRuns: 2000, seed: 20 },
    );
  });

  it('cuts between characters, never inside one', () => {
    const name = cleanPlayerName('\uFA6C'.repeat(16), 20);
    expect(name).toBe('\u{242EE}'.repeat(12)); // 12 × 4 bytes = 48
    expect(cleanPlayerName('a'.repeat(47) + '\uFA6C', 60)).toBe('a'.repeat(47));
  });
});
