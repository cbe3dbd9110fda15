import { describe, expect, it } from 'vitest';
import {
  countdownBeepHz,
  engineTone,
  gearCount,
  idleHz,
  impactLevel,
  redlineHz,
  squealLevel,
} from '../../src/audio/engine-tone';

const topSpeed = 60;

describe('the engine tone', () => {
  it('idles at rest and is louder and brighter under throttle', () => {
    const coasting = engineTone(0, 0, topSpeed);
    const pressed = engineTone(0, 1, topSpeed);
    expect(coasting.frequencyHz).toBe(idleHz);
    expect(coasting.gear).toBe(0);
    expect(pressed.frequencyHz).toBe(idleHz);
    expect(pressed.gain).toBeGreaterThan(coasting.gain);
    expect(pressed.cutoffHz).toBeGreaterThan(coasting.cutoffHz);
  });

  it('rises with speed inside each gear and drops at each shift, always above idle when moving', () => {
    let previous = engineTone(0, 1, topSpeed);
    let shifts = 0;
    for (let speed = 0.5; speed <= topSpeed; speed += 0.5) {
      const tone = engineTone(speed, 1, topSpeed);
      expect(tone.frequencyHz).toBeGreaterThan(idleHz);
      expect(tone.frequencyHz).toBeLessThanOrEqual(redlineHz);
      if (tone.gear === previous.gear) expect(tone.frequencyHz).toBeGreaterThan(previous.frequencyHz);
      else {
        expect(tone.gear).toBe(previous.gear + 1);
        if (previous.gear > 0) {
          shifts++;
          expect(tone.frequencyHz).toBeLessThan(previous.frequencyHz);
        }
      }
      previous = tone;
    }
    expect(shifts).toBe(gearCount - 1);
    expect(engineTone(topSpeed * 2, 1, topSpeed).frequencyHz).toBeCloseTo(redlineHz, 9);
  });

  it('reads reversing like driving forward, and a broken figure as rest', () => {
    expect(engineTone(-10, 0.5, topSpeed)).toEqual(engineTone(10, 0.5, topSpeed));
    expect(engineTone(Number.NaN, Number.NaN, topSpeed)).toEqual(engineTone(0, 0, topSpeed));
  });
});

describe('the tyres, impacts and the countdown', () => {
  it('squeal only when the car slides sideways', () => {
    expect(squealLevel(30, 30)).toBe(0);
    expect(squealLevel(30, 29.95)).toBe(0);
    expect(squealLevel(10, 0)).toBe(1);
    expect(squealLevel(Math.hypot(20, 6), 20)).toBeCloseTo(0.5, 10);
  });

  it('thud for a jolt past what the engine and brakes give, not for hard braking', () => {
    expect(impactLevel(12)).toBe(0);
    expect(impactLevel(25)).toBe(0);
    expect(impactLevel(87.5)).toBeCloseTo(0.5, 10);
    expect(impactLevel(1000)).toBe(1);
    expect(impactLevel(Number.POSITIVE_INFINITY)).toBe(0);
  });

  it('beep low for 3, 2, 1 and an octave up for GO', () => {
    expect(countdownBeepHz('3')).toBe(440);
    expect(countdownBeepHz('1')).toBe(440);
    expect(countdownBeepHz('GO')).toBe(880);
    expect(countdownBeepHz(null)).toBeNull();
  });
});
