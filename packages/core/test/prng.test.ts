import { describe, expect, it } from 'vitest';
import { nextUint32, Random, type RandomState, seedRandom, splitMix32 } from '../src/random/prng';

/**
 * A second, independent xoshiro128** written from the algorithm's definition (Blackman & Vigna,
 * "Scrambled linear pseudorandom number generators", 2018; the C code at prng.di.unimi.it) in BigInt
 * arithmetic with explicit 32-bit masks — no Math.imul, no `>>> 0` — so a slip in the production
 * code's 32-bit idioms cannot be repeated here.
 */
const MASK = 0xffffffffn;
const rotlBig = (x: bigint, k: bigint) => ((x << k) | (x >> (32n - k))) & MASK;

function referenceNext(s: bigint[]): bigint {
  const result = (rotlBig((s[1] * 5n) & MASK, 7n) * 9n) & MASK;
  const t = (s[1] << 9n) & MASK;
  s[2] ^= s[0];
  s[3] ^= s[1];
  s[1] ^= s[2];
  s[0] ^= s[3];
  s[2] ^= t;
  s[3] = rotlBig(s[3], 11n);
  return result;
}

/** The project's seeding (prng.ts: SplitMix32 with the MurmurHash3 finaliser), also in BigInt. */
function referenceSplitMix32(x: bigint): bigint {
  const y = (x + 0x9e3779b9n) & MASK;
  let z = y;
  z = ((z ^ (z >> 16n)) * 0x85ebca6bn) & MASK;
  z = ((z ^ (z >> 13n)) * 0xc2b2ae35n) & MASK;
  return (z ^ (z >> 16n)) & MASK;
}

function referenceSeed(seed: number, key: number): bigint[] {
  let x = referenceSplitMix32(BigInt(seed >>> 0)) ^ ((BigInt(key >>> 0) * 0x632be5abn) & MASK);
  return Array.from({ length: 4 }, () => {
    x = referenceSplitMix32(x);
    return x;
  });
}

const stateOf = (s: readonly number[]): RandomState => ({ s0: s[0], s1: s[1], s2: s[2], s3: s[3] });

describe('xoshiro128** streams', () => {
  it('matches the published reference sequence of xoshiro128** for a given state', () => {
    // Test data produced with the reference C implementation (prng.di.unimi.it/xoshiro128starstar.c)
    // for the state below, as published in edorfaus/xoshiro-6502 (test-rom/testdata.asm): the
    // outputs and the state after each step. Independent of this project's code.
    const state = stateOf([0x964d4a0c, 0xd40ab895, 0xad7fdecb, 0x3006f0f0]);
    const expected = [
      [0xf1391922, 0x72410269, 0xef382c52, 0x2e43bec7, 0x62432f20],
      [0x6fe53806, 0xff3a011b, 0xb33a90fc, 0x2c5a18ae, 0xd81b946b],
      [0xa5be2840, 0x941b058c, 0x605a8949, 0xa641e1b5, 0x0824bb59],
      [0xf510ee70, 0xfc65379c, 0x52006d70, 0x87487639, 0xf1908343],
    ];
    for (const [output, s0, s1, s2, s3] of expected) {
      expect(nextUint32(state)).toBe(output);
      expect(state).toEqual({ s0, s1, s2, s3 });
    }
  });

  it('agrees with an independent BigInt xoshiro128** for 10 000 outputs from several states', () => {
    const states = [
      [1, 2, 3, 4],
      [0xffffffff, 0xffffffff, 0xffffffff, 0xffffffff],
      [0x80000000, 0, 0, 1],
      [0xdeadbeef, 0x01234567, 0x89abcdef, 0x7fffffff],
    ];
    for (const s of states) {
      const ours = stateOf(s);
      const ref = s.map(BigInt);
      for (let i = 0; i < 10_000; i++) expect(nextUint32(ours)).toBe(Number(referenceNext(ref)));
    }
  });

  it('seeds exactly as the BigInt reference of the project’s SplitMix32 seeding', () => {
    for (const x of [0, 1, 0x9e3779b9, 0xffffffff, 123456789]) {
      expect(splitMix32(x)).toBe(Number(referenceSplitMix32(BigInt(x))));
    }
    for (const [seed, key] of [
      [1, 0],
      [42, 7],
      [0xffffffff, 0xffffffff],
      [-1, 3],
    ]) {
      const ref = referenceSeed(seed, key);
      const ours = seedRandom(seed, key);
      expect([ours.s0, ours.s1, ours.s2, ours.s3]).toEqual(ref.map(Number));
      for (let i = 0; i < 1000; i++) expect(nextUint32(ours)).toBe(Number(referenceNext(ref)));
    }
  });

  it('pins the first values of seed 1 (computed by the BigInt reference above, not by prng.ts)', () => {
    const r = new Random(1);
    expect([r.uint32(), r.uint32(), r.uint32()]).toEqual([3915505223, 738585492, 2771401732]);
    const ref = referenceSeed(1, 0);
    expect([referenceNext(ref), referenceNext(ref), referenceNext(ref)].map(Number)).toEqual([
      3915505223, 738585492, 2771401732,
    ]);
  });

  it('gives the same sequence for the same seed and key', () => {
    const a = seedRandom(42, 7);
    const b = seedRandom(42, 7);
    for (let i = 0; i < 1000; i++) expect(nextUint32(a)).toBe(nextUint32(b));
  });

  it('gives different sequences for different keys', () => {
    const a = new Random(42, 1);
    const b = new Random(42, 2);
    const same = Array.from({ length: 100 }, () => a.uint32() === b.uint32()).filter(Boolean).length;
    expect(same).toBeLessThan(3);
  });

  it('passes a chi-square uniformity test over 64 bins (false-failure rate 0.1 %, fixed seed)', () => {
    // 64 000 floats into 64 equal bins, 1000 expected per bin; under uniformity the statistic is
    // χ² with 63 degrees of freedom, whose 0.999 quantile is 103.44 (Wilson–Hilferty gives 103.45).
    // A correct generator fails with probability 0.001 for a random seed; the seed is fixed, so the
    // test is deterministic. Moving 1.5 % of the draws into the last bin scores ~1900 (seeds 1, 2, 3, 123).
    const bins = 64;
    const draws = 64_000;
    const expected = draws / bins;
    const r = new Random(123);
    const counts = new Array<number>(bins).fill(0);
    for (let i = 0; i < draws; i++) counts[Math.floor(r.float() * bins)]++;
    const chiSquare = counts.reduce((sum, c) => sum + (c - expected) ** 2 / expected, 0);
    expect(chiSquare).toBeLessThan(103.44);
  });

  it('keeps ints inside their inclusive bounds', () => {
    const r = new Random(9);
    for (let i = 0; i < 10_000; i++) {
      const v = r.int(-3, 3);
      expect(v).toBeGreaterThanOrEqual(-3);
      expect(v).toBeLessThanOrEqual(3);
    }
  });
});
