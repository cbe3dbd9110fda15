/**
 * The speedometer of book client 9.0 (chapter 9, 9.2 Billboarding: screen-aligned billboards) as numbers:
 * where the dial, its needle and the digits sit on the screen, the needle's angle and which digits show.
 * Pure arithmetic, so the unit tests check it and the browser test finds the needle's pixels with it.
 */

/**
 * The dial's range. The book's dial turns the needle 4° per km/h from 140° (0 km/h) to −140° (70 km/h);
 * our cars reach about 200 km/h (core/sim/car-spec.ts: 55 m/s), so the same 280° sweep covers 0–280 km/h,
 * 1° per km/h, and the needle stays on the scale at any speed the car reaches.
 */
export const dialMaxKmh = 280;
/** The needle's angle at 0 km/h, degrees anticlockwise from straight up (the book's 140°). */
export const needleStartDegrees = 140;
/** The sweep from 0 to `dialMaxKmh`. */
export const needleSweepDegrees = 280;

/**
 * The needle's angle for a speed, degrees anticlockwise from straight up: 140° at rest, 0° (up) at half
 * the range, −140° at `dialMaxKmh` and beyond (the needle rests on its stop); reversing reads as its speed.
 */
export function needleAngleDegrees(speedKmh: number): number {
  if (!Number.isFinite(speedKmh)) throw new Error(`speedometer: speed ${speedKmh} km/h is not a number`);
  const clamped = Math.min(Math.abs(speedKmh), dialMaxKmh);
  return needleStartDegrees - (needleSweepDegrees * clamped) / dialMaxKmh;
}

/** Unit vector the needle points along on the screen (x right, y up) for an angle from `needleAngleDegrees`. */
export function needleDirection(angleDegrees: number): [number, number] {
  const a = (angleDegrees * Math.PI) / 180;
  return [-Math.sin(a), Math.cos(a)];
}

/**
 * The digits of the read-out, hundreds, tens, units, of the whole km/h (the book's client shows two
 * digits and indexes a digit "10" above 99 km/h: three digits, clamped at 999). A leading zero is null,
 * shown blank; 0 km/h shows one 0.
 */
export function speedDigits(speedKmh: number): [number | null, number | null, number] {
  if (!Number.isFinite(speedKmh)) throw new Error(`speedometer: speed ${speedKmh} km/h is not a number`);
  const whole = Math.min(999, Math.floor(Math.abs(speedKmh)));
  const hundreds = Math.floor(whole / 100);
  const tens = Math.floor(whole / 10) % 10;
  const units = whole % 10;
  return [hundreds > 0 ? hundreds : null, hundreds > 0 || tens > 0 ? tens : null, units];
}

/** The texture rectangle of digit d in the strip of ten (the book's u ∈ [0.1 d, 0.1 d + 0.1], v ∈ [0, 1]). */
export function digitUvRect(digit: number): [number, number, number, number] {
  if (!Number.isInteger(digit) || digit < 0 || digit > 9)
    throw new Error(`speedometer: digit ${digit} is not an integer in 0–9`);
  return [0.1 * digit, 0, 0.1 * digit + 0.1, 1];
}

/** A screen-aligned billboard: centre and half-size in pixels from the canvas's bottom-left corner. */
export interface ScreenRect {
  centre: [number, number];
  halfSize: [number, number];
}

/** Where the gadget's parts are on a canvas of this size, in pixels (y up from the bottom). */
export interface SpeedometerLayout {
  dial: ScreenRect;
  /** The needle's quad: square, centred on the dial's pivot, its length the dial's radius. */
  needle: ScreenRect;
  /** The three digit cells, left to right. */
  digits: [ScreenRect, ScreenRect, ScreenRect];
}

/** The dial's radius as a fraction of the canvas's shorter side (so any size and pixel ratio look alike). */
export const dialRadiusFraction = 0.1;

/**
 * The gadget's layout: sized from the canvas's shorter side, so it is round and of the same relative size
 * on any canvas and at any pixel ratio (the book scales by the width and corrects by the aspect ratio;
 * on a tall canvas that grows the dial off the screen). In the chase and other views it sits in the
 * bottom-left corner as in the book (Figure 9.4); in the driver's view it sits on the dashboard, left of
 * the centre, below its top edge (render/cockpit-shape.ts: the dashboard rises to −0.5 in NDC at the middle).
 */
export function speedometerLayout(width: number, height: number, onDashboard: boolean): SpeedometerLayout {
  if (!(width >= 1 && height >= 1)) throw new Error(`speedometer: canvas ${width}×${height} is empty`);
  const radius = dialRadiusFraction * Math.min(width, height);
  const margin = 0.25 * radius;
  const centre: [number, number] = onDashboard
    ? [width * 0.5 - 1.6 * radius, (height * 0.25) / 2]
    : [margin + radius, margin + radius];
  if (onDashboard) centre[1] = Math.max(centre[1], radius + 2);
  const cell: [number, number] = [0.2 * radius, 0.32 * radius];
  const digitsY = centre[1] - 0.45 * radius;
  const digit = (i: number): ScreenRect => ({
    centre: [centre[0] + (i - 1) * 2.1 * cell[0], digitsY],
    halfSize: [...cell],
  });
  return {
    dial: { centre, halfSize: [radius, radius] },
    needle: { centre: [...centre], halfSize: [radius, radius] },
    digits: [digit(0), digit(1), digit(2)],
  };
}
