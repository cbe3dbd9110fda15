/**
 * Chapter 7's running text (a self-exercise of 7.11.2 Client: a text scrolling on a floating polygon over the car):
 * the text drawn once with the canvas's 2D text into rgba8 texels (rows bottom to top as GL reads them),
 * and how far it has scrolled at a time. The pass (running-text-pass.ts) puts it on the polygon.
 */

/** The sign's texture's height in texels (its width is the message's: the strip wraps round seamlessly). */
export const runningTextHeight = 64;

/** What the sign says. */
export const runningTextMessage = 'EnvyMyCar · Introduction to Computer Graphics · chapter 7: texturing · ';

/** The sign's scroll speed: its texture's widths per second (one pass of the message in 8 s). */
export const scrollPerSecond = 1 / 8;

/** How far the text has moved along the sign at `time` seconds of the race, as a texture offset in [0, 1). */
export function scrollOffset(time: number): number {
  const offset = (time * scrollPerSecond) % 1;
  return offset < 0 ? offset + 1 : offset;
}

/** Flips rows top-to-bottom (a canvas's) into bottom-to-top (GL's). */
export function flipRows(texels: Uint8ClampedArray | Uint8Array, width: number, height: number): Uint8Array {
  const out = new Uint8Array(width * height * 4);
  const row = width * 4;
  for (let y = 0; y < height; y++) out.set(texels.subarray(y * row, (y + 1) * row), (height - 1 - y) * row);
  return out;
}

/**
 * The sign's texels, one message long (its end meets its start, so the strip wraps round): amber letters
 * on a dark, half see-through band, drawn with the canvas's 2D text.
 */
export function runningTextTexels(): { width: number; height: number; data: Uint8Array } {
  const height = runningTextHeight;
  const canvas = document.createElement('canvas');
  const font = `bold ${Math.round(height * 0.6)}px sans-serif`;
  const measure = canvas.getContext('2d');
  if (!measure) throw new Error('render: the running text needs a 2D canvas');
  measure.font = font;
  const width = Math.max(1, Math.ceil(measure.measureText(runningTextMessage).width));
  canvas.width = width;
  canvas.height = height;
  // Resizing the canvas resets its context's state: the font is set again.
  const g = canvas.getContext('2d')!;
  g.fillStyle = 'rgba(10, 10, 16, 0.75)';
  g.fillRect(0, 0, width, height);
  g.fillStyle = '#ffb000';
  g.font = font;
  g.textBaseline = 'middle';
  g.fillText(runningTextMessage, 0, height / 2);
  return { width, height, data: flipRows(g.getImageData(0, 0, width, height).data, width, height) };
}
